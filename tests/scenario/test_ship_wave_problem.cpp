// The ship's wave problem shared by helmwave-cli and the GUI (core/scenario/ship_wave_problem.hpp): the
// S-175's floating body from its ship file, the grid of the drift table made on demand, and the scenario's
// coupling.wave_problem and coupling.table fields (read, refused with the field named, written back).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/common/errors.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/ship_wave_problem.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "tests/common/test_support.hpp"

namespace helmwave::scenario {
namespace {

std::filesystem::path scratch(const std::string& name, const std::string& text) {
  return testing::writeScratchFile("ship_wave_problem", name, text);
}

using testing::messageOf;

/// A scenario file with the given "coupling" section (S-175 in waves).
std::filesystem::path couplingScenario(const std::string& name, const std::string& coupling) {
  return scratch(name,
                 "{\"format\": \"helmwave-scenario\", \"format_version\": 1, \"ship\": \"s175\",\n"
                 " \"waves\": {\"amplitude_m\": 1.75, \"lambda_over_l\": 1},\n \"coupling\": " +
                     coupling + "}\n");
}

TEST(ShipWaveProblem, S175BodyHasMassRhoVAndItsCentreOfGravityAtKgMinusDraught) {
  const maneuvering::MmgShip ship = maneuvering::loadShip("s175");
  ASSERT_TRUE(ship.seakeeping.has_value());
  const ShipWaveBody body = shipWaveProblemBody(ship, 300, "test");
  const double volume = seakeeping::computeHydrostatics(body.hull.wetted.mesh).volume;
  EXPECT_NEAR(body.body.mass(0, 0), ship.density * volume, 1e-9 * ship.density * volume);
  EXPECT_NEAR(body.body.mass(2, 2), body.body.mass(0, 0), 1e-6);
  // Roll inertia m k_xx^2 with the ship file's k_xx = 8.331 m.
  EXPECT_NEAR(body.body.mass(3, 3), body.body.mass(0, 0) * 8.331 * 8.331, 1e-6 * body.body.mass(3, 3));
  // z from the waterline, up: KG 9.55 m above the keel at the design draught 9.5 m.
  EXPECT_NEAR(body.body.reference.z(), ship.seakeeping->kg - floatingDraft(body.hull), 1e-9);
  EXPECT_NEAR(body.body.reference.z(), 0.05, 1e-6);
  EXPECT_DOUBLE_EQ(body.body.rollDampingFraction, kShipWaveProblemRollDamping);
  EXPECT_GT(body.body.restoring(2, 2), 0.0);

  const seakeeping::MotionModes modes = shipWaveProblemModes();
  for (const char* name : {"surge", "sway", "heave", "roll", "pitch", "yaw"}) {
    const bool free =
        std::string(name) == "heave" || std::string(name) == "roll" || std::string(name) == "pitch";
    EXPECT_EQ(modes.free[static_cast<std::size_t>(seakeeping::modeIndex(name))], free) << name;
  }
  // A ship without a seakeeping section has no wave problem.
  const std::string message = messageOf(
      [] { shipWaveProblemBody(maneuvering::loadShip("kvlcc2_l7"), std::nullopt, "--coupling direct"); });
  EXPECT_NE(message.find("--coupling direct: ship 'kvlcc2_l7' has no \"seakeeping\" section"),
            std::string::npos)
      << message;
}

TEST(ShipWaveProblem, DefaultGridHas28RowsStraightAnd252Maneuvering) {
  const double speed = 6.2;
  const double lpp = 175.0;
  const coupling::DriftTableGrid straight = onDemandDriftTableGrid({}, speed, lpp, lpp);
  EXPECT_EQ(straight.rows().size(), 28u);
  EXPECT_FALSE(straight.maneuvering());
  ASSERT_EQ(straight.speeds.size(), 4u);
  EXPECT_DOUBLE_EQ(straight.speeds.front(), 0.25 * speed);
  EXPECT_DOUBLE_EQ(straight.speeds.back(), speed);
  EXPECT_EQ(straight.headingsDeg, (std::vector<double>{0, 30, 60, 90, 120, 150, 180}));
  EXPECT_EQ(straight.waveLengths, std::vector<double>{lpp});

  OnDemandTableFields maneuvering;
  maneuvering.slowState = "maneuvering";
  const coupling::DriftTableGrid turning = onDemandDriftTableGrid(maneuvering, speed, lpp, lpp);
  EXPECT_EQ(turning.rows().size(), 252u);
  EXPECT_EQ(turning.driftAnglesDeg, (std::vector<double>{-15.0, 0.0, 15.0}));
  ASSERT_EQ(turning.yawRates.size(), 3u);
  EXPECT_DOUBLE_EQ(turning.yawRates.back(), 0.35 * speed / lpp);

  OnDemandTableFields given;
  given.speedsMS = std::vector<double>{6.2};
  given.headingsDeg = std::vector<double>{180, 0, 90};
  const coupling::DriftTableGrid small = onDemandDriftTableGrid(given, speed, lpp, lpp);
  EXPECT_EQ(small.rows().size(), 3u);
  EXPECT_EQ(small.headingsDeg, (std::vector<double>{0, 90, 180}));  // sorted

  given.headingsDeg = std::vector<double>{0, 90};
  EXPECT_NE(messageOf([&] {
              onDemandDriftTableGrid(given, speed, lpp, lpp, {"--table-speeds", "--h '0,90'"});
            }).find("--h '0,90': the headings must run from 0 to 180 deg"),
            std::string::npos);
}

// The table made on demand has the wave problem of the direct coupling (its numerics, free modes and the
// reference amplitude lambda/100), except the start-up ramp: 4 periods (coupling::kDriftTableRampPeriods,
// docs/drift.md), which lets the rows with free roll settle in their 14 periods. Also the ramp of
// `drift-table`; the direct coupling keeps the solver's 2.
TEST(ShipWaveProblem, OnDemandTableRowsRampOverFourPeriods) {
  const maneuvering::MmgShip ship = maneuvering::loadShip("s175");
  WaveProblemFields waveProblem;
  waveProblem.panels = 300;
  const OnDemandDriftTableInputs inputs =
      onDemandDriftTableInputs(ship, 6.2, 175.0, waveProblem, OnDemandTableFields{}, "test");
  EXPECT_EQ(inputs.settings.numerics.rampPeriods, coupling::kDriftTableRampPeriods);
  EXPECT_EQ(coupling::kDriftTableRampPeriods, 4.0);
  EXPECT_DOUBLE_EQ(inputs.settings.amplitude, 1.75);
  EXPECT_EQ(shipDirectCouplingOptions(waveProblem, ship.density, std::nullopt, true).numerics.rampPeriods,
            seakeeping::TimeDomainOptions{}.rampPeriods);
}

TEST(ShipWaveProblem, ScenarioFieldsAreReadTypedAndWrittenBack) {
  const Scenario s = loadScenario(couplingScenario(
      "good.json",
      "{\"mode\": \"table\", \"wave_problem\": {\"panels\": 300, \"fs_panels_per_wavelength\": 6, "
      "\"fs_domain\": 1.5, \"fs_beach\": 0.75, \"steps_per_period\": 0}, \"table\": {\"speeds_m_s\": [6.2], "
      "\"headings_deg\": [0, 90, 180], \"slow_state\": \"maneuvering\"}}"));
  const CouplingFields fields = readCouplingFields(s);
  EXPECT_EQ(fields.waveProblem.panels, 300);
  EXPECT_EQ(fields.waveProblem.fsPanelsPerWavelength, 6.0);
  EXPECT_EQ(fields.waveProblem.fsDomain, 1.5);
  EXPECT_EQ(fields.waveProblem.fsBeach, 0.75);
  EXPECT_EQ(fields.waveProblem.stepsPerPeriod, 0);
  EXPECT_EQ(*fields.table.speedsMS, std::vector<double>{6.2});
  EXPECT_EQ(*fields.table.slowState, "maneuvering");
  const seakeeping::TimeDomainOptions numerics = waveProblemNumerics(fields.waveProblem, 1025.0);
  EXPECT_EQ(numerics.grid.panelsPerWavelength, 6.0);
  EXPECT_EQ(numerics.grid.domainWavelengths, 1.5);
  EXPECT_EQ(numerics.grid.beachWavelengths, 0.75);
  EXPECT_EQ(numerics.stepsPerPeriod, 0);
  EXPECT_EQ(waveProblemJson(fields.waveProblem), s.coupling.at("wave_problem"));
  EXPECT_EQ(onDemandTableJson(fields.table), s.coupling.at("table"));
  // Flags override field by field.
  WaveProblemFields flags;
  flags.fsDomain = 2.0;
  const WaveProblemFields merged = fields.waveProblem.overriddenBy(flags);
  EXPECT_EQ(merged.fsDomain, 2.0);
  EXPECT_EQ(merged.panels, 300);
  EXPECT_TRUE(WaveProblemFields{}.empty());
  EXPECT_TRUE(waveProblemJson({}).is_null());
}

TEST(ShipWaveProblem, BadTableFieldsAreRefusedWithTheFieldNamed) {
  const std::pair<std::string, std::string> refused[] = {
      {"{\"table\": {\"headings_deg\": [0, 90]}}",
       "field 'coupling.table.headings_deg': the headings must run from 0 to 180 deg"},
      {"{\"table\": {\"speeds_m_s\": [3, -1]}}",
       "field 'coupling.table.speeds_m_s': the speeds must be >= 0"},
      {"{\"table\": {\"speeds_m_s\": []}}", "field 'coupling.table.speeds_m_s' must be a non-empty array"},
      {"{\"table\": {\"headings_deg\": \"0:180:30\"}}", "field 'coupling.table.headings_deg' must be"},
      {"{\"table\": {\"slow_state\": \"turning\"}}",
       "field 'coupling.table.slow_state' = \"turning\" must be"},
      {"{\"table\": {\"speed\": [1]}}", "coupling.table.speed"},
      {"{\"wave_problem\": {\"panels\": 2.5}}",
       "field 'coupling.wave_problem.panels' must be a whole number"},
      {"{\"wave_problem\": {\"fs_domain\": 0}}", "field 'coupling.wave_problem.fs_domain' must be > 0"},
      {"{\"wave_problem\": {\"steps_per_period\": -1}}", "field 'coupling.wave_problem.steps_per_period'"},
      {"{\"wave_problem\": {\"fs_beach\": -1}}", "field 'coupling.wave_problem.fs_beach' must be >= 0"},
      {"{\"drift_table\": \"t.csv\", \"table\": {\"speeds_m_s\": [1]}}",
       "field 'coupling.table' describes the drift table made on demand"},
      {"{\"drift_table\": \"t.csv\", \"wave_problem\": {\"panels\": 300}}",
       "field 'coupling.wave_problem' applies to --coupling direct and to the drift table made on demand"},
      {"{\"mode\": \"direct\", \"table\": {\"speeds_m_s\": [1]}}", "mode is \"direct\""},
  };
  for (const auto& [coupling, expected] : refused) {
    const std::filesystem::path file = couplingScenario("bad.json", coupling);
    const std::string message = messageOf([&] { loadScenario(file); });
    EXPECT_NE(message.find(file.string() + ": "), std::string::npos) << coupling << "\n" << message;
    EXPECT_NE(message.find(expected), std::string::npos) << coupling << "\n" << message;
  }
  // Direct coupling shares the wave problem.
  EXPECT_NO_THROW(loadScenario(couplingScenario("direct.json",
                                                "{\"mode\": \"direct\", \"wave_problem\": "
                                                "{\"panels\": 300}}")));
}

}  // namespace
}  // namespace helmwave::scenario
