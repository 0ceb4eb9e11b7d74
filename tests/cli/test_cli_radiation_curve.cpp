// helmwave-cli radiation --omega-range: the curve JSON keys of the issue, several modes in one run, the
// files --out writes (CSV, JSON, retardation functions, WAMIT .1 with --format wamit), and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.hpp"
#include "tests/seakeeping/hulme_table.hpp"

namespace {

using helmwave::testing::CliRun;
using helmwave::testing::runCli;

}  // namespace

TEST(CliRadiationCurve, CurveKeysFilesAndWamitOutput) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "cli_radiation_curve";
  std::filesystem::remove_all(directory);
  const CliRun run = runCli(
      "radiation --hull hemisphere:r=1 --panels 150 --rho 1000 --dof heave,surge "
      "--omega-range 2:4:5 --json --format wamit --out " +
      directory.string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const nlohmann::json out = nlohmann::json::parse(run.output);
  ASSERT_EQ(out["curve"].size(), 5u);
  const auto& point = out["curve"][2];
  EXPECT_NEAR(point["omega"].get<double>(), 3.0, 1e-12);
  // Several modes: 6 x 6 matrices with the forced columns filled (heave column 2, surge column 0).
  const double heave = point["added_mass"][2][2].get<double>();
  const double volume = 2.0 / 3.0 * 3.141592653589793 * 1000.0;
  EXPECT_GT(heave / volume, 0.3);  // Hulme a33 at K a 0.92: 0.44
  EXPECT_LT(heave / volume, 0.6);
  EXPECT_GT(point["damping"][0][0].get<double>(), 0.0);
  EXPECT_EQ(point["added_mass"][2][4].get<double>(), 0.0) << "pitch was not forced";
  ASSERT_EQ(out["usable_range"].size(), 2u);
  EXPECT_LE(out["usable_range"][0].get<double>(), out["usable_range"][1].get<double>());
  EXPECT_EQ(out["runs"].size(), 2u);
  for (const auto& modeRun : out["runs"])
    EXPECT_EQ(modeRun["growth_detected_at_s"].get<double>(), 0.0)
        << "a short hemisphere record does not grow";
  for (const char* file : {"radiation-curve.csv", "radiation-curve.json", "retardation.csv", "helmwave.1",
                           "pulse-record-heave.csv", "pulse-record-surge.csv"})
    EXPECT_TRUE(std::filesystem::exists(directory / file)) << file;
  // helmwave.1: PER I J Abar Bbar; first the infinite-frequency block (PER = 0, Abar only).
  std::ifstream wamit(directory / "helmwave.1");
  std::string line;
  int finite = 0, limit = 0;
  while (std::getline(wamit, line)) {
    std::istringstream fields(line);
    double period = 0.0, abar = 0.0, bbar = 0.0;
    int i = 0, j = 0;
    ASSERT_TRUE(fields >> period >> i >> j >> abar) << line;
    EXPECT_TRUE(j == 1 || j == 3) << line;
    if (period == 0.0) {
      ++limit;
      continue;
    }
    ASSERT_TRUE(fields >> bbar) << line;
    ++finite;
    if (i == 3 && j == 3 && std::abs(period - 2.0 * 3.141592653589793 / 3.0) < 1e-4) {
      // Abar = A33 / (rho L^3) with ULEN = 1.
      EXPECT_NEAR(abar, heave / 1000.0, 1e-5 * heave / 1000.0);
    }
  }
  EXPECT_EQ(limit, 12);
  EXPECT_EQ(finite % 12, 0);
  EXPECT_GE(finite, 12);

  const CliRun single = runCli(
      "radiation --hull hemisphere:r=1 --panels 150 --rho 1000 --dof heave "
      "--omega-range 2:4:3 --json");
  ASSERT_EQ(single.exitCode, 0) << single.output;
  const nlohmann::json one = nlohmann::json::parse(single.output);
  for (const char* key : {"omega", "added_mass", "damping", "added_mass_column", "damping_column"})
    EXPECT_TRUE(one["curve"][0].contains(key)) << key;
  EXPECT_TRUE(one["curve"][0]["added_mass"].is_number());
}

// Issue 16's acceptance at the defaults: one pulse run of heave and surge side by side on the built-in
// hemisphere with no numerical flags (grading 0.75, 1200 panels, the curve's free-surface defaults) meets all
// 27 of Hulme's (1982) points within 5 % (measured: heave 4.4 % worst, b33 at K a 3; surge 2.2 %), the curve
// interpolated linearly at Hulme's K a. With `--fs-first-spacing segment` b33 is +8.8 % at K a 3 and fails.
// About 10 s.
TEST(CliRadiationCurve, HemisphereAtTheDefaultsMeetsAllHulmePoints) {
  const double g = 9.80665;
  const double low = 0.97 * std::sqrt(0.2 * g);
  const double high = 1.02 * std::sqrt(3.0 * g);
  std::ostringstream range;
  range << low << ':' << high << ":200";
  const CliRun run = runCli("radiation --hull hemisphere:r=1 --rho 1000 --dof heave,surge --omega-range " +
                            range.str() + " --json");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const nlohmann::json out = nlohmann::json::parse(run.output);
  const double displaced = 1000.0 * 2.0 / 3.0 * 3.141592653589793;
  const auto& curve = out["curve"];
  ASSERT_EQ(curve.size(), 200u);
  // Non-dimensional a or b of mode (0 surge, 2 heave) at omega, linear between the curve's points.
  const auto at = [&](int mode, double omega, bool damping) {
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
      const double w0 = curve[i]["omega"].get<double>(), w1 = curve[i + 1]["omega"].get<double>();
      if (omega < w0 || omega > w1)
        continue;
      const auto value = [&](std::size_t k, double w) {
        const auto& matrix = curve[k][damping ? "damping" : "added_mass"];
        return matrix[mode][mode].get<double>() / (displaced * (damping ? w : 1.0));
      };
      const double t = (omega - w0) / (w1 - w0);
      return (1.0 - t) * value(i, w0) + t * value(i + 1, w1);
    }
    return std::nan("");
  };
  int points = 0;
  for (const std::string name : {"heave", "surge"}) {
    for (const auto& [k, a, b] : helmwave::testing::hulmeRows(name)) {
      if (std::isnan(b) || k < 0.2 - 1e-9 || k > (name == "heave" ? 3.0 : 1.4) + 1e-9)
        continue;
      const int mode = name == "heave" ? 2 : 0;
      const double omega = std::sqrt(k * g);
      EXPECT_NEAR(at(mode, omega, false) / a, 1.0, 0.05) << name << " a at K a " << k;
      EXPECT_NEAR(at(mode, omega, true) / b, 1.0, 0.05) << name << " b at K a " << k;
      ++points;
    }
  }
  EXPECT_EQ(points, 27);
}

TEST(CliRadiationCurve, RefusesBadRangesAndCombinations) {
  for (const char* arguments :
       {"--omega-range 4:2:5", "--omega-range 2:4", "--omega-range 2:4:1", "--omega-range a:4:5",
        "--omega 3 --omega-range 2:4:5", "--dof all --omega 3", "--dof heave,heave --omega-range 2:4:3",
        "--omega-range 2:4:3 --format wamit"}) {
    const CliRun run = runCli(std::string("radiation --hull hemisphere:r=1 --panels 100 ") + arguments, true);
    EXPECT_NE(run.exitCode, 0) << arguments;
    EXPECT_EQ(run.output.find("terminate"), std::string::npos) << run.output;
  }
}

TEST(CliSeakeepingCurve, RaoCurveAgreesWithTheFreeMotionRunAndWritesWamitFiles) {
  // seakeeping --omega-range: exciting forces from one wave-packet run, heave added mass and damping from one
  // pulse run, the RAO from the frequency-domain equation; against the free-heave time-domain run at one
  // frequency below the resonance (measured: 1.7 % in amplitude, 0.1 deg in phase on this coarse hull; the
  // single-frequency run carries its beach-reflection ripple, docs/radiation-curves.md).
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "cli_seakeeping_curve";
  std::filesystem::remove_all(directory);
  const std::string hull = "seakeeping --hull hemisphere:r=1 --panels 150 --rho 1000 --dofs heave ";
  const CliRun curveRun =
      runCli(hull + "--omega-range 2:2.6:4 --json --format wamit --out " + directory.string());
  ASSERT_EQ(curveRun.exitCode, 0) << curveRun.output;
  const nlohmann::json curve = nlohmann::json::parse(curveRun.output);
  ASSERT_EQ(curve["curve"].size(), 4u);
  const auto& point = curve["curve"][0];
  for (const char* key : {"omega", "omega_e", "rao", "force_per_amplitude", "usable"})
    EXPECT_TRUE(point.contains(key)) << key;
  EXPECT_TRUE(curve.contains("usable_range"));
  const CliRun singleRun =
      runCli(hull + "--omega 2 --amplitude 0.02 --periods 20 --fs-first-spacing hull-row --json");
  ASSERT_EQ(singleRun.exitCode, 0) << singleRun.output;
  const nlohmann::json single = nlohmann::json::parse(singleRun.output);
  EXPECT_NEAR(
      point["rao"]["heave"]["amplitude"].get<double>() / single["rao"]["heave"]["amplitude"].get<double>(),
      1.0, 0.03);
  EXPECT_NEAR(point["rao"]["heave"]["phase_deg"].get<double>(),
              single["rao"]["heave"]["phase_deg"].get<double>(), 3.0);
  // (The free run's force_per_amplitude is the total hydrodynamic force on the moving body, not the exciting
  // force; the exciting force is checked against Haskind in tests/seakeeping/test_radiation_curves.cpp.)
  // helmwave.3: PER BETA I |X| phase Re Im with X / (rho g) (ULEN = 1); helmwave.4 the heave RAO only.
  for (const char* file : {"helmwave.3", "helmwave.4", "seakeeping-curve.csv", "seakeeping-curve.json"})
    EXPECT_TRUE(std::filesystem::exists(directory / file)) << file;
  std::ifstream motions(directory / "helmwave.4");
  std::string line;
  int lines = 0;
  while (std::getline(motions, line)) {
    std::istringstream fields(line);
    double period = 0.0, beta = 0.0, amplitude = 0.0, phase = 0.0, re = 0.0, im = 0.0;
    int i = 0;
    ASSERT_TRUE(fields >> period >> beta >> i >> amplitude >> phase >> re >> im) << line;
    EXPECT_EQ(i, 3);
    EXPECT_EQ(beta, 180.0);
    EXPECT_NEAR(std::hypot(re, im), amplitude, 1e-5 * amplitude);
    ++lines;
  }
  EXPECT_GE(lines, 1);
  // packet-record.csv: the wave-packet force record, one row per step, starting at t = 0, with the incident
  // elevation at the origin (a Gaussian packet: largest in the middle of the record, small at its start).
  std::ifstream record(directory / "packet-record.csv");
  ASSERT_TRUE(std::getline(record, line));
  EXPECT_EQ(line, "t_s,zeta_origin_m,F_surge,F_sway,F_heave,F_roll,F_pitch,F_yaw");
  std::vector<double> times, elevations;
  while (std::getline(record, line)) {
    std::istringstream fields(line);
    std::string cell;
    std::getline(fields, cell, ',');
    times.push_back(std::stod(cell));
    std::getline(fields, cell, ',');
    elevations.push_back(std::abs(std::stod(cell)));
  }
  ASSERT_GT(times.size(), 20u);
  EXPECT_EQ(times.front(), 0.0);
  const double largestElevation = *std::max_element(elevations.begin(), elevations.end());
  EXPECT_GT(largestElevation, 0.0);
  EXPECT_LT(elevations.front(), 0.1 * largestElevation);
}

TEST(CliSeakeepingCurve, ForwardSpeedExcitingForcesAgreeWithTheSingleFrequencyRun) {
  // Wigley hull at Fn 0.2 in head seas, body fixed (double body): the wave-packet curve at omega 4.5 rad/s
  // (omega_e 6.74) against the single-frequency diffraction run on similar numerics. Measured: heave -0.6 %,
  // pitch -0.1 %, phases within 0.2 deg. A wrong encounter-frequency map or a missing double-body forcing
  // term of the packet moves these by far more.
  const std::string common =
      "seakeeping --hull wigley --panels 200 --dofs none --froude 0.2 --rho 1000 --fs-panels-per-wavelength "
      "6 "
      "--json ";
  const CliRun curveRun = runCli(common + "--omega-range 3.5:6:26");
  ASSERT_EQ(curveRun.exitCode, 0) << curveRun.output;
  const CliRun singleRun = runCli(common +
                                  "--omega 4.5 --amplitude 0.01 --fs-first-spacing hull-row --fs-domain 2 "
                                  "--fs-beach 1 --periods 14");
  ASSERT_EQ(singleRun.exitCode, 0) << singleRun.output;
  const nlohmann::json curve = nlohmann::json::parse(curveRun.output);
  const nlohmann::json single = nlohmann::json::parse(singleRun.output);
  const nlohmann::json* point = nullptr;
  for (const auto& entry : curve["curve"]) {
    if (std::abs(entry["omega"].get<double>() - 4.5) < 1e-9)
      point = &entry;
  }
  ASSERT_NE(point, nullptr);
  EXPECT_NEAR((*point)["omega_e"].get<double>(), single["omega_e"].get<double>(), 1e-9);
  EXPECT_TRUE((*point)["usable"].get<bool>());
  for (const char* mode : {"heave", "pitch"}) {
    const auto& got = (*point)["force_per_amplitude"][mode];
    const auto& expected = single["force_per_amplitude"][mode];
    EXPECT_NEAR(got["amplitude"].get<double>() / expected["amplitude"].get<double>(), 1.0, 0.03) << mode;
    EXPECT_NEAR(got["phase_deg"].get<double>(), expected["phase_deg"].get<double>(), 2.0) << mode;
  }
}
