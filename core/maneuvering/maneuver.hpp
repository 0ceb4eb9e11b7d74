#pragma once
/// @file maneuver.hpp
/// @brief Calm-water (or externally loaded) maneuvers with the MMG model: turning, zig-zag and a user rudder
/// schedule, integrated with fixed-step RK4, and the standard IMO/ITTC indices.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/progress.hpp"
#include "core/maneuvering/maneuver_result.hpp"
#include "core/maneuvering/mmg_frame.hpp"
#include "core/maneuvering/mmg_model.hpp"

namespace helmwave::maneuvering {

enum class ManeuverKind { Turning, ZigZag, Schedule };

/// Side of the (first) rudder order: starboard = positive MMG rudder angle.
enum class TurnSide { Starboard, Port };

/// A rudder order at a time: commanded angle [rad] (MMG sign), the steering gear follows at its rate limit.
struct RudderOrder {
  double time = 0.0;   ///< [s]
  double angle = 0.0;  ///< [rad]
};

/// Reads a rudder schedule CSV: an optional header line, then "time_s,angle_deg" rows with increasing times.
/// Throws FileError naming the file and line for malformed rows and InputError for an angle beyond maxAngle.
std::vector<RudderOrder> loadRudderSchedule(const std::filesystem::path& file, double maxAngle);

/// Observer of the accepted samples of a maneuver (the slow state in Helmwave's frames).
using AcceptedStepFunction = std::function<void(const BodyFrameState&)>;

/// What to simulate. Angles in rad (MMG sign convention for the rudder), times in s, speeds in m/s.
struct ManeuverSettings {
  ManeuverKind kind = ManeuverKind::Turning;
  TurnSide side = TurnSide::Starboard;  ///< turning side, or side of the first zig-zag rudder
  double rudderAngle = 0.0;             ///< turning: |delta| [rad]; zig-zag: A [rad]
  double zigzagHeading = 0.0;           ///< zig-zag: B, heading change that reverses the rudder [rad]
  std::vector<RudderOrder> schedule;    ///< schedule maneuver: orders (time ascending)
  double approachSpeed = 0.0;           ///< U0 [m/s] (> 0)
  std::optional<double> rps;            ///< propeller revolutions [1/s]; empty = self-propulsion point
  std::optional<double> rudderRate;     ///< steering rate [rad/s]; empty = the ship file's value
  std::optional<double> duration;       ///< simulated time [s]; empty = maneuver default (see docs/mmg.md)
  std::optional<double> timeStep;       ///< RK4 step [s]; empty = defaultTimeStepFactor * L / U0
  ExternalLoadFunction externalLoads;   ///< optional X_W, Y_W, N_W (Helmwave body frame); may be empty
  /// Optional observer, called exactly once per accepted sample (the initial state, every completed RK4 step
  /// and every zig-zag reversal instant), in time order, never at Runge-Kutta stages or discarded trial
  /// steps: the hook for live previews and for stateful load models that advance with the maneuver.
  AcceptedStepFunction onAcceptedStep;
  std::string description;  ///< overrides the automatic description when not empty
};

/// Default RK4 step as a fraction of L/U0, chosen by the step-convergence test in
/// tests/maneuvering/test_maneuvers.cpp (indices change by less than 1e-5 relative when the step is halved).
inline constexpr double kDefaultTimeStepFactor = 0.02;

/// Validates the settings against the ship (rudder beyond the limit, missing zig-zag angles, negative
/// speed...); throws InputError naming the field.
void validateManeuver(const MmgShip& ship, const ManeuverSettings& settings);

/// Runs the maneuver. Results in Helmwave's frame (see ManeuverTimeSeries), one sample per RK4 step plus the
/// exact rudder-reversal instants. progress may be null.
ManeuverResult simulateManeuver(const MmgModel& model, const ManeuverSettings& settings,
                                ProgressSink* progress = nullptr);

/// The standard indices from MMG samples (exposed for tests): events interpolated by cubic Hermite
/// polynomials between the samples (heading with its rate, positions with their velocities).
ManeuverIndices computeIndices(const std::vector<MmgSample>& samples, const ManeuverSettings& settings,
                               const std::vector<double>& reversalTimes);

}  // namespace helmwave::maneuvering
