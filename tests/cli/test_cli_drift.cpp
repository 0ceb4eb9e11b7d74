// helmwave-cli seakeeping: the mean drift keys of the drift issue on the fixed vertical cylinder (k a = 1),
// against the exact MacCamy-Fuchs drift force (the solver-level checks are in tests/drift).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.hpp"
#include "tests/drift/maccamy_fuchs.hpp"

namespace {

using helmwave::testing::CliRun;
using helmwave::testing::runCli;

}  // namespace

// Waves travelling towards +x (heading 0) push the fixed cylinder towards +x: mean_drift_force_N[0] > 0,
// within 8 % of the exact value on the default 800-panel mesh, the far field beside it, the transverse force
// and the yaw moment zero by symmetry, and the coefficients normalised as docs/conventions.md says.
TEST(CliDrift, FixedCylinderDriftKeys) {
  const double amplitude = 0.05;
  const CliRun r = runCli("seakeeping --hull cylinder:r=1,draft=4 --dofs none --heading 0 --wave-length " +
                          std::to_string(2.0 * M_PI) + " --amplitude " + std::to_string(amplitude) +
                          " --periods 20 --json");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  for (const char* key : {"mean_drift_force_N", "mean_drift_moment_Nm", "drift_terms", "drift_coefficients",
                          "drift_period_spread", "far_field_drift"}) {
    ASSERT_TRUE(json.contains(key)) << key;
  }
  EXPECT_FALSE(json.contains("added_resistance_coefficient"));  // head seas only
  const double rho = json["rho_kg_m3"].get<double>();
  const double exact = helmwave::drift::testing::macCamyFuchsDriftCoefficient(1.0) * rho * 9.80665 *
                       amplitude * amplitude * 1.0;
  const double forceX = json["mean_drift_force_N"][0].get<double>();
  EXPECT_NEAR(forceX / exact, 1.0, 0.08) << forceX << " vs " << exact;
  EXPECT_NEAR(json["far_field_drift"]["Fx"].get<double>() / exact, 1.0, 0.10);
  EXPECT_LT(std::abs(json["mean_drift_force_N"][1].get<double>()), 1e-3 * exact);
  EXPECT_LT(std::abs(json["mean_drift_moment_Nm"][2].get<double>()), 1e-3 * exact);
  double sum = 0.0;
  for (const auto& [name, term] : json["drift_terms"].items())
    sum += term[0].get<double>();
  EXPECT_NEAR(sum, forceX, 1e-9 * std::abs(forceX));
  // C_XW = X / (rho g zeta_a^2 B^2 / L) with B = L = 2 m for the cylinder.
  EXPECT_NEAR(json["drift_coefficients"]["C_XW"].get<double>(),
              forceX / (rho * 9.80665 * amplitude * amplitude * 2.0), 1e-9);
  EXPECT_LT(json["drift_period_spread"].get<double>(), 0.05);
}

// At forward speed the drift comes with the double body (the default) and is refused, with the reason in
// `mean_drift`, for Neumann-Kelvin; no far field at speed.
TEST(CliDrift, ForwardSpeedNeedsTheDoubleBody) {
  const std::string run =
      "seakeeping --hull wigley --panels 200 --froude 0.2 --wave-length 3 --amplitude 0.01 --periods 6 "
      "--fs-panels-per-wavelength 6 --fs-domain 1.5 --fs-beach 0.75 --json";
  const CliRun doubleBody = runCli(run);
  ASSERT_EQ(doubleBody.exitCode, 0) << doubleBody.output;
  const auto json = nlohmann::json::parse(doubleBody.output);
  ASSERT_TRUE(json.contains("mean_drift_force_N"));
  EXPECT_TRUE(json.contains("added_resistance_coefficient"));
  EXPECT_FALSE(json.contains("far_field_drift"));
  const CliRun neumannKelvin = runCli(run + " --free-surface neumann-kelvin");
  ASSERT_EQ(neumannKelvin.exitCode, 0) << neumannKelvin.output;
  const auto other = nlohmann::json::parse(neumannKelvin.output);
  EXPECT_FALSE(other.contains("mean_drift_force_N"));
  EXPECT_NE(other["mean_drift"].get<std::string>().find("not available"), std::string::npos);
}
