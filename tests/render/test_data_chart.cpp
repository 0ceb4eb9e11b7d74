// Generic data charts (ui/render/data_chart.hpp, behind `helmwave-cli plot`): the image has the requested
// size, the series are drawn in their style colours, markers and lines give different pictures, the axis
// ranges follow the documented 5 % margin rule on linear and log scales, the legend avoids the data, and
// bad input is refused with a message. Rendered headlessly (OSMesa) at small sizes to stay fast.
#include <gtest/gtest.h>
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "ui/render/chart_figure.hpp"
#include "ui/render/data_chart.hpp"
#include "ui/render/image_io.hpp"
#include "ui/render/style.hpp"

using namespace helmwave::render;

namespace {

/// Pixels within tolerance levels (of 255, per channel) of colour.
long pixelsOfColor(vtkImageData* image, const style::Color& color, int tolerance = 40) {
  int dimensions[3];
  image->GetDimensions(dimensions);
  const int components = image->GetNumberOfScalarComponents();
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  long count = 0;
  for (long pixel = 0; pixel < static_cast<long>(dimensions[0]) * dimensions[1]; ++pixel) {
    bool near = true;
    for (int channel = 0; channel < 3; ++channel) {
      near = near && std::abs(pixels[pixel * components + channel] - std::lround(255.0 * color[channel])) <=
                         tolerance;
    }
    count += near ? 1 : 0;
  }
  return count;
}

/// Pixels where a and b (same size) differ by more than kPixelChannelThreshold levels in some channel.
long differingPixels(vtkImageData* a, vtkImageData* b) {
  const long count = static_cast<long>(a->GetDimensions()[0]) * a->GetDimensions()[1];
  const int componentsA = a->GetNumberOfScalarComponents();
  const int componentsB = b->GetNumberOfScalarComponents();
  const auto* pixelsA = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pixelsB = static_cast<const unsigned char*>(b->GetScalarPointer());
  long differing = 0;
  for (long pixel = 0; pixel < count; ++pixel) {
    bool differs = false;
    for (int channel = 0; channel < 3; ++channel) {
      differs = differs || std::abs(pixelsA[pixel * componentsA + channel] -
                                    pixelsB[pixel * componentsB + channel]) > kPixelChannelThreshold;
    }
    differing += differs ? 1 : 0;
  }
  return differing;
}

/// Pixels that are not the white background.
long nonBackgroundPixels(vtkImageData* image) {
  const long all = static_cast<long>(image->GetDimensions()[0]) * image->GetDimensions()[1];
  return all - pixelsOfColor(image, style::kBackground, 0);
}

/// y = x^2 on 0..2 with 21 points, and a second series y = 4 - x^2.
std::vector<DataSeries> twoParabolas(SeriesStyle first, SeriesStyle second) {
  DataSeries rising{"x^2", {}, {}, first};
  DataSeries falling{"4 - x^2", {}, {}, second};
  for (int index = 0; index <= 20; ++index) {
    const double x = 0.1 * index;
    rising.x.push_back(x);
    rising.y.push_back(x * x);
    falling.x.push_back(x);
    falling.y.push_back(4.0 - x * x);
  }
  return {rising, falling};
}

/// The chart that addDataChart put into a scene (its first vtkChartXY item).
vtkChartXY* firstChart(vtkContextScene* scene) {
  for (unsigned int item = 0; item < scene->GetNumberOfItems(); ++item) {
    if (auto* chart = vtkChartXY::SafeDownCast(scene->GetItem(item))) {
      return chart;
    }
  }
  return nullptr;
}

}  // namespace

TEST(DataChart, ImageHasSizeAndShowsBothSeriesInTheirColours) {
  DataChartOptions options;
  options.title = "two parabolas";
  options.xTitle = "x [-]";
  options.yTitle = "y [-]";
  const auto image =
      renderDataChart(twoParabolas(SeriesStyle::Lines, SeriesStyle::Lines), options, {400, 300});
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->GetDimensions()[0], 400);
  EXPECT_EQ(image->GetDimensions()[1], 300);
  // Each curve spans the width of the axes box (about 300 px) with a line width of at least 1 px: far more
  // than 200 pixels of its colour. Axes, grid, text and background use none of the series colours.
  EXPECT_GT(pixelsOfColor(image, style::seriesColor(0)), 200);
  EXPECT_GT(pixelsOfColor(image, style::seriesColor(1)), 200);
  EXPECT_GT(nonBackgroundPixels(image), 2000);
}

TEST(DataChart, LargeValuesAreDrawnAndTheirPowerOfTenGoesIntoTheAxisTitle) {
  // Pitch damping of a ship in SI, about 1.4e10 kg m^2/s: VTK 9.1 drew no line for such values (the ticks
  // were right, the axes empty). Divided by 1e10 before they reach VTK, the lines are there, and the axis
  // title says by what the tick values are to be multiplied.
  std::vector<DataSeries> series = twoParabolas(SeriesStyle::Lines, SeriesStyle::Lines);
  for (DataSeries& line : series) {
    for (double& value : line.y) {
      value = 1e10 * (1.0 + value);
    }
  }
  DataChartOptions options;
  options.yTitle = "B55 [kg m^2/s]";
  ChartFigure figure({400, 300});
  addDataChart(figure.scene(), series, options, vtkRectf(0.0F, 0.0F, 400.0F, 300.0F), 300);
  vtkChartXY* chart = firstChart(figure.scene());
  ASSERT_NE(chart, nullptr);
  EXPECT_EQ(chart->GetAxis(vtkAxis::LEFT)->GetTitle(), std::string("B55 [kg m^2/s] (\u00d7 1e10)"));
  EXPECT_EQ(chart->GetAxis(vtkAxis::BOTTOM)->GetTitle(), std::string(""));
  const auto image = figure.render();
  EXPECT_GT(pixelsOfColor(image, style::seriesColor(0)), 200);
  EXPECT_GT(pixelsOfColor(image, style::seriesColor(1)), 200);
}

TEST(DataChart, PointsAndLinesGiveDifferentPictures) {
  const DataChartOptions options;
  const auto lines =
      renderDataChart(twoParabolas(SeriesStyle::Lines, SeriesStyle::Lines), options, {320, 240});
  const auto points =
      renderDataChart(twoParabolas(SeriesStyle::Points, SeriesStyle::Lines), options, {320, 240});
  const auto both =
      renderDataChart(twoParabolas(SeriesStyle::LinesPoints, SeriesStyle::Lines), options, {320, 240});
  // The first series (21 points over about 250 px of the axes box) is drawn differently, the second the
  // same: 21 markers of about 7x7 px, or the line between them, differ from the other pictures in far more
  // than 100 pixels (same-input renders are identical, see the last check).
  EXPECT_GT(differingPixels(points, lines), 300);
  EXPECT_GT(differingPixels(both, lines), 300);
  EXPECT_GT(differingPixels(both, points), 100);
  EXPECT_EQ(differingPixels(lines, renderDataChart(twoParabolas(SeriesStyle::Lines, SeriesStyle::Lines),
                                                   options, {320, 240})),
            0);
  // Markers only: 21 markers, still visible.
  EXPECT_GT(pixelsOfColor(points, style::seriesColor(0)), 21 * 10);
  // Lines with markers cover more than the bare line.
  EXPECT_GT(pixelsOfColor(both, style::seriesColor(0)), pixelsOfColor(lines, style::seriesColor(0)));
}

TEST(DataChart, AutomaticRangesHaveFivePercentMarginOnLinearAndLogAxes) {
  // Reference: the documented rule (data_chart.hpp), data span widened by 5 % at each end, on the log10
  // scale for a log axis. y = 10^x for x = 0..2: log y spans 0..2 decades -> 10^-0.1 .. 10^2.1.
  DataSeries exponential{"10^x",
                         {0.0, 0.5, 1.0, 1.5, 2.0},
                         {1.0, std::sqrt(10.0), 10.0, std::sqrt(1000.0), 100.0},
                         SeriesStyle::LinesPoints};
  DataChartOptions options;
  options.logY = true;
  ChartFigure figure({320, 240});
  addDataChart(figure.scene(), {exponential}, options, vtkRectf(0.0F, 0.0F, 320.0F, 240.0F), 240);
  vtkChartXY* chart = firstChart(figure.scene());
  ASSERT_NE(chart, nullptr);
  vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
  EXPECT_FALSE(x->GetLogScaleActive());
  EXPECT_TRUE(y->GetLogScaleActive());
  EXPECT_NEAR(x->GetUnscaledMinimum(), -0.1, 1e-12);
  EXPECT_NEAR(x->GetUnscaledMaximum(), 2.1, 1e-12);
  EXPECT_NEAR(y->GetUnscaledMinimum() / std::pow(10.0, -0.1), 1.0, 1e-9);
  // The legend sits at the top left (the rising curve fills the top right), so the top is not raised.
  EXPECT_NEAR(y->GetUnscaledMaximum() / std::pow(10.0, 2.1), 1.0, 1e-9);
  EXPECT_EQ(chart->GetLegend()->GetHorizontalAlignment(), vtkChartLegend::LEFT);
  EXPECT_EQ(chart->GetLegend()->GetVerticalAlignment(), vtkChartLegend::TOP);
  // Ticks: on the 2.2-decade log axis of this small figure only the powers of ten fit (positions on the
  // log10 scale); on the linear axis the integers.
  vtkDoubleArray* yTicks = y->GetTickPositions();
  ASSERT_EQ(yTicks->GetNumberOfTuples(), 3);
  for (vtkIdType tick = 0; tick < 3; ++tick) {
    EXPECT_NEAR(yTicks->GetValue(tick), static_cast<double>(tick), 1e-12);
  }
  EXPECT_EQ(y->GetTickLabels()->GetValue(2), "100");
  vtkDoubleArray* xTicks = x->GetTickPositions();
  ASSERT_EQ(xTicks->GetNumberOfTuples(), 3);
  EXPECT_DOUBLE_EQ(xTicks->GetValue(2), 2.0);
  const auto image = figure.render();
  EXPECT_GT(pixelsOfColor(image, style::seriesColor(0)), 150);
}

TEST(DataChart, FixedRangesAreKept) {
  DataChartOptions options;
  options.logX = true;
  options.xRange = AxisInterval{0.5, 500.0};
  options.yRange = AxisInterval{-1.0, 1.0};
  ChartFigure figure({320, 240});
  addDataChart(figure.scene(), {DataSeries{"a", {1.0, 10.0, 100.0}, {-0.5, 0.0, 0.5}, SeriesStyle::Points}},
               options, vtkRectf(0.0F, 0.0F, 320.0F, 240.0F), 240);
  vtkChartXY* chart = firstChart(figure.scene());
  ASSERT_NE(chart, nullptr);
  EXPECT_TRUE(chart->GetAxis(vtkAxis::BOTTOM)->GetLogScaleActive());
  EXPECT_NEAR(chart->GetAxis(vtkAxis::BOTTOM)->GetUnscaledMinimum(), 0.5, 1e-12);
  EXPECT_NEAR(chart->GetAxis(vtkAxis::BOTTOM)->GetUnscaledMaximum(), 500.0, 1e-9);
  EXPECT_DOUBLE_EQ(chart->GetAxis(vtkAxis::LEFT)->GetUnscaledMinimum(), -1.0);
  EXPECT_DOUBLE_EQ(chart->GetAxis(vtkAxis::LEFT)->GetUnscaledMaximum(), 1.0);
}

TEST(DataChart, LegendCoveringDataEverywhereRaisesTheTop) {
  // A zig-zag that crosses all four corners of the axes box: no free corner, so the y axis top is raised
  // above the data maximum (plus its 5 % margin) to make room for a top-right legend.
  DataSeries zigzag{"zig-zag", {}, {}, SeriesStyle::Lines};
  for (int index = 0; index <= 40; ++index) {
    zigzag.x.push_back(index);
    zigzag.y.push_back(index % 2 == 0 ? 0.0 : 1.0);
  }
  ChartFigure figure({320, 240});
  addDataChart(figure.scene(), {zigzag}, DataChartOptions{}, vtkRectf(0.0F, 0.0F, 320.0F, 240.0F), 240);
  vtkChartXY* chart = firstChart(figure.scene());
  ASSERT_NE(chart, nullptr);
  EXPECT_GT(chart->GetAxis(vtkAxis::LEFT)->GetUnscaledMaximum(), 1.05 + 0.05);
  EXPECT_EQ(chart->GetLegend()->GetHorizontalAlignment(), vtkChartLegend::RIGHT);
  EXPECT_EQ(chart->GetLegend()->GetVerticalAlignment(), vtkChartLegend::TOP);
}

TEST(DataChart, BadInputIsRefusedWithAMessage) {
  const auto expectMessage = [](const std::vector<DataSeries>& series, const DataChartOptions& options,
                                const std::string& message) {
    try {
      validateDataChart(series, options);
      ADD_FAILURE() << "no error, expected: " << message;
    } catch (const helmwave::InputError& error) {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
    }
  };
  const DataSeries good{"a", {1.0, 2.0}, {1.0, 2.0}, SeriesStyle::Lines};
  DataChartOptions logY;
  logY.logY = true;
  expectMessage({}, {}, "no data series");
  expectMessage({DataSeries{"a", {1.0, 2.0}, {0.0, 1.0}, SeriesStyle::Lines}}, logY,
                "series 'a' point 1: y = 0 cannot be drawn on a log y axis");
  expectMessage({DataSeries{"a", {1.0}, {1.0, 2.0}, SeriesStyle::Lines}}, {}, "1 x values and 2 y values");
  expectMessage({DataSeries{"b", {}, {}, SeriesStyle::Lines}}, {}, "series 'b' has no points");
  expectMessage({DataSeries{"c", {1.0, NAN}, {1.0, 2.0}, SeriesStyle::Lines}}, {}, "not a finite number");
  DataChartOptions badRange;
  badRange.xRange = AxisInterval{2.0, 1.0};
  expectMessage({good}, badRange, "x range 2 to 1 is invalid");
  DataChartOptions logRange;
  logRange.logX = true;
  logRange.xRange = AxisInterval{0.0, 1.0};
  expectMessage({good}, logRange, "cannot be drawn on a log axis");
  EXPECT_THROW(parseSeriesStyle("dots"), helmwave::InputError);
  EXPECT_EQ(parseSeriesStyle("linespoints"), SeriesStyle::LinesPoints);
}

TEST(DataChart, PngIsWrittenAtomicallyOrNotAtAll) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "render_data_chart";
  std::filesystem::create_directories(directory);
  const auto path = directory / "chart.png";
  std::filesystem::remove(path);
  writeDataChartPng(twoParabolas(SeriesStyle::Lines, SeriesStyle::Points), {}, {300, 200}, path);
  const auto image = readPng(path);
  EXPECT_EQ(image->GetDimensions()[0], 300);
  EXPECT_EQ(image->GetDimensions()[1], 200);
  EXPECT_GT(pixelsOfColor(image, style::seriesColor(0)), 150);
  const auto bad = directory / "bad.png";
  std::filesystem::remove(bad);
  DataChartOptions logX;
  logX.logX = true;
  EXPECT_THROW(writeDataChartPng({DataSeries{"a", {-1.0, 1.0}, {1.0, 2.0}, SeriesStyle::Lines}}, logX,
                                 {300, 200}, bad),
               helmwave::InputError);
  EXPECT_FALSE(std::filesystem::exists(bad));
}

TEST(DataChart, ALonePointOfALineSeriesIsStillDrawn) {
  // One point, style lines: no segment to draw, so it gets its marker (about 7x7 px at this size).
  const auto image = renderDataChart({DataSeries{"", {1.0}, {2.0}, SeriesStyle::Lines}}, {}, {200, 150});
  EXPECT_GT(pixelsOfColor(image, style::seriesColor(0)), 15);
}
