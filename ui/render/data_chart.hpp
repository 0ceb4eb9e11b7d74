#pragma once
/// @file data_chart.hpp
/// @brief A report figure of generic (x, y) data series on one pair of axes, in the project style: lines,
/// markers or both per series, linear or logarithmic axes, automatic or fixed ranges, a legend placed in the
/// corner of the axes box that covers the least data. Used by `helmwave-cli plot` (CSV to PNG for the
/// validation scripts); it knows nothing about files or command lines.

#include <vtkContextScene.h>
#include <vtkImageData.h>
#include <vtkRect.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ui/render/offscreen_window.hpp"

namespace helmwave::render {

/// How a series is drawn.
enum class SeriesStyle {
  Lines,       ///< straight segments between consecutive points, in the given order (a lone point: marker)
  Points,      ///< a marker at each point, no line
  LinesPoints  ///< both
};

/// Parses "lines", "points" or "linespoints". Throws InputError naming the text otherwise.
SeriesStyle parseSeriesStyle(const std::string& text);

/// One data series: x and y of equal length (any units; the axis titles say which), its legend entry.
struct DataSeries {
  std::string label;  ///< legend entry; hidden from the legend when empty
  std::vector<double> x;
  std::vector<double> y;
  SeriesStyle style = SeriesStyle::Lines;
};

/// A closed axis interval [minimum, maximum] in data units (minimum < maximum).
struct AxisInterval {
  double minimum = 0.0;
  double maximum = 1.0;
};

/// Titles, axis scales and ranges of a data chart.
struct DataChartOptions {
  std::string title;   ///< above the axes; no title band when empty
  std::string xTitle;  ///< e.g. style::quantityLabel("Wave frequency", "omega", "rad/s")
  std::string yTitle;
  bool logX = false;  ///< base-10 logarithmic x axis (every x must then be > 0)
  bool logY = false;  ///< base-10 logarithmic y axis (every y must then be > 0)
  /// Fixed x range; when absent the range is the data's, widened by 5 % of its span on each side (of the
  /// log10 span on a log axis). Data outside a fixed range is clipped.
  std::optional<AxisInterval> xRange;
  std::optional<AxisInterval> yRange;  ///< same for y
};

/// Throws InputError when the chart cannot be drawn: no series; a series with x and y of different lengths
/// or without points; a non-finite value; a value <= 0 on a log axis (naming the series, the point and the
/// value); a range with minimum >= maximum, non-finite, or with minimum <= 0 on a log axis.
void validateDataChart(const std::vector<DataSeries>& series, const DataChartOptions& options);

/// Adds the chart (axes, series, legend) and its title into scene, within area [px, scene coordinates,
/// origin lower left] of a figure figureHeight pixels high. Series are drawn in order with the style's
/// colours (style::seriesColor(i) for series i) and, where they have markers, a marker shape per series
/// (circle, square, diamond, cross, plus, repeating). Validates first (validateDataChart). A linear axis
/// whose largest magnitude is 1e5 or more, or below 1e-3, is drawn in units of its power of ten (the values
/// divided by 10^e, " (\u00d7 1e<e>)" appended to its title): VTK draws no line for values of about 1e10.
void addDataChart(vtkContextScene* scene, const std::vector<DataSeries>& series,
                  const DataChartOptions& options, const vtkRectf& area, int figureHeight);

/// The chart alone in a figure of size [px], rendered offscreen (RGB image, origin lower left).
vtkSmartPointer<vtkImageData> renderDataChart(const std::vector<DataSeries>& series,
                                              const DataChartOptions& options, const ImageSize& size,
                                              const OffscreenWindowOptions& window = {});

/// renderDataChart written atomically to a PNG file (complete or absent). Throws as validateDataChart, and
/// FileError naming path when it cannot be written.
void writeDataChartPng(const std::vector<DataSeries>& series, const DataChartOptions& options,
                       const ImageSize& size, const std::filesystem::path& path,
                       const OffscreenWindowOptions& window = {});

}  // namespace helmwave::render
