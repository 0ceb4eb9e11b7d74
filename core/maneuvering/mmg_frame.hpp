#pragma once
/// @file mmg_frame.hpp
/// @brief The ONE interface between the MMG frame (inside core/maneuvering: y to starboard, z down) and
/// Helmwave's frames (core/common/conventions.hpp: earth Z up, body y to port). Every conversion in the
/// maneuvering module goes through the functions of this file; nothing else in the module knows Helmwave's
/// frame.
///
/// MMG earth frame: x0 forward along the initial course, y0 to starboard of it, psi_mmg clockwise from above.
/// Helmwave earth frame: X = x0, Y = -y0, psi = -psi_mmg. Body: v = -v_m, r = -r_mmg, Y = -Y_mmg,
/// N = -N_mmg; X, u and the rudder angle (MMG sign, documented in ManeuverTimeSeries) are unchanged.

#include <functional>
#include <vector>

#include "core/maneuvering/maneuver_result.hpp"
#include "core/maneuvering/mmg_model.hpp"

namespace helmwave::maneuvering {

/// Loads in Helmwave's body frame: X forward [N], Y to PORT [N], N about z UP [N m].
struct BodyFrameLoads {
  double X = 0.0;
  double Y = 0.0;
  double N = 0.0;
};

/// The slow state handed to an external load model, in Helmwave's frames.
struct BodyFrameState {
  double time = 0.0;         ///< [s]
  double x = 0.0;            ///< earth X of midship [m]
  double y = 0.0;            ///< earth Y of midship [m]
  double psi = 0.0;          ///< heading, from X towards Y [rad]
  double u = 0.0;            ///< surge [m/s]
  double v = 0.0;            ///< sway at midship, to port [m/s]
  double r = 0.0;            ///< yaw rate, counter-clockwise from above [rad/s]
  double rudderAngle = 0.0;  ///< delta [rad], MMG sign (positive = starboard turn)
};

/// External (e.g. mean second-order wave) loads as a function of the slow state: the plug-in point of the
/// wave issues. Called at every Runge-Kutta stage, at discarded trial steps and once more per recorded sample
/// (so several times at one time, and out of time order at zig-zag reversals); must be thread-compatible and
/// cheap (table interpolation). To observe accepted samples use ManeuverSettings::onAcceptedStep.
using ExternalLoadFunction = std::function<BodyFrameLoads(const BodyFrameState&)>;

/// One integration sample in the MMG frame (internal to the module, full resolution).
struct MmgSample {
  double time = 0.0;
  double x0 = 0.0, y0 = 0.0, psi = 0.0;  ///< MMG earth frame [m, m, rad]
  MmgVelocity velocity;
  MmgAcceleration acceleration;  ///< d/dt of velocity at the sample
  double rudderAngle = 0.0;      ///< [rad]
  double rps = 0.0;              ///< [1/s]
  MmgLoads external;             ///< external loads used, MMG frame
};

/// MMG sample -> Helmwave state (for the external-load callback).
BodyFrameState toBodyFrame(const MmgSample& sample);
/// Helmwave body-frame loads -> MMG loads.
MmgLoads toMmgFrame(const BodyFrameLoads& loads);
/// Fills result.series from MMG samples (converting every quantity to Helmwave's frame).
void fillTimeSeries(const std::vector<MmgSample>& samples, ManeuverTimeSeries& series);

}  // namespace helmwave::maneuvering
