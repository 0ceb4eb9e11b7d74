// helmwave-cli radiation / seakeeping: runs the real binary (HELMWAVE_CLI) on coarse meshes and checks the
// --json keys of issue 5, the physics against Hulme (1982) loosely (the solver itself is verified in
// tests/seakeeping),
// --out files, and the messages and exit codes of bad inputs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.hpp"

namespace {

using helmwave::testing::CliRun;
using helmwave::testing::runCli;

}  // namespace

// Heave of the unit hemisphere at K a = 1 (omega = sqrt(g) rad/s) in fresh water: added_mass and damping
// within 8% of Hulme's a33 = 0.4284, b33 = 0.2484 on this coarse mesh; the keys of the issue are present.
TEST(CliSeakeeping, RadiationJson) {
  const double omega = std::sqrt(9.80665);
  const CliRun r = runCli("radiation --hull hemisphere:r=1 --dof heave --omega " + std::to_string(omega) +
                          " --rho 1000 --panels 200 --periods 10 --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  for (const char* key : {"added_mass", "damping", "rho_kg_m3", "omega_e", "periods_used"}) {
    ASSERT_TRUE(json.contains(key)) << key;
  }
  const double displaced = 1000.0 * 2.0 / 3.0 * M_PI;
  EXPECT_NEAR(json["added_mass"].get<double>() / displaced / 0.4284, 1.0, 0.08);
  EXPECT_NEAR(json["damping"].get<double>() / (displaced * omega) / 0.2484, 1.0, 0.08);
  EXPECT_DOUBLE_EQ(json["rho_kg_m3"].get<double>(), 1000.0);
  EXPECT_GE(json["periods_used"].get<int>(), 3);
}

// seakeeping --json prints omega_e and one rao object per free mode; --out writes the time series and fields.
TEST(CliSeakeeping, SeakeepingJsonAndOut) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "cli_seakeeping";
  std::filesystem::remove_all(directory);
  const CliRun r = runCli(
      "seakeeping --hull hemisphere:r=1 --panels 200 --heading 180 --omega 2.8 --amplitude 0.01 "
      "--dofs heave --kg 0.8 --periods 10 --json --out " +
      directory.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  ASSERT_TRUE(json.contains("omega_e"));
  EXPECT_NEAR(json["omega_e"].get<double>(), 2.8, 1e-12);  // zero speed: omega_e = omega
  ASSERT_TRUE(json["rao"].contains("heave"));
  EXPECT_FALSE(json["rao"].contains("pitch"));
  const double amplitude = json["rao"]["heave"]["amplitude"].get<double>();
  EXPECT_GT(amplitude, 0.2);  // near resonance (K a = 0.8) the heave RAO is O(1)
  EXPECT_LT(amplitude, 3.0);
  EXPECT_TRUE(json["rao"]["heave"]["phase_deg"].is_number());
  for (const char* file : {"timeseries.csv", "result.json", "hull_pressure.csv", "free_surface_elevation.csv",
                           "free_surface_panels.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(directory / file)) << file;
  }
}

TEST(CliSeakeeping, BadInputsAreOneLineErrors) {
  CliRun r = runCli("radiation --hull hemisphere:r=1 --dof bounce --omega 2", true);
  EXPECT_NE(r.exitCode, 0);
  r = runCli("seakeeping --hull hemisphere:r=1 --omega 2 --wave-length 3 --amplitude 0.1", true);
  EXPECT_NE(r.exitCode, 0);
  r = runCli("seakeeping --hull hemisphere:r=1 --omega 2 --amplitude 0.1 --dofs heave,bounce", true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("helmwave-cli: error: --dofs: unknown mode 'bounce'"), std::string::npos)
      << r.output;
  r = runCli("radiation --hull hemisphere:r=1 --dof heave --omega 3 --panels 100 --steps-per-period 3", true);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("stability limit"), std::string::npos) << r.output;
}

// Short waves through the CLI: heave of the unit hemisphere at K a = 3 (omega = sqrt(3 g)) with the mesh
// graded toward the waterline and the free surface starting at the top hull row
// (docs/seakeeping-hemisphere.md): Hulme a33 = 0.4111, b33 = 0.0452; measured 0.4253 (+3.5%), 0.0466 (+3.1%)
// on 576 panels, 20 periods. Tolerance 5% (the issue's); `--fs-first-spacing segment` on the same hull gives
// b33 about +10% and fails. A bad value of the option is a one-line error naming it.
TEST(CliSeakeeping, RadiationShortWavesWithGradedHullMeetHulme) {
  const double omega = std::sqrt(3.0 * 9.80665);
  const CliRun r =
      runCli("radiation --hull hemisphere:r=1,grading=1 --panels 576 --dof heave --omega " +
             std::to_string(omega) + " --rho 1000 --periods 20 --fs-first-spacing hull-row --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  const double displaced = 1000.0 * 2.0 / 3.0 * M_PI;
  EXPECT_NEAR(json["added_mass"].get<double>() / displaced / 0.4111, 1.0, 0.05);
  EXPECT_NEAR(json["damping"].get<double>() / (displaced * omega) / 0.0452, 1.0, 0.05);
  const CliRun bad =
      runCli("radiation --hull hemisphere:r=1 --dof heave --omega 2 --fs-first-spacing wide", true);
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("--fs-first-spacing"), std::string::npos) << bad.output;
}

// The same point with no numerical flags at all: the built-in hemisphere's defaults (grading 0.75, 1200
// panels) and the zero-speed free-surface start from the hull's top row (0.028 m, a third of the 0.092 m
// waterline segment) meet Hulme within 5 % (measured a33 +2.4 %, b33 +4.0 %; the defaults before 24 Dec gave
// b33 +13.5 %). `--fs-first-spacing segment` restores the segment start (b33 +9.0 %). About 15 s.
TEST(CliSeakeeping, RadiationShortWavesAtTheDefaultsMeetHulme) {
  const double omega = std::sqrt(3.0 * 9.80665);
  const std::string command =
      "radiation --hull hemisphere:r=1 --dof heave --omega " + std::to_string(omega) + " --rho 1000 --json";
  const CliRun r = runCli(command);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  const double displaced = 1000.0 * 2.0 / 3.0 * M_PI;
  EXPECT_NEAR(json["added_mass"].get<double>() / displaced / 0.4111, 1.0, 0.05);
  EXPECT_NEAR(json["damping"].get<double>() / (displaced * omega) / 0.0452, 1.0, 0.05);
  // Without --periods the record is extended until the damping part (a ninth of the force here) settles too:
  // 18 periods instead of 14 (measured b33 +4.4 %; the 14-period fit of the amplitude-only test gave +5.4 %
  // with the rest beach of 0.2).
  EXPECT_TRUE(json["settled"].get<bool>());
  EXPECT_GT(json["periods_simulated"].get<int>(), 14);
  const double firstSpacing = json["free_surface_grid"]["first_spacing_m"].get<double>();
  EXPECT_NEAR(firstSpacing, 0.028, 0.002);
  const CliRun segment = runCli(command + " --fs-first-spacing segment");
  ASSERT_EQ(segment.exitCode, 0) << segment.output;
  const auto segmentJson = nlohmann::json::parse(segment.output);
  EXPECT_NEAR(segmentJson["free_surface_grid"]["first_spacing_m"].get<double>(), 2.0 * M_PI / 68.0, 0.005);
  EXPECT_GT(segmentJson["damping"].get<double>() / json["damping"].get<double>(), 1.03);
}

// --fs-panels-around splits each waterline segment into more parts: the 200-panel uniform hemisphere has 28
// waterline segments (the automatic target of 32 rounds to one part each); 64 splits each in two, so the
// free-surface grid has twice the panels per ring, and its first spacing (here the segment, shorter than the
// hull's top row) halves: 2464 instead of 1092 panels, 0.111 instead of 0.223 m. A negative count is refused
// with a message naming the option.
TEST(CliSeakeeping, FreeSurfacePanelsAroundIsAnOption) {
  const std::string command =
      "radiation --hull hemisphere:r=1,grading=0 --panels 200 --dof heave --omega 3 "
      "--periods 5 --json";
  const CliRun automatic = runCli(command);
  const CliRun finer = runCli(command + " --fs-panels-around 64");
  ASSERT_EQ(automatic.exitCode, 0) << automatic.output;
  ASSERT_EQ(finer.exitCode, 0) << finer.output;
  const auto coarseJson = nlohmann::json::parse(automatic.output);
  const auto fineJson = nlohmann::json::parse(finer.output);
  EXPECT_GT(fineJson["free_surface_panels"].get<double>(),
            1.8 * coarseJson["free_surface_panels"].get<double>());
  EXPECT_LT(fineJson["free_surface_grid"]["first_spacing_m"].get<double>(),
            0.7 * coarseJson["free_surface_grid"]["first_spacing_m"].get<double>());
  const CliRun bad = runCli(command + " --fs-panels-around -3", true);
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("--fs-panels-around"), std::string::npos) << bad.output;
}

// --fs-beach-strength sets the beach's alpha: on a coarse hemisphere a stronger beach (1) than the automatic
// one at rest (0.2, the same as given explicitly) changes the damping (the single-frequency beach reflection,
// docs/radiation-curves.md), and a negative alpha is refused with a message naming the option.
TEST(CliSeakeeping, BeachStrengthIsAnOption) {
  const std::string command =
      "radiation --hull hemisphere:r=1,grading=0 --panels 200 --dof heave --omega 3 --periods 8 --json";
  const CliRun weak = runCli(command);
  ASSERT_EQ(weak.exitCode, 0) << weak.output;
  const CliRun explicitWeak = runCli(command + " --fs-beach-strength 0.2");
  const CliRun strong = runCli(command + " --fs-beach-strength 1");
  ASSERT_EQ(explicitWeak.exitCode, 0) << explicitWeak.output;
  EXPECT_EQ(nlohmann::json::parse(explicitWeak.output)["damping"].get<double>(),
            nlohmann::json::parse(weak.output)["damping"].get<double>());
  ASSERT_EQ(strong.exitCode, 0) << strong.output;
  const double strongDamping = nlohmann::json::parse(strong.output)["damping"].get<double>();
  const double weakDamping = nlohmann::json::parse(weak.output)["damping"].get<double>();
  EXPECT_GT(std::abs(weakDamping / strongDamping - 1.0), 1e-4);
  const CliRun bad = runCli(command + " --fs-beach-strength -1", true);
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.output.find("--fs-beach-strength"), std::string::npos) << bad.output;
}

TEST(CliRadiation, AnUnsettledResultSaysSoOnStderr) {
  // 5 periods with the 2-period start-up ramp leave too few steady periods to settle.
  const CliRun r =
      runCli("radiation --hull hemisphere:r=1 --panels 100 --dof heave --omega 2 --periods 5 --json", true);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"settled\": false"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("helmwave-cli: warning: the radiation force did not settle within the 5 simulated "
                          "periods"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("try --periods 10"), std::string::npos) << r.output;
}

// Without --periods a wave record that has not settled is extended 4 periods at a time (up to 40): the coarse
// Wigley III at Fn 0.3, lambda 3 m, has not settled after 14 encounter periods (an explicit --periods 14 says
// so on stderr and fits the last 3) and settles after 18. An explicit --periods is taken as given.
TEST(CliSeakeeping, AnUnsettledWaveRecordIsExtendedUnlessPeriodsIsGiven) {
  const std::string command =
      "seakeeping --hull wigley --panels 300 --froude 0.3 --wave-length 3 --amplitude 0.01 --json";
  const CliRun automatic = runCli(command, true);
  ASSERT_EQ(automatic.exitCode, 0) << automatic.output;
  // The estimate printed before assembly says that the record may be extended.
  EXPECT_NE(automatic.output.find("a record that has not settled is extended, up to 40 periods"),
            std::string::npos)
      << automatic.output;
  const std::size_t automaticBegin = automatic.output.find('{');
  ASSERT_NE(automaticBegin, std::string::npos) << automatic.output;
  const auto automaticJson = nlohmann::json::parse(
      automatic.output.substr(automaticBegin, automatic.output.rfind('}') - automaticBegin + 1));
  EXPECT_TRUE(automaticJson["settled"].get<bool>());
  EXPECT_GT(automaticJson["periods_simulated"].get<int>(), 14);
  EXPECT_LE(automaticJson["periods_simulated"].get<int>(), 40);
  const CliRun given = runCli(command + " --periods 14", true);
  ASSERT_EQ(given.exitCode, 0) << given.output;
  EXPECT_NE(given.output.find("did not settle within the 14 simulated periods"), std::string::npos)
      << given.output;
  EXPECT_EQ(given.output.find("is extended, up to"), std::string::npos) << given.output;
  const std::size_t begin = given.output.find('{');
  ASSERT_NE(begin, std::string::npos) << given.output;
  const auto givenJson =
      nlohmann::json::parse(given.output.substr(begin, given.output.rfind('}') - begin + 1));
  EXPECT_EQ(givenJson["periods_simulated"].get<int>(), 14);
  EXPECT_FALSE(givenJson["settled"].get<bool>());
}

// --headings: several headings on one set-up (runWaves). The fixed cylinder at k a 1 (coarse: 300 hull
// panels, 8 free-surface panels per wave length, 10 periods; about 1 s) at 0, 45 and 90 deg gives per heading
// the exciting forces of a --heading run to 1e-5 (the single-precision product's rounding), turned with the
// heading (surge at 0 deg is sway at 90 deg); headings with different encounter frequencies at forward
// speed are refused with a message naming them.
TEST(CliSeakeeping, HeadingsShareOneSetUp) {
  const std::string common =
      "seakeeping --hull cylinder:r=1,draft=4 --panels 300 --fs-panels-per-wavelength 8 --wave-length 6.2832 "
      "--amplitude 0.05 --dofs none --periods 10 --json";
  const CliRun together = runCli(common + " --headings 0,45,90");
  ASSERT_EQ(together.exitCode, 0) << together.output;
  const auto json = nlohmann::json::parse(together.output);
  ASSERT_EQ(json["headings"].size(), 3u);
  EXPECT_EQ(json["runs_sharing_set_up"].get<int>(), 3);
  const auto surge = [](const nlohmann::json& run) {
    return run["force_per_amplitude"]["surge"]["amplitude"].get<double>();
  };
  const auto sway = [](const nlohmann::json& run) {
    return run["force_per_amplitude"]["sway"]["amplitude"].get<double>();
  };
  const nlohmann::json& oblique = json["headings"][1];
  EXPECT_EQ(oblique["heading_deg"].get<double>(), 45.0);
  const CliRun alone = runCli(common + " --heading 45");
  ASSERT_EQ(alone.exitCode, 0) << alone.output;
  const auto single = nlohmann::json::parse(alone.output);
  EXPECT_NEAR(surge(oblique) / surge(single), 1.0, 1e-5);
  EXPECT_NEAR(sway(oblique) / sway(single), 1.0, 1e-5);
  EXPECT_NEAR(surge(json["headings"][0]) / sway(json["headings"][2]), 1.0, 1e-3);
  EXPECT_NEAR(surge(oblique) / surge(json["headings"][0]), std::cos(M_PI / 4.0), 1e-3);
  ASSERT_TRUE(oblique.contains("mean_drift_force_N"));

  const CliRun refused = runCli(
      "seakeeping --hull wigley --froude 0.2 --wave-length 4 --amplitude 0.01 --headings 150,120", true);
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.output.find("heading 120 deg has another encounter frequency"), std::string::npos)
      << refused.output;
}
