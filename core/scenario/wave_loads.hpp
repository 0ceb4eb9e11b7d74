#pragma once
/// @file wave_loads.hpp
/// @brief A scenario's regular wave and the load model that feeds its maneuver (table coupling,
/// docs/coupling.md), built in one place for helmwave-cli and the GUI: the wave from the "waves" section
/// (length as lambda, lambda/Lpp, period or omega, deep water), the checks of the wave input, and the
/// coupling::TableWaveLoads read from the drift table of the "coupling" section.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/coupling/earth_wave.hpp"
#include "core/coupling/table_coupling.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "core/scenario/scenario.hpp"

namespace helmwave::scenario {

/// Receives each warning of a wave run as one line (e.g. "warning: the wave is beyond the linear range:
/// ..."). May be called during the maneuver (from the thread that runs it) for the drift table's one-time
/// out-of-range warnings.
using WaveWarningSink = std::function<void(const std::string& text)>;

/// The table-coupled load model of a run in waves. `loads` must stay alive while the maneuver that uses it
/// runs.
struct TableWaveLoadModel {
  std::filesystem::path driftTable;                 ///< the drift table file as given (resolved)
  std::size_t unsettledRows = 0;                    ///< table rows with settled = 0
  std::unique_ptr<coupling::TableWaveLoads> loads;  ///< X_W, Y_W, N_W from the table
};

/// The wave of a run in waves and its table-coupled load model (what the GUI runs). `loads` must stay alive
/// while the maneuver that uses it (ManeuverSettings::externalLoads, see attachTo) runs.
struct WaveLoadModel {
  coupling::EarthWave wave;                         ///< the earth-fixed regular wave (SI, chi0 in rad)
  std::string mode;                                 ///< "table"
  std::filesystem::path driftTable;                 ///< the drift table file as given (resolved)
  std::size_t unsettledRows = 0;                    ///< table rows with settled = 0
  std::unique_ptr<coupling::TableWaveLoads> loads;  ///< X_W, Y_W, N_W from the table

  /// Sets settings.externalLoads to these loads (this object must outlive the maneuver).
  void attachTo(maneuvering::ManeuverSettings& settings) const;
};

/// True when the sections describe a run in waves: "calm" is not true and an amplitude or a length is given.
bool isWaveRun(const WaveFields& waves);

/// The wave of waves for ship (lambda/L uses ship.lpp), or nothing in calm water (isWaveRun false).
/// Throws InputError when only one of amplitude and length is given (the message names the CLI flags and
/// the scenario fields) and for a wave steeper than breaking (coupling::makeEarthWave, "wave input: ...").
std::optional<coupling::EarthWave> makeScenarioWave(const WaveFields& waves,
                                                    const maneuvering::MmgShip& ship);

/// The table-coupled loads of wave for ship from the "coupling" section's drift table: read, checked
/// against the ship (coupling::TableWaveLoads: L and B within 0.5 %), unsettled rows warned through warn
/// ("warning: drift table ...: 5 of 7 rows did not settle ..."), and during the run the table's one-time
/// clamped-lookup warnings ("warning: drift table ...: speed ... is below the tabulated range ..."). Used by
/// helmwave-cli maneuver (table mode) and the GUI. Throws InputError when no drift table is given, for a
/// table of another ship, and FileError / InputError from the table reader (naming file and line).
TableWaveLoadModel makeTableWaveLoads(const coupling::EarthWave& wave, const CouplingFields& coupling,
                                      const maneuvering::MmgShip& ship, const WaveWarningSink& warn);

/// The wave and table-coupled load model of a run in waves, or nothing in calm water (the GUI's entry):
/// makeScenarioWave, the linear-range warning (through warn), makeTableWaveLoads. Throws InputError for
/// coupling.mode "direct" (it needs the wave problem's hull and numerics: helmwave-cli maneuver --coupling
/// direct), besides the errors of makeScenarioWave and makeTableWaveLoads.
std::optional<WaveLoadModel> makeWaveLoadModel(const WaveFields& waves, const CouplingFields& coupling,
                                               const maneuvering::MmgShip& ship, const WaveWarningSink& warn);

}  // namespace helmwave::scenario
