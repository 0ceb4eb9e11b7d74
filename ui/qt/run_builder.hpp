#pragma once
/// @file run_builder.hpp
/// @brief From the panels' GuiScenario to the core's inputs and to the worker's job. This is the one place
/// where the GUI's units (degrees, optional "use the default" values) become the core's SI inputs.

#include <memory>
#include <optional>
#include <string>

#include "core/maneuvering/maneuver.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "core/scenario/drift_table_cache.hpp"
#include "core/scenario/scenario.hpp"
#include "ui/qt/gui_scenario.hpp"
#include "ui/qt/simulation_worker.hpp"

namespace helmwave::gui {

/// The MMG maneuver settings of scenario for ship (angles to radians, defaults left empty for the core).
/// Throws InputError when a value is out of range for the ship (validateManeuver).
maneuvering::ManeuverSettings makeManeuverSettings(const GuiScenario& scenario,
                                                   const maneuvering::MmgShip& ship);

/// The scenario's wave as the core's "waves" section (calm, amplitude, length field, direction chi0).
scenario::WaveFields waveFields(const GuiScenario& scenario);
/// The scenario's coupling choice as the core's "coupling" section: the drift table chosen, or without one
/// the wave problem and grid of the table made on demand (table mode); direct mode: the wave problem.
scenario::CouplingFields couplingFields(const GuiScenario& scenario);

/// Why a run of scenario with ship stays in calm water although a wave is set (one sentence for the Waves
/// dock and the Messages), or nothing when the run is coupled to the wave or calm water was chosen. Table
/// coupling needs a ship whose ship file links a hull mesh (its "seakeeping" section: without a hull no
/// drift table can exist for it); without a drift table file the table is made on demand.
std::optional<std::string> calmWaterReason(const GuiScenario& scenario, const maneuvering::MmgShip& ship);

/// The job of a run: loads the ship and runs the maneuver on the worker thread from a copy of scenario.
/// In waves (calmWaterReason empty) the mean wave loads come from scenario::makeWaveLoadModel, built on the
/// functions `helmwave-cli maneuver` calls (makeScenarioWave, makeTableWaveLoads), and the result's series
/// carry X_W, Y_W, N_W, chi and omega_e. Table coupling without a drift table makes the table on demand
/// first, as helmwave-cli does (scenario::onDemandDriftTableInputs, cached by its inputs in
/// scenario::driftTableCacheDirectory: $HELMWAVE_CACHE_DIR/drift-tables, ...): progress per row with the
/// row in the stage, cancel between time steps (the finished rows stay cached; the next run resumes), a
/// cached table at once; the job's notes receive "drift table: made on demand, N rows, cached in FILE" or
/// "drift table: cached table reused (...)". The job's warnings receive the wave warnings (linear range,
/// unsettled table rows, clamped lookups). Direct coupling builds the wave problem as helmwave-cli maneuver
/// --coupling direct does (scenario::shipWaveProblemBody, scenario::shipDirectCouplingOptions), warms it up
/// with progress and cancel, advances it with every accepted sample and notes "direct coupling: N hull + M
/// free-surface panels, ...". Partial results are streamed from the integrator's accepted
/// samples (ManeuverSettings::onAcceptedStep, thinned to one per 0.02 L/U0); the final result replaces them.
std::shared_ptr<const SimulationJob> makeManeuverJob(const GuiScenario& scenario);

/// What the cache holds of the drift table that the scenario's next run would make on demand, or nothing
/// when the run makes none (calm water, zero amplitude, a drift table file, direct coupling, a ship without a
/// hull): builds the table's inputs as the run does (scenario::onDemandDriftTableInputs: loads the seakeeping
/// hull, a fraction of a second) and reads the cache (scenario::driftTableCacheStatus); computes no row.
/// Throws what onDemandDriftTableInputs throws (bad grid, unreadable hull).
std::optional<scenario::DriftTableCacheStatus> onDemandTableCacheStatus(const GuiScenario& scenario,
                                                                        const maneuvering::MmgShip& ship);

/// Wavelength [m] of the scenario's wave for a ship of length lpp [m] (deep water for periods).
double waveLength(const GuiScenario& scenario, double lpp);

}  // namespace helmwave::gui
