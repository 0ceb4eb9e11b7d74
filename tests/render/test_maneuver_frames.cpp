// The frame sequence of a maneuver (ui/render/maneuver_frames.hpp) and the sampling of the direct
// coupling's moving free-surface grid onto the earth-axes wave-field grid (surface_field_sampler.hpp), and
// the GUI's bounded history of disturbance snapshots (disturbance_history.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "tests/render/render_test_support.hpp"
#include "ui/render/disturbance_history.hpp"
#include "ui/render/maneuver_figures.hpp"
#include "ui/render/maneuver_frames.hpp"
#include "ui/render/surface_field_sampler.hpp"

using namespace helmwave::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// A structured n x n quad grid on [-1, 1]^2 with a square hole of half-width `hole` (body frame, z = 0).
helmwave::mesh::PanelMesh squareGrid(int n, double hole) {
  helmwave::mesh::VertexMatrix vertices((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      vertices.row(i + (n + 1) * j) << -1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, 0.0;
  std::vector<helmwave::mesh::Panel> panels;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double cx = -1.0 + (2.0 * i + 1.0) / n;
      const double cy = -1.0 + (2.0 * j + 1.0) / n;
      if (std::abs(cx) < hole && std::abs(cy) < hole)
        continue;
      const int a = i + (n + 1) * j;
      panels.push_back(helmwave::mesh::Panel::quad(a, a + 1, a + n + 2, a + n + 1));
    }
  return helmwave::mesh::PanelMesh(vertices, panels);
}

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << stream.rdbuf();
  return bytes.str();
}

}  // namespace

TEST(SurfaceFieldSampler, ALinearFieldIsSampledExactlyInTheMovedFrameAndZeroOutside) {
  // f = 1 + 2 x - 3 y at the panel centroids. Area-weighted vertex means of a linear field on a uniform grid
  // are exact at interior vertices, so interior samples are exact; the grid is moved to (10, 5), turned
  // 30 deg, and sampled at earth points.
  const helmwave::mesh::PanelMesh surface = squareGrid(20, 0.3);
  Eigen::VectorXd values(surface.panelCount());
  for (Eigen::Index p = 0; p < surface.panelCount(); ++p)
    values(p) = 1.0 + 2.0 * surface.centroids()(p, 0) - 3.0 * surface.centroids()(p, 1);
  const SurfaceFieldSampler sampler(surface);
  const ShipPose pose{10.0, 5.0, kPi / 6.0};
  const auto earth = [&pose](double xb, double yb) {
    return std::make_pair(pose.x + std::cos(pose.heading) * xb - std::sin(pose.heading) * yb,
                          pose.y + std::sin(pose.heading) * xb + std::cos(pose.heading) * yb);
  };
  for (const auto& [xb, yb] :
       std::vector<std::pair<double, double>>{{0.6, 0.1}, {-0.55, -0.72}, {0.05, 0.8}}) {
    const auto [X, Y] = earth(xb, yb);
    const std::vector<double> field = sampler.sample(values, pose, {X}, {Y});
    ASSERT_EQ(field.size(), 1u);
    EXPECT_NEAR(field[0], 1.0 + 2.0 * xb - 3.0 * yb, 1e-9) << xb << ", " << yb;
  }
  // Inside the hole and beyond the edge: 0.
  for (const auto& [xb, yb] : std::vector<std::pair<double, double>>{{0.0, 0.0}, {1.5, 0.0}, {0.0, -1.2}}) {
    const auto [X, Y] = earth(xb, yb);
    EXPECT_EQ(sampler.sample(values, pose, {X}, {Y})[0], 0.0) << xb << ", " << yb;
  }
  EXPECT_THROW(sampler.sample(Eigen::VectorXd::Zero(3), pose, {0.0}, {0.0}), helmwave::InputError);
}

TEST(ManeuverFrames, ScheduleTakesTheFirstSampleAtOrAfterEachMultipleOfTheInterval) {
  FrameSchedule schedule(2.0);
  std::vector<double> taken;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.56 * k;
    if (schedule.due(t))
      taken.push_back(t);
  }
  ASSERT_EQ(taken.size(), 6u);  // 0, 2.24, 4.48, 6.16, 8.4, 10.08
  EXPECT_DOUBLE_EQ(taken[1], 0.56 * 4);
  EXPECT_DOUBLE_EQ(taken[3], 0.56 * 11);
  EXPECT_THROW(FrameSchedule(0.0), helmwave::InputError);
}

TEST(ManeuverFrames, WritesOneFramePerInstantThatFollowTheShip) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "render_frames";
  std::filesystem::remove_all(directory);
  const auto result = test_support::syntheticTurning(true);
  ManeuverFrameOptions options;
  options.times = frameTimes(result, 20.0);
  ASSERT_GE(options.times.size(), 3u);
  options.times.resize(3);
  options.wave = IncidentWave{0.05, 2.0 * kPi / 3.5, std::sqrt(9.80665 * 2.0 * kPi / 3.5), kPi};
  options.hull = test_support::wigleyTestHull(10, 3).scaled(0.07);
  options.size = {240, 150};
  const std::vector<ManeuverFrame> frames = writeManeuverFrames(result, directory, options);
  ASSERT_EQ(frames.size(), 3u);
  for (const ManeuverFrame& frame : frames)
    EXPECT_TRUE(std::filesystem::exists(frame.file)) << frame.file;
  EXPECT_EQ(frames[2].file.filename(), "frame_00002.png");
  EXPECT_NE(fileBytes(frames[0].file), fileBytes(frames[1].file));
  // The pose is the result's at the frame's time.
  EXPECT_DOUBLE_EQ(frames[1].pose.x, shipPoseAt(result, options.times[1]).x);
  // A disturbance count that does not match the frames is refused.
  options.disturbanceGrid = std::make_shared<const helmwave::mesh::PanelMesh>(squareGrid(4, 0.0));
  EXPECT_THROW(writeManeuverFrames(result, directory, options), helmwave::InputError);
}

TEST(DisturbanceRecorder, KeepsAtMostOnePerSpacingAndThinsEvenlyWhenFull) {
  auto grid = std::make_shared<const helmwave::mesh::PanelMesh>(squareGrid(4, 0.0));
  // Capacity 8 snapshots, cadence 1 s, samples every 0.5 s over 0..40 s.
  DisturbanceRecorder recorder(grid, std::nullopt, 1.0, 8);
  EXPECT_EQ(recorder.capacity(), 8u);
  const auto snapshot = [&grid](double t) {
    return DisturbanceSnapshot{t, Eigen::VectorXd::Constant(grid->panelCount(), t), ShipPose{t, 0.0, 0.0}};
  };
  std::size_t kept = 0;
  for (int k = 0; k <= 80; ++k)
    kept += recorder.add(snapshot(0.5 * k)) ? 1 : 0;
  const auto& snapshots = recorder.history().snapshots;
  EXPECT_LE(snapshots.size(), 8u);
  EXPECT_GE(snapshots.size(), 4u);
  EXPECT_GT(kept, snapshots.size());
  EXPECT_DOUBLE_EQ(snapshots.front()->time, 0.0);
  // Evenly spread over the run: equal gaps, the last one within a gap of the end.
  for (std::size_t i = 1; i < snapshots.size(); ++i)
    EXPECT_NEAR(snapshots[i]->time - snapshots[i - 1]->time, recorder.spacing(), 1e-9) << i;
  EXPECT_GT(snapshots.back()->time, 40.0 - recorder.spacing() - 1e-9);
  EXPECT_DOUBLE_EQ(snapshots[1]->pose.x, snapshots[1]->time);
  // The memory bound: room for 3 snapshots of 16 panels.
  const DisturbanceRecorder small(grid, std::nullopt, 0.0, 100,
                                  3 * (16 * sizeof(double) + sizeof(DisturbanceSnapshot)));
  EXPECT_EQ(small.capacity(), 3u);
  EXPECT_THROW(recorder.add(DisturbanceSnapshot{100.0, Eigen::VectorXd::Zero(3), {}}), helmwave::InputError);
  EXPECT_THROW(DisturbanceRecorder(nullptr, std::nullopt, 1.0), helmwave::InputError);
}

TEST(DisturbanceRecorder, TheDisturbanceAtAnInstantIsLinearBetweenTheSnapshots) {
  auto grid = std::make_shared<const helmwave::mesh::PanelMesh>(squareGrid(2, 0.0));
  DisturbanceRecorder recorder(grid, std::nullopt, 0.0);
  EXPECT_EQ(disturbanceAt(recorder.history(), 1.0).size(), 0);
  recorder.add({1.0, Eigen::VectorXd::Constant(grid->panelCount(), 2.0), {}});
  recorder.add({3.0, Eigen::VectorXd::Constant(grid->panelCount(), 6.0), {}});
  EXPECT_DOUBLE_EQ(disturbanceAt(recorder.history(), 0.0)(0), 2.0);  // before the first: the first
  EXPECT_DOUBLE_EQ(disturbanceAt(recorder.history(), 1.5)(1), 3.0);
  EXPECT_DOUBLE_EQ(disturbanceAt(recorder.history(), 3.0)(2), 6.0);
  EXPECT_DOUBLE_EQ(disturbanceAt(recorder.history(), 9.0)(3), 6.0);  // after the last: the last
}
