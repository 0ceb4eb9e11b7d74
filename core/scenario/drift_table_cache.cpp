#include "core/scenario/drift_table_cache.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "core/common/errors.hpp"

#ifndef HELMWAVE_VERSION
#define HELMWAVE_VERSION "unknown"
#endif

namespace helmwave::scenario {
namespace {

/// 64-bit FNV-1a over bytes, continued from `hash`.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = 14695981039346656037ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string hex(std::uint64_t value) {
  std::ostringstream text;
  text << std::hex << std::setw(16) << std::setfill('0') << value;
  return text.str();
}

/// Digest of the numbers of the floating body that a wave run reads.
std::string bodyDigest(const seakeeping::SeakeepingBody& body) {
  std::uint64_t hash = fnv1a(nullptr, 0);
  const auto add = [&hash](const auto& matrix) {
    const Eigen::MatrixXd values = matrix.template cast<double>();
    const Eigen::Index rows = values.rows();
    const Eigen::Index cols = values.cols();
    hash = fnv1a(&rows, sizeof rows, hash);
    hash = fnv1a(&cols, sizeof cols, hash);
    hash = fnv1a(values.data(), static_cast<std::size_t>(values.size()) * sizeof(double), hash);
  };
  add(body.wetted.mesh.centroids());
  add(body.wetted.mesh.normals());
  add(body.wetted.mesh.areas());
  for (const auto& waterline : body.wetted.waterlines)
    add(waterline);
  add(body.reference);
  add(body.mass);
  add(body.restoring);
  add(Eigen::Vector2d(body.length, body.rollDampingFraction));
  return hex(hash);
}

nlohmann::json numericsJson(const seakeeping::TimeDomainOptions& numerics) {
  // Every field that changes a row, except the slow state (speed, sway, yaw rate) that each row sets.
  const seakeeping::FreeSurfaceGridOptions& grid = numerics.grid;
  return {{"rho", numerics.rho},
          {"linearisation", seakeeping::linearisationName(numerics.linearisation)},
          {"convective_force", seakeeping::convectiveForceFormName(numerics.convectiveForce)},
          {"variable_slow_state", numerics.variableSlowState},
          {"solve_precision", numerics.solvePrecision == bem::SolvePrecision::Single ? "single" : "double"},
          {"grid",
           {{"panels_per_wavelength", grid.panelsPerWavelength},
            {"domain_wavelengths", grid.domainWavelengths},
            {"minimum_domain_lengths", grid.minimumDomainLengths},
            {"beach_wavelengths", grid.beachWavelengths},
            {"minimum_beach_lengths", grid.minimumBeachLengths},
            {"beach_strength", grid.beachStrength},
            {"growth_ratio", grid.growthRatio},
            {"panels_around", grid.panelsAround},
            {"first_spacing", grid.firstSpacing},
            {"first_spacing_at_most_segment", grid.firstSpacingAtMostSegment},
            {"fine_zone_distance", grid.fineZoneDistance},
            {"offset_rings", grid.offsetRings},
            {"arc_length_rings", grid.arcLengthRings}}},
          {"first_spacing_from_hull_row", numerics.firstSpacingFromHullRow},
          {"first_spacing_from_hull_row_at_zero_speed", numerics.firstSpacingFromHullRowAtZeroSpeed},
          {"steps_per_period", numerics.stepsPerPeriod},
          {"periods", numerics.periods},
          {"period_limit", numerics.periodLimit},
          {"ramp_periods", numerics.rampPeriods},
          {"steady_tolerance", numerics.steadyTolerance},
          {"minimum_fit_periods", numerics.minimumFitPeriods},
          {"stability_factor", numerics.stabilityFactor},
          {"forward_speed_step_fraction", numerics.forwardSpeedStepFraction},
          {"trapezoidal_velocity_damping", numerics.trapezoidalVelocityDamping},
          {"centred_free_surface_step", numerics.centredFreeSurfaceStep}};
}

std::optional<std::string> metadataValue(const coupling::DriftTable& table, const std::string& key) {
  for (const auto& [name, value] : table.metadata.other)
    if (name == key)
      return value;
  return std::nullopt;
}

}  // namespace

std::string driftTableCacheKey(const std::string& hullSpec, const seakeeping::SeakeepingBody& body,
                               const coupling::DriftTableRunSettings& settings,
                               const coupling::DriftTableGrid& grid) {
  nlohmann::json modes = nlohmann::json::array();
  for (const bool free : settings.modes.free)
    modes.push_back(free);
  const nlohmann::json key = {{"cache_revision", kDriftTableCacheRevision},
                              {"version", HELMWAVE_VERSION},
                              {"hull", hullSpec},
                              {"body", bodyDigest(body)},
                              {"free_modes", modes},
                              {"numerics", numericsJson(settings.numerics)},
                              {"amplitude_m", settings.amplitude},
                              {"length_m", settings.length},
                              {"beam_m", settings.beam},
                              {"speeds_m_s", grid.speeds},
                              {"headings_deg", grid.headingsDeg},
                              {"wave_lengths_m", grid.waveLengths},
                              {"drift_angles_deg", grid.driftAnglesDeg},
                              {"yaw_rates_rad_s", grid.yawRates}};
  return key.dump();
}

std::string driftTableCacheFileName(const std::string& key) {
  return "drift-table-" + hex(fnv1a(key.data(), key.size())) + ".csv";
}

std::filesystem::path driftTableCacheDirectory(const std::optional<std::filesystem::path>& given) {
  if (given)
    return *given;
  const auto environment = [](const char* name) -> std::optional<std::filesystem::path> {
    const char* value = std::getenv(name);
    if (value == nullptr || std::strlen(value) == 0)
      return std::nullopt;
    return std::filesystem::path(value);
  };
  if (const auto directory = environment("HELMWAVE_CACHE_DIR"))
    return *directory / "drift-tables";
  if (const auto directory = environment("XDG_CACHE_HOME"))
    return *directory / "helmwave" / "drift-tables";
  if (const auto home = environment("HOME"))
    return *home / ".cache" / "helmwave" / "drift-tables";
  throw InputError(
      "no cache directory for the drift table made on demand: set HELMWAVE_CACHE_DIR (or HOME), give "
      "--cache-dir DIR, or give a table file with --drift-table FILE");
}

namespace {

/// The cached table at file when its key is key; nothing for a missing, unreadable (e.g. truncated by hand)
/// or foreign file, which is then computed again.
std::optional<coupling::DriftTable> readCachedTable(const std::filesystem::path& file,
                                                    const std::string& key) {
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    return std::nullopt;
  try {
    coupling::DriftTable table = coupling::readDriftTable(file);
    if (metadataValue(table, "cache_key") == key)
      return table;
  } catch (const Error&) {
  }
  return std::nullopt;
}

/// The key of a request and its file in the cache directory.
std::pair<std::string, std::filesystem::path> cacheEntry(const std::filesystem::path& directory,
                                                         const std::string& hullSpec,
                                                         const seakeeping::SeakeepingBody& body,
                                                         const coupling::DriftTableRunSettings& settings,
                                                         const coupling::DriftTableGrid& grid) {
  std::string key = driftTableCacheKey(hullSpec, body, settings, grid);
  std::filesystem::path file = directory / driftTableCacheFileName(key);
  return {std::move(key), std::move(file)};
}

}  // namespace

DriftTableCacheStatus driftTableCacheStatus(const std::filesystem::path& directory,
                                            const std::string& hullSpec,
                                            const seakeeping::SeakeepingBody& body,
                                            const coupling::DriftTableRunSettings& settings,
                                            const coupling::DriftTableGrid& grid) {
  const auto [key, file] = cacheEntry(directory, hullSpec, body, settings, grid);
  DriftTableCacheStatus status;
  status.file = file;
  const std::vector<coupling::DriftTableRowRequest> requests = grid.rows();
  status.rows = requests.size();
  if (const std::optional<coupling::DriftTable> table = readCachedTable(status.file, key)) {
    status.rowsCached = static_cast<std::size_t>(std::count_if(
        requests.begin(), requests.end(), [&table](const coupling::DriftTableRowRequest& request) {
          return coupling::containsRow(*table, request);
        }));
  }
  return status;
}

CachedDriftTable cachedDriftTable(const std::filesystem::path& directory, const std::string& hullSpec,
                                  const seakeeping::SeakeepingBody& body,
                                  const coupling::DriftTableRunSettings& settings,
                                  const coupling::DriftTableGrid& grid,
                                  const coupling::DriftTableFillEvents& events) {
  const auto [key, file] = cacheEntry(directory, hullSpec, body, settings, grid);
  CachedDriftTable cached;
  cached.file = file;
  cached.rows = grid.rows().size();
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw FileError(directory.string() +
                    ": cannot create the drift-table cache directory: " + error.message());

  std::optional<coupling::DriftTable> stored = readCachedTable(cached.file, key);
  coupling::DriftTable table;
  if (stored) {
    table = std::move(*stored);
  } else {
    table = coupling::emptyDriftTable(hullSpec, body, settings, grid.maneuvering(),
                                      "helmwave table coupling, made on demand (docs/coupling.md)");
    table.metadata.other.emplace_back("cache_key", key);
  }
  cached.rowsReused = table.rows.size();
  coupling::DriftTableFillEvents fill = events;
  fill.rowAdded = [&](const coupling::DriftTable& current, const coupling::DriftTableRow& row) {
    coupling::writeDriftTable(current, cached.file);
    ++cached.rowsComputed;
    if (events.rowAdded)
      events.rowAdded(current, row);
  };
  coupling::fillDriftTable(table, body, settings, grid, fill);
  return cached;
}

}  // namespace helmwave::scenario
