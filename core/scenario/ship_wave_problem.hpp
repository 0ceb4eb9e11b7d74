#pragma once
/// @file ship_wave_problem.hpp
/// @brief The wave problem of a maneuvering ship, built in one place for helmwave-cli and the GUI: its
/// floating body (the ship file's "seakeeping" hull, KG and radii of gyration; heave, roll and pitch free,
/// roll damped at 5 % of critical), its numerics (the "coupling.wave_problem" fields over the wave-run
/// defaults) and the grid of the drift table made on demand (4 speeds x 7 headings, optionally drift angle
/// and yaw rate; docs/coupling.md "Tables made on demand and cached"). Used by direct coupling and by table
/// coupling without a table file (core/scenario/drift_table_cache.hpp caches the table).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/coupling/direct_coupling.hpp"
#include "core/coupling/drift_table_builder.hpp"
#include "core/io/hull_loader.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "core/scenario/scenario.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::scenario {

/// Linear roll damping of the ship's wave problem, fraction of critical (as in the drift tables).
inline constexpr double kShipWaveProblemRollDamping = 0.05;

/// Speeds of the drift table made on demand, as fractions of the approach speed U0: a hard-over turn slows
/// a merchant ship to 0.3-0.5 U0; below 0.25 U0 the table is clamped (and says so once).
inline constexpr double kOnDemandSpeedFractions[] = {0.25, 0.5, 0.75, 1.0};
/// The maneuvering slow state of the table made on demand: drift angles -b, 0, b [deg] and yaw rates -r1,
/// 0, r1 with r1 = kOnDemandYawRateFactor U0 / L (about the largest of a hard-over turn of a merchant ship,
/// which slows it to about half its approach speed; the S-175 at 6.2 m/s: 0.012 rad/s).
inline constexpr double kOnDemandDriftAngleDeg = 15.0;
inline constexpr double kOnDemandYawRateFactor = 0.35;

/// The free modes of the maneuvering ship's wave problem: heave, roll and pitch (surge, sway and yaw are
/// the maneuvering model's), as in the drift tables.
seakeeping::MotionModes shipWaveProblemModes();

/// The hull's draught [m]: its nominal draught when known, else the depth of its lowest wetted point.
double floatingDraft(const io::LoadedHull& hull);

/// The freely floating body of a loaded hull: centre of gravity above the centre of buoyancy at KG [m]
/// above the keel (default: on the waterline), mass rho V [kg], the radii of gyration [m] about the centre
/// of gravity, hydrostatic restoring about it, linear roll damping as a fraction of critical (InputError
/// outside [0, 1)). Warns of nothing (the CLI's warnImplausibleLoading does).
seakeeping::SeakeepingBody floatingHullBody(const io::LoadedHull& hull, const std::optional<double>& kg,
                                            const Eigen::Vector3d& radiiOfGyration, double rho,
                                            double rollDampingFraction);

/// A ship's wave-problem hull and floating body.
struct ShipWaveBody {
  io::LoadedHull hull;  ///< the ship file's seakeeping hull, loaded for `panels`
  seakeeping::SeakeepingBody
      body;  ///< floatingHullBody at the ship's KG, radii and density, 5 % roll damping
};

/// The floating body of the ship's wave problem: its ship file's "seakeeping" hull (io::loadHull with the
/// target panel count `panels`, the hull's design draught) and mass distribution. Throws InputError for a
/// ship without a "seakeeping" section (`use` names the coupling in the message, e.g. "--coupling direct"),
/// and what io::loadHull throws.
ShipWaveBody shipWaveProblemBody(const maneuvering::MmgShip& ship, const std::optional<int>& panels,
                                 const std::string& use);

/// The wave-run numerics of the ship's wave problem: TimeDomainOptions with the time step chosen
/// automatically (stepsPerPeriod 0), the fields given applied, rho the water density [kg/m^3].
seakeeping::TimeDomainOptions waveProblemNumerics(const WaveProblemFields& fields, double rho);

/// The direct coupling's options of the ship's wave problem (helmwave-cli maneuver --coupling direct and the
/// GUI): waveProblemNumerics(fields, rho), the free modes of shipWaveProblemModes, warmUpPeriods encounter
/// periods on the approach course (empty: coupling::DirectCouplingOptions' default) and
/// straightCourseWaveProblem (only U and chi in the wave problem).
coupling::DirectCouplingOptions shipDirectCouplingOptions(const WaveProblemFields& fields, double rho,
                                                          const std::optional<double>& warmUpPeriods,
                                                          bool straightCourseWaveProblem);

/// Throws InputError "<where>: the speeds must be >= 0 m/s" unless every speed [m/s] is finite and >= 0.
void requireOnDemandSpeeds(const std::vector<double>& speeds, const std::string& where);
/// Sorts the headings [deg] and throws InputError "<where>: the headings must run from 0 to 180 deg, both
/// included (180-360 deg is mirrored)" unless the first is 0 and the last 180.
void requireOnDemandHeadings(std::vector<double>& headingsDeg, const std::string& where);

/// Where the messages of onDemandDriftTableGrid name the speeds and headings (the CLI passes its flags).
struct OnDemandGridLabels {
  std::string speeds = "coupling.table.speeds_m_s";
  std::string headings = "coupling.table.headings_deg";
};

/// The grid of the drift table made on demand at the wave length [m] for a ship of length lpp [m] at the
/// approach speed [m/s]: fields.speedsMS or kOnDemandSpeedFractions x U0; fields.headingsDeg or 0-180 deg in
/// 30 deg steps (sorted); with slow state "maneuvering" the drift angles and yaw rates above (9 times the
/// rows). The default grid has 28 rows (252 maneuvering). Throws InputError (requireOnDemand*, a
/// maneuvering slow state without speed, an unknown slow state).
coupling::DriftTableGrid onDemandDriftTableGrid(const OnDemandTableFields& fields, double approachSpeed,
                                                double waveLength, double lpp,
                                                const OnDemandGridLabels& labels = {});

/// Everything a drift table made on demand is computed from (and cached by: driftTableCacheKey).
struct OnDemandDriftTableInputs {
  std::string hullSpec;                      ///< the ship file's seakeeping hull spec
  ShipWaveBody ship;                         ///< hull and floating body
  coupling::DriftTableRunSettings settings;  ///< modes, numerics, reference amplitude, L and B
  coupling::DriftTableGrid grid;
};

/// The inputs of the drift table made on demand for a table-coupled run of ship at approachSpeed [m/s] in a
/// wave of length waveLength [m]: the grid first (its errors before the hull is loaded), then the body
/// (shipWaveProblemBody with waveProblem.panels), the numerics (waveProblemNumerics), L and B of the hull
/// (else the ship's) and the reference amplitude lambda / 100 (H/lambda 1/50: the coefficients of the linear
/// wave runs do not depend on it, so every amplitude of the same wave length reuses the table). Pass the
/// result to cachedDriftTable (core/scenario/drift_table_cache.hpp). `use` as in shipWaveProblemBody.
OnDemandDriftTableInputs onDemandDriftTableInputs(const maneuvering::MmgShip& ship, double approachSpeed,
                                                  double waveLength, const WaveProblemFields& waveProblem,
                                                  const OnDemandTableFields& table, const std::string& use,
                                                  const OnDemandGridLabels& labels = {});

}  // namespace helmwave::scenario
