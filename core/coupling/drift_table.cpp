#include "core/coupling/drift_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::coupling {
namespace {

// Column indices of the standard columns (order of driftTableColumns()).
enum Column : std::size_t {
  kSpeed,
  kHeading,
  kWaveLength,
  kOmega,
  kOmegaE,
  kDriftAngle,
  kYawRate,
  kAmplitude,
  kCxw,
  kCyw,
  kCnw,
  kSettled,
  kPeriodSpread,
  kColumnCount
};

// Axes of the interpolation grid.
enum Axis : std::size_t { kAxisSpeed, kAxisHeading, kAxisWaveLength, kAxisDriftAngle, kAxisYawRate };
constexpr const char* kAxisNames[] = {"speed", "heading", "wave length", "drift angle", "yaw rate"};
constexpr const char* kAxisColumns[] = {"speed_m_s", "heading_deg", "wave_length_m", "drift_angle_deg",
                                        "yaw_rate_rad_s"};
constexpr const char* kAxisUnits[] = {"m/s", "deg", "m", "deg", "rad/s"};

std::string trim(std::string text) {
  const auto notBlank = [](char c) { return c != ' ' && c != '\t'; };
  text.erase(std::find_if(text.rbegin(), text.rend(), notBlank).base(), text.end());
  text.erase(text.begin(), std::find_if(text.begin(), text.end(), notBlank));
  return text;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) {
    fields.push_back(trim(field));
  }
  if (!line.empty() && line.back() == ',') {
    fields.emplace_back();
  }
  return fields;
}

/// Shortest text that reads back as the same double.
std::string formatExact(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

/// A number for messages ("6.2", "175").
std::string formatShort(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

bool parseDouble(const std::string& text, double& value) {
  if (text.empty()) {
    return false;
  }
  const char* begin = text.data();
  if (*begin == '+') {
    ++begin;
  }
  const auto result = std::from_chars(begin, text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

/// "# key: value" -> (key, value); false when the comment is not of that form.
bool metadataLine(const std::string& comment, std::string& key, std::string& value) {
  const auto colon = comment.find(':');
  if (colon == std::string::npos || colon == 0) {
    return false;
  }
  key = trim(comment.substr(0, colon));
  if (key.empty() || !std::all_of(key.begin(), key.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
      })) {
    return false;
  }
  value = trim(comment.substr(colon + 1));
  return true;
}

/// Tolerance for "the same grid value" and "inside the range".
double tolerance(double a, double b) {
  return 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

/// Sorted distinct values (values closer than the tolerance are merged).
std::vector<double> distinct(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<double> out;
  for (double v : values) {
    if (out.empty() || v - out.back() > tolerance(v, out.back())) {
      out.push_back(v);
    }
  }
  return out;
}

std::size_t positionOf(const std::vector<double>& axis, double value) {
  const auto it = std::lower_bound(axis.begin(), axis.end(), value - tolerance(value, value));
  return static_cast<std::size_t>(it - axis.begin());
}

/// Heading in degrees wrapped to [0, 360).
double wrapDegrees(double degrees) {
  double wrapped = std::fmod(degrees, 360.0);
  if (wrapped < 0.0) {
    wrapped += 360.0;
  }
  return wrapped >= 360.0 - 1e-9 ? 0.0 : wrapped;
}

bool symmetricAboutZero(const std::vector<double>& axis) {
  return std::all_of(axis.begin(), axis.end(), [&](double v) {
    const std::size_t i = positionOf(axis, -v);
    return i < axis.size() && std::abs(axis[i] + v) <= tolerance(v, v);
  });
}

}  // namespace

const std::vector<std::string>& driftTableColumns() {
  static const std::vector<std::string> columns = {
      "speed_m_s",      "heading_deg", "wave_length_m", "omega_rad_s", "omega_e_rad_s", "drift_angle_deg",
      "yaw_rate_rad_s", "amplitude_m", "C_XW",          "C_YW",        "C_NW",          "settled",
      "period_spread"};
  return columns;
}

DriftTable parseDriftTable(const std::string& text, const std::string& origin) {
  DriftTable table;
  std::istringstream stream(text);
  std::string line;
  int lineNumber = 0;
  bool inMetadata = true;
  bool headerSeen = false;
  std::vector<std::string> metadataKeys;
  // Header position of each standard column (kColumnCount = absent) and of each extra column.
  std::vector<std::size_t> position(kColumnCount, kColumnCount);
  std::vector<std::size_t> extraPosition;
  std::size_t fieldCount = 0;
  auto where = [&]() { return origin + ":" + std::to_string(lineNumber) + ": "; };

  while (std::getline(stream, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    const std::string trimmed = trim(line);
    if (trimmed.empty()) {
      continue;
    }
    if (trimmed.front() == '#') {
      const std::string comment = trim(trimmed.substr(1));
      std::string key, value;
      if (comment.empty()) {
        inMetadata = false;  // a bare "#" ends the metadata block (the writer puts one before free comments)
        continue;
      }
      if (inMetadata && !headerSeen && metadataLine(comment, key, value)) {
        if (std::find(metadataKeys.begin(), metadataKeys.end(), key) != metadataKeys.end()) {
          throw FileError(where() + "metadata key '" + key + "' given twice");
        }
        metadataKeys.push_back(key);
        auto number = [&](double& target) {
          if (!parseDouble(value, target) || !std::isfinite(target) || !(target > 0.0)) {
            throw FileError(where() + "metadata '" + key + "' = '" + value + "' must be a number > 0");
          }
        };
        if (key == "format") {
          if (value != kDriftTableFormat) {
            throw FileError(where() + "format '" + value + "' is not supported (this version reads '" +
                            kDriftTableFormat + "')");
          }
        } else if (key == "hull") {
          table.metadata.hull = value;
        } else if (key == "length_m") {
          number(table.metadata.length);
        } else if (key == "beam_m") {
          number(table.metadata.beam);
        } else if (key == "rho_kg_m3") {
          number(table.metadata.density);
        } else if (key == "gravity") {
          number(table.metadata.gravity);
        } else {
          table.metadata.other.emplace_back(key, value);
        }
      } else {
        inMetadata = false;
        table.comments.push_back(comment);
      }
      continue;
    }
    if (!headerSeen) {
      headerSeen = true;
      for (const char* key : {"format", "hull", "length_m", "beam_m", "rho_kg_m3", "gravity"}) {
        if (std::find(metadataKeys.begin(), metadataKeys.end(), key) == metadataKeys.end()) {
          throw FileError(origin + ": metadata line '# " + key +
                          ": ...' is missing before the header (docs/coupling.md)");
        }
      }
      const std::vector<std::string> names = splitFields(trimmed);
      fieldCount = names.size();
      const auto& standard = driftTableColumns();
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i].empty()) {
          throw FileError(where() + "column " + std::to_string(i + 1) + " of the header has no name");
        }
        if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) !=
            names.begin() + static_cast<std::ptrdiff_t>(i)) {
          throw FileError(where() + "column '" + names[i] + "' appears twice in the header");
        }
        const auto it = std::find(standard.begin(), standard.end(), names[i]);
        if (it != standard.end()) {
          position[static_cast<std::size_t>(it - standard.begin())] = i;
        } else {
          table.extraColumns.push_back(names[i]);
          extraPosition.push_back(i);
        }
      }
      for (std::size_t c = 0; c < kColumnCount; ++c) {
        if (position[c] == kColumnCount && c != kDriftAngle && c != kYawRate) {
          throw FileError(where() + "the header has no column '" + standard[c] + "' (docs/coupling.md)");
        }
      }
      table.hasDriftAngle = position[kDriftAngle] != kColumnCount;
      table.hasYawRate = position[kYawRate] != kColumnCount;
      continue;
    }
    const std::vector<std::string> fields = splitFields(trimmed);
    if (fields.size() != fieldCount) {
      throw FileError(where() + "expected " + std::to_string(fieldCount) + " comma-separated values, got " +
                      std::to_string(fields.size()));
    }
    auto field = [&](std::size_t index, const std::string& name) {
      double value = 0.0;
      if (!parseDouble(fields[index], value)) {
        throw FileError(where() + "column '" + name + "': '" + fields[index] + "' is not a number");
      }
      if (!std::isfinite(value)) {
        throw FileError(where() + "column '" + name + "': non-finite value '" + fields[index] + "'");
      }
      return value;
    };
    const auto& standard = driftTableColumns();
    std::vector<double> values(kColumnCount, 0.0);
    for (std::size_t c = 0; c < kColumnCount; ++c) {
      if (position[c] != kColumnCount) {
        values[c] = field(position[c], standard[c]);
      }
    }
    auto require = [&](bool ok, std::size_t column, const char* rule) {
      if (!ok) {
        throw FileError(where() + "column '" + standard[column] + "' = " + fields[position[column]] +
                        " must be " + rule);
      }
    };
    require(values[kSpeed] >= 0.0, kSpeed, ">= 0");
    require(values[kWaveLength] > 0.0, kWaveLength, "> 0");
    require(values[kOmega] > 0.0, kOmega, "> 0");
    require(values[kAmplitude] >= 0.0, kAmplitude, ">= 0");
    require(values[kSettled] == 0.0 || values[kSettled] == 1.0, kSettled, "0 or 1");
    require(values[kPeriodSpread] >= 0.0, kPeriodSpread, ">= 0");
    DriftTableRow row;
    row.speed = values[kSpeed];
    row.headingDeg = values[kHeading];
    row.waveLength = values[kWaveLength];
    row.omega = values[kOmega];
    row.omegaE = values[kOmegaE];
    row.driftAngleDeg = values[kDriftAngle];
    row.yawRate = values[kYawRate];
    row.amplitude = values[kAmplitude];
    row.cxw = values[kCxw];
    row.cyw = values[kCyw];
    row.cnw = values[kCnw];
    row.settled = values[kSettled] == 1.0;
    row.periodSpread = values[kPeriodSpread];
    for (std::size_t e = 0; e < extraPosition.size(); ++e) {
      row.extras.push_back(field(extraPosition[e], table.extraColumns[e]));
    }
    table.rows.push_back(std::move(row));
  }
  if (!headerSeen) {
    throw FileError(origin + ": no header line (expected metadata comments, then the column names)");
  }
  if (table.rows.empty()) {
    throw FileError(origin + ": the drift table has no rows");
  }
  return table;
}

DriftTable readDriftTable(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    throw FileError(file.string() + ": cannot be read (drift table)");
  }
  std::ostringstream text;
  text << stream.rdbuf();
  return parseDriftTable(text.str(), file.string());
}

void writeDriftTable(const DriftTable& table, std::ostream& stream) {
  const auto& m = table.metadata;
  stream << "# format: " << kDriftTableFormat << '\n'
         << "# hull: " << m.hull << '\n'
         << "# length_m: " << formatExact(m.length) << '\n'
         << "# beam_m: " << formatExact(m.beam) << '\n'
         << "# rho_kg_m3: " << formatExact(m.density) << '\n'
         << "# gravity: " << formatExact(m.gravity) << '\n';
  for (const auto& [key, value] : m.other) {
    stream << "# " << key << ": " << value << '\n';
  }
  if (!table.comments.empty()) {
    stream << "#\n";  // ends the metadata block: a comment that looks like "key: value" stays a comment
    for (const auto& comment : table.comments) {
      stream << "# " << comment << '\n';
    }
  }
  const auto& columns = driftTableColumns();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    stream << (c == 0 ? "" : ",") << columns[c];
  }
  for (const auto& name : table.extraColumns) {
    stream << ',' << name;
  }
  stream << '\n';
  for (const auto& row : table.rows) {
    if (row.extras.size() != table.extraColumns.size()) {
      throw InputError("drift table: a row has " + std::to_string(row.extras.size()) + " extra values for " +
                       std::to_string(table.extraColumns.size()) + " extra columns");
    }
    const double values[] = {row.speed,  row.headingDeg,    row.waveLength, row.omega,
                             row.omegaE, row.driftAngleDeg, row.yawRate,    row.amplitude,
                             row.cxw,    row.cyw,           row.cnw};
    for (std::size_t c = 0; c < std::size(values); ++c) {
      stream << (c == 0 ? "" : ",") << formatExact(values[c]);
    }
    stream << ',' << (row.settled ? 1 : 0) << ',' << formatExact(row.periodSpread);
    for (double extra : row.extras) {
      stream << ',' << formatExact(extra);
    }
    stream << '\n';
  }
}

void writeDriftTable(const DriftTable& table, const std::filesystem::path& file) {
  writeFileAtomically(file, [&](std::ostream& stream) { writeDriftTable(table, stream); });
}

DriftTableInterpolator::DriftTableInterpolator(const DriftTable& table, std::string origin)
    : origin_(std::move(origin)), metadata_(table.metadata) {
  if (table.rows.empty()) {
    throw InputError(origin_ + ": the drift table has no rows");
  }
  auto coordinates = [](const DriftTableRow& row) {
    return std::array<double, 5>{row.speed, wrapDegrees(row.headingDeg), row.waveLength, row.driftAngleDeg,
                                 row.yawRate};
  };
  for (std::size_t a = 0; a < 5; ++a) {
    std::vector<double> values;
    for (const auto& row : table.rows) {
      values.push_back(coordinates(row)[a]);
    }
    axes_[a] = distinct(std::move(values));
  }
  const auto& headings = axes_[kAxisHeading];
  const double maxHeading = headings.back();
  if (maxHeading <= 180.0 + 1e-9) {
    if (headings.front() > 1e-9 || maxHeading < 180.0 - 1e-9) {
      throw InputError(origin_ + ": heading_deg covers " + formatShort(headings.front()) + "-" +
                       formatShort(maxHeading) +
                       " deg: a table must cover 0-180 deg (both ends; the other half is mirror-filled) or "
                       "the full circle");
    }
    if (!symmetricAboutZero(axes_[kAxisDriftAngle]) || !symmetricAboutZero(axes_[kAxisYawRate])) {
      throw InputError(
          origin_ +
          ": a table over 0-180 deg is mirror-filled (chi, beta, r) -> (360 - chi, -beta, -r), so "
          "its drift_angle_deg and yaw_rate_rad_s values must be symmetric about 0");
    }
    mirror_ = true;
  } else {
    double largestGap = 0.0;
    for (std::size_t i = 0; i + 1 < headings.size(); ++i) {
      largestGap = std::max(largestGap, headings[i + 1] - headings[i]);
    }
    const double wrapGap = headings.front() + 360.0 - maxHeading;
    if (wrapGap > largestGap + 1e-9) {
      throw InputError(
          origin_ + ": heading_deg covers " + formatShort(headings.front()) + "-" + formatShort(maxHeading) +
          " deg: the gap of " + formatShort(wrapGap) +
          " deg across 360 deg is wider than the table's spacing; give 0-180 deg (mirror-filled) "
          "or the full circle");
    }
  }

  std::size_t size = 1;
  for (const auto& axis : axes_) {
    size *= axis.size();
  }
  values_.assign(size, DriftCoefficients{});
  std::vector<std::size_t> rowOf(size, table.rows.size());
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const auto& row = table.rows[k];
    const auto point = coordinates(row);
    std::array<std::size_t, 5> i{};
    for (std::size_t a = 0; a < 5; ++a) {
      i[a] = positionOf(axes_[a], point[a]);
    }
    const std::size_t n = index(i);
    const DriftCoefficients c{row.cxw, row.cyw, row.cnw};
    if (rowOf[n] != table.rows.size()) {
      // Allowed only for 360 deg given as a copy of 0 deg, with the same values.
      const auto& other = table.rows[rowOf[n]];
      const bool copyOfZero = std::abs(std::abs(row.headingDeg - other.headingDeg) - 360.0) < 1e-9;
      const auto& v = values_[n];
      const bool same = std::abs(v.cxw - c.cxw) <= tolerance(v.cxw, c.cxw) &&
                        std::abs(v.cyw - c.cyw) <= tolerance(v.cyw, c.cyw) &&
                        std::abs(v.cnw - c.cnw) <= tolerance(v.cnw, c.cnw);
      if (!copyOfZero || !same) {
        std::ostringstream message;
        message << origin_ << ": data rows " << rowOf[n] + 1 << " and " << k + 1
                << " are the same grid point ("
                << "speed_m_s " << row.speed << ", heading_deg " << row.headingDeg << ", wave_length_m "
                << row.waveLength << ", drift_angle_deg " << row.driftAngleDeg << ", yaw_rate_rad_s "
                << row.yawRate << ")" << (copyOfZero ? " with different coefficients" : "");
        throw InputError(message.str());
      }
      continue;
    }
    rowOf[n] = k;
    values_[n] = c;
  }
  const auto missing = std::find(rowOf.begin(), rowOf.end(), table.rows.size());
  if (missing != rowOf.end()) {
    std::size_t rest = static_cast<std::size_t>(missing - rowOf.begin());
    std::array<std::size_t, 5> i{};
    for (std::size_t a = 5; a-- > 0;) {
      i[a] = rest % axes_[a].size();
      rest /= axes_[a].size();
    }
    std::ostringstream message;
    message << origin_ << ": the rows do not form a full grid; missing the point";
    for (std::size_t a = 0; a < 5; ++a) {
      message << (a == 0 ? " " : ", ") << kAxisColumns[a] << " " << axes_[a][i[a]];
    }
    message << " (" << table.rows.size() << " rows for a " << axes_[0].size();
    for (std::size_t a = 1; a < 5; ++a) {
      message << "x" << axes_[a].size();
    }
    message << " grid)";
    throw InputError(message.str());
  }
}

std::size_t DriftTableInterpolator::index(const std::array<std::size_t, 5>& i) const {
  std::size_t n = 0;
  for (std::size_t a = 0; a < 5; ++a) {
    n = n * axes_[a].size() + i[a];
  }
  return n;
}

void DriftTableInterpolator::warnOnce(std::size_t axis, bool above, double value) const {
  auto& flag = warned_[axis][above ? 1 : 0];
  if (flag) {
    return;
  }
  flag = true;
  const auto& grid = axes_[axis];
  std::ostringstream message;
  message << "drift table " << origin_ << ": " << kAxisNames[axis] << " " << value << " " << kAxisUnits[axis]
          << " is " << (above ? "above" : "below") << " the tabulated range " << grid.front();
  if (grid.size() > 1) {
    message << "-" << grid.back();
  }
  message << " " << kAxisUnits[axis] << "; the coefficients are clamped to the range end (warned once)";
  warnings_.push_back(message.str());
  if (sink_) {
    sink_(warnings_.back());
  }
}

DriftTableInterpolator::Bracket DriftTableInterpolator::bracket(std::size_t axis, double value) const {
  const auto& grid = axes_[axis];
  const bool tabulated = !(grid.size() == 1 && (axis == kAxisDriftAngle || axis == kAxisYawRate));
  if (value < grid.front() - tolerance(value, grid.front())) {
    if (tabulated) {
      warnOnce(axis, false, value);
    }
    return {0, 0, 0.0};
  }
  if (value > grid.back() + tolerance(value, grid.back())) {
    if (tabulated) {
      warnOnce(axis, true, value);
    }
    return {grid.size() - 1, grid.size() - 1, 0.0};
  }
  if (grid.size() == 1) {
    return {0, 0, 0.0};
  }
  auto high = static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), value) - grid.begin());
  high = std::clamp<std::size_t>(high, 1, grid.size() - 1);
  const std::size_t low = high - 1;
  const double weight = std::clamp((value - grid[low]) / (grid[high] - grid[low]), 0.0, 1.0);
  return {low, high, weight};
}

DriftTableInterpolator::Bracket DriftTableInterpolator::headingBracket(double headingDeg) const {
  const auto& grid = axes_[kAxisHeading];
  if (mirror_ || (headingDeg >= grid.front() && headingDeg <= grid.back())) {
    return bracket(kAxisHeading, headingDeg);  // inside the tabulated span: never clamped
  }
  // Periodic wrap between the last heading and the first + 360 deg.
  const double span = grid.front() + 360.0 - grid.back();
  const double offset =
      headingDeg >= grid.back() ? headingDeg - grid.back() : headingDeg + 360.0 - grid.back();
  return {grid.size() - 1, 0, std::clamp(offset / span, 0.0, 1.0)};
}

DriftCoefficients DriftTableInterpolator::at(const DriftTableQuery& query) const {
  double heading = wrapDegrees(radiansToDegrees(query.heading));
  double driftAngle = radiansToDegrees(query.driftAngle);
  double yawRate = query.yawRate;
  double mirrorSign = 1.0;
  if (mirror_ && heading > 180.0) {
    heading = 360.0 - heading;
    driftAngle = -driftAngle;
    yawRate = -yawRate;
    mirrorSign = -1.0;
  }
  const std::array<Bracket, 5> brackets = {
      bracket(kAxisSpeed, query.speed), headingBracket(heading), bracket(kAxisWaveLength, query.waveLength),
      bracket(kAxisDriftAngle, driftAngle), bracket(kAxisYawRate, yawRate)};
  DriftCoefficients sum;
  for (unsigned corner = 0; corner < 32; ++corner) {
    double weight = 1.0;
    std::array<std::size_t, 5> i{};
    for (std::size_t a = 0; a < 5; ++a) {
      const bool high = (corner >> a) & 1U;
      weight *= high ? brackets[a].weight : 1.0 - brackets[a].weight;
      i[a] = high ? brackets[a].high : brackets[a].low;
    }
    if (weight == 0.0) {
      continue;
    }
    const auto& c = values_[index(i)];
    sum.cxw += weight * c.cxw;
    sum.cyw += weight * c.cyw;
    sum.cnw += weight * c.cnw;
  }
  sum.cyw *= mirrorSign;
  sum.cnw *= mirrorSign;
  return sum;
}

}  // namespace helmwave::coupling
