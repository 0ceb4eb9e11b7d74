// Forward-speed consistency of the time-domain Rankine radiation solver (issue 5 acceptance point
// "Timman-Newman symmetry ... and the zero-speed limit of the forward-speed code equals the zero-speed
// code"), on the fore-aft symmetric Wigley hull (L 3 m, B 0.3 m, T 0.1875 m), heave-pitch coupling, reference
// point midship on the waterline, Fn 0.2, omega sqrt(L/g) = 3.5. Coarse meshes (300 hull panels, free surface
// at 8 panels per wavelength, domain 2 wavelengths, beach 1 wavelength) keep the suite short; each run is a
// forced oscillation (runRadiation) and the runs are shared between the tests.
//
// References and exact relations checked:
// - Fore-aft mirror symmetry (exact for the continuous problem and for this solver, whose hull mesh and
//   free-surface grid are mirror images under x -> -x): reversing U is the mirror image, so the even terms
//   (A33, A55, A15, B33, B55, B15) are unchanged and the odd ones (A35, A53, A13, B35, B53, B13) change sign.
//   This is what `speed < 0` must reproduce (upwind operator built from W = (-U, 0), m-terms U n3); checked
//   to 1e-6 of the diagonal terms (observed 4.4e-8: round-off and the fit).
// - Timman & Newman (1962), J. Ship Res. 6(2): A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U). With the mirror
//   relation this also means A35(U) = -A53(U) for the Wigley hull (strip theory: A35 = -U B33/omega^2 = -A53,
//   B35 = U A33 = -B53; Salvesen, Tuck & Faltinsen 1970). Checked for the double-body linearisation, for
//   which the theorem holds; the Neumann-Kelvin problem violates it by a waterline integral (last test).
// - U -> 0: the forward-speed code path (m-terms, hull d phi/dx, upwind W.grad) at U = 1e-6 m/s equals the
//   zero-speed path to 1e-4 (relative to the diagonal term of the forced mode, with L for rotations), and the
//   cross terms start linearly: A35(U)/U at Fn 0.001 equals the slope at U = 1e-6 m/s within 5%.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <utility>

#include "core/common/conventions.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kLength = 3.0;
constexpr int kHeave = 2;
constexpr int kPitch = 4;
const double kOmega = 3.5 * std::sqrt(kGravity / kLength);        // 6.33 rad/s
const double kFroudeSpeed = 0.2 * std::sqrt(kGravity * kLength);  // Fn 0.2: 1.085 m/s

const SeakeepingBody& wigley() {
  static const SeakeepingBody body = [] {
    mesh::HullMeshOptions meshOptions;
    meshOptions.targetPanels = 300;
    const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("wigley"), meshOptions);
    SeakeepingBody b;
    b.wetted = hull.wetted;
    b.length = kLength;
    return b;
  }();
  return body;
}

TimeDomainOptions coarseOptions(
    double speed, bool automaticStep,
    FreeSurfaceLinearisation linearisation = FreeSurfaceLinearisation::NeumannKelvin) {
  TimeDomainOptions options;
  options.linearisation = linearisation;
  options.rho = 1025.0;
  options.speed = speed;
  // Double precision: the slopes at U = 1e-6 come from cross terms about 1e-5 of A33, below the
  // single-precision solve's round-off (B35 slope 18.7 instead of 33 in single precision).
  options.solvePrecision = bem::SolvePrecision::Double;
  options.periods = 10;
  // Fixed 50 steps per period for the small-speed runs, so that U = 0 and U -> 0 use the same time step;
  // automatic (half the stability limit) at Fn 0.2.
  options.stepsPerPeriod = automaticStep ? 0 : 50;
  options.grid.panelsPerWavelength = 8.0;
  options.grid.domainWavelengths = 2.0;
  options.grid.beachWavelengths = 1.0;
  options.grid.beachStrength = kMovingBeachStrength;  // the moving frame's, at U = 0 too (one grid for all)
  // Rings translated along the rays (the grid before 22 Dec), on which the tolerances below were set. On the
  // default offset-ring grid the Timman-Newman residuals of this coarse case converge with the hull mesh:
  // |A35(U) - A53(-U)| 0.99 / 0.72 / 0.36 and |B35(U) - B53(-U)| 0.70 / 1.10 / 1.49 at 300 / 600 / 1200 hull
  // panels (ray rings: 0.44 / 0.35 / 0.21 and 2.24 / 0.90 / 0.94), against tolerances of about 0.75 and 4.3;
  // the 1200-panel runs take 70 s each, too long for this suite (docs/seakeeping.md, free-surface grid).
  options.grid.offsetRings = false;
  // The segment-length first ring at every speed, so that U = 0 and U -> 0 share one grid (the automatic
  // zero-speed start from the hull's top row would differ).
  options.firstSpacingFromHullRowAtZeroSpeed = false;
  return options;
}

/// Forced heave (0.01 m) or pitch (0.01 / 1.5 rad) at the given speed, cached per (mode, speed, step mode,
/// linearisation).
const RadiationResult& radiation(
    int mode, double speed, bool automaticStep = false,
    FreeSurfaceLinearisation linearisation = FreeSurfaceLinearisation::NeumannKelvin) {
  static std::map<std::tuple<int, double, bool, FreeSurfaceLinearisation>, RadiationResult> cache;
  const auto key = std::make_tuple(mode, speed, automaticStep, linearisation);
  auto found = cache.find(key);
  if (found == cache.end()) {
    const double amplitude = mode == kHeave ? 0.01 : 0.01 / 1.5;
    found = cache
                .emplace(key, runRadiation(wigley(), mode, kOmega, amplitude,
                                           coarseOptions(speed, automaticStep, linearisation)))
                .first;
  }
  return found->second;
}

/// Scale of coefficient i of a run forced in mode j: the diagonal term, times L when i is a rotation and j
/// a translation, divided by L in the opposite case.
double scale(const Vector6d& coefficients, int i, int j) {
  const double diagonal = std::abs(coefficients(j));
  const bool rotationI = i >= 3, rotationJ = j >= 3;
  return rotationI == rotationJ ? diagonal : (rotationI ? diagonal * kLength : diagonal / kLength);
}

}  // namespace

// Reversed speed = mirror image (see the file comment). A mishandled negative speed (|U| in the upwind
// operator, a sign lost in the m-terms or in -U rho int phi_x n dS) breaks the parity by O(1) of the cross
// terms, which are themselves O(1) here (A35 about -7 kg m against A55 15 kg m^2).
TEST(WigleyForwardSpeed, ReversedSpeedIsTheMirrorImage) {
  double worst = 0.0;
  for (const int mode : {kHeave, kPitch}) {
    const RadiationResult& ahead = radiation(mode, kFroudeSpeed, true);
    const RadiationResult& astern = radiation(mode, -kFroudeSpeed, true);
    EXPECT_TRUE(ahead.settled) << "mode " << mode;
    for (int i = 0; i < 6; ++i) {
      // Under x -> -x the generalized normals n1 and n5 change sign, n3 does not; sway, roll and yaw are
      // not excited (port-starboard symmetry) and are skipped.
      if (i == 1 || i == 3 || i == 5)
        continue;
      const bool flipsI = i == 0 || i == kPitch;
      const bool flipsJ = mode == kPitch;
      const double parity = flipsI == flipsJ ? 1.0 : -1.0;
      worst = std::max(
          {worst,
           std::abs(astern.addedMass(i) - parity * ahead.addedMass(i)) / scale(ahead.addedMass, i, mode),
           std::abs(astern.damping(i) - parity * ahead.damping(i)) / scale(ahead.damping, i, mode)});
      EXPECT_NEAR(astern.addedMass(i), parity * ahead.addedMass(i), 1e-6 * scale(ahead.addedMass, i, mode))
          << "A(" << i << "," << mode << ")";
      EXPECT_NEAR(astern.damping(i), parity * ahead.damping(i), 1e-6 * scale(ahead.damping, i, mode))
          << "B(" << i << "," << mode << ")";
    }
  }
  std::printf("mirror parity: largest relative deviation %.3g\n", worst);
  // The cross terms are really there at speed (zero at U = 0 by symmetry): |A35| and |B35| above 10% of
  // the strip-theory size U B33 / omega^2 and U A33, so the parity check is not trivially met by zeros.
  const RadiationResult& heave = radiation(kHeave, kFroudeSpeed, true);
  const RadiationResult& pitch = radiation(kPitch, kFroudeSpeed, true);
  EXPECT_GT(std::abs(pitch.addedMass(kHeave)),
            0.1 * kFroudeSpeed * heave.damping(kHeave) / (kOmega * kOmega));
  EXPECT_GT(std::abs(pitch.damping(kHeave)), 0.1 * kFroudeSpeed * heave.addedMass(kHeave));
}

// U -> 0 limit: every coefficient of the heave and the pitch runs at U = 1e-6 m/s equals the U = 0 run
// (same grid and time step) within 1e-4 of the diagonal term (measured: 2.3e-6 at most, A35).
TEST(WigleyForwardSpeed, ZeroSpeedLimitOfForwardSpeedPath) {
  double worst = 0.0;
  for (const int mode : {kHeave, kPitch}) {
    const RadiationResult& still = radiation(mode, 0.0);
    const RadiationResult& creeping = radiation(mode, 1e-6);
    for (int i = 0; i < 6; ++i) {
      worst = std::max(
          {worst, std::abs(creeping.addedMass(i) - still.addedMass(i)) / scale(still.addedMass, i, mode),
           std::abs(creeping.damping(i) - still.damping(i)) / scale(still.damping, i, mode)});
      EXPECT_NEAR(creeping.addedMass(i), still.addedMass(i), 1e-4 * scale(still.addedMass, i, mode))
          << "A(" << i << "," << mode << ")";
      EXPECT_NEAR(creeping.damping(i), still.damping(i), 1e-4 * scale(still.damping, i, mode))
          << "B(" << i << "," << mode << ")";
    }
  }
  std::printf("U = 1e-6 vs 0: largest relative deviation %.3g\n", worst);
}

// The cross terms start linearly in U: the slope (A35(U) - A35(0)) / U at Fn 0.001 (U = 5.4 mm/s) equals
// the slope at U = 1e-6 m/s within 5% of the slope scale max(|dA35/dU|, |dA53/dU|) (same for B). The
// slopes themselves change by 15-25% between U -> 0 and Fn 0.01 (measured), linearly in |U|: the first-order
// upwind difference adds a numerical diffusion proportional to |U| dx (A33 and B33 also change linearly in
// |U|, by 0.6% at Fn 0.01, where the exact even dependence would be O(U^2)). At Fn 0.001 the measured change
// is 1-3% (A35 -10.68 -> -10.50, B53 30.9 -> 30.1).
TEST(WigleyForwardSpeed, CrossTermsStartLinearlyInSpeed) {
  const double small = 1e-3 * std::sqrt(kGravity * kLength);
  const double tiny = 1e-6;
  const auto slope = [](const Vector6d& moving, const Vector6d& still, int i, double speed) {
    return (moving(i) - still(i)) / speed;
  };
  for (const bool damping : {false, true}) {
    const auto pick = [damping](const RadiationResult& r) -> const Vector6d& {
      return damping ? r.damping : r.addedMass;
    };
    const double a35Tiny = slope(pick(radiation(kPitch, tiny)), pick(radiation(kPitch, 0.0)), kHeave, tiny);
    const double a53Tiny = slope(pick(radiation(kHeave, tiny)), pick(radiation(kHeave, 0.0)), kPitch, tiny);
    const double a35Small =
        slope(pick(radiation(kPitch, small)), pick(radiation(kPitch, 0.0)), kHeave, small);
    const double a53Small =
        slope(pick(radiation(kHeave, small)), pick(radiation(kHeave, 0.0)), kPitch, small);
    const double slopeScale = std::max(std::abs(a35Tiny), std::abs(a53Tiny));
    std::printf("%s slopes: 35 %.4g (U 1e-6) %.4g (Fn 0.001); 53 %.4g / %.4g; scale %.4g\n",
                damping ? "B" : "A", a35Tiny, a35Small, a53Tiny, a53Small, slopeScale);
    EXPECT_GT(slopeScale, 1.0);  // kg m / (m/s) or kg m/s / (m/s): the cross terms do depend on U
    EXPECT_NEAR(a35Small, a35Tiny, 0.05 * slopeScale) << (damping ? "B35" : "A35");
    EXPECT_NEAR(a53Small, a53Tiny, 0.05 * slopeScale) << (damping ? "B53" : "A53");
  }
}

// Timman-Newman: A35(U) = A53(-U), B35(U) = B53(-U) at Fn 0.2, double-body linearisation, force in Tuck's
// m-term form (the defaults' ConvectiveForceForm).
//
// Why this combination: with the m-term form the force of mode j on mode i is, exactly (body condition
// d phi_i(-U)/dn = i omega n_i + m_i(-U), m linear in U), F_ij(U) = rho int_S phi_j(U) d phi_i(-U)/dn dS, so
// F_ij(U) - F_ji(-U) is Green's reciprocity integral on the hull, equal to minus its free-surface part. With
// the double-body conditions (d/dt + W.grad)^2 phi + (div W)(d/dt + W.grad) phi + g phi_z = 0 that part is a
// divergence of terms carrying W, and W is tangent to the hull at the waterline, so it vanishes (up to the
// beach): Timman & Newman (1962), J. Ship Res. 6(2). With the uniform stream (Neumann-Kelvin) W.n != 0 on the
// waterline and the relation picks up (rho/g) oint [2 i omega U phi_i(-U) phi_j(U) + U^2 (phi_j phi_i,x -
// phi_i phi_j,x)] n_x dl: Neumann-Kelvin does NOT satisfy Timman-Newman on a hull with n_x != 0 at the
// waterline, and this test does not ask it to (docs/seakeeping.md). Measured here (300 hull panels, 8
// free-surface panels per wave length, kg m and kg m/s):
//   double body, m-term form:         A35(U) -1.71, A53(-U) -1.27; B35(U) 22.9, B53(-U) 20.7  (600 panels:
//                                     -1.56 / -1.20; 21.1 / 20.2)
//   double body, pressure integral:   A35 -1.35 / -1.96; B35 13.1 / 21.7
//   Neumann-Kelvin, m-term form:      A35 -2.96 / -3.39; B35 21.1 / -2.3
//   Neumann-Kelvin, pressure integral: A35 -7.14 / +2.33; B35 33.3 / -12.0
//   double body before the sharp-edge fix of the m-terms (core/basic_flow): A35 -7.68 / -7.77, B35 4.2 / 5.3,
//   A55 78 kg m^2 against 16 (the m-terms were 100-1000 times too large on the end panels).
// Tolerance: 10% of the strip-theory size of the speed-induced cross terms, U B33 / omega^2 for A and U A33
// for B (Salvesen, Tuck & Faltinsen 1970: A35 = -U B33/omega^2, B35 = U A33 for a fore-aft symmetric hull),
// taken from the same runs: 0.77 kg m and 4.2 kg m/s. Only the double body with the m-term form passes both.
// The unreversed pair (A35(U) against A53(U) = -A53(-U) by the mirror relation) must differ by more than the
// tolerance, so the check is not met by cross terms that are merely small.
TEST(WigleyForwardSpeed, TimmanNewmanSymmetryDoubleBody) {
  const auto doubleBody = FreeSurfaceLinearisation::DoubleBody;
  const RadiationResult& pitchAhead = radiation(kPitch, kFroudeSpeed, true, doubleBody);
  const RadiationResult& heaveAstern = radiation(kHeave, -kFroudeSpeed, true, doubleBody);
  const RadiationResult& heaveAhead = radiation(kHeave, kFroudeSpeed, true, doubleBody);
  EXPECT_EQ(pitchAhead.discretisation.linearisation, "double-body");
  EXPECT_EQ(pitchAhead.discretisation.convectiveForce, "tuck-m-terms");
  const double a35 = pitchAhead.addedMass(kHeave), a53Reversed = heaveAstern.addedMass(kPitch);
  const double b35 = pitchAhead.damping(kHeave), b53Reversed = heaveAstern.damping(kPitch);
  const double addedTolerance = 0.1 * kFroudeSpeed * heaveAhead.damping(kHeave) / (kOmega * kOmega);
  const double dampingTolerance = 0.1 * kFroudeSpeed * heaveAhead.addedMass(kHeave);
  std::printf(
      "Timman-Newman (double body): A35(U) %.4g A53(-U) %.4g (tolerance %.3g); B35(U) %.4g B53(-U) %.4g "
      "(tolerance %.3g)\n",
      a35, a53Reversed, addedTolerance, b35, b53Reversed, dampingTolerance);
  EXPECT_NEAR(a35, a53Reversed, addedTolerance);
  EXPECT_NEAR(b35, b53Reversed, dampingTolerance);
  EXPECT_GT(std::abs(a35 - heaveAhead.addedMass(kPitch)), 2.0 * addedTolerance);
  EXPECT_GT(std::abs(b35 - heaveAhead.damping(kPitch)), 2.0 * dampingTolerance);
}

// The encounter-frequency free surface (FreeSurfaceLinearisation::EncounterFrequency): the zero-speed
// free-surface conditions at omega_e, the uniform stream's m-terms on the hull and Tuck's force form. Then
// the speed enters only through the body condition and the force, and the radiation coefficients at speed
// follow exactly from the zero-speed ones at the same frequency (Salvesen, Tuck & Faltinsen 1970, eqs. 20-27
// without transom terms; Ogilvie & Tuck 1969): phi_5 = phi_5(0) + U phi_3(0) / (i omega) gives
//   A33 = A33(0), B33 = B33(0),  A35 = A35(0) - U B33(0) / omega^2,  B35 = B35(0) + U A33(0),
//   A53 = A53(0) + U B33(0) / omega^2,  B53 = B53(0) - U A33(0),
//   A55 = A55(0) + U^2 A33(0) / omega^2,  B55 = B55(0) + U^2 B33(0) / omega^2.
// Same grid (the rest values: this free surface has no Kelvin waves) and the same 50 steps per period in the
// runs at U = 0 and at Fn 0.2, so the relations hold up to the start-up transient (the ramp multiplies the
// displacement in the m-term and the velocity in the i omega term; measured within 0.1 %). Tolerance: 2 % of
// the size of each relation's speed term; flipping the sign of the speed term (a sign lost in the m-terms or
// the force) misses it by 200 %, and a convected free surface (the Neumann-Kelvin run) by more than the
// tolerance.
TEST(WigleyForwardSpeed, EncounterFrequencyFreeSurfaceGivesTheStripTheorySpeedRelations) {
  const auto encounter = FreeSurfaceLinearisation::EncounterFrequency;
  const RadiationResult& heave0 = radiation(kHeave, 0.0, false, encounter);
  const RadiationResult& pitch0 = radiation(kPitch, 0.0, false, encounter);
  const RadiationResult& heave = radiation(kHeave, kFroudeSpeed, false, encounter);
  const RadiationResult& pitch = radiation(kPitch, kFroudeSpeed, false, encounter);
  EXPECT_EQ(pitch.discretisation.linearisation, "encounter-frequency");
  EXPECT_EQ(pitch.discretisation.convectiveForce, "tuck-m-terms");
  const double u = kFroudeSpeed, w2 = kOmega * kOmega;
  const double a33 = heave0.addedMass(kHeave), b33 = heave0.damping(kHeave);
  struct Relation {
    const char* name;
    double atSpeed, atRest, speedTerm;
  };
  const Relation relations[] = {
      {"A33", heave.addedMass(kHeave), a33, 0.0},
      {"B33", heave.damping(kHeave), b33, 0.0},
      {"A35", pitch.addedMass(kHeave), pitch0.addedMass(kHeave), -u * b33 / w2},
      {"B35", pitch.damping(kHeave), pitch0.damping(kHeave), u * a33},
      {"A53", heave.addedMass(kPitch), heave0.addedMass(kPitch), u * b33 / w2},
      {"B53", heave.damping(kPitch), heave0.damping(kPitch), -u * a33},
      {"A55", pitch.addedMass(kPitch), pitch0.addedMass(kPitch), u * u * a33 / w2},
      {"B55", pitch.damping(kPitch), pitch0.damping(kPitch), u * u * b33 / w2},
  };
  for (const Relation& relation : relations) {
    // The diagonal heave terms have no speed term: 2 % of the heave coefficient itself.
    const double size = relation.speedTerm != 0.0 ? std::abs(relation.speedTerm) : std::abs(relation.atRest);
    std::printf("encounter frequency: %s(U) %.5g, %s(0) %.5g, speed term %.5g\n", relation.name,
                relation.atSpeed, relation.name, relation.atRest, relation.speedTerm);
    EXPECT_NEAR(relation.atSpeed, relation.atRest + relation.speedTerm, 0.02 * size) << relation.name;
  }
  // The Neumann-Kelvin run (convected free surface, the same m-terms) does not give them.
  const RadiationResult& pitchNeumannKelvin = radiation(kPitch, kFroudeSpeed, false);
  EXPECT_GT(std::abs(pitchNeumannKelvin.damping(kHeave) - (pitch0.damping(kHeave) + u * a33)),
            0.1 * std::abs(u * a33));
}
