// Time-domain Rankine panel radiation: the floating hemisphere in forced heave and surge at zero speed
// against Hulme (1982) (resources/reference/hulme1982_hemisphere.csv), plus the stability check and the
// zero-speed limit of the forward-speed code path. Coarse meshes (324-400 hull, ~1600-2600 free-surface
// panels) keep this under a minute; the fine sweep is scripts/validate-seakeeping, which runs the disabled
// HemisphereRadiationSweep test below (docs/seakeeping-hemisphere.md).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "tests/seakeeping/hemisphere_support.hpp"
#include "tests/seakeeping/wigley_support.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kRho = 1000.0;
constexpr double kRadius = 1.0;

/// The unit hemisphere; graded: wet rows clustered toward the waterline (hemisphere:grading=1).
SeakeepingBody hemisphere(int panels, bool graded) {
  return helmwave::testing::unitHemisphere(panels, graded);
}

/// Hulme's (added mass, damping) at K a from the reference file; throws when absent.
std::pair<double, double> hulme(const std::string& mode, double ka) {
  for (const auto& row : helmwave::testing::hulmeRows(mode)) {
    if (std::abs(row[0] - ka) < 1e-9)
      return {row[1], row[2]};
  }
  throw std::runtime_error("no Hulme value for " + mode);
}

struct Coefficients {
  double addedMass;
  double damping;
  RadiationResult result;
};

/// How the hull and free-surface panels meet at the waterline.
enum class Junction {
  /// Hull rows graded toward the waterline and the free-surface grid started with a ring as tall as the
  /// hull's
  /// waterline panels (the method of docs/seakeeping-hemisphere.md).
  Graded,
  /// Graded hull rows, first free-surface ring as wide as a waterline segment (the forward-speed default,
  /// about 7-8 times the graded size here).
  Segment,
  /// Uniform hull rows and the segment-wide first ring: the earlier method (and the uniform hull the
  /// forward-speed tests below were written for).
  Uniform
};

Coefficients radiate(int mode, double ka, TimeDomainOptions options, int panels = 324,
                     Junction junction = Junction::Graded) {
  // Runs shared by several tests are computed once (zero-speed runs only: the cache key has no speed).
  static std::map<std::tuple<int, double, int, int, int, int>, Coefficients> cache;
  const auto key =
      std::make_tuple(mode, ka, panels, static_cast<int>(junction), options.periods, options.stepsPerPeriod);
  const bool cacheable = options.speed == 0.0 &&
                         options.grid.panelsPerWavelength == FreeSurfaceGridOptions{}.panelsPerWavelength;
  if (cacheable && cache.count(key) != 0)
    return cache.at(key);
  const SeakeepingBody body = hemisphere(panels, junction != Junction::Uniform);
  if (junction == Junction::Graded && options.grid.firstSpacing == 0.0)
    options.grid.firstSpacing = waterlinePanelHeight(body.wetted.mesh);
  if (junction != Junction::Graded)
    options.firstSpacingFromHullRowAtZeroSpeed = false;  // the segment-wide first ring
  const double omega = std::sqrt(ka * kGravity / kRadius);
  const RadiationResult result = runRadiation(body, mode, omega, 0.01, options);
  const double displacedMass = kRho * 2.0 / 3.0 * kPi * std::pow(kRadius, 3);
  const Coefficients coefficients{result.addedMass(mode) / displacedMass,
                                  result.damping(mode) / (displacedMass * omega), result};
  if (cacheable)
    cache.emplace(key, coefficients);
  return coefficients;
}

TimeDomainOptions coarseOptions() {
  TimeDomainOptions options;
  options.rho = kRho;
  options.periods = 11;
  options.stepsPerPeriod = 0;  // automatic (0.9 of the stability limit), as the CLI
  return options;
}

}  // namespace

// Heave at K a = 1 (324 hull panels, 14 periods) and 3 (400 hull panels, 20 periods: the start-up wave
// reflected by the beach passes the hull around period 6): Hulme a33 = 0.4284 / 0.4111, b33 = 0.2484 /
// 0.0452. Hull graded toward the waterline, free-surface grid started at the waterline panel height: a33
// +2.7 / +4.0 %, b33 +2.5 / +4.5 % when this test was written; tolerance 6 %. The earlier method (uniform
// hull rows, first ring as wide as a waterline segment) gives b33 +14.8 % at K a = 3 on the same 400 panels
// and fails; so do a wrong sign, factor or missing term (beach reflection, wrong phi_z jump, unsettled fit).
// The cause is the junction: on the same graded hull a segment-wide first ring alone raises b33 at K a = 3 by
// 5.8 % (required: more than 3 %; docs/seakeeping-hemisphere.md).
TEST(HemisphereRadiation, HeaveAgainstHulme) {
  for (const double ka : {1.0, 3.0}) {
    TimeDomainOptions options = coarseOptions();
    const bool shortWave = ka > 2.0;
    options.periods = shortWave ? 20 : 14;  // 11 periods leave the graded runs just short of "settled"
    options.periodLimit = 40;               // extended until the damping part settles too, as the CLI does
    const int panels = shortWave ? 400 : 324;
    const Coefficients c = radiate(2, ka, options, panels);
    const auto [a, b] = hulme("heave", ka);
    EXPECT_NEAR(c.addedMass / a, 1.0, 0.06) << "K a = " << ka << ": a33 " << c.addedMass << " vs Hulme " << a;
    EXPECT_NEAR(c.damping / b, 1.0, 0.06) << "K a = " << ka << ": b33 " << c.damping << " vs Hulme " << b;
    EXPECT_TRUE(c.result.settled) << "K a = " << ka;
    EXPECT_GE(c.result.periodsUsed, 3);
    // Heave does not couple into surge/pitch on an axisymmetric body.
    EXPECT_LT(std::abs(c.result.addedMass(0)), 1e-3 * std::abs(c.result.addedMass(2)));
    if (shortWave) {
      const Coefficients segment = radiate(2, ka, options, panels, Junction::Segment);
      EXPECT_GT(segment.damping / c.damping, 1.03)
          << "graded " << c.damping << ", segment-wide first ring " << segment.damping;
    }
  }
}

// Surge at K a = 0.5 and 1 (324 hull panels, 14 periods): Hulme a11 = 0.6439 / 0.5740, b11 = 0.0987 / 0.3535.
// Graded junction: a11 +2.5 / +2.6 %, b11 +1.0 / +3.1 % when this test was written; tolerance 5 %. The
// earlier method gives b11 -6.5 / -7.2 % and fails.
TEST(HemisphereRadiation, SurgeAgainstHulme) {
  for (const double ka : {0.5, 1.0}) {
    TimeDomainOptions options = coarseOptions();
    options.periods = 14;
    const Coefficients c = radiate(0, ka, options);
    const auto [a, b] = hulme("surge", ka);
    EXPECT_NEAR(c.addedMass / a, 1.0, 0.05) << "K a = " << ka << ": a11 " << c.addedMass << " vs Hulme " << a;
    EXPECT_NEAR(c.damping / b, 1.0, 0.05) << "K a = " << ka << ": b11 " << c.damping << " vs Hulme " << b;
    // Surge couples into pitch about the waterline origin, not into heave.
    EXPECT_LT(std::abs(c.result.addedMass(2)), 1e-3 * std::abs(c.result.addedMass(0)));
  }
}

// A time step above the emplicit-Euler limit 2 / sqrt(g lambda_max) is refused at start with a clear message.
TEST(HemisphereRadiation, UnstableTimeStepIsRefused) {
  TimeDomainOptions options = coarseOptions();
  options.stepsPerPeriod = 4;
  try {
    radiate(2, 3.0, options, 100, Junction::Uniform);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("stability limit"), std::string::npos) << error.what();
  }
}

// The explicit beach term -2 nu zeta: a 2.5-wave-length beach (nu_max about 6 omega) at 40 steps per period
// (nu_max dt 0.93) diverged without naming the beach; it is now refused with a message naming it, and the
// automatic step keeps nu_max dt <= 0.5 and runs (positive damping, finite).
TEST(HemisphereRadiation, TooStrongBeachIsRefusedAndTheAutomaticStepCopes) {
  TimeDomainOptions options = coarseOptions();
  options.grid.domainWavelengths = 5.0;
  options.grid.beachWavelengths = 2.5;
  options.grid.beachStrength =
      1.0;  // the strength of the moving frame (0.2, the rest default, is not too strong)
  options.stepsPerPeriod = 40;
  try {
    radiate(2, 3.0, options, 100, Junction::Uniform);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("damping beach is too strong"), std::string::npos)
        << error.what();
  }
  options.stepsPerPeriod = 0;
  const auto automatic = radiate(2, 3.0, options, 100, Junction::Uniform);
  EXPECT_GT(automatic.damping, 0.0);
  EXPECT_TRUE(std::isfinite(automatic.addedMass));
}

// A beach of 1 wave length at rest with the automatic strength (0.675 there, 0.2 on 1.5 wave lengths) gives
// the Wigley III's sway and heave added mass and damping of a 1.5-wave-length beach: measured within 0.3 %,
// the beach-position ripple there is +-1.2 % (docs/radiation-curves.md, "A short beach at rest"). At the old
// fixed 0.2 the outer edge reflected: B22 +13 %, A33 -21 %.
TEST(WigleyRadiation, ShortBeachAtRestAbsorbsWithTheAutomaticStrength) {
  constexpr double rho = 1000.0;
  const SeakeepingBody body = helmwave::testing::coarseWigleyIII(200, rho);
  const double omega = std::sqrt(2.0 * kPi * kGravity / body.length);  // lambda / L = 1
  TimeDomainOptions shortBeach;
  shortBeach.rho = rho;
  shortBeach.stepsPerPeriod = 0;
  shortBeach.grid.panelsPerWavelength = 6.0;
  shortBeach.grid.domainWavelengths = 1.75;
  shortBeach.grid.beachWavelengths = 1.0;
  TimeDomainOptions longBeach = shortBeach;
  longBeach.grid.domainWavelengths = 2.25;
  longBeach.grid.beachWavelengths = kRestBeachWavelengths;
  for (const int mode : {1, 2}) {
    const RadiationResult reference = runRadiation(body, mode, omega, 0.03, longBeach);
    const RadiationResult result = runRadiation(body, mode, omega, 0.03, shortBeach);
    EXPECT_NEAR(result.discretisation.beachStrength, 0.675, 1e-12);
    EXPECT_NEAR(reference.discretisation.beachStrength, kRestBeachStrength, 1e-12);
    EXPECT_TRUE(result.settled) << "mode " << mode;
    EXPECT_NEAR(result.damping(mode) / reference.damping(mode), 1.0, 0.04) << "mode " << mode;
    EXPECT_NEAR(result.addedMass(mode) / reference.addedMass(mode), 1.0, 0.04) << "mode " << mode;
  }
}

// The forward-speed code path (m-terms, hull d phi/dx, upwind convective operator) at U -> 0 equals the
// zero-speed result (relative 1e-4 at U = 1e-6 m/s).
TEST(HemisphereRadiation, ZeroSpeedLimitOfForwardSpeedPath) {
  TimeDomainOptions options = coarseOptions();
  options.periods = 7;
  options.stepsPerPeriod = 50;  // fixed, so that the runs compared share one time step
  // Given, so that the runs compared share one grid (the automatic values differ at rest and at speed).
  options.grid.panelsPerWavelength = 8;
  options.grid.domainWavelengths = kRestDomainWavelengths;
  options.grid.beachWavelengths = kRestBeachWavelengths;
  options.grid.beachStrength = kRestBeachStrength;
  const Coefficients still = radiate(2, 1.0, options, 100, Junction::Uniform);
  options.speed = 1e-6;
  const Coefficients moving = radiate(2, 1.0, options, 100, Junction::Uniform);
  EXPECT_NEAR(moving.addedMass / still.addedMass, 1.0, 1e-4);
  EXPECT_NEAR(moving.damping / still.damping, 1.0, 1e-4);
}

// The double-body linearisation (basic flow of core/basic_flow in the convective terms, Phi_zz, its m-terms)
// has the same zero-speed limit: at U = 1e-6 m/s it equals the zero-speed result (relative 1e-4), and the run
// records its linearisation. At 0.2 m/s (Fn 0.06 on the diameter) it differs from Neumann-Kelvin (the switch
// is not a no-op): the hemisphere's double-body flow is the sphere's, whose m-terms and Phi_zz are O(U / a);
// by fore-aft symmetry the heave damping changes as U^2 (4.4e-4 relative at 0.05 m/s; more than 1e-3 is
// required at 0.2 m/s).
TEST(HemisphereRadiation, DoubleBodyZeroSpeedLimitAndSwitch) {
  TimeDomainOptions options = coarseOptions();
  options.periods = 7;
  options.stepsPerPeriod = 50;  // fixed, so that the runs compared share one time step
  // Given, so that the runs compared share one grid (the automatic values differ at rest and at speed).
  options.grid.panelsPerWavelength = 8;
  options.grid.domainWavelengths = kRestDomainWavelengths;
  options.grid.beachWavelengths = kRestBeachWavelengths;
  options.grid.beachStrength = kRestBeachStrength;
  const Coefficients still = radiate(2, 1.0, options, 100, Junction::Uniform);
  options.linearisation = FreeSurfaceLinearisation::DoubleBody;
  options.speed = 1e-6;
  const Coefficients moving = radiate(2, 1.0, options, 100, Junction::Uniform);
  EXPECT_NEAR(moving.addedMass / still.addedMass, 1.0, 1e-4);
  EXPECT_NEAR(moving.damping / still.damping, 1.0, 1e-4);
  EXPECT_EQ(moving.result.discretisation.linearisation, "double-body");
  options.speed = 0.2;
  const Coefficients doubleBody = radiate(2, 1.0, options, 100, Junction::Uniform);
  options.linearisation = FreeSurfaceLinearisation::NeumannKelvin;
  const Coefficients neumannKelvin = radiate(2, 1.0, options, 100, Junction::Uniform);
  EXPECT_EQ(neumannKelvin.result.discretisation.linearisation, "neumann-kelvin");
  EXPECT_GT(std::abs(doubleBody.damping / neumannKelvin.damping - 1.0), 1e-3)
      << "double body " << doubleBody.damping << ", Neumann-Kelvin " << neumannKelvin.damping;
}

// The fine sweep of scripts/validate-seakeeping (not run by ctest: DISABLED_). Environment: HELMWAVE_SK_CASES
// (e.g. "heave:0.2,heave:3,surge:1"), HELMWAVE_SK_PANELS (hull panels, default 576), HELMWAVE_SK_PERIODS
// (default 20), HELMWAVE_SK_JUNCTION ("graded", "segment" or "uniform": see Junction),
// HELMWAVE_SK_BEACH_STRENGTH (alpha of the beach, default 1), HELMWAVE_SK_DOMAIN and HELMWAVE_SK_BEACH (wave
// lengths, default automatic). Prints one "HULME_SWEEP {json}" line per case; the script compares them with
// Hulme and writes the table.
TEST(HemisphereRadiationSweep, DISABLED_HulmeTable) {
  const auto environment = [](const char* name, const std::string& fallback) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : fallback;
  };
  const int panels = std::stoi(environment("HELMWAVE_SK_PANELS", "576"));
  const std::string junctionName = environment("HELMWAVE_SK_JUNCTION", "graded");
  ASSERT_TRUE(junctionName == "graded" || junctionName == "segment" || junctionName == "uniform")
      << junctionName;
  const Junction junction = junctionName == "graded"    ? Junction::Graded
                            : junctionName == "segment" ? Junction::Segment
                                                        : Junction::Uniform;
  TimeDomainOptions options = coarseOptions();
  options.periods = std::stoi(environment("HELMWAVE_SK_PERIODS", "20"));
  options.grid.beachStrength = std::stod(environment("HELMWAVE_SK_BEACH_STRENGTH", "1"));
  options.grid.domainWavelengths = std::stod(environment("HELMWAVE_SK_DOMAIN", "0"));
  options.grid.beachWavelengths = std::stod(environment("HELMWAVE_SK_BEACH", "0"));
  std::stringstream cases(environment("HELMWAVE_SK_CASES", "heave:1"));
  std::string item;
  while (std::getline(cases, item, ',')) {
    const std::size_t colon = item.find(':');
    ASSERT_NE(colon, std::string::npos) << "HELMWAVE_SK_CASES item '" << item << "' is not mode:Ka";
    const std::string mode = item.substr(0, colon);
    ASSERT_TRUE(mode == "heave" || mode == "surge") << item;
    const double ka = std::stod(item.substr(colon + 1));
    const auto start = std::chrono::steady_clock::now();
    const Coefficients c = radiate(mode == "heave" ? 2 : 0, ka, options, panels, junction);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "HULME_SWEEP {\"mode\": \"%s\", \"Ka\": %.6g, \"a\": %.6f, \"b\": %.6f, \"hull_panels\": %ld, "
        "\"fs_panels\": %ld, \"periods_used\": %d, \"settled\": %s, \"seconds\": %.1f}\n",
        mode.c_str(), ka, c.addedMass, c.damping, static_cast<long>(c.result.discretisation.hullPanels),
        static_cast<long>(c.result.discretisation.freeSurfacePanels), c.result.periodsUsed,
        c.result.settled ? "true" : "false", seconds);
    std::fflush(stdout);
  }
}
