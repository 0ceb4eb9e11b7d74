#pragma once
/// @file maneuver_charts.hpp
/// @brief The charts behind maneuver_figures.hpp, for the GUI (its own vtkContextView) and the tests: the
/// earth-fixed trajectory with equal axis scales and the time-history panels.

#include <vtkContextScene.h>
#include <vtkImageData.h>
#include <vtkRect.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

#include "core/maneuvering/maneuver_result.hpp"
#include "ui/render/maneuver_figures.hpp"
#include "ui/render/offscreen_window.hpp"

namespace helmwave::render {

/// Throws InputError when result cannot be plotted: fewer than two samples, a series (x, y, psi, u, v, r,
/// rudderAngle) whose length differs from time's, wave series neither empty nor of time's length, or
/// lpp <= 0.
void validateManeuverResult(const helmwave::maneuvering::ManeuverResult& result);

/// Linear interpolation of a time series at time t [s] (times ascending; clamped to the end values).
double interpolateAtTime(const std::vector<double>& times, const std::vector<double>& values, double t);

/// True when any of the mean wave force series is non-zero.
bool hasWaveLoads(const helmwave::maneuvering::ManeuverResult& result);

/// Adds the trajectory chart, its title and index annotation into scene, within area [px, scene
/// coordinates, origin lower left] of a figure figureHeight pixels high. Both axes are in ship lengths with
/// the same scale (a circle stays a circle).
void addTrajectoryChart(vtkContextScene* scene, const helmwave::maneuvering::ManeuverResult& result,
                        const vtkRectf& area, int figureHeight, const ManeuverFigureOptions& options);

/// Adds the time-history panels and the figure title into scene, within area [px].
void addTimeSeriesCharts(vtkContextScene* scene, const helmwave::maneuvering::ManeuverResult& result,
                         const vtkRectf& area, int figureHeight);

/// Adds the wave-load panels (X_W, Y_W [kN], N_W [MN m], chi [deg] when recorded) and the figure title into
/// scene, within area [px]. Throws InputError when the result has no wave loads.
void addWaveLoadCharts(vtkContextScene* scene, const helmwave::maneuvering::ManeuverResult& result,
                       const vtkRectf& area, int figureHeight);

/// The wave-load figure rendered offscreen (size [px]).
vtkSmartPointer<vtkImageData> renderWaveLoadFigure(const helmwave::maneuvering::ManeuverResult& result,
                                                   const ImageSize& size,
                                                   const OffscreenWindowOptions& window = {});

/// The trajectory figure rendered offscreen (size [px]).
vtkSmartPointer<vtkImageData> renderTrajectoryFigure(const helmwave::maneuvering::ManeuverResult& result,
                                                     const ImageSize& size,
                                                     const ManeuverFigureOptions& options,
                                                     const OffscreenWindowOptions& window = {});

/// The time-series figure rendered offscreen (size [px]).
vtkSmartPointer<vtkImageData> renderTimeSeriesFigure(const helmwave::maneuvering::ManeuverResult& result,
                                                     const ImageSize& size,
                                                     const OffscreenWindowOptions& window = {});

}  // namespace helmwave::render
