#include "ui/render/data_chart.hpp"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include "core/common/errors.hpp"
#include "ui/render/chart_figure.hpp"
#include "ui/render/image_io.hpp"
#include "ui/render/style.hpp"

namespace helmwave::render {
namespace {

std::string formatted(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

std::string seriesName(const DataSeries& series, std::size_t index) {
  return series.label.empty() ? "number " + std::to_string(index + 1) : "'" + series.label + "'";
}

/// The value on the axis' drawing scale: log10 on a log axis.
double toScale(double value, bool logarithmic) {
  return logarithmic ? std::log10(value) : value;
}

double fromScale(double value, bool logarithmic) {
  return logarithmic ? std::pow(10.0, value) : value;
}

/// An axis interval on its drawing scale (log10 of the data on a log axis).
struct ScaleInterval {
  double minimum = 0.0;
  double maximum = 1.0;
};

/// The data's interval on the drawing scale, widened by 5 % of its span at each end (a single value by
/// half a decade on a log axis, by 10 % of its magnitude, or 1 when it is zero, on a linear one).
ScaleInterval automaticInterval(const std::vector<DataSeries>& series, bool useX, bool logarithmic) {
  double minimum = std::numeric_limits<double>::infinity();
  double maximum = -std::numeric_limits<double>::infinity();
  for (const DataSeries& line : series) {
    for (const double value : useX ? line.x : line.y) {
      minimum = std::min(minimum, toScale(value, logarithmic));
      maximum = std::max(maximum, toScale(value, logarithmic));
    }
  }
  if (!(maximum > minimum)) {
    const double half = logarithmic ? 0.5 : (minimum != 0.0 ? 0.1 * std::abs(minimum) : 1.0);
    return {minimum - half, maximum + half};
  }
  const double pad = 0.05 * (maximum - minimum);
  return {minimum - pad, maximum + pad};
}

ScaleInterval axisInterval(const std::optional<AxisInterval>& fixed, const std::vector<DataSeries>& series,
                           bool useX, bool logarithmic) {
  if (fixed) {
    return {toScale(fixed->minimum, logarithmic), toScale(fixed->maximum, logarithmic)};
  }
  return automaticInterval(series, useX, logarithmic);
}

/// Sets an axis' scale and fixed range (given on the drawing scale).
void setAxis(vtkChartXY* chart, int location, const ScaleInterval& interval, bool logarithmic) {
  const double minimum = fromScale(interval.minimum, logarithmic);
  const double maximum = fromScale(interval.maximum, logarithmic);
  // The range is set in data units before and after switching the scale: vtkAxis decides whether a log
  // scale is active from the current range, and converts the range when the scale changes.
  setFixedAxisRange(chart, location, minimum, maximum);
  vtkAxis* axis = chart->GetAxis(location);
  axis->SetLogScale(logarithmic);
  axis->SetUnscaledRange(minimum, maximum);
  if (logarithmic && !axis->GetLogScaleActive()) {
    throw InputError("log axis: range " + formatted(minimum) + " to " + formatted(maximum) +
                     " cannot be drawn on a log scale");
  }
}

/// The smallest of 1, 2, 2.5, 5 times a power of ten that is >= raw (> 0).
double niceStep(double raw) {
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 2.5, 5.0}) {
    if (factor * decade >= raw * (1.0 - 1e-12)) {
      return factor * decade;
    }
  }
  return 10.0 * decade;
}

/// Multiples of a nice step in [minimum, maximum] (data units), at most about maximumCount of them.
std::vector<double> linearTickValues(double minimum, double maximum, double maximumCount) {
  const double step = niceStep((maximum - minimum) / maximumCount);
  std::vector<double> values;
  for (double multiple = std::ceil(minimum / step - 1e-9); multiple * step <= maximum + 1e-9 * step;
       multiple += 1.0) {
    const double value = multiple * step;
    values.push_back(std::abs(value) < 1e-9 * step ? 0.0 : value);
  }
  return values;
}

/// Tick marks with "%g" labels of an axis spanning [minimum, maximum] on its drawing scale over length
/// pixels, at least spacing pixels apart. Linear axis: multiples of the smallest 1, 2, 2.5 or 5 times a power
/// of ten that keeps them apart. Log axis: 1, 2, 5 times the powers of ten when they fit, else the powers of
/// ten (every n-th decade on a long axis); an axis shorter than that (about a decade) gets nice linear
/// values. (VTK's own choice crowds labels on large figures and gives odd values on short log axes.)
void setTicks(vtkAxis* axis, double minimum, double maximum, bool logarithmic, double length,
              double spacing) {
  const double maximumCount = std::max(2.0, std::floor(length / spacing));
  std::vector<double> values;
  if (!logarithmic) {
    values = linearTickValues(minimum, maximum, maximumCount);
  } else {
    const double firstDecade = std::floor(minimum);
    for (const std::vector<double>& mantissas :
         {std::vector<double>{1.0, 2.0, 5.0}, std::vector<double>{1.0}}) {
      std::vector<double> candidates;
      for (double decade = firstDecade; decade <= std::ceil(maximum); decade += 1.0) {
        for (const double mantissa : mantissas) {
          const double position = decade + std::log10(mantissa);
          if (position >= minimum - 1e-9 && position <= maximum + 1e-9) {
            candidates.push_back(std::pow(10.0, decade) * mantissa);
          }
        }
      }
      if (candidates.size() <= static_cast<std::size_t>(maximumCount)) {
        values = candidates;
        break;
      }
    }
    if (values.empty()) {  // more decades than room: every n-th power of ten
      const double every = std::ceil((maximum - minimum) / maximumCount);
      for (double decade = std::ceil(minimum / every) * every; decade <= maximum + 1e-9; decade += every) {
        values.push_back(std::pow(10.0, decade));
      }
    }
    if (values.size() < 3) {  // about a decade or less: nice values in data units
      const std::vector<double> linear =
          linearTickValues(std::pow(10.0, minimum), std::pow(10.0, maximum), std::min(maximumCount, 6.0));
      if (linear.size() > values.size()) {
        values = linear;
      }
    }
  }
  auto positions = vtkSmartPointer<vtkDoubleArray>::New();
  auto labels = vtkSmartPointer<vtkStringArray>::New();
  for (const double value : values) {
    if (!logarithmic || value > 0.0) {
      // Tick positions are on the drawing scale (log10 of the value on a log axis).
      positions->InsertNextValue(toScale(value, logarithmic));
      labels->InsertNextValue(formatted(value));
    }
  }
  axis->SetCustomTickPositions(positions, labels);
}

/// Margins [px] around the axes box for the tick labels and axis titles.
struct Margins {
  float left;
  float bottom;
  float right;
  float top;
};

Margins chartMargins(int figureHeight, bool yTitle, bool xTitle) {
  const auto tick = static_cast<float>(style::fontSize(style::TextRole::TickLabel, figureHeight));
  const auto title = static_cast<float>(style::fontSize(style::TextRole::AxisTitle, figureHeight));
  return {4.8F * tick + (yTitle ? 1.9F * title : 0.0F), 2.0F * tick + (xTitle ? 2.2F * title : 0.0F),
          2.6F * tick, 1.2F * tick};
}

/// Legend size [px] estimated from its entries (VTK measures it only while painting).
std::pair<float, float> estimatedLegendSize(std::size_t entries, std::size_t longestLabel, int figureHeight) {
  const auto font = static_cast<float>(style::fontSize(style::TextRole::Legend, figureHeight));
  return {3.5F * font + 0.56F * font * static_cast<float>(longestLabel),
          1.4F * font * static_cast<float>(entries) + font};
}

/// A point on the drawing scale [px from the axes box's lower-left corner].
using PixelPoint = std::pair<double, double>;

/// Where the series are drawn inside a box of width x height pixels: each point, and for series with
/// lines, samples every few pixels along the segments.
std::vector<PixelPoint> drawnSamples(const std::vector<DataSeries>& series, const ScaleInterval& xInterval,
                                     const ScaleInterval& yInterval, const DataChartOptions& options,
                                     double width, double height) {
  const auto toPixel = [&](double x, double y) {
    return PixelPoint{
        (toScale(x, options.logX) - xInterval.minimum) / (xInterval.maximum - xInterval.minimum) * width,
        (toScale(y, options.logY) - yInterval.minimum) / (yInterval.maximum - yInterval.minimum) * height};
  };
  constexpr double kSampleSpacing = 3.0;  // [px]
  constexpr double kMaximumSamplesPerSegment = 1000.0;
  std::vector<PixelPoint> samples;
  for (const DataSeries& line : series) {
    for (std::size_t point = 0; point < line.x.size(); ++point) {
      const PixelPoint end = toPixel(line.x[point], line.y[point]);
      if (line.style != SeriesStyle::Points && point > 0) {
        const PixelPoint start = toPixel(line.x[point - 1], line.y[point - 1]);
        const double length = std::hypot(end.first - start.first, end.second - start.second);
        const double steps = std::min(std::floor(length / kSampleSpacing), kMaximumSamplesPerSegment);
        for (double step = 1.0; step < steps; step += 1.0) {
          const double fraction = step / steps;
          samples.emplace_back(start.first + fraction * (end.first - start.first),
                               start.second + fraction * (end.second - start.second));
        }
      }
      samples.push_back(end);
    }
  }
  return samples;
}

struct LegendCorner {
  bool right = true;
  bool top = true;
  std::size_t coveredSamples = 0;
};

/// The corner of a width x height box where a legend of legendSize [px] covers the fewest samples (ties:
/// top right, top left, bottom right, bottom left).
LegendCorner emptiestCorner(const std::vector<PixelPoint>& samples, double width, double height,
                            const std::pair<float, float>& legendSize) {
  const std::array<LegendCorner, 4> corners{
      {{true, true, 0}, {false, true, 0}, {true, false, 0}, {false, false, 0}}};
  LegendCorner best = corners[0];
  best.coveredSamples = std::numeric_limits<std::size_t>::max();
  for (LegendCorner corner : corners) {
    const double left = corner.right ? width - legendSize.first : 0.0;
    const double bottom = corner.top ? height - legendSize.second : 0.0;
    for (const auto& [x, y] : samples) {
      corner.coveredSamples +=
          x >= left && x <= left + legendSize.first && y >= bottom && y <= bottom + legendSize.second;
    }
    if (corner.coveredSamples < best.coveredSamples) {
      best = corner;
    }
  }
  return best;
}

/// Marker shapes in order of use, so that series stay distinguishable in grey-scale print.
int markerStyle(std::size_t index) {
  static constexpr std::array<int, 5> shapes{{vtkPlotPoints::CIRCLE, vtkPlotPoints::SQUARE,
                                              vtkPlotPoints::DIAMOND, vtkPlotPoints::CROSS,
                                              vtkPlotPoints::PLUS}};
  return shapes[index % shapes.size()];
}

void styleMarkers(vtkPlot* plot, std::size_t index, int figureHeight) {
  auto* points = vtkPlotPoints::SafeDownCast(plot);
  if (points == nullptr) {
    return;
  }
  const style::Color color = style::seriesColor(static_cast<int>(index));
  points->SetMarkerStyle(markerStyle(index));
  points->SetMarkerSize(2.5F * style::lineWidth(figureHeight) + 5.0F);
  plot->GetBrush()->SetColorF(color[0], color[1], color[2]);
}

/// A marker-only series (addLineSeries draws the lines).
vtkPlot* addPointSeries(vtkChartXY* chart, const DataSeries& series, std::size_t index, int figureHeight) {
  auto table = vtkSmartPointer<vtkTable>::New();
  auto xColumn = vtkSmartPointer<vtkDoubleArray>::New();
  xColumn->SetName("x");
  auto yColumn = vtkSmartPointer<vtkDoubleArray>::New();
  yColumn->SetName(series.label.empty() ? "y" : series.label.c_str());
  table->AddColumn(xColumn);
  table->AddColumn(yColumn);
  table->SetNumberOfRows(static_cast<vtkIdType>(series.x.size()));
  for (std::size_t row = 0; row < series.x.size(); ++row) {
    xColumn->SetValue(static_cast<vtkIdType>(row), series.x[row]);
    yColumn->SetValue(static_cast<vtkIdType>(row), series.y[row]);
  }
  vtkPlot* plot = chart->AddPlot(vtkChart::POINTS);
  plot->SetInputData(table, 0, 1);
  plot->SetLabel(series.label);
  plot->SetLegendVisibility(!series.label.empty());
  style::styleSeriesPen(plot->GetPen(), static_cast<int>(index), figureHeight);
  return plot;
}

void validateInterval(const std::optional<AxisInterval>& interval, const char* axis, bool logarithmic) {
  if (!interval) {
    return;
  }
  if (!std::isfinite(interval->minimum) || !std::isfinite(interval->maximum) ||
      !(interval->minimum < interval->maximum)) {
    throw InputError(std::string(axis) + " range " + formatted(interval->minimum) + " to " +
                     formatted(interval->maximum) + " is invalid: it needs finite ends, minimum < maximum");
  }
  if (logarithmic && !(interval->minimum > 0.0)) {
    throw InputError(std::string(axis) + " range " + formatted(interval->minimum) + " to " +
                     formatted(interval->maximum) + " cannot be drawn on a log axis: it needs values > 0");
  }
}

}  // namespace

SeriesStyle parseSeriesStyle(const std::string& text) {
  if (text == "lines") {
    return SeriesStyle::Lines;
  }
  if (text == "points") {
    return SeriesStyle::Points;
  }
  if (text == "linespoints") {
    return SeriesStyle::LinesPoints;
  }
  throw InputError("unknown series style '" + text + "': use lines, points or linespoints");
}

void validateDataChart(const std::vector<DataSeries>& series, const DataChartOptions& options) {
  if (series.empty()) {
    throw InputError("nothing to plot: no data series");
  }
  for (std::size_t index = 0; index < series.size(); ++index) {
    const DataSeries& line = series[index];
    const std::string name = "series " + seriesName(line, index);
    if (line.x.size() != line.y.size()) {
      throw InputError(name + " has " + std::to_string(line.x.size()) + " x values and " +
                       std::to_string(line.y.size()) + " y values");
    }
    if (line.x.empty()) {
      throw InputError(name + " has no points");
    }
    for (std::size_t point = 0; point < line.x.size(); ++point) {
      for (const auto& [value, axis, logarithmic] : {std::make_tuple(line.x[point], "x", options.logX),
                                                     std::make_tuple(line.y[point], "y", options.logY)}) {
        const std::string where =
            name + " point " + std::to_string(point + 1) + ": " + axis + " = " + formatted(value);
        if (!std::isfinite(value)) {
          throw InputError(where + " is not a finite number");
        }
        if (logarithmic && !(value > 0.0)) {
          throw InputError(where + " cannot be drawn on a log " + axis + " axis (it needs values > 0)");
        }
      }
    }
  }
  validateInterval(options.xRange, "x", options.logX);
  validateInterval(options.yRange, "y", options.logY);
}

namespace {

/// The power of ten by which the values of a linear axis are divided before they reach VTK: 10^e with e the
/// decade of the largest magnitude (data or fixed range) when that is at least 1e5 or below 1e-3, else 1.
/// VTK 9.1's chart draws no line at all for values of about 1e10 (added mass and damping of a ship in SI)
/// although its axis ticks are right; scaled to [1, 10) they are drawn. Log axes are left alone.
double axisDivisor(const std::vector<DataSeries>& series, const std::optional<AxisInterval>& fixed, bool useX,
                   bool logarithmic) {
  if (logarithmic) {
    return 1.0;
  }
  double largest = 0.0;
  for (const DataSeries& line : series) {
    for (const double value : useX ? line.x : line.y) {
      largest = std::max(largest, std::abs(value));
    }
  }
  if (fixed) {
    largest = std::max({largest, std::abs(fixed->minimum), std::abs(fixed->maximum)});
  }
  if (largest == 0.0 || (largest >= 1e-3 && largest < 1e5)) {
    return 1.0;
  }
  return std::pow(10.0, std::floor(std::log10(largest)));
}

/// " (x 1e10)" style suffix for an axis title whose values were divided by divisor (a power of ten).
std::string divisorSuffix(double divisor) {
  return " (\u00d7 1e" + std::to_string(static_cast<int>(std::lround(std::log10(divisor)))) + ")";
}

}  // namespace

void addDataChart(vtkContextScene* scene, const std::vector<DataSeries>& unscaledSeries,
                  const DataChartOptions& unscaledOptions, const vtkRectf& area, int figureHeight) {
  validateDataChart(unscaledSeries, unscaledOptions);
  const double xDivisor = axisDivisor(unscaledSeries, unscaledOptions.xRange, true, unscaledOptions.logX);
  const double yDivisor = axisDivisor(unscaledSeries, unscaledOptions.yRange, false, unscaledOptions.logY);
  std::vector<DataSeries> series = unscaledSeries;
  DataChartOptions options = unscaledOptions;
  for (DataSeries& line : series) {
    for (double& value : line.x) {
      value /= xDivisor;
    }
    for (double& value : line.y) {
      value /= yDivisor;
    }
  }
  if (xDivisor != 1.0) {
    options.xTitle += divisorSuffix(xDivisor);
    if (options.xRange) {
      options.xRange = AxisInterval{options.xRange->minimum / xDivisor, options.xRange->maximum / xDivisor};
    }
  }
  if (yDivisor != 1.0) {
    options.yTitle += divisorSuffix(yDivisor);
    if (options.yRange) {
      options.yRange = AxisInterval{options.yRange->minimum / yDivisor, options.yRange->maximum / yDivisor};
    }
  }
  const int titleFont = style::fontSize(style::TextRole::Title, figureHeight);
  const float titleBand = options.title.empty() ? 0.0F : 2.2F * static_cast<float>(titleFont);
  const Margins margins = chartMargins(figureHeight, !options.yTitle.empty(), !options.xTitle.empty());
  const float boxX = area.GetX() + margins.left;
  const float boxY = area.GetY() + margins.bottom;
  const float boxWidth = std::max(40.0F, area.GetWidth() - margins.left - margins.right);
  const float boxHeight = std::max(40.0F, area.GetHeight() - margins.bottom - margins.top - titleBand);

  const ScaleInterval xInterval = axisInterval(options.xRange, series, true, options.logX);
  ScaleInterval yInterval = axisInterval(options.yRange, series, false, options.logY);

  // Legend in the emptiest corner of the axes box; when every corner covers data and the y range is free,
  // the top of the y axis is raised so the data stays below a top-right legend.
  std::size_t entries = 0;
  std::size_t longestLabel = 0;
  for (const DataSeries& line : series) {
    entries += line.label.empty() ? 0 : 1;
    longestLabel = std::max(longestLabel, line.label.size());
  }
  LegendCorner corner;
  if (entries > 0) {
    const auto legendSize = estimatedLegendSize(entries, longestLabel, figureHeight);
    corner = emptiestCorner(drawnSamples(series, xInterval, yInterval, options, boxWidth, boxHeight),
                            boxWidth, boxHeight, legendSize);
    if (corner.coveredSamples > 0 && !options.yRange) {
      const double legendFraction = std::min(0.6, static_cast<double>(legendSize.second / boxHeight));
      yInterval.maximum =
          yInterval.minimum + (yInterval.maximum - yInterval.minimum) / (1.0 - legendFraction - 0.02);
      corner = LegendCorner{true, true, 0};
    }
  }

  vtkSmartPointer<vtkChartXY> chart = addChart(scene, vtkRectf(boxX, boxY, boxWidth, boxHeight),
                                               options.xTitle, options.yTitle, figureHeight);
  setAxis(chart, vtkAxis::BOTTOM, xInterval, options.logX);
  setAxis(chart, vtkAxis::LEFT, yInterval, options.logY);
  const auto tickFont = static_cast<double>(style::fontSize(style::TextRole::TickLabel, figureHeight));
  setTicks(chart->GetAxis(vtkAxis::BOTTOM), xInterval.minimum, xInterval.maximum, options.logX, boxWidth,
           7.0 * tickFont);
  setTicks(chart->GetAxis(vtkAxis::LEFT), yInterval.minimum, yInterval.maximum, options.logY, boxHeight,
           3.5 * tickFont);

  for (std::size_t index = 0; index < series.size(); ++index) {
    const DataSeries& line = series[index];
    vtkPlot* plot = line.style == SeriesStyle::Points ? addPointSeries(chart, line, index, figureHeight)
                                                      : addLineSeries(chart, line.x, line.y, line.label,
                                                                      static_cast<int>(index), figureHeight);
    // A single point has no line to draw: it gets its marker whatever the style.
    if (line.style != SeriesStyle::Lines || line.x.size() == 1) {
      styleMarkers(plot, index, figureHeight);
    }
  }

  chart->SetShowLegend(entries > 0);
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetInline(true);
  legend->SetHorizontalAlignment(corner.right ? vtkChartLegend::RIGHT : vtkChartLegend::LEFT);
  legend->SetVerticalAlignment(corner.top ? vtkChartLegend::TOP : vtkChartLegend::BOTTOM);

  if (!options.title.empty()) {
    auto title = vtkSmartPointer<TextItem>::New();
    title->set(options.title, area.GetX() + 0.5F * area.GetWidth(),
               area.GetY() + area.GetHeight() - 0.6F * static_cast<float>(titleFont), style::TextRole::Title,
               figureHeight);
    title->textProperty()->SetJustificationToCentered();
    title->textProperty()->SetVerticalJustificationToTop();
    scene->AddItem(title);
  }
}

vtkSmartPointer<vtkImageData> renderDataChart(const std::vector<DataSeries>& series,
                                              const DataChartOptions& options, const ImageSize& size,
                                              const OffscreenWindowOptions& window) {
  validateImageSize(size);
  validateDataChart(series, options);
  ChartFigure figure(size, window);
  addDataChart(figure.scene(), series, options,
               vtkRectf(0.0F, 0.0F, static_cast<float>(size.width), static_cast<float>(size.height)),
               size.height);
  return figure.render();
}

void writeDataChartPng(const std::vector<DataSeries>& series, const DataChartOptions& options,
                       const ImageSize& size, const std::filesystem::path& path,
                       const OffscreenWindowOptions& window) {
  writePng(renderDataChart(series, options, size, window), path);
}

}  // namespace helmwave::render
