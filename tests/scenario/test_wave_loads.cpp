// The wave and table-coupled load model of a scenario (core/scenario/wave_loads.hpp), the one code path of
// helmwave-cli maneuver and the GUI: the shipped S-175 example in waves, calm water, the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/maneuvering/maneuver.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/wave_loads.hpp"

namespace helmwave::scenario {
namespace {

const std::filesystem::path kWaveExample =
    std::filesystem::path(HELMWAVE_RESOURCE_DIR) / "scenarios" / "s175_turning_35_waves_head.json";

TEST(ScenarioWaveLoads, TheS175HeadSeaExampleGivesTheTableCoupledWave) {
  const Scenario s = loadScenario(kWaveExample);
  const ResolvedManeuver resolved = resolveManeuver(s);
  std::vector<std::string> warnings;
  const auto model = makeWaveLoadModel(readWaveFields(s), readCouplingFields(s), resolved.ship,
                                       [&warnings](const std::string& text) { warnings.push_back(text); });
  ASSERT_TRUE(model.has_value());
  // zeta_a 0.01 L, lambda = L, head seas at the start (chi0 = 180 deg).
  EXPECT_DOUBLE_EQ(model->wave.amplitude, 1.75);
  EXPECT_NEAR(model->wave.waveLength, 175.0, 1e-9);
  EXPECT_NEAR(model->wave.direction, kPi, 1e-12);
  EXPECT_EQ(model->mode, "table");
  EXPECT_TRUE(std::filesystem::exists(model->driftTable)) << model->driftTable;
  // The shipped table says which of its rows did not settle (resources/ships/s175/README.md): 189 of 315;
  // and, from its sharp_edge_share column, which are not converged with the hull mesh: 296 of 315 (its rows
  // with drift angle or yaw rate, and the oblique straight rows whose drift is small; docs/drift.md).
  EXPECT_EQ(model->unsettledRows, 189U);
  ASSERT_EQ(warnings.size(), 2U);
  EXPECT_NE(warnings[0].find("189 of 315 rows did not settle"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("296 of 315 rows are not converged with the hull mesh"), std::string::npos)
      << warnings[1];
  // Head seas at the approach speed 6.214 m/s, straight course: the table's C_XW(180 deg) interpolated
  // linearly between its rows at 5 m/s (-4.8337815) and 6.25 m/s (-6.7464871), i.e. an added resistance of
  // rho g zeta_a^2 B^2/L C_XW, and no side force (C_YW within 1e-5 of zero there, 1.5e-6 of C_XW: the hull,
  // its flow and head seas are mirror-symmetric, up to the single-precision solve's rounding, -4e-6 in the
  // 6.25 m/s row).
  maneuvering::BodyFrameState state;
  state.u = resolved.settings.approachSpeed;
  const auto loads = (*model->loads)(state);
  const double scale = 1025.0 * kGravity * 1.75 * 1.75 * 25.4 * 25.4 / 175.0;
  const double fraction = (state.u - 5.0) / 1.25;
  EXPECT_NEAR(loads.X / scale, -4.8337815 + fraction * (-6.7464871 + 4.8337815), 1e-6);
  EXPECT_NEAR(loads.Y / scale, 0.0, 1e-5);
  // attachTo plugs exactly these loads into the maneuver.
  maneuvering::ManeuverSettings settings;
  model->attachTo(settings);
  ASSERT_TRUE(static_cast<bool>(settings.externalLoads));
  EXPECT_DOUBLE_EQ(settings.externalLoads(state).X, loads.X);
}

TEST(ScenarioWaveLoads, CalmWaterHasNoModelAndBadCouplingIsRefused) {
  const maneuvering::MmgShip ship = maneuvering::loadShip("s175");
  WaveFields waves;
  CouplingFields coupling;
  EXPECT_FALSE(makeWaveLoadModel(waves, coupling, ship, {}).has_value());
  waves.amplitudeM = 1.75;
  waves.lengthKey = WaveLengthKey::LambdaOverL;
  waves.lengthValue = 1.0;
  waves.calm = true;  // calm wins over the other fields
  EXPECT_FALSE(makeWaveLoadModel(waves, coupling, ship, {}).has_value());
  waves.calm = false;
  auto message = [&] {
    try {
      makeWaveLoadModel(waves, coupling, ship, {});
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message().find("needs a drift table"), std::string::npos) << message();
  coupling.mode = "direct";  // needs the CLI's wave problem set-up
  EXPECT_NE(message().find("helmwave-cli maneuver --coupling direct"), std::string::npos) << message();
  coupling.mode = "table";
  waves.amplitudeM = 30.0;  // H/lambda = 60/175 > 1/7
  EXPECT_NE(message().find("steeper than breaking"), std::string::npos) << message();
}

}  // namespace
}  // namespace helmwave::scenario
