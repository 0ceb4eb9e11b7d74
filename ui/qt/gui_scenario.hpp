#pragma once
/// @file gui_scenario.hpp
/// @brief Everything the set-up panels edit, as one plain value. A run takes a copy (the immutable snapshot
/// the worker computes from); the panels never hand out references to their widgets' state.

#include <optional>
#include <string>

#include "core/scenario/scenario.hpp"

namespace helmwave::gui {

/// How the wave length is given in the Waves panel.
enum class WaveLengthInput { Wavelength, LambdaOverL, Period };

/// How the mean wave loads enter the maneuver (docs/coupling.md).
enum class WaveCoupling {
  Table,   ///< X_W, Y_W, N_W interpolated from a drift table (coupling::TableWaveLoads)
  Direct,  ///< the seakeeping solver inside the maneuver (coupling::DirectWaveLoads; driftTable unused)
};

/// Linearisation of the free-surface conditions of the seakeeping solver (method.md section 4).
/// The set-up of one run, in the units shown to the user (degrees, m, s), converted to SI radians when the
/// core inputs are built.
struct GuiScenario {
  // Hull
  std::string hullSpec = "s175";  ///< built-in spec ("s175", "wigley:L=3,B=0.3,T=0.1875") or mesh path
  std::optional<double> draft;    ///< [m]; empty = design draught (built-ins) / file's z = 0 (meshes)
  double meshScale = 1.0;         ///< mesh files: coordinate factor [-]
  std::optional<int> hullPanels;  ///< target wetted panel count; empty = the hull's default

  // Ship (MMG data)
  std::string ship = "s175";  ///< built-in ship name or ship file path

  // Waves
  bool calmWater = true;
  double waveAmplitude = 1.0;  ///< zeta_a [m]
  WaveLengthInput waveLengthInput = WaveLengthInput::LambdaOverL;
  double waveLengthValue = 1.0;     ///< [m], [-] or [s] according to waveLengthInput
  double waveDirectionDeg = 180.0;  ///< chi0, propagation direction, earth frame [deg]
  WaveCoupling waveCoupling = WaveCoupling::Table;
  std::string driftTable;  ///< drift table CSV for table coupling (absolute or relative to the cwd); "" = the
                           ///< table made on demand and cached (docs/coupling.md)
  /// The table made on demand (table coupling without driftTable): the wave problem's numerics
  /// ("coupling.wave_problem") and the grid ("coupling.table"); empty fields = the defaults. Kept through
  /// scenario files; not edited in the docks.
  scenario::WaveProblemFields waveProblem;
  scenario::OnDemandTableFields onDemandTable;

  // Maneuver
  bool zigzag = false;                           ///< false = turning circle
  bool starboard = true;                         ///< turning side / side of the first zig-zag rudder
  double rudderAngleDeg = 35.0;                  ///< turning: |delta| [deg]
  double zigzagRudderDeg = 10.0;                 ///< zig-zag A [deg]
  double zigzagHeadingDeg = 10.0;                ///< zig-zag B [deg]
  std::optional<double> rudderRateDegPerSecond;  ///< empty = ship file's steering rate
  std::optional<double> approachSpeed;           ///< U0 [m/s]; empty = ship file's approach speed
  std::optional<double> rps;                     ///< [1/s]; empty = self-propulsion point
  std::optional<double> duration;                ///< [s]; empty = maneuver default

  // Numerics
  double timeStepFactor = 0.01;  ///< MMG RK4 step as a fraction of L/U0 (kDefaultTimeStepFactor)
  // The wave problem's numerics (hull panels, free-surface resolution, steps per period) are waveProblem's
  // fields above: empty = the automatic defaults (docs/seakeeping-convergence.md).
};

}  // namespace helmwave::gui
