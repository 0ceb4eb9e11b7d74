/// helmwave-cli seakeeping: motion RAOs of a hull in a regular wave at zero or forward speed (time-domain
/// Rankine panel method, docs/seakeeping.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "app/cli/seakeeping_body.hpp"
#include "app/cli/time_domain_cli.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/io/hull_loader.hpp"
#include "core/io/mesh_writers.hpp"
#include "core/seakeeping/harmonic_analysis.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/waves/dispersion.hpp"
#ifdef HELMWAVE_HAVE_RENDER
#include "ui/render/image_io.hpp"
#include "ui/render/seakeeping_figures.hpp"
#endif

namespace helmwave::cli {
namespace {

struct SeakeepingOptions {
  HullOptions hull;
  std::optional<double> speed;
  std::optional<double> froude;
  double headingDegrees = 180.0;
  /// --headings: several headings on one set-up (runWaves); empty: the one --heading.
  std::string headings;
  std::optional<double> waveLength;
  std::optional<double> omega;
  double amplitude = 0.0;
  FloatingBodyOptions body;
  double rho = kSeaWaterDensity;
  seakeeping::TimeDomainOptions numerics = timeDomainCliDefaults();
  std::string out;
  std::optional<std::string> figures;
  std::string omegaRange;
  std::string format = "csv";
  GivenNumericFlags given;
  bool json = false;
};

/// First harmonic at frequency omega [rad/s] of per-panel fields sampled at times (the last-period
/// snapshots): the complex amplitude Q per panel with q(t) = mean + Re{Q exp(i omega t)} (least squares over
/// all samples).
Eigen::VectorXcd firstHarmonic(const std::vector<double>& times, const std::vector<Eigen::VectorXd>& fields,
                               double omega) {
  if (fields.empty())
    return {};
  Eigen::VectorXcd amplitude(fields.front().size());
  std::vector<double> samples(fields.size());
  for (Eigen::Index p = 0; p < amplitude.size(); ++p) {
    for (std::size_t s = 0; s < fields.size(); ++s)
      samples[s] = fields[s](p);
    amplitude(p) = seakeeping::fitHarmonic(times, samples, omega, 0, samples.size()).complexAmplitude();
  }
  return amplitude;
}

/// The last-period fields as ParaView files in directory: hull_NNN.vtp (dynamic pressure) and
/// free_surface_NNN.vtp (elevation) per snapshot, seakeeping.pvd listing both parts at every instant, and
/// hull_harmonic.vtp / free_surface_harmonic.vtp with the first-harmonic amplitude and phase.
void writeParaViewFiles(const std::filesystem::path& directory, const seakeeping::WaveResult& result,
                        const mesh::PanelMesh& hull) {
  const auto numbered = [](const std::string& stem, std::size_t index) {
    std::ostringstream name;
    name << stem << '_' << std::setw(3) << std::setfill('0') << index << ".vtp";
    return name.str();
  };
  std::ostringstream collection;
  collection << std::setprecision(10);
  for (std::size_t s = 0; s < result.snapshotTimes.size(); ++s) {
    io::PanelFields hullFields;
    hullFields.scalars["dynamic_pressure_Pa"] = result.hullPressure[s];
    io::writeVtp(directory / numbered("hull", s), hull, hullFields);
    io::PanelFields surfaceFields;
    surfaceFields.scalars["elevation_m"] = result.freeSurfaceElevation[s];
    io::writeVtp(directory / numbered("free_surface", s), result.freeSurfaceMesh, surfaceFields);
    for (const auto& [part, stem] : {std::pair<int, std::string>{0, "hull"}, {1, "free_surface"}}) {
      collection << "    <DataSet timestep=\"" << result.snapshotTimes[s] << "\" group=\"\" part=\"" << part
                 << "\" file=\"" << numbered(stem, s) << "\"/>\n";
    }
  }
  writeFileAtomically(directory / "seakeeping.pvd", [&](std::ostream& stream) {
    stream << "<?xml version=\"1.0\"?>\n"
           << "<!-- helmwave seakeeping, last period: part 0 = wetted hull (dynamic pressure), part 1 = free "
              "surface (elevation) -->\n"
           << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n"
           << collection.str() << "  </Collection>\n</VTKFile>\n";
  });
  const auto harmonicFields = [&](const std::vector<Eigen::VectorXd>& snapshots, const std::string& name,
                                  const mesh::PanelMesh& mesh) {
    const Eigen::VectorXcd amplitude = firstHarmonic(result.snapshotTimes, snapshots, result.omegaE);
    io::PanelFields fields;
    fields.vectors["panel_centroid_m"] = mesh.centroids();
    fields.scalars[name + "_amplitude" + (name == "elevation" ? "_m" : "_Pa")] = amplitude.cwiseAbs();
    fields.scalars[name + "_phase_deg"] =
        amplitude.unaryExpr([](const std::complex<double>& q) { return radiansToDegrees(std::arg(q)); });
    return fields;
  };
  io::writeVtp(directory / "hull_harmonic.vtp", hull, harmonicFields(result.hullPressure, "pressure", hull));
  io::writeVtp(directory / "free_surface_harmonic.vtp", result.freeSurfaceMesh,
               harmonicFields(result.freeSurfaceElevation, "elevation", result.freeSurfaceMesh));
}

void writeOutputs(const std::filesystem::path& directory, const seakeeping::WaveResult& result,
                  const mesh::PanelMesh& hull, const nlohmann::json& summary) {
  if (!std::filesystem::is_directory(directory)) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
      throw FileError("--out: cannot create directory " + directory.string() + ": " + error.message());
  }
  writeFileAtomically(directory / "result.json",
                      [&](std::ostream& stream) { stream << summary.dump(2) << "\n"; });
  writeFileAtomically(directory / "timeseries.csv", [&](std::ostream& stream) {
    stream << "# time series: t [s], incident elevation at the origin [m], motions xi1..xi6 (m, rad), "
              "hydrodynamic\n"
              "# force on the body F1..F6 (N, N m; incident + disturbance pressure, without restoring)\n";
    stream << "t,zeta_incident,surge,sway,heave,roll,pitch,yaw,F1,F2,F3,F4,F5,F6\n";
    stream << std::setprecision(10);
    for (std::size_t s = 0; s < result.times.size(); ++s) {
      stream << result.times[s] << ',' << result.incidentElevation[s];
      for (int j = 0; j < 6; ++j)
        stream << ',' << result.motions[s](j);
      for (int j = 0; j < 6; ++j)
        stream << ',' << result.forcesTime[s](j);
      stream << '\n';
    }
  });
  const auto writeField = [&](const std::string& name, const std::vector<Eigen::VectorXd>& values,
                              const std::string& what) {
    writeFileAtomically(directory / name, [&](std::ostream& stream) {
      stream << "# " << what
             << ", one row per saved time step of the last period: t [s], then one value per panel\n";
      stream << std::setprecision(8);
      for (std::size_t s = 0; s < values.size(); ++s) {
        stream << result.snapshotTimes[s];
        for (Eigen::Index p = 0; p < values[s].size(); ++p)
          stream << ',' << values[s](p);
        stream << '\n';
      }
    });
  };
  writeField("hull_pressure.csv", result.hullPressure,
             "dynamic hull pressure [Pa] per wetted panel (input order)");
  writeField("free_surface_elevation.csv", result.freeSurfaceElevation,
             "total wave elevation [m] per free-surface panel (free_surface_panels.csv)");
  writeFileAtomically(directory / "free_surface_panels.csv", [&](std::ostream& stream) {
    stream << "# free-surface grid panels: centroid x,y [m], area [m^2]; corners x0,y0..x3,y3 [m]\n";
    stream << "x,y,area,x0,y0,x1,y1,x2,y2,x3,y3\n" << std::setprecision(10);
    const auto& mesh = result.freeSurfaceMesh;
    for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
      stream << mesh.centroids()(p, 0) << ',' << mesh.centroids()(p, 1) << ',' << mesh.areas()(p);
      for (int c = 0; c < 4; ++c)
        stream << ',' << mesh.corner(p, c).x() << ',' << mesh.corner(p, c).y();
      stream << '\n';
    }
  });
  writeParaViewFiles(directory, result, hull);
}

/// The mean drift loads of the run into the JSON summary (docs/drift.md; keys of the drift issue). At forward
/// speed only with the double-body linearisation; otherwise `mean_drift` says why instead of printing
/// numbers.
void addMeanDrift(nlohmann::json& summary, const seakeeping::SeakeepingBody& body,
                  const seakeeping::WaveResult& result, const waves::RegularWaveParameters& wave,
                  double speed, double rho, double beam, double length, double headingDegrees) {
  drift::MeanDriftOptions driftOptions;
  driftOptions.rho = rho;
  waves::RegularWaveParameters moving = wave;
  moving.speed = speed;
  drift::MeanDriftLoads loads;
  if (speed != 0.0 && result.discretisation.linearisation != "double-body") {
    summary["mean_drift"] = "not available with the " + result.discretisation.linearisation +
                            " linearisation at forward speed (docs/drift.md)";
    return;
  }
  loads = drift::computeMeanDrift(body, result, moving, driftOptions);
  const seakeeping::Vector6d total = loads.nearField.total();
  summary["mean_drift"] = speed != 0.0 ? "near field (Pinkster with the double-body terms), forward speed"
                                       : "near field (Pinkster), zero speed";
  summary["mean_drift_force_N"] = {total(0), total(1), total(2)};
  summary["mean_drift_moment_Nm"] = {total(3), total(4), total(5)};
  nlohmann::json terms = nlohmann::json::object();
  const std::array<const seakeeping::Vector6d*, 4> values{
      {&loads.nearField.waterline, &loads.nearField.velocitySquared, &loads.nearField.motion,
       &loads.nearField.rotation}};
  for (std::size_t t = 0; t < values.size(); ++t) {
    const seakeeping::Vector6d& term = *values[t];
    terms[drift::nearFieldTermNames()[t]] = {term(0), term(1), term(2), term(3), term(4), term(5)};
  }
  summary["drift_terms"] = terms;
  const drift::DriftCoefficients coefficients =
      drift::driftCoefficients(total(0), total(1), total(5), rho, wave.amplitude, beam, length);
  summary["drift_coefficients"] = {
      {"C_XW", coefficients.surge}, {"C_YW", coefficients.sway}, {"C_NW", coefficients.yaw}};
  summary["drift_period_spread"] = loads.periodSpread;
  if (speed != 0.0) {
    summary["drift_sharp_edge_share"] = loads.sharpEdgeShare;
    const seakeeping::Vector6d& sharp = loads.sharpEdgeSteadyFlowMotion;
    summary["drift_sharp_edge_steady_flow"] = {sharp(0), sharp(1), sharp(2), sharp(3), sharp(4), sharp(5)};
    if (loads.sharpEdgeShare >= drift::kSharpEdgeShareWarning)
      std::cerr
          << "helmwave-cli: warning: the near-field drift at forward speed is not converged with the mesh: "
          << std::lround(100.0 * loads.sharpEdgeShare)
          << " % of it comes from the steady flow's gradient at sharp hull edges (drift_sharp_edge_share; "
          << drift::sharpEdgeWarningReason() << ")\n";
  }
  if (std::abs(headingDegrees - 180.0) < 1e-9)
    summary["added_resistance_coefficient"] = -coefficients.surge;
  if (loads.farField) {
    summary["far_field_drift"] = {{"Fx", loads.farField->forceX},
                                  {"Fy", loads.farField->forceY},
                                  {"Mz", loads.farField->momentZ},
                                  {"control_radius_m", loads.farField->radius}};
  }
}

#ifdef HELMWAVE_HAVE_RENDER
/// The report figures of `--figures DIR` (ui/render/seakeeping_figures.hpp).
void writeFigures(const std::filesystem::path& directory, const seakeeping::WaveResult& result,
                  const io::LoadedHull& hull, const seakeeping::MotionModes& modes,
                  const SeakeepingOptions& options, const nlohmann::json& summary) {
  if (result.snapshotTimes.empty())
    throw InputError("--figures: the run saved no snapshot of the last period");
  render::SeakeepingFigureData data;
  data.hull = hull.wetted.mesh;
  data.waterlines = hull.wetted.waterlines;
  const double length = summary["wave_length_m"].get<double>();
  const double shipLength = hull.length > 0.0 ? hull.length : 1.0;
  data.viewScale = std::max(shipLength, length);
  data.waveAmplitude = result.waveAmplitude;
  data.freeSurface = result.freeSurfaceMesh;
  data.elevation = result.freeSurfaceElevation.back();
  data.elevationTime = result.snapshotTimes.back();
  data.elevationAmplitude =
      firstHarmonic(result.snapshotTimes, result.freeSurfaceElevation, result.omegaE).cwiseAbs();
  data.pressureAmplitude = firstHarmonic(result.snapshotTimes, result.hullPressure, result.omegaE).cwiseAbs();
  std::ostringstream caption;
  caption << std::setprecision(3) << hull.description.substr(0, hull.description.find(" (")) << ", Fn "
          << summary["froude_number"].get<double>() << ", heading " << options.headingDegrees
          << " deg, lambda/L " << length / shipLength << ", zeta_a " << result.waveAmplitude << " m";
  data.caption = caption.str();

  render::TimeHistoryPanel translations{"elevation, translation [m]", {}};
  translations.series.push_back({"incident wave at the origin zeta_I", result.times, result.incidentElevation,
                                 render::SeriesStyle::Lines});
  render::TimeHistoryPanel rotations{"rotation [deg]", {}};
  bool anyFree = false;
  for (int j = 0; j < 6; ++j) {
    if (!modes.free[static_cast<std::size_t>(j)])
      continue;
    anyFree = true;
    render::DataSeries series{
        seakeeping::modeNames()[static_cast<std::size_t>(j)], result.times, {}, render::SeriesStyle::Lines};
    for (const auto& motion : result.motions)
      series.y.push_back(j < 3 ? motion(j) : radiansToDegrees(motion(j)));
    (j < 3 ? translations : rotations).series.push_back(std::move(series));
  }
  data.timeHistories.push_back(std::move(translations));
  if (!rotations.series.empty())
    data.timeHistories.push_back(std::move(rotations));
  if (!anyFree) {
    // A fixed body: the wave forces it is held against.
    render::TimeHistoryPanel forces{"hydrodynamic force [kN]", {}};
    for (int j = 0; j < 3; ++j) {
      render::DataSeries series{
          "F" + std::to_string(j + 1) + " (" + seakeeping::modeNames()[static_cast<std::size_t>(j)] + ")",
          result.times,
          {},
          render::SeriesStyle::Lines};
      for (const auto& force : result.forcesTime)
        series.y.push_back(1e-3 * force(j));
      forces.series.push_back(std::move(series));
    }
    data.timeHistories.push_back(std::move(forces));
  }
  render::writeSeakeepingFigures(data, directory);
}
#endif

/// WAMIT .3 / .4 layout: PER BETA I |X| phase Re Im, normalised with rho g A (forces, ULEN = 1) or A
/// (motions), phases in degrees (leads on the incident crest at the origin, Re{X exp(i omega t)}).
void writeWamitComplexTable(std::ostream& stream, const std::vector<double>& omegas,
                            const std::vector<std::array<std::complex<double>, 6>>& values,
                            const std::vector<bool>& usable, const std::array<bool, 6>& present,
                            double headingDegrees, double scale) {
  char line[200];
  for (std::size_t k = 0; k < omegas.size(); ++k) {
    if (!usable[k])
      continue;
    for (int i = 0; i < 6; ++i) {
      if (!present[static_cast<std::size_t>(i)])
        continue;
      const std::complex<double> value = values[k][static_cast<std::size_t>(i)] / scale;
      std::snprintf(line, sizeof line, " %13.6E %13.6E %5d %13.6E %13.6E %13.6E %13.6E\n",
                    2.0 * kPi / omegas[k], headingDegrees, i + 1, std::abs(value),
                    radiansToDegrees(std::arg(value)), value.real(), value.imag());
      stream << line;
    }
  }
}

/// What every seakeeping run of the command starts from: the loaded hull, its length [m] (1 when unknown, for
/// the Froude number), the forward speed [m/s] from --speed or --froude, the floating body, and the numerics
/// with the density and speed set (their defaults for the kind of run are the caller's).
struct SeakeepingSetUp {
  io::LoadedHull hull;
  double length = 1.0;
  double speed = 0.0;
  seakeeping::SeakeepingBody body;
  seakeeping::TimeDomainOptions settings;
};

SeakeepingSetUp loadSeakeepingSetUp(const SeakeepingOptions& options) {
  SeakeepingSetUp setUp;
  setUp.hull = options.hull.load();
  setUp.length = setUp.hull.length > 0.0 ? setUp.hull.length : 1.0;
  setUp.speed =
      options.froude ? *options.froude * std::sqrt(kGravity * setUp.length) : options.speed.value_or(0.0);
  setUp.body = makeFloatingBody(setUp.hull, options.hull, options.body, options.rho);
  setUp.settings = options.numerics;
  setUp.settings.rho = options.rho;
  setUp.settings.speed = setUp.speed;
  return setUp;
}

/// --omega-range: exciting forces from one wave-packet run with the body fixed, and for the free modes the
/// added mass and damping from one pulse run on the same encounter band; RAOs from the frequency-domain
/// equation of motion (docs/radiation-curves.md).
void runSeakeepingCurveCommand(const SeakeepingOptions& options) {
  if (options.waveLength || options.omega)
    throw InputError("give either --omega-range or --omega / --wave-length, not both");
  if (options.figures)
    throw InputError("--figures is for single-frequency runs; --omega-range writes curves (--out)");
  if (options.format == "wamit" && options.out.empty())
    throw InputError("--format wamit writes files: give --out DIR");
  const seakeeping::RadiationCurveOptions range = parseOmegaRange(options.omegaRange);
  SeakeepingSetUp setUp = loadSeakeepingSetUp(options);
  const io::LoadedHull& hull = setUp.hull;
  const double length = setUp.length;
  const double speed = setUp.speed;
  const seakeeping::SeakeepingBody& body = setUp.body;
  const seakeeping::MotionModes modes = parseModes(options.body.dofs);
  seakeeping::TimeDomainOptions& settings = setUp.settings;
  applyCurveDefaults(settings, options.given);
  printEstimateOnStderr(settings);
  TerminalProgress progress;
  seakeeping::WaveCurveOptions band;
  band.omegaMin = range.omegaMin;
  band.omegaMax = range.omegaMax;
  band.count = range.count;
  band.heading = degreesToRadians(options.headingDegrees);
  const seakeeping::WaveCurveResult waves = seakeeping::runWaveCurve(body, band, settings, &progress);
  if (waves.growthDetectedAt > 0.0) {
    warnRecordCutAtGrowth("wave-packet", "packet", waves.growthDetectedAt,
                          waves.times.empty() ? 0.0 : waves.times.back(), waves.tailRatio);
  } else if (!waves.settled) {
    std::cerr << "warning: the wave-packet force had not decayed when the record ended (tail "
              << waves.tailRatio << " of its peak); the lowest frequencies are approximate\n";
  }
  std::vector<int> free;
  for (int j = 0; j < 6; ++j) {
    if (modes.free[static_cast<std::size_t>(j)])
      free.push_back(j);
  }
  const std::size_t count = waves.omegas.size();
  std::vector<std::array<std::complex<double>, 6>> raos(count);
  double usableMin = waves.usable.min, usableMax = waves.usable.max;
  std::vector<seakeeping::RadiationCurveResult> radiation;
  if (!free.empty()) {
    seakeeping::RadiationCurveOptions radiationBand;
    radiationBand.omegaMin = *std::min_element(waves.omegasE.begin(), waves.omegasE.end());
    radiationBand.omegaMax = *std::max_element(waves.omegasE.begin(), waves.omegasE.end());
    radiationBand.outputOmegas = waves.omegasE;
    std::vector<double> amplitudes;
    for (int j : free)
      amplitudes.push_back(j < 3 ? 0.01 * length : 0.01);
    radiation = seakeeping::runRadiationCurves(body, free, radiationBand, amplitudes, settings, &progress);
    for (std::size_t k = 0; k < count; ++k) {
      const double omegaE = waves.omegasE[k];
      const Eigen::Index n = static_cast<Eigen::Index>(free.size());
      Eigen::MatrixXcd system(n, n);
      Eigen::VectorXcd forcing(n);
      for (Eigen::Index a = 0; a < n; ++a) {
        const int i = free[static_cast<std::size_t>(a)];
        forcing(a) = waves.force[k][static_cast<std::size_t>(i)];
        for (Eigen::Index b = 0; b < n; ++b) {
          const int j = free[static_cast<std::size_t>(b)];
          const seakeeping::RadiationCurveResult& column = radiation[static_cast<std::size_t>(b)];
          double damping = column.damping[k](i);
          if (i == 3 && j == 3 && body.rollDampingFraction > 0.0 && body.restoring(3, 3) > 0.0) {
            damping +=
                2.0 * body.rollDampingFraction *
                std::sqrt((body.mass(3, 3) + column.infiniteFrequencyAddedMass(3)) * body.restoring(3, 3));
          }
          system(a, b) = -omegaE * omegaE * (body.mass(i, j) + column.addedMass[k](i)) +
                         std::complex<double>(0.0, omegaE) * damping + body.restoring(i, j);
        }
      }
      const Eigen::VectorXcd motion = system.fullPivLu().solve(forcing);
      for (Eigen::Index a = 0; a < n; ++a)
        raos[k][static_cast<std::size_t>(free[static_cast<std::size_t>(a)])] = motion(a);
    }
  }
  // A point is usable when its wave frequency is inside the packet run's range and its encounter frequency
  // inside every radiation run's; the reported range is the packet's, narrowed to the usable points.
  std::vector<bool> usable(count);
  std::vector<double> usableOmegas;
  for (std::size_t k = 0; k < count; ++k) {
    usable[k] = waves.usable.contains(waves.omegas[k]) &&
                std::all_of(radiation.begin(), radiation.end(),
                            [&](const auto& column) { return column.usable.contains(waves.omegasE[k]); });
    if (usable[k])
      usableOmegas.push_back(waves.omegas[k]);
  }
  if (!radiation.empty() && !usableOmegas.empty()) {
    usableMin = std::max(usableMin, usableOmegas.front());
    usableMax = std::min(usableMax, usableOmegas.back());
  }
  nlohmann::json curve = nlohmann::json::array();
  for (std::size_t k = 0; k < count; ++k) {
    nlohmann::json point;
    point["omega"] = waves.omegas[k];
    point["omega_e"] = waves.omegasE[k];
    nlohmann::json force = nlohmann::json::object(), rao = nlohmann::json::object();
    for (int j = 0; j < 6; ++j) {
      const std::string& name = seakeeping::modeNames()[static_cast<std::size_t>(j)];
      const std::complex<double> f = waves.force[k][static_cast<std::size_t>(j)];
      force[name] = {{"amplitude", std::abs(f)}, {"phase_deg", radiansToDegrees(std::arg(f))}};
      if (!modes.free[static_cast<std::size_t>(j)])
        continue;
      const std::complex<double> x = raos[k][static_cast<std::size_t>(j)];
      rao[name] = {{"amplitude", std::abs(x)}, {"phase_deg", radiansToDegrees(std::arg(x))}};
    }
    point["force_per_amplitude"] = force;
    point["rao"] = rao;
    point["usable"] = static_cast<bool>(usable[k]);
    curve.push_back(point);
  }
  nlohmann::json out;
  out["hull"] = hull.description;
  out["heading_deg"] = options.headingDegrees;
  out["speed_m_s"] = speed;
  out["froude_number"] = froudeNumber(speed, length);
  out["rho_kg_m3"] = options.rho;
  out["omega_range"] = {range.omegaMin, range.omegaMax, range.count};
  out["usable_range"] = {usableMin, usableMax};
  out["usable_range_limits"] = {waves.usable.minLimit, waves.usable.maxLimit};
  out["center_of_gravity_m"] = {body.reference.x(), body.reference.y(), body.reference.z()};
  out["curve"] = curve;
  out["settled"] = waves.settled &&
                   std::all_of(radiation.begin(), radiation.end(), [](const auto& r) { return r.settled; });
  nlohmann::json packet;
  packet["components"] = waves.components;
  packet["record_s"] = waves.times.back();
  packet["settled"] = waves.settled;
  packet["tail_ratio"] = waves.tailRatio;
  packet["growth_detected_at_s"] = waves.growthDetectedAt;
  addDiscretisationToJson(waves.discretisation, packet);
  out["wave_packet"] = packet;
  if (!options.out.empty()) {
    const std::filesystem::path directory(options.out);
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
      throw FileError(directory.string() + ": cannot create the output directory (" + error.message() + ")");
    writeFileAtomically(directory / "seakeeping-curve.json",
                        [&](std::ostream& stream) { stream << out.dump(2) << "\n"; });
    writeFileAtomically(directory / "seakeeping-curve.csv", [&](std::ostream& stream) {
      stream << "omega_rad_s,omega_e_rad_s,mode,force_amplitude,force_phase_deg,rao_amplitude,rao_phase_deg,"
                "usable\n"
             << std::setprecision(10);
      for (std::size_t k = 0; k < count; ++k) {
        for (int j = 0; j < 6; ++j) {
          const std::complex<double> f = waves.force[k][static_cast<std::size_t>(j)];
          const std::complex<double> x = raos[k][static_cast<std::size_t>(j)];
          stream << waves.omegas[k] << "," << waves.omegasE[k] << ","
                 << seakeeping::modeNames()[static_cast<std::size_t>(j)] << "," << std::abs(f) << ","
                 << radiansToDegrees(std::arg(f)) << ",";
          if (modes.free[static_cast<std::size_t>(j)])
            stream << std::abs(x) << "," << radiansToDegrees(std::arg(x));
          else
            stream << ",";
          stream << "," << (usable[k] ? 1 : 0) << "\n";
        }
      }
    });
    // The wave-packet record itself, like radiation's pulse-record-MODE.csv: whether the force decayed
    // within the record (or grew, which a truncated transform would hide) can be seen here.
    writeForceRecordCsv(directory / "packet-record.csv", "zeta_origin_m", waves.times,
                        waves.incidentElevation, waves.forces);
    if (options.format == "wamit") {
      const std::array<bool, 6> all{{true, true, true, true, true, true}};
      writeFileAtomically(directory / "helmwave.3", [&](std::ostream& stream) {
        writeWamitComplexTable(stream, waves.omegas, waves.force, usable, all, options.headingDegrees,
                               options.rho * kGravity);
      });
      if (!free.empty()) {
        writeFileAtomically(directory / "helmwave.4", [&](std::ostream& stream) {
          writeWamitComplexTable(stream, waves.omegas, raos, usable, modes.free, options.headingDegrees, 1.0);
        });
      }
    }
  }
  if (options.json) {
    printJson(out);
    return;
  }
  std::cout << hull.description << "\n  wave packet, omega " << range.omegaMin << " to " << range.omegaMax
            << " rad/s (" << count << " frequencies), usable " << usableMin << " to " << usableMax
            << " rad/s, heading " << options.headingDegrees << " deg, U " << speed << " m/s\n";
  std::cout << "  " << std::left << std::setw(12) << "omega" << std::setw(12) << "omega_e" << std::right;
  for (int j : free)
    std::cout << std::setw(14) << ("|" + seakeeping::modeNames()[static_cast<std::size_t>(j)] + "|");
  std::cout << std::setw(14) << "|F heave|"
            << "\n";
  for (std::size_t k = 0; k < count; ++k) {
    std::cout << "  " << std::left << std::setw(12) << waves.omegas[k] << std::setw(12) << waves.omegasE[k]
              << std::right;
    for (int j : free)
      std::cout << std::setw(14) << std::abs(raos[k][static_cast<std::size_t>(j)]);
    std::cout << std::setw(14) << std::abs(waves.force[k][2])
              << (usable[k] ? "" : "   (outside the usable range)") << "\n";
  }
}

/// "rao" {mode: {amplitude, phase_deg}} of the free modes and "force_per_amplitude" of all six of a wave run.
void addRaoAndForce(nlohmann::json& out, const seakeeping::WaveResult& result,
                    const seakeeping::MotionModes& modes) {
  nlohmann::json rao = nlohmann::json::object();
  nlohmann::json force = nlohmann::json::object();
  for (int j = 0; j < 6; ++j) {
    const std::string& name = seakeeping::modeNames()[static_cast<std::size_t>(j)];
    const std::complex<double> f = result.force[static_cast<std::size_t>(j)];
    force[name] = {{"amplitude", std::abs(f)}, {"phase_deg", radiansToDegrees(std::arg(f))}};
    if (!modes.free[static_cast<std::size_t>(j)])
      continue;
    const std::complex<double> x = result.rao[static_cast<std::size_t>(j)];
    rao[name] = {{"amplitude", std::abs(x)}, {"phase_deg", radiansToDegrees(std::arg(x))}};
  }
  out["rao"] = rao;
  out["force_per_amplitude"] = force;
}

/// --headings: one wave run per heading, all on one set-up (seakeeping::runWaves: one assembly and
/// factorisation, one multi-right-hand-side solve per step), which needs one encounter frequency for all of
/// them (any headings at zero speed; chi and -chi at forward speed).
void runSeakeepingHeadingsCommand(const SeakeepingOptions& options) {
  if (!options.out.empty() || options.figures)
    throw InputError("--out and --figures are for one heading; with --headings use --json");
  if (options.speed && options.froude)
    throw InputError("give either --speed or --froude, not both");
  if (options.waveLength.has_value() == options.omega.has_value())
    throw InputError("give exactly one of --wave-length M or --omega W");
  if (!(options.amplitude > 0.0))
    throw InputError("--amplitude must be a positive wave amplitude in m");
  const std::vector<double> headings = parseNumberList(options.headings, "--headings");
  SeakeepingSetUp setUp = loadSeakeepingSetUp(options);
  const io::LoadedHull& hull = setUp.hull;
  const double length = setUp.length;
  const double speed = setUp.speed;
  const seakeeping::SeakeepingBody& body = setUp.body;
  std::vector<waves::RegularWaveParameters> waves;
  for (const double heading : headings) {
    waves::RegularWaveParameters wave;
    wave.amplitude = options.amplitude;
    wave.omega = options.omega ? *options.omega : waves::frequencyFromWaveLength(*options.waveLength);
    wave.heading = degreesToRadians(heading);
    wave.speed = speed;
    if (std::abs(waves::RegularWave(wave).encounterFrequency() -
                 waves::RegularWave(waves.empty() ? wave : waves.front()).encounterFrequency()) >
        1e-12 * wave.omega) {
      std::ostringstream message;
      message << "--headings: heading " << heading << " deg has another encounter frequency than "
              << headings.front() << " deg at U " << speed
              << " m/s; headings on one set-up need one (any at zero speed, chi and 360 - chi at speed): "
                 "give them in separate runs";
      throw InputError(message.str());
    }
    waves.push_back(wave);
  }
  const seakeeping::MotionModes modes = parseModes(options.body.dofs);
  seakeeping::TimeDomainOptions& settings = setUp.settings;
  prepareSingleFrequencyRun(settings, options.given);
  TerminalProgress progress;
  const std::vector<seakeeping::WaveResult> results =
      seakeeping::runWaves(body, waves, modes, settings, &progress);
  nlohmann::json summary;
  summary["hull"] = hull.description;
  summary["omega"] = waves.front().omega;
  summary["omega_e"] = results.front().omegaE;
  summary["wave_length_m"] = 2.0 * kPi / waves::waveNumber(waves.front().omega);
  summary["speed_m_s"] = speed;
  summary["froude_number"] = froudeNumber(speed, length);
  summary["amplitude_m"] = options.amplitude;
  summary["rho_kg_m3"] = options.rho;
  summary["center_of_gravity_m"] = {body.reference.x(), body.reference.y(), body.reference.z()};
  nlohmann::json perHeading = nlohmann::json::array();
  for (std::size_t h = 0; h < results.size(); ++h) {
    const seakeeping::WaveResult& result = results[h];
    std::ostringstream what;
    what << "the wave response at heading " << headings[h] << " deg";
    warnIfUnsettled(result.settled, result.periodsSimulated, what.str());
    nlohmann::json entry;
    entry["heading_deg"] = headings[h];
    entry["periods_used"] = result.periodsUsed;
    entry["periods_simulated"] = result.periodsSimulated;
    entry["settled"] = result.settled;
    addRaoAndForce(entry, result, modes);
    addMeanDrift(entry, body, result, waves[h], speed, options.rho, hull.beam > 0.0 ? hull.beam : length,
                 length, headings[h]);
    perHeading.push_back(entry);
  }
  summary["headings"] = perHeading;
  addDiscretisationToJson(results.front().discretisation, summary);
  summary["runs_sharing_set_up"] = results.front().discretisation.runsSharingSetUp;
  if (options.json) {
    printJson(summary);
    return;
  }
  std::cout << hull.description << "\n  omega " << waves.front().omega << " rad/s, omega_e "
            << results.front().omegaE << " rad/s, U " << speed << " m/s (Fn " << froudeNumber(speed, length)
            << "), " << results.size() << " headings on one set-up\n";
  for (const nlohmann::json& entry : perHeading) {
    std::cout << "  heading " << std::setw(6) << entry["heading_deg"].get<double>() << " deg:";
    for (const auto& [name, value] : entry["rao"].items())
      std::cout << " " << name << " " << value["amplitude"].get<double>();
    if (entry["rao"].empty()) {
      std::cout << " exciting force per amplitude [N/m, N m/m]:";
      for (const auto& [name, value] : entry["force_per_amplitude"].items())
        std::cout << " " << name << " " << value["amplitude"].get<double>();
    }
    std::cout << (entry["settled"].get<bool>() ? "" : " (not settled)") << "\n";
  }
}

void runSeakeepingCommand(const SeakeepingOptions& options) {
  requirePositiveDensity(options.rho);
  if (!options.omegaRange.empty() && !options.headings.empty())
    throw InputError("--headings is for one frequency (--omega or --wave-length), not --omega-range");
  if (!options.omegaRange.empty()) {
    if (options.speed && options.froude)
      throw InputError("give either --speed or --froude, not both");
    runSeakeepingCurveCommand(options);
    return;
  }
  if (!options.out.empty() && options.format != "csv")
    throw InputError("--format wamit needs --omega-range (the WAMIT files hold curves)");
  if (!options.headings.empty()) {
    runSeakeepingHeadingsCommand(options);
    return;
  }
#ifdef HELMWAVE_HAVE_RENDER
  if (options.figures)
    render::createFigureDirectory(*options.figures);  // a bad path fails now, not after the run
#else
  if (options.figures) {
    throw InputError(
        "--figures: this helmwave-cli was built without the render library "
        "(configure with -DHELMWAVE_BUILD_RENDER=ON); use --out DIR for the CSV and ParaView files");
  }
#endif
  if (options.speed && options.froude)
    throw InputError("give either --speed or --froude, not both");
  if (options.waveLength.has_value() == options.omega.has_value()) {
    throw InputError("give exactly one of --wave-length M or --omega W");
  }
  if (!(options.amplitude > 0.0))
    throw InputError("--amplitude must be a positive wave amplitude in m");
  SeakeepingSetUp setUp = loadSeakeepingSetUp(options);
  const io::LoadedHull& hull = setUp.hull;
  const double length = setUp.length;
  const double speed = setUp.speed;
  const seakeeping::SeakeepingBody& body = setUp.body;

  waves::RegularWaveParameters wave;
  wave.amplitude = options.amplitude;
  wave.omega = options.omega ? *options.omega : waves::frequencyFromWaveLength(*options.waveLength);
  wave.heading = degreesToRadians(options.headingDegrees);
  const seakeeping::MotionModes modes = parseModes(options.body.dofs);

  seakeeping::TimeDomainOptions& settings = setUp.settings;
  prepareSingleFrequencyRun(settings, options.given);
  TerminalProgress progress;
  const seakeeping::WaveResult result = seakeeping::runWave(body, wave, modes, settings, &progress);
  warnIfUnsettled(result.settled, result.periodsSimulated, "the wave response");

  nlohmann::json summary;
  summary["hull"] = hull.description;
  summary["omega"] = wave.omega;
  summary["omega_e"] = result.omegaE;
  summary["wave_length_m"] = 2.0 * kPi / waves::waveNumber(wave.omega);
  summary["heading_deg"] = options.headingDegrees;
  summary["speed_m_s"] = speed;
  summary["froude_number"] = froudeNumber(speed, length);
  summary["amplitude_m"] = options.amplitude;
  summary["rho_kg_m3"] = options.rho;
  summary["linearisation"] = result.discretisation.linearisation;
  summary["convective_force"] = result.discretisation.convectiveForce;
  summary["solve_precision"] = result.discretisation.solvePrecision;
  summary["periods_used"] = result.periodsUsed;
  summary["periods_simulated"] = result.periodsSimulated;
  summary["settled"] = result.settled;
  summary["center_of_gravity_m"] = {body.reference.x(), body.reference.y(), body.reference.z()};
  addRaoAndForce(summary, result, modes);
  const nlohmann::json& rao = summary["rao"];
  addMeanDrift(summary, body, result, wave, speed, options.rho, hull.beam > 0.0 ? hull.beam : length, length,
               options.headingDegrees);
  addDiscretisationToJson(result.discretisation, summary);
  if (!options.out.empty())
    writeOutputs(options.out, result, hull.wetted.mesh, summary);
#ifdef HELMWAVE_HAVE_RENDER
  if (options.figures)
    writeFigures(*options.figures, result, hull, modes, options, summary);
#endif
  if (options.json) {
    printJson(summary);
    return;
  }
  std::cout << hull.description << "\n  omega " << wave.omega << " rad/s, omega_e " << result.omegaE
            << " rad/s, heading " << options.headingDegrees << " deg, U " << speed << " m/s (Fn "
            << froudeNumber(speed, length) << ", " << result.discretisation.linearisation << ")\n"
            << "  fit over " << result.periodsUsed << " periods"
            << (result.settled ? "" : " (WARNING: transient not settled; results approximate)") << "\n";
  for (const auto& [name, value] : rao.items()) {
    std::cout << "  " << std::left << std::setw(8) << name << std::right << " amplitude " << std::setw(12)
              << value["amplitude"].get<double>() << (seakeeping::modeIndex(name) < 3 ? " m/m  " : " rad/m")
              << "  phase " << std::setw(8) << value["phase_deg"].get<double>() << " deg\n";
  }
}

void registerSeakeepingCommand(CLI::App& application) {
  auto options = std::make_shared<SeakeepingOptions>();
  CLI::App* command = application.add_subcommand(
      "seakeeping",
      "Motions of a hull in a regular wave (time-domain Rankine panel method; at forward speed linearised "
      "about the double-body flow by default, --free-surface).\n"
      "RAO phases are relative to the incident wave elevation at the origin (positive = lead).");
  HullOptionChoice hullChoice;
  hullChoice.kgUse = " (default: on the waterline)";
  addHullOptions(command, options->hull, hullChoice);
  auto* speed = command->add_option("--speed", options->speed, "forward speed U [m/s]");
  auto* froude = command->add_option("--froude", options->froude, "Froude number U / sqrt(g L)");
  speed->excludes(froude);
  auto* heading = command
                      ->add_option("--heading", options->headingDegrees,
                                   "wave heading relative to the ship [deg], 180 = head seas")
                      ->capture_default_str();
  command
      ->add_option(
          "--headings", options->headings,
          "several headings [deg] on one set-up: LIST or START:STOP:STEP; one assembly and "
          "factorisation and one multi-right-hand-side solve per step for all of them, so they need "
          "one encounter frequency (any headings at zero speed; chi and 360 - chi at forward speed); "
          "--json then gives \"headings\": one object per heading with heading_deg, rao, "
          "force_per_amplitude, settled and the drift keys")
      ->excludes(heading);
  auto* length = command->add_option("--wave-length", options->waveLength, "wave length [m] (deep water)");
  auto* omega = command->add_option("--omega", options->omega, "wave frequency [rad/s]");
  length->excludes(omega);
  command->add_option("--amplitude", options->amplitude,
                      "wave amplitude [m] (required for one frequency; --omega-range results are per unit "
                      "amplitude)");
  command->add_option("--omega-range", options->omegaRange,
                      "MIN:MAX:N wave frequencies [rad/s]: exciting forces from one wave-packet run with the "
                      "body fixed, and for the free --dofs the added mass and damping from one pulse run, "
                      "RAOs from the frequency-domain equation; curve defaults as radiation --omega-range "
                      "(docs/radiation-curves.md)");
  command
      ->add_option("--format", options->format,
                   "with --omega-range and --out: csv (default) or wamit (also helmwave.3 exciting forces "
                   "and helmwave.4 RAOs, WAMIT layout, ULEN = 1)")
      ->check(CLI::IsMember({"csv", "wamit"}));
  addFloatingBodyOptions(command, options->body);
  addWaterDensityOption(command, options->rho);
  addTimeDomainNumericsOptions(command, options->numerics,
                               "simulated encounter periods (not given: 14, and a record that has not "
                               "settled is extended 4 periods at a time up to 40; with --omega-range the "
                               "record cap)");
  command->add_option(
      "--out", options->out,
      "directory for result.json, timeseries.csv, the last-period fields as CSV (hull_pressure.csv, "
      "free_surface_elevation.csv, free_surface_panels.csv) and for ParaView: hull_NNN.vtp (dynamic pressure "
      "dynamic_pressure_Pa) and free_surface_NNN.vtp (elevation_m) per saved instant, seakeeping.pvd (the "
      "time series of both), hull_harmonic.vtp and free_surface_harmonic.vtp (first-harmonic amplitude and "
      "phase "
      "over the last period); with --omega-range: seakeeping-curve.csv, seakeeping-curve.json, "
      "packet-record.csv (the wave-packet force record) (and the "
      "WAMIT "
      "files of --format wamit)");
  command->add_option("--figures", options->figures,
                      "render wave_elevation.png (plan view at the last saved instant), wave_amplitude.png "
                      "(first-harmonic amplitude / zeta_a over the last period), hull_pressure_amplitude.png "
                      "and motions.png (time histories) to DIR, headless (no display needed)");
  command->add_flag(
      "--json", options->json,
      "print one JSON object: omega_e, rao {mode: {amplitude, phase_deg}}, ..., "
      "estimated_memory_bytes, estimated_seconds (the estimate printed on stderr before assembly)");
  command->callback([options, command]() {
    options->given = givenNumericFlags(command);
    runSeakeepingCommand(*options);
  });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(seakeeping, registerSeakeepingCommand);

}  // namespace helmwave::cli
