// The MSS tanker against WAMIT in CI: a coarse heave radiation run on the unmodified WAMIT mesh
// (resources/reference/tanker-wamit/tanker.gdf, coarsened to 1000 panels, 6 free-surface panels per wave
// length) against WAMIT's own tanker.1 for that mesh. The fine runs at the defaults (within 4.7 % over T 7-20
// s in every diagonal) are in docs/mesh-import-wamit.md; they take minutes each.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/common/conventions.hpp"
#include "core/io/wamit_numeric.hpp"
#include "tests/cli/cli_runner.hpp"

namespace {

using helmwave::testing::CliRun;
using helmwave::testing::runCli;

constexpr double kRho = 1025.0;  // WAMIT's run (tanker.out)
using helmwave::kPi;

std::filesystem::path tankerFile(const std::string& name) {
  return std::filesystem::path(HELMWAVE_RESOURCE_DIR) / "reference" / "tanker-wamit" / name;
}

/// WAMIT's heave added mass [kg] and damping [kg/s] at period [s] from tanker.1 (read by io's WAMIT reader,
/// ULEN 1); NaN when the period is not tabulated.
std::pair<double, double> wamitHeave(double period) {
  for (const auto& entry : helmwave::io::readWamitRadiation(tankerFile("tanker.1"), kRho)) {
    if (std::abs(entry.period - period) < 1e-6 && entry.present(2, 2))
      return {entry.addedMass(2, 2), entry.damping(2, 2)};
  }
  return {std::nan(""), std::nan("")};
}

}  // namespace

// Heave at T = 9.49 s on the tanker coarsened to 1000 panels with a coarse free surface (about 8600 unknowns,
// 20-30 s): A33 +5.6 % and B33 +2.6 % against WAMIT when written. Tolerances 8 % and 6 %: a free surface
// without its waves (the rigid-wall limit) has no damping at all, and a hull that lost or doubled its
// waterline panels moves A33 by more.
TEST(CliTankerWamit, CoarseHeaveRadiationOnTheWamitMeshIsNearWamit) {
  const double period = 9.49;
  const auto [wamitAddedMass, wamitDamping] = wamitHeave(period);
  ASSERT_TRUE(std::isfinite(wamitAddedMass)) << "T = 9.49 s not found in tanker.1";
  std::ostringstream arguments;
  arguments.precision(10);
  arguments << "radiation --hull " << tankerFile("tanker.gdf").string() << " --rho 1025 --dof heave --omega "
            << 2.0 * kPi / period << " --panels 1000 --fs-panels-per-wavelength 6 --json";
  const CliRun run = runCli(arguments.str());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const nlohmann::json out = nlohmann::json::parse(run.output);
  const double addedMass = out["added_mass"].get<double>();
  const double damping = out["damping"].get<double>();
  EXPECT_NEAR(addedMass / wamitAddedMass, 1.0, 0.08)
      << "A33 " << addedMass << " kg, WAMIT " << wamitAddedMass;
  EXPECT_NEAR(damping / wamitDamping, 1.0, 0.06) << "B33 " << damping << " kg/s, WAMIT " << wamitDamping;
  EXPECT_NEAR(out["hull_panels"].get<double>(), 1000.0, 100.0);  // the 10 % of the request
}
