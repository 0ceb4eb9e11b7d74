// Maneuver figure regression tests (trajectory, time series) against committed baselines; reference and
// tolerance as in test_hull_scene.cpp (helmwave::render::kImageTolerance, docs/rendering.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/common/errors.hpp"
#include "tests/render/render_test_support.hpp"
#include "ui/render/maneuver_charts.hpp"
#include "ui/render/maneuver_figures.hpp"

using namespace helmwave::render;

TEST(ManeuverFigures, TrajectoryMatchesBaseline) {
  ManeuverFigureOptions options;
  options.waveDirection = 3.14159265358979;  // head seas on the approach course
  const auto image = renderTrajectoryFigure(test_support::syntheticTurning(true), {480, 360}, options);
  test_support::expectMatchesBaseline(image, "maneuver_trajectory");
}

TEST(ManeuverFigures, TimeSeriesMatchesBaseline) {
  const auto image = renderTimeSeriesFigure(test_support::syntheticTurning(true), {700, 500});
  test_support::expectMatchesBaseline(image, "maneuver_timeseries");
}

namespace {

/// The synthetic turning in waves: wave loads, chi = chi0 - psi for chi0 = 180 deg, and the circle carried
/// by a drift of 0.02 m/s towards -X (down-wave), so that it no longer lies on the calm-water one.
helmwave::maneuvering::ManeuverResult syntheticTurningInWaves() {
  auto result = test_support::syntheticTurning(true);
  auto& series = result.series;
  const double pi = 3.14159265358979;
  for (std::size_t index = 0; index < series.size(); ++index) {
    series.x[index] -= 0.02 * series.time[index];
    series.relativeWaveHeading.push_back(std::fmod(pi - series.psi[index] + 4.0 * pi, 2.0 * pi));
  }
  return result;
}

}  // namespace

TEST(ManeuverFigures, TrajectoryInWavesOverCalmWaterMatchesBaseline) {
  const auto calm = test_support::syntheticTurning(false);
  ManeuverFigureOptions options;
  options.waveDirection = 3.14159265358979;
  options.waveAmplitude = 0.05;
  options.calmWater = &calm;
  const auto image = renderTrajectoryFigure(syntheticTurningInWaves(), {480, 360}, options);
  test_support::expectMatchesBaseline(image, "maneuver_trajectory_waves");
}

TEST(ManeuverFigures, WaveLoadsMatchBaseline) {
  const auto image = renderWaveLoadFigure(syntheticTurningInWaves(), {700, 500});
  test_support::expectMatchesBaseline(image, "maneuver_waveloads");
  // Calm water has no wave-load figure.
  EXPECT_THROW(renderWaveLoadFigure(test_support::syntheticTurning(false), {700, 500}), helmwave::InputError);
}

TEST(ManeuverFigures, IncidentWaveAndInstantOfTheWaveField) {
  // zeta = a cos(omega t - k (X cos chi0 + Y sin chi0)) at two points and two times.
  const IncidentWave wave{2.0, 0.1, 0.99, 0.5};
  const std::vector<double> x{0.0, 7.0};
  const std::vector<double> y{-3.0};
  const auto at = [&](double t) { return incidentElevation(wave, x, y, t); };
  ASSERT_EQ(at(0.0).size(), 2U);
  EXPECT_NEAR(at(0.0)[0], 2.0 * std::cos(-0.1 * (-3.0 * std::sin(0.5))), 1e-12);
  EXPECT_NEAR(at(4.0)[1], 2.0 * std::cos(0.99 * 4.0 - 0.1 * (7.0 * std::cos(0.5) - 3.0 * std::sin(0.5))),
              1e-12);
  // The synthetic turning reaches 180 deg of heading change between its samples: the first sample past it.
  const auto turning = test_support::syntheticTurning();
  const double instant = waveFieldInstant(turning);
  std::size_t index = 0;
  while (turning.series.time[index] < instant) {
    ++index;
  }
  EXPECT_GE(std::abs(turning.series.psi[index] - turning.series.psi.front()), 3.14159265358979);
  EXPECT_LT(std::abs(turning.series.psi[index - 1] - turning.series.psi.front()), 3.14159265358979);
}

TEST(ManeuverFigures, WaveFieldMatchesBaseline) {
  const auto directory =
      std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "render_figures" / "waves";
  std::filesystem::remove_all(directory);
  const auto calm = test_support::syntheticTurning(false);
  ManeuverFigureOptions options;
  options.trajectoryWidth = 300;
  options.trajectoryHeight = 240;
  options.timeSeriesWidth = 300;
  options.timeSeriesHeight = 240;
  options.waveLoadsWidth = 300;
  options.waveLoadsHeight = 240;
  options.waveFieldWidth = 400;
  options.waveFieldHeight = 300;
  options.calmWater = &calm;
  // lambda = 3.5 m = L/2 travelling towards -X, seen at t = 40 s, around the Wigley test hull scaled to the
  // synthetic ship's 7 m.
  options.wave = IncidentWave{0.05, 2.0 * 3.14159265358979 / 3.5,
                              std::sqrt(9.80665 * 2.0 * 3.14159265358979 / 3.5), 3.14159265358979};
  options.hull = test_support::wigleyTestHull(10, 3).scaled(0.07);
  options.waveFieldTime = 40.0;
  writeManeuverFigures(syntheticTurningInWaves(), directory, options);
  for (const char* name : {"trajectory.png", "timeseries.png", "waveloads.png", "wavefield.png"}) {
    EXPECT_TRUE(std::filesystem::exists(directory / name)) << name;
  }
  test_support::expectMatchesBaseline(readPng(directory / "wavefield.png"), "maneuver_wavefield");
}

TEST(ManeuverFigures, WritesBothFilesAndRejectsBadResults) {
  const auto directory =
      std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "render_figures" / "new";
  std::filesystem::remove_all(directory);
  ManeuverFigureOptions small;
  small.trajectoryWidth = 300;
  small.trajectoryHeight = 240;
  small.timeSeriesWidth = 300;
  small.timeSeriesHeight = 240;
  writeManeuverFigures(test_support::syntheticTurning(), directory, small);  // creates the directory
  EXPECT_TRUE(std::filesystem::exists(directory / "trajectory.png"));
  EXPECT_TRUE(std::filesystem::exists(directory / "timeseries.png"));
  // Calm water, no wave given: no wave-load or wave-field figure.
  EXPECT_FALSE(std::filesystem::exists(directory / "waveloads.png"));
  EXPECT_FALSE(std::filesystem::exists(directory / "wavefield.png"));

  auto truncated = test_support::syntheticTurning();
  truncated.series.psi.pop_back();
  EXPECT_THROW(writeManeuverFigures(truncated, directory, small), helmwave::InputError);
  auto single = test_support::syntheticTurning();
  for (auto* series : {&single.series.time, &single.series.x, &single.series.y, &single.series.psi,
                       &single.series.u, &single.series.v, &single.series.r, &single.series.rudderAngle}) {
    series->resize(1);
  }
  EXPECT_THROW(writeManeuverFigures(single, directory, small), helmwave::InputError);
  auto noLength = test_support::syntheticTurning();
  noLength.lpp = 0.0;
  EXPECT_THROW(writeManeuverFigures(noLength, directory, small), helmwave::InputError);
  // A regular file where the directory should be.
  EXPECT_THROW(writeManeuverFigures(test_support::syntheticTurning(), directory / "trajectory.png", small),
               helmwave::FileError);
}

// Not a check: writes the full-size figures into <build>/render-preview/ for a person to look at
// (run with --gtest_also_run_disabled_tests).
TEST(ManeuverFigures, DISABLED_WriteFullSizePreview) {
  ManeuverFigureOptions options;
  options.waveDirection = 3.14159265358979;
  options.waveAmplitude = 0.05;
  writeManeuverFigures(test_support::syntheticTurning(true),
                       std::filesystem::path(HELMWAVE_BINARY_DIR) / "render-preview", options);
}
