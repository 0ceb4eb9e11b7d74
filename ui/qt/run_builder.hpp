#pragma once
/// @file run_builder.hpp
/// @brief From the panels' GuiScenario to the core's inputs and to the worker's job. This is the one place
/// where the GUI's units (degrees, optional "use the default" values) become the core's SI inputs.

#include <memory>

#include "core/maneuvering/maneuver.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "ui/qt/gui_scenario.hpp"
#include "ui/qt/simulation_worker.hpp"

namespace helmwave::gui {

/// The MMG maneuver settings of scenario for ship (angles to radians, defaults left empty for the core).
/// Throws InputError when a value is out of range for the ship (validateManeuver).
maneuvering::ManeuverSettings makeManeuverSettings(const GuiScenario& scenario,
                                                   const maneuvering::MmgShip& ship);

/// The job of a run: loads the ship and runs the maneuver on the worker thread from a copy of scenario.
/// Partial results are streamed from the integrator's accepted samples (ManeuverSettings::onAcceptedStep,
/// thinned to one per 0.02 L/U0); the final result replaces them.
std::shared_ptr<const SimulationJob> makeManeuverJob(const GuiScenario& scenario);

/// Wavelength [m] of the scenario's wave for a ship of length lpp [m] (deep water for periods).
double waveLength(const GuiScenario& scenario, double lpp);

}  // namespace helmwave::gui
