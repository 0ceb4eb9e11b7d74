// helmwave-cli render and maneuver --figures: runs the real binary (HELMWAVE_CLI) with DISPLAY unset (true
// headless rendering, issue 6) and checks that the PNG files exist with the requested size (read from the
// PNG header), and the messages and exit codes of bad inputs. The picture content itself is checked against
// baselines in tests/render.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_runner.hpp"

namespace {

using helmwave::testing::CliRun;
using helmwave::testing::pngSize;

/// helmwave-cli ARGUMENTS with DISPLAY unset, stdout and stderr together.
CliRun runCli(const std::string& arguments) {
  return helmwave::testing::runCli(arguments, true);
}

std::filesystem::path scratchDirectory() {
  return helmwave::testing::scratchDirectoryFor("cli_render");
}

}  // namespace

TEST(CliRender, WigleyPngWithoutDisplay) {
  const auto out = scratchDirectory() / "wigley.png";
  std::filesystem::remove(out);
  const CliRun run = runCli(
      "render --hull wigley --field hydrostatic_pressure --view side --size 320x240 --out " + out.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(pngSize(out), std::make_pair(std::uint32_t{320}, std::uint32_t{240}));
  EXPECT_NE(run.output.find("wrote"), std::string::npos) << run.output;
}

TEST(CliRender, BadInputsGiveClearMessages) {
  const auto out = (scratchDirectory() / "bad.png").string();
  struct Case {
    std::string arguments;
    std::string message;
  };
  const std::array<Case, 6> cases{{
      {"render --hull wigley --out /nonexistent-dir/x.png", "directory /nonexistent-dir does not exist"},
      {"render --hull wigley --field vorticity --out " + out, "unknown panel field 'vorticity'"},
      {"render --hull wigley --size 0x100 --out " + out, "image size 0x100 is invalid"},
      {"render --hull wigley --size big --out " + out, "image size 'big' is invalid"},
      {"render --hull wigley --view front --out " + out, "unknown view 'front'"},
      {"render --hull wigley --out " + (scratchDirectory() / "x.jpg").string(), "ending in .png"},
  }};
  for (const Case& test : cases) {
    const CliRun run = runCli(test.arguments);
    EXPECT_EQ(run.exitCode, 1) << test.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find("helmwave-cli: error: "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(test.message), std::string::npos) << test.arguments << "\n" << run.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliRender, OutputPathThatIsADirectoryIsRefused) {
  const auto directory = scratchDirectory() / "a_directory.png";
  std::filesystem::create_directories(directory);
  const CliRun run = runCli("render --hull wigley --out " + directory.string());
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("it is a directory"), std::string::npos) << run.output;
}

TEST(CliRender, ManeuverFiguresWithoutDisplay) {
  const auto directory = scratchDirectory() / "figures";
  std::filesystem::remove_all(directory);
  const CliRun run =
      runCli("maneuver --ship kvlcc2_l7 --maneuver turning --rudder 35 --figures " + directory.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(pngSize(directory / "trajectory.png"), std::make_pair(std::uint32_t{1200}, std::uint32_t{900}));
  EXPECT_EQ(pngSize(directory / "timeseries.png"), std::make_pair(std::uint32_t{1400}, std::uint32_t{1100}));
}

TEST(CliRender, ManeuverFiguresInWavesWithoutDisplay) {
  // The S-175 turning in head waves (table coupling): trajectory over the calm-water track, wave loads and
  // the incident wave around the ship (calm water writes neither of the last two: tests/render).
  const auto directory = scratchDirectory() / "figures-waves";
  std::filesystem::remove_all(directory);
  const std::string scenario =
      (std::filesystem::path(HELMWAVE_RESOURCE_DIR) / "scenarios" / "s175_turning_35_waves_head.json")
          .string();
  const CliRun run = runCli("maneuver " + scenario + " --figures " + directory.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(pngSize(directory / "trajectory.png"), std::make_pair(std::uint32_t{1200}, std::uint32_t{900}));
  EXPECT_EQ(pngSize(directory / "waveloads.png"), std::make_pair(std::uint32_t{1400}, std::uint32_t{1000}));
  EXPECT_EQ(pngSize(directory / "wavefield.png"), std::make_pair(std::uint32_t{1600}, std::uint32_t{1000}));
  EXPECT_EQ(run.output.find("wavefield.png not written"), std::string::npos) << run.output;
}

TEST(CliRender, AMeshWithAHoleIsDrawnWithTheDefectsMarked) {
  // The loader refuses the file (tests/cli/test_cli_mesh_import.cpp); render draws it so the user can see
  // why.
  const auto out = scratchDirectory() / "box_hole.png";
  std::filesystem::remove(out);
  const std::string file =
      (std::filesystem::path(HELMWAVE_SOURCE_DIR) / "tests" / "data" / "meshes" / "seams" / "box_hole.gdf")
          .string();
  const CliRun run = runCli("render --hull " + file + " --size 320x240 --out " + out.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(pngSize(out), std::make_pair(std::uint32_t{320}, std::uint32_t{240}));
  EXPECT_NE(run.output.find("helmwave-cli: warning: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("a hole, not a seam"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("10 defective edges marked in red"), std::string::npos) << run.output;
}
