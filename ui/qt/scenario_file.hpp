#pragma once
/// @file scenario_file.hpp
/// @brief Scenario files for the GUI: read with the core's scenario reader (core/scenario/scenario.hpp, the
/// same one `helmwave-cli maneuver SCENARIO.json` uses) and written in its format (docs/scenario-format.md),
/// with the GUI-only settings (hull, free-surface numerics) in its "gui" section, the wave in "waves" and the
/// coupling mode and drift table in "coupling".

#include <QString>

#include "ui/qt/gui_scenario.hpp"

namespace helmwave::gui {

/// Reads path into a GuiScenario. Throws FileError / InputError (from the core reader) naming the file and
/// field at fault.
GuiScenario readScenarioFile(const QString& path);

/// Writes scenario atomically (complete file or none), then reads it back with the core reader so that a
/// file the CLI would reject is never left behind silently. lpp [m] and shipSpeed [m/s] convert the GUI's
/// time-step factor into time_step_s (0 = unknown: the step is then left to the core's default).
/// Throws FileError naming the file.
void writeScenarioFile(const GuiScenario& scenario, const QString& path, double lpp, double shipSpeed);

}  // namespace helmwave::gui
