// Freely floating hemisphere at zero speed, all six modes free (surge, heave and pitch respond in head seas):
// the near-field mean drift force (Pinkster: waterline, velocity squared, motion and rotation terms) against
// the far-field momentum flux of the same solution. The two share only the first-order solution, so their
// agreement checks the motion and rotation terms, which vanish for the fixed cylinder.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "tests/seakeeping/hemisphere_support.hpp"

using namespace helmwave;

namespace {

constexpr double kRho = 1025.0;

struct HemisphereDrift {
  double nearField = 0.0;
  double farField = 0.0;
  drift::NearFieldTerms terms;
  double heaveRao = 0.0;
};

HemisphereDrift floatingHemisphere(double ka, const std::array<bool, 6>& freeModes, bool graded = false,
                                   int panels = 600, int stepsPerPeriod = 0, int periods = 20,
                                   double rampPeriods = 0.0, const char* spec = nullptr,
                                   bool hullRow = false) {
  seakeeping::SeakeepingBody body = spec != nullptr ? helmwave::testing::unitHemisphereFromSpec(panels, spec)
                                                    : helmwave::testing::unitHemisphere(panels, graded);
  const double mass = kRho * seakeeping::computeHydrostatics(body.wetted.mesh).volume;
  body.reference = Eigen::Vector3d(0.0, 0.0, -0.2);
  body.mass = seakeeping::rigidBodyMass(mass, Eigen::Vector3d(0.5, 0.5, 0.5));
  body.restoring = seakeeping::hydrostaticRestoring(body.wetted.mesh, kRho, body.reference, body.reference);
  seakeeping::TimeDomainOptions options;
  options.rho = kRho;
  options.periods = periods;
  if (rampPeriods > 0.0)
    options.rampPeriods = rampPeriods;
  options.stepsPerPeriod = stepsPerPeriod;  // 0: automatic, as the CLI
  options.firstSpacingFromHullRow = graded || hullRow;
  waves::RegularWaveParameters wave;
  wave.amplitude = 0.02;
  wave.omega = std::sqrt(ka * kGravity);
  wave.heading = kPi;
  seakeeping::MotionModes modes;
  modes.free = freeModes;
  const seakeeping::WaveResult result = seakeeping::runWave(body, wave, modes, options);
  drift::MeanDriftOptions driftOptions;
  driftOptions.rho = kRho;
  const drift::MeanDriftLoads loads = drift::computeMeanDrift(body, result, wave, driftOptions);
  HemisphereDrift drift;
  const double scale = kRho * kGravity * wave.amplitude * wave.amplitude;
  drift.nearField = loads.nearField.total()(0) / scale;
  drift.farField = loads.farField ? loads.farField->forceX / scale : std::nan("");
  drift.terms = loads.nearField;
  drift.heaveRao = std::abs(result.rao[2]);
  std::printf(
      "K a %.2f: heave RAO %.3f, near %.4f far %.4f (wl %.4f v2 %.4f motion %.4f rotation %.4f), %d steps "
      "per period, %s (%d periods fitted)\n",
      ka, drift.heaveRao, drift.nearField, drift.farField, loads.nearField.waterline(0) / scale,
      loads.nearField.velocitySquared(0) / scale, loads.nearField.motion(0) / scale,
      loads.nearField.rotation(0) / scale, result.discretisation.steps / options.periods,
      result.settled ? "settled" : "not settled", result.periodsUsed);
  return drift;
}

}  // namespace

// Head seas travelling towards -x: the drift pushes the body towards -x. Surge and heave free at K a = 1
// (near the heave resonance, RAO 1.85), the uniform 600-panel mesh and the automatic 40 steps per period:
// near and far field within 8 % (measured 5.2 %; 1.8 % at 5400 panels), with the motion term a large part of
// the near field. Before the body velocity was taken at the step's instant (docs/drift.md, "The body
// velocity at the step's instant") they differed by 12 % here. 1 s.
TEST(HemisphereDrift, SurgeHeaveNearFieldMatchesFarFieldAtKaOne) {
  const HemisphereDrift drift = floatingHemisphere(1.0, {{true, false, true, false, false, false}});
  EXPECT_LT(drift.nearField, 0.0);
  EXPECT_NEAR(drift.nearField / drift.farField, 1.0, 0.08);
  EXPECT_GT(std::abs(drift.terms.motion(0)), 0.3 * std::abs(drift.terms.total()(0)));
}

// The same case at the automatic 40 and at 160 steps per period: the near field within 4 % (measured 2.5 %;
// the step's error is second order), the far field within 5 % (3.6 %; its error is the resonant heave's).
// With the staggered symplectic-Euler velocity in the free surface's kinematic forcing and in the harmonics
// of the source strengths, the body's radiation lagged the fluid by omega dt / 2, a first-order error: 10 %
// between 40 and 160 steps. 3 s.
TEST(HemisphereDrift, SurgeHeaveNearFieldConvergesWithTheTimeStep) {
  const std::array<bool, 6> surgeHeave{{true, false, true, false, false, false}};
  const HemisphereDrift automatic = floatingHemisphere(1.0, surgeHeave);
  const HemisphereDrift fine = floatingHemisphere(1.0, surgeHeave, false, 600, 160);
  EXPECT_NEAR(automatic.nearField / fine.nearField, 1.0, 0.04);
  EXPECT_NEAR(automatic.farField / fine.farField, 1.0, 0.05);
}

// Surge, heave and pitch free at K a = 1 on 2400 panels, 100 steps per period: near and far field within 3 %
// (measured 1.4 %, 0.5 % at 5400 panels; before the velocity fix 6.2 %). The waterline (-5.4) and rotation
// (+3.3) terms nearly cancel here, so this checks the rotational displacement and the rotation of the
// first-order force as well. 9 s.
TEST(HemisphereDrift, PitchFreeNearFieldMatchesFarFieldAtKaOne) {
  const HemisphereDrift drift =
      floatingHemisphere(1.0, {{true, false, true, false, true, false}}, false, 2400, 100);
  EXPECT_LT(drift.nearField, 0.0);
  EXPECT_NEAR(drift.nearField / drift.farField, 1.0, 0.03);
  EXPECT_GT(std::abs(drift.terms.rotation(0)), std::abs(drift.terms.total()(0)));
}

// Surge, heave and pitch free on the 600-panel mesh graded toward the waterline (grading=1 with the first
// free-surface spacing from the hull's top row), automatic steps: near and far field within 5 % at K a
// 1, 1.25, 1.5 and 2 (measured 0.9, 3.6, 1.7 and 0.7 %; 5.0 % at K a 0.75, docs/drift.md). The uniform
// 600-panel mesh gives 5-10 % there; before the velocity fix the graded one gave 10.9 % at K a 1. About 8 s.
TEST(HemisphereDrift, PitchFreeGradedMeshMatchesFarFieldOverKaRange) {
  for (const double ka : {1.0, 1.25, 1.5, 2.0}) {
    const HemisphereDrift drift =
        floatingHemisphere(ka, {{true, false, true, false, true, false}}, true, 600, 0);
    EXPECT_LT(drift.nearField, 0.0) << ka;
    EXPECT_NEAR(drift.nearField / drift.farField, 1.0, 0.05) << ka;
  }
}

// Surge, heave and pitch free on the built-in hemisphere at its defaults (hemisphere:r=1: grading 0.75,
// 1200 panels; the zero-speed free-surface start from the hull's top row), automatic steps: the issue's
// acceptance, near and far field within 5 % over K a 0.75-2 (measured 4.6, 0.1, 4.4, 3.1 and 1.4 % at K a
// 0.75, 1, 1.25, 1.5 and 2; at K a 0.5 both are 0.001 of the peak and the ratio means nothing). The
// uniform 600-panel mesh of the earlier default gave 5-21 %. About 50 s.
TEST(HemisphereDrift, PitchFreeDefaultMeshMatchesFarFieldOverKaRange) {
  for (const double ka : {0.75, 1.0, 1.25, 1.5, 2.0}) {
    const HemisphereDrift drift =
        floatingHemisphere(ka, {{true, false, true, false, true, false}}, false,
                           mesh::kHemisphereDefaultPanels, 0, 20, 0.0, "hemisphere:r=1");
    EXPECT_LT(drift.nearField, 0.0) << ka;
    EXPECT_NEAR(drift.nearField / drift.farField, 1.0, 0.05) << ka;
  }
}

// Diagnostic sweep (not in CI): HW_KA (one K a), HW_MODES (six 0/1 flags, surge..yaw), HW_GRADED,
// HW_PANELS, HW_STEPS (steps per period, default automatic), HW_PERIODS (default 20), HW_RAMP (ramp periods,
// default that of TimeDomainOptions), HW_SPEC (a hemisphere spec such as hemisphere:r=1,grading=0.75, instead
// of HW_GRADED) and HW_HULL_ROW (the first free-surface spacing from the hull's top row) select the case;
// docs/drift.md lists what it gave.
TEST(HemisphereDrift, DISABLED_Sweep) {
  const char* list = std::getenv("HW_KA");
  std::array<bool, 6> modes{{true, false, true, false, true, false}};
  if (const char* selection = std::getenv("HW_MODES"))
    for (std::size_t j = 0; j < 6 && selection[j] != '\0'; ++j)
      modes[j] = selection[j] == '1';
  const int panels = std::getenv("HW_PANELS") ? std::atoi(std::getenv("HW_PANELS")) : 600;
  for (const double ka : list ? std::vector<double>{std::atof(list)} : std::vector<double>{0.5, 1.0, 2.0})
    floatingHemisphere(ka, modes, std::getenv("HW_GRADED") != nullptr, panels,
                       std::getenv("HW_STEPS") ? std::atoi(std::getenv("HW_STEPS")) : 0,
                       std::getenv("HW_PERIODS") ? std::atoi(std::getenv("HW_PERIODS")) : 20,
                       std::getenv("HW_RAMP") ? std::atof(std::getenv("HW_RAMP")) : 0.0,
                       std::getenv("HW_SPEC"), std::getenv("HW_HULL_ROW") != nullptr);
}
