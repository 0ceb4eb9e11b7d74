#include "core/scenario/ship_wave_problem.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/seakeeping/rigid_body.hpp"

namespace helmwave::scenario {

seakeeping::MotionModes shipWaveProblemModes() {
  seakeeping::MotionModes modes;
  for (const char* name : {"heave", "roll", "pitch"})
    modes.free[static_cast<std::size_t>(seakeeping::modeIndex(name))] = true;
  return modes;
}

double floatingDraft(const io::LoadedHull& hull) {
  return hull.draft > 0.0 ? hull.draft : -hull.wetted.mesh.bounds().first.z();
}

seakeeping::SeakeepingBody floatingHullBody(const io::LoadedHull& hull, const std::optional<double>& kg,
                                            const Eigen::Vector3d& radiiOfGyration, double rho,
                                            double rollDampingFraction) {
  if (!(rollDampingFraction >= 0.0 && rollDampingFraction < 1.0))
    throw InputError("--roll-damping must be a fraction of critical in [0, 1)");
  const double draft = floatingDraft(hull);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = hull.length > 0.0 ? hull.length : 1.0;
  body.reference = seakeeping::floatingCentreOfGravity(hull.wetted.mesh, kg.value_or(draft), draft);
  const double mass = rho * seakeeping::computeHydrostatics(hull.wetted.mesh).volume;
  body.mass = seakeeping::rigidBodyMass(mass, radiiOfGyration);
  body.restoring = seakeeping::hydrostaticRestoring(hull.wetted.mesh, rho, body.reference, body.reference);
  body.rollDampingFraction = rollDampingFraction;
  return body;
}

ShipWaveBody shipWaveProblemBody(const maneuvering::MmgShip& ship, const std::optional<int>& panels,
                                 const std::string& use) {
  if (!ship.seakeeping) {
    throw InputError(use + ": ship '" + ship.name +
                     "' has no \"seakeeping\" section (hull and mass distribution) in its ship file; give a "
                     "drift table: --coupling table --drift-table FILE or coupling.drift_table (format: "
                     "docs/coupling.md)");
  }
  const maneuvering::SeakeepingLink& link = *ship.seakeeping;
  io::HullLoadOptions load;
  load.targetPanels = panels;
  ShipWaveBody result;
  result.hull = io::loadHull(link.hull, load);
  result.body = floatingHullBody(result.hull, link.kg,
                                 Eigen::Vector3d(link.rollRadius, link.pitchRadius, link.yawRadius),
                                 ship.density, kShipWaveProblemRollDamping);
  return result;
}

seakeeping::TimeDomainOptions waveProblemNumerics(const WaveProblemFields& fields, double rho) {
  seakeeping::TimeDomainOptions numerics;
  numerics.stepsPerPeriod = fields.stepsPerPeriod.value_or(0);
  numerics.grid.panelsPerWavelength =
      fields.fsPanelsPerWavelength.value_or(numerics.grid.panelsPerWavelength);
  numerics.grid.domainWavelengths = fields.fsDomain.value_or(numerics.grid.domainWavelengths);
  numerics.grid.beachWavelengths = fields.fsBeach.value_or(numerics.grid.beachWavelengths);
  numerics.rho = rho;
  return numerics;
}

coupling::DirectCouplingOptions shipDirectCouplingOptions(const WaveProblemFields& fields, double rho,
                                                          const std::optional<double>& warmUpPeriods,
                                                          bool straightCourseWaveProblem) {
  coupling::DirectCouplingOptions options;
  options.numerics = waveProblemNumerics(fields, rho);
  if (warmUpPeriods)
    options.warmUpPeriods = *warmUpPeriods;
  options.straightCourseWaveProblem = straightCourseWaveProblem;
  options.modes = shipWaveProblemModes();
  return options;
}

void requireOnDemandSpeeds(const std::vector<double>& speeds, const std::string& where) {
  for (const double speed : speeds)
    if (!(speed >= 0.0) || !std::isfinite(speed))
      throw InputError(where + ": the speeds must be >= 0 m/s");
}

void requireOnDemandHeadings(std::vector<double>& headingsDeg, const std::string& where) {
  // The interpolator mirror-fills 180-360 deg from a 0-180 deg table with both ends.
  std::sort(headingsDeg.begin(), headingsDeg.end());
  if (headingsDeg.empty() || headingsDeg.front() != 0.0 || headingsDeg.back() != 180.0)
    throw InputError(where +
                     ": the headings must run from 0 to 180 deg, both included (180-360 deg is mirrored)");
}

coupling::DriftTableGrid onDemandDriftTableGrid(const OnDemandTableFields& fields, double approachSpeed,
                                                double waveLength, double lpp,
                                                const OnDemandGridLabels& labels) {
  coupling::DriftTableGrid grid;
  if (fields.speedsMS) {
    grid.speeds = *fields.speedsMS;
  } else if (approachSpeed > 0.0) {
    for (const double fraction : kOnDemandSpeedFractions)
      grid.speeds.push_back(fraction * approachSpeed);
  } else {
    grid.speeds = {0.0};
  }
  requireOnDemandSpeeds(grid.speeds, labels.speeds);
  if (fields.headingsDeg) {
    grid.headingsDeg = *fields.headingsDeg;
  } else {
    for (int heading = 0; heading <= 180; heading += 30)
      grid.headingsDeg.push_back(heading);
  }
  requireOnDemandHeadings(grid.headingsDeg, labels.headings);
  grid.waveLengths = {waveLength};
  const std::string slowState = fields.slowState.value_or("straight");
  if (slowState == "maneuvering") {
    if (!(approachSpeed > 0.0))
      throw InputError(
          "--table-slow-state maneuvering (coupling.table.slow_state) needs a ship under way (approach speed "
          "> "
          "0)");
    const double yawRate = kOnDemandYawRateFactor * approachSpeed / lpp;
    grid.driftAnglesDeg = {-kOnDemandDriftAngleDeg, 0.0, kOnDemandDriftAngleDeg};
    grid.yawRates = {-yawRate, 0.0, yawRate};
  } else if (slowState != "straight") {
    throw InputError("table slow state '" + slowState + "' must be straight or maneuvering");
  }
  return grid;
}

OnDemandDriftTableInputs onDemandDriftTableInputs(const maneuvering::MmgShip& ship, double approachSpeed,
                                                  double waveLength, const WaveProblemFields& waveProblem,
                                                  const OnDemandTableFields& table, const std::string& use,
                                                  const OnDemandGridLabels& labels) {
  OnDemandDriftTableInputs inputs;
  inputs.grid = onDemandDriftTableGrid(table, approachSpeed, waveLength, ship.lpp, labels);
  inputs.ship = shipWaveProblemBody(ship, waveProblem.panels, use);
  inputs.hullSpec = ship.seakeeping->hull;
  coupling::DriftTableRunSettings& settings = inputs.settings;
  settings.modes = shipWaveProblemModes();
  settings.numerics = waveProblemNumerics(waveProblem, ship.density);
  settings.numerics.rampPeriods = coupling::kDriftTableRampPeriods;
  const io::LoadedHull& hull = inputs.ship.hull;
  settings.length = hull.length > 0.0 ? hull.length : ship.lpp;
  settings.beam = hull.beam > 0.0 ? hull.beam : ship.beam;
  settings.amplitude = waveLength / 100.0;
  return inputs;
}

}  // namespace helmwave::scenario
