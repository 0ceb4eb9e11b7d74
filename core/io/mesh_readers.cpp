#include "core/io/mesh_readers.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <unordered_map>

#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/mesh_checks.hpp"

namespace helmwave::io {
namespace {

std::string lowerCase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// A number for a message: 6 significant digits, no trailing zeros.
std::string shortNumber(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

/// Shortens a token for a message (garbage files can have very long "tokens").
std::string shownToken(const std::string& token) {
  std::string shown;
  for (char c : token.substr(0, 40)) {
    shown += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  return "'" + shown + (token.size() > 40 ? "...'" : "'");
}

/// Splits input into whitespace-separated tokens, remembering the line of each.
class TokenStream {
 public:
  TokenStream(std::istream& input, std::string fileName) : input_(input), fileName_(std::move(fileName)) {}

  /// The next line (without its end), or nullopt at the end of the input.
  std::optional<std::string> nextLine() {
    std::string line;
    if (!std::getline(input_, line)) {
      return std::nullopt;
    }
    ++line_;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    return line;
  }

  /// The next token, crossing line ends; nullopt at the end of the input.
  std::optional<std::string> nextToken() {
    while (position_ >= tokens_.size()) {
      const auto line = nextLine();
      if (!line) {
        return std::nullopt;
      }
      tokens_ = split(*line);
      position_ = 0;
    }
    return tokens_[position_++];
  }

  /// The tokens of the next non-blank line, or an empty vector at the end of the input. Discards
  /// what is left of the current line.
  std::vector<std::string> nextLineTokens() {
    position_ = tokens_.size();
    while (const auto line = nextLine()) {
      auto tokens = split(*line);
      if (!tokens.empty()) {
        return tokens;
      }
    }
    return {};
  }

  int line() const { return line_; }
  const std::string& fileName() const { return fileName_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw FileError(fileName_ + ", line " + std::to_string(line_) + ": " + what);
  }

  /// Parses token as a number (Fortran "1.0D+00" accepted); fails naming what when it is not one or is
  /// not finite.
  double number(const std::string& token, const std::string& what) const {
    std::string text = token;
    std::replace(text.begin(), text.end(), 'D', 'E');
    std::replace(text.begin(), text.end(), 'd', 'e');
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) {
      fail(what + " " + shownToken(token) + " is not a number");
    }
    if (!std::isfinite(value) || errno == ERANGE) {
      if (errno == ERANGE && std::isfinite(value)) {
        return 0.0;  // underflow to (nearly) zero is harmless
      }
      fail("non-finite " + what + " " + shownToken(token));
    }
    return value;
  }

  /// Parses token as an integer in [low, high].
  long long integer(const std::string& token, const std::string& what, long long low, long long high) const {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(token.c_str(), &end, 10);
    if (token.empty() || end != token.c_str() + token.size() || errno == ERANGE) {
      fail(what + " " + shownToken(token) + " is not an integer");
    }
    if (value < low || value > high) {
      fail(what + " = " + token + " is out of range [" + std::to_string(low) + ", " + std::to_string(high) +
           "]");
    }
    return value;
  }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> tokens;
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      tokens.push_back(word);
    }
    return tokens;
  }

  std::istream& input_;
  std::string fileName_;
  int line_ = 0;
  std::vector<std::string> tokens_;
  std::size_t position_ = 0;
};

/// A surface as read: independent corner lists, before merging.
struct PolygonSoup {
  std::vector<Eigen::RowVector3d> points;
  std::vector<mesh::Panel> panels;
  std::vector<int> lines;
};

/// Adds the mirror image of all panels so far in the plane axis = 0 (vertex order reversed so that
/// normals still point the same way relative to the body).
void addMirror(PolygonSoup& soup, int axis) {
  const int pointOffset = static_cast<int>(soup.points.size());
  const std::size_t panelCount = soup.panels.size();
  for (std::size_t i = 0; i < static_cast<std::size_t>(pointOffset); ++i) {
    Eigen::RowVector3d point = soup.points[i];
    point(axis) = -point(axis);
    soup.points.push_back(point);
  }
  for (std::size_t p = 0; p < panelCount; ++p) {
    mesh::Panel panel = soup.panels[p];
    for (int c = 0; c < panel.cornerCount(); ++c) {
      panel.vertices[static_cast<std::size_t>(c)] += pointOffset;
    }
    if (panel.isTriangle()) {
      std::swap(panel.vertices[1], panel.vertices[2]);
    } else {
      std::swap(panel.vertices[1], panel.vertices[3]);
    }
    soup.panels.push_back(panel);
    soup.lines.push_back(soup.lines[p]);
  }
}

std::string panelPlace(const std::string& fileName, const std::vector<int>& lines, Eigen::Index panel) {
  const int line = lines.empty() ? 0 : lines[static_cast<std::size_t>(panel)];
  if (line > 0) {
    return fileName + ", line " + std::to_string(line) + " (panel " + std::to_string(panel + 1) + ")";
  }
  return fileName + ", panel " + std::to_string(panel + 1);
}

/// For each point, the index of its representative among the distinct points (first occurrence order):
/// points closer than tolerance [m] are merged. Hash grid of cell size tolerance, neighbours searched.
std::vector<int> mergeCoincidentPoints(const std::vector<Eigen::RowVector3d>& points, double tolerance) {
  const double cell = tolerance > 0.0 ? tolerance : 1e-300;
  struct KeyHash {
    std::size_t operator()(const std::array<long long, 3>& key) const {
      return std::hash<long long>()(key[0] * 73856093LL ^ key[1] * 19349663LL ^ key[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<int>, KeyHash> grid;
  std::vector<int> representative(points.size(), -1);
  std::vector<Eigen::RowVector3d> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::RowVector3d& point = points[i];
    std::array<long long, 3> key{};
    for (int k = 0; k < 3; ++k) {
      key[static_cast<std::size_t>(k)] = static_cast<long long>(std::floor(point(k) / cell));
    }
    int match = -1;
    for (long long dx = -1; dx <= 1 && match < 0; ++dx) {
      for (long long dy = -1; dy <= 1 && match < 0; ++dy) {
        for (long long dz = -1; dz <= 1 && match < 0; ++dz) {
          const auto found = grid.find({{key[0] + dx, key[1] + dy, key[2] + dz}});
          if (found == grid.end()) {
            continue;
          }
          for (int candidate : found->second) {
            if ((kept[static_cast<std::size_t>(candidate)] - point).norm() <= tolerance) {
              match = candidate;
              break;
            }
          }
        }
      }
    }
    if (match < 0) {
      match = static_cast<int>(kept.size());
      kept.push_back(point);
      grid[key].push_back(match);
    }
    representative[i] = match;
  }
  return representative;
}

/// Merges coincident vertices (within kWeldRelative of the bounding-box diagonal), turns quads with a
/// repeated vertex into triangles, and rejects degenerate panels naming their line.
MeshFileContents finish(PolygonSoup soup, const std::string& fileName, std::string format,
                        std::vector<std::string> notes) {
  if (soup.panels.empty()) {
    throw FileError(fileName + ": the file holds no panels");
  }
  mesh::VertexMatrix vertices(static_cast<Eigen::Index>(soup.points.size()), 3);
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    vertices.row(static_cast<Eigen::Index>(i)) = soup.points[i];
  }
  for (Eigen::Index v : mesh::findNonFiniteVertices(vertices)) {
    throw FileError(fileName + ": vertex " + std::to_string(v + 1) + " has a non-finite coordinate");
  }
  const Eigen::Vector3d extent = vertices.colwise().maxCoeff() - vertices.colwise().minCoeff();
  const double diagonal = extent.norm();
  if (!std::isfinite(diagonal)) {
    throw FileError(fileName + ": coordinates are too large (the mesh extent overflows)");
  }
  const double farthest = vertices.cwiseAbs().maxCoeff();
  if (!(diagonal > 0.0)) {
    throw FileError(fileName + ": all vertices coincide (every panel is degenerate)");
  }
  if (farthest > 1e8 * diagonal) {
    throw FileError(fileName + ": coordinates up to " + std::to_string(farthest) +
                    " are far larger than the mesh extent " + std::to_string(diagonal) +
                    " (wrong units or garbage?)");
  }
  const double weldTolerance = kWeldRelative * diagonal;
  const std::vector<int> newIndex = mergeCoincidentPoints(soup.points, weldTolerance);
  int keptCount = 0;
  for (int index : newIndex) {
    keptCount = std::max(keptCount, index + 1);
  }
  mesh::VertexMatrix kept(keptCount, 3);
  std::vector<char> placed(static_cast<std::size_t>(keptCount), 0);
  int welded = 0;
  double weldedDistance = 0.0;
  for (std::size_t i = 0; i < newIndex.size(); ++i) {
    if (!placed[static_cast<std::size_t>(newIndex[i])]) {  // the first occurrence represents the others
      placed[static_cast<std::size_t>(newIndex[i])] = 1;
      kept.row(newIndex[i]) = soup.points[i];
    } else if (const double distance = (kept.row(newIndex[i]) - soup.points[i]).norm(); distance > 0.0) {
      ++welded;
      weldedDistance = std::max(weldedDistance, distance);
    }
  }
  if (welded > 0) {
    std::ostringstream note;
    note.precision(3);
    note << "welded " << welded << " near-coincident vertices (apart by up to " << weldedDistance
         << " in file units; tolerance " << weldTolerance << " = " << kWeldRelative << " of the mesh size)";
    notes.push_back(note.str());
  }
  std::vector<mesh::Panel> panels;
  panels.reserve(soup.panels.size());
  for (std::size_t p = 0; p < soup.panels.size(); ++p) {
    mesh::Panel panel = soup.panels[p];
    for (int c = 0; c < panel.cornerCount(); ++c) {
      auto& index = panel.vertices[static_cast<std::size_t>(c)];
      index = newIndex[static_cast<std::size_t>(index)];
    }
    std::vector<int> distinct;
    for (int c = 0; c < panel.cornerCount(); ++c) {
      const int v = panel.vertices[static_cast<std::size_t>(c)];
      if (std::find(distinct.begin(), distinct.end(), v) == distinct.end()) {
        distinct.push_back(v);
      }
    }
    if (distinct.size() < 3) {
      throw FileError(panelPlace(fileName, soup.lines, static_cast<Eigen::Index>(p)) +
                      ": degenerate panel (only " + std::to_string(distinct.size()) + " distinct vertices)");
    }
    panels.push_back(distinct.size() == 3
                         ? mesh::Panel::triangle(distinct[0], distinct[1], distinct[2])
                         : mesh::Panel::quad(distinct[0], distinct[1], distinct[2], distinct[3]));
  }
  MeshFileContents contents;
  contents.mesh = mesh::PanelMesh(std::move(kept), std::move(panels));
  const auto degenerate = mesh::findDegeneratePanels(contents.mesh);
  if (!degenerate.empty()) {
    throw FileError(panelPlace(fileName, soup.lines, degenerate.front()) + ": degenerate panel (area " +
                    std::to_string(contents.mesh.areas()(degenerate.front())) + " m^2 in file units)" +
                    (degenerate.size() > 1
                         ? "; " + std::to_string(degenerate.size()) + " degenerate panels in all"
                         : std::string()));
  }
  contents.format = std::move(format);
  contents.notes = std::move(notes);
  contents.sourceLines = std::move(soup.lines);
  return contents;
}

/// Opens path for reading, failing with a clear message for a missing, unreadable or empty file.
std::ifstream openForReading(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw FileError(path.string() + ": no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw FileError(path.string() + ": is a directory, not a mesh file");
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    throw FileError(path.string() + ": cannot be opened for reading (permission denied?)");
  }
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size == 0) {
    throw FileError(path.string() + ": the file is empty");
  }
  return stream;
}

}  // namespace

MeshFileContents parseGdf(std::istream& input, const std::string& fileName) {
  TokenStream tokens(input, fileName);
  if (!tokens.nextLine()) {
    throw FileError(fileName + ": the file is empty");
  }
  std::vector<std::string> notes;
  auto header = tokens.nextLineTokens();
  if (header.size() < 2) {
    tokens.fail(header.empty() ? "file ends before the 'ULEN GRAV' line"
                               : "expected 'ULEN GRAV' (two numbers)");
  }
  const double ulen = tokens.number(header[0], "ULEN");
  tokens.number(header[1], "GRAV");
  if (!(ulen > 0.0)) {
    tokens.fail("ULEN must be positive (got " + header[0] + ")");
  }
  header = tokens.nextLineTokens();
  if (header.size() < 2) {
    tokens.fail(header.empty() ? "file ends before the 'ISX ISY' line" : "expected 'ISX ISY' (two integers)");
  }
  const bool isx = tokens.integer(header[0], "ISX", 0, 1) == 1;
  const bool isy = tokens.integer(header[1], "ISY", 0, 1) == 1;
  header = tokens.nextLineTokens();
  if (header.empty()) {
    tokens.fail("file ends before the NPAN line");
  }
  // Higher-order GDF: "NPATCH IGDEF" with IGDEF != 0 (B-splines, or IGDEF < 0: a patch subroutine or its
  // table), followed by an NLINES line. Low order has NPAN alone (or IGDEF = 0).
  if (header.size() >= 2) {
    char* end = nullptr;
    const long long igdef = std::strtoll(header[1].c_str(), &end, 10);
    if (end == header[1].c_str() + header[1].size() && igdef != 0) {
      tokens.fail(
          "higher-order GDF (NPATCH " + header[0] + ", IGDEF = " + header[1] +
          ") is not supported: Helmwave reads low-order GDF (4 vertices per panel). Export the "
          "panels of the geometry (e.g. WAMIT's low-order .gdf, a NEMOH .dat or an STL) and load that");
    }
  }
  const long long declared = tokens.integer(header[0], "NPAN", 1, 1'000'000'000'000'000LL);
  const int npanLine = tokens.line();
  PolygonSoup soup;
  // Never trust NPAN for an allocation: reserve at most what a plausible file holds.
  soup.panels.reserve(static_cast<std::size_t>(std::min<long long>(declared, 1 << 16)));
  for (long long p = 0; p < declared; ++p) {
    int firstLine = 0;
    std::array<Eigen::RowVector3d, 4> corners;
    for (int k = 0; k < 12; ++k) {
      const auto token = tokens.nextToken();
      if (!token) {
        throw FileError(fileName + ", line " + std::to_string(tokens.line()) + ": the file ends in panel " +
                        std::to_string(p + 1) + " of NPAN = " + std::to_string(declared) + " (line " +
                        std::to_string(npanLine) + "): " + std::to_string(p) + " complete panels, " +
                        std::to_string(k) + " of 12 numbers of the next (truncated file?)");
      }
      if (k == 0) {
        firstLine = tokens.line();
      }
      corners[static_cast<std::size_t>(k / 3)](k % 3) =
          tokens.number(*token, "coordinate " + std::string(1, "xyz"[k % 3]) + " of vertex " +
                                    std::to_string(k / 3 + 1) + " of panel " + std::to_string(p + 1));
    }
    const int base = static_cast<int>(soup.points.size());
    for (const auto& corner : corners) {
      soup.points.push_back(corner);
    }
    soup.panels.push_back(mesh::Panel::quad(base, base + 1, base + 2, base + 3));
    soup.lines.push_back(firstLine);
  }
  if (tokens.nextToken()) {
    notes.push_back(fileName + ": text after the " + std::to_string(declared) + " panels (line " +
                    std::to_string(tokens.line()) + ") ignored");
  }
  if (isx) {
    addMirror(soup, 0);
    notes.push_back("ISX = 1: mirror copy in the plane x = 0 added");
  }
  if (isy) {
    addMirror(soup, 1);
    notes.push_back("ISY = 1: mirror copy in the plane y = 0 added");
  }
  return finish(std::move(soup), fileName, "WAMIT GDF", std::move(notes));
}

MeshFileContents parseNemoh(std::istream& input, const std::string& fileName) {
  TokenStream tokens(input, fileName);
  auto fields = tokens.nextLineTokens();
  if (fields.empty()) {
    throw FileError(fileName + ": the file is empty");
  }
  if (fields.size() < 2 || fields[0] != "2") {
    tokens.fail("a NEMOH mesh starts with the line '2 ISYM' (got " + shownToken(fields[0]) + ")");
  }
  const bool symmetric = tokens.integer(fields[1], "ISYM", 0, 1) == 1;
  PolygonSoup soup;
  std::unordered_map<long long, int> indexOfId;
  while (true) {
    fields = tokens.nextLineTokens();
    if (fields.empty()) {
      throw FileError(
          fileName + ", line " + std::to_string(tokens.line()) +
          ": the file ends in the vertex list, before its end line '0 0. 0. 0.' (truncated file?)");
    }
    const long long id = tokens.integer(fields[0], "vertex id", 0, 2'000'000'000LL);
    if (id == 0) {
      break;
    }
    if (fields.size() < 4) {
      tokens.fail("vertex " + fields[0] + " needs 'id x y z' but the line has " +
                  std::to_string(fields.size()) + " numbers (truncated?)");
    }
    Eigen::RowVector3d point;
    for (int k = 0; k < 3; ++k) {
      point(k) = tokens.number(fields[static_cast<std::size_t>(k + 1)],
                               "coordinate " + std::string(1, "xyz"[k]) + " of vertex " + fields[0]);
    }
    if (!indexOfId.emplace(id, static_cast<int>(soup.points.size())).second) {
      tokens.fail("vertex id " + fields[0] + " is used twice");
    }
    soup.points.push_back(point);
  }
  while (true) {
    fields = tokens.nextLineTokens();
    if (fields.empty()) {
      throw FileError(fileName + ", line " + std::to_string(tokens.line()) +
                      ": the file ends in the panel list, before its end line '0 0 0 0' (truncated file?)");
    }
    if (fields.size() < 4) {
      tokens.fail("a panel needs 4 vertex ids but the line has " + std::to_string(fields.size()) +
                  " (truncated?)");
    }
    std::array<int, 4> corners{};
    bool end = true;
    for (int k = 0; k < 4; ++k) {
      const long long id =
          tokens.integer(fields[static_cast<std::size_t>(k)], "vertex id", 0, 2'000'000'000LL);
      end = end && id == 0;
      if (id == 0) {
        corners[static_cast<std::size_t>(k)] = -1;
        continue;
      }
      const auto found = indexOfId.find(id);
      if (found == indexOfId.end()) {
        tokens.fail("panel " + std::to_string(soup.panels.size() + 1) + " refers to vertex " +
                    fields[static_cast<std::size_t>(k)] + ", which the vertex list does not define");
      }
      corners[static_cast<std::size_t>(k)] = found->second;
    }
    if (end) {
      break;
    }
    for (int c : corners) {
      if (c < 0) {
        tokens.fail("panel " + std::to_string(soup.panels.size() + 1) + " mixes vertex id 0 with real ids");
      }
    }
    soup.panels.push_back(mesh::Panel::quad(corners[0], corners[1], corners[2], corners[3]));
    soup.lines.push_back(tokens.line());
  }
  std::vector<std::string> notes;
  if (symmetric) {
    addMirror(soup, 1);
    notes.push_back("ISYM = 1: mirror copy in the plane y = 0 added");
  }
  return finish(std::move(soup), fileName, "NEMOH", std::move(notes));
}

namespace {

/// One property of a PLY element: a scalar, or a list with its count and item types.
struct PlyProperty {
  std::string name;
  std::string type;
  bool isList = false;
  std::string countType;
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

int plyTypeSize(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") {
    return 8;
  }
  return 0;
}

/// Reads the values of a PLY body, ASCII or binary, one at a time.
class PlyBody {
 public:
  PlyBody(const std::string& text, std::size_t offset, std::string format, std::string fileName,
          int firstLine)
      : text_(text),
        offset_(offset),
        format_(std::move(format)),
        fileName_(std::move(fileName)),
        line_(firstLine) {}

  double next(const std::string& type, const std::string& what) {
    if (format_ == "ascii") {
      return nextAscii(what);
    }
    const int size = plyTypeSize(type);
    if (offset_ + static_cast<std::size_t>(size) > text_.size()) {
      throw FileError(fileName_ + ": the binary PLY data ends in " + what + " (truncated file?)");
    }
    unsigned char bytes[8];
    for (int k = 0; k < size; ++k) {
      const auto index = static_cast<std::size_t>(format_ == "binary_little_endian" ? k : size - 1 - k);
      bytes[index] = static_cast<unsigned char>(text_[offset_ + static_cast<std::size_t>(k)]);
    }
    offset_ += static_cast<std::size_t>(size);
    std::uint64_t bits = 0;
    for (int k = size - 1; k >= 0; --k) {
      bits = (bits << 8) | bytes[k];
    }
    if (type == "float" || type == "float32") {
      float value = 0.0f;
      const auto narrow = static_cast<std::uint32_t>(bits);
      std::memcpy(&value, &narrow, sizeof(value));
      return value;
    }
    if (type == "double" || type == "float64") {
      double value = 0.0;
      std::memcpy(&value, &bits, sizeof(value));
      return value;
    }
    const bool isSigned = type == "char" || type == "int8" || type == "short" || type == "int16" ||
                          type == "int" || type == "int32";
    if (isSigned && size < 8 && (bits >> (8 * size - 1)) != 0) {
      return static_cast<double>(static_cast<std::int64_t>(bits) - (std::int64_t{1} << (8 * size)));
    }
    return static_cast<double>(bits);
  }

  const std::string& fileName() const { return fileName_; }
  int line() const { return line_; }

 private:
  double nextAscii(const std::string& what) {
    while (offset_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[offset_]))) {
      line_ += text_[offset_] == '\n' ? 1 : 0;
      ++offset_;
    }
    const std::size_t start = offset_;
    while (offset_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[offset_]))) {
      ++offset_;
    }
    if (start == offset_) {
      throw FileError(fileName_ + ", line " + std::to_string(line_) + ": the file ends in " + what +
                      " (truncated file?)");
    }
    const std::string token = text_.substr(start, offset_ - start);
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size()) {
      throw FileError(fileName_ + ", line " + std::to_string(line_) + ": " + what + " " + shownToken(token) +
                      " is not a number");
    }
    return value;
  }

  const std::string& text_;
  std::size_t offset_;
  std::string format_;
  std::string fileName_;
  int line_;
};

}  // namespace

MeshFileContents readPly(const std::filesystem::path& path) {
  std::ifstream stream = openForReading(path);
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  return parsePly(buffer.str(), path.string());
}

MeshFileContents parsePly(const std::string& text, const std::string& name) {
  static const std::vector<std::string> types = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                                 "float", "double", "int8",    "uint8",  "int16", "uint16",
                                                 "int32", "uint32", "float32", "float64"};
  const auto isType = [&](const std::string& word) {
    return std::find(types.begin(), types.end(), word) != types.end();
  };
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t offset = 0;
  int number = 0;
  while (true) {
    ++number;
    const std::size_t end = text.find('\n', offset);
    if (end == std::string::npos) {
      throw FileError(name + ", line " + std::to_string(number) +
                      ": the PLY header is incomplete (the file ends inside it; truncated file?)");
    }
    std::string line = text.substr(offset, end - offset);
    offset = end + 1;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    std::istringstream words(line);
    std::vector<std::string> word;
    for (std::string w; words >> w;) {
      word.push_back(w);
    }
    const auto fail = [&](const std::string& what) {
      throw FileError(name + ", line " + std::to_string(number) + ": " + what + " (got " + shownToken(line) +
                      ")");
    };
    if (number == 1) {
      if (line != "ply") {
        fail("a PLY file starts with the line 'ply'");
      }
      continue;
    }
    if (!word.empty() && (word[0] == "comment" || word[0] == "obj_info")) {
      continue;
    }
    if (word.size() == 1 && word[0] == "end_header") {
      break;
    }
    if (word.size() == 3 && word[0] == "format" && word[2] == "1.0" &&
        (word[1] == "ascii" || word[1] == "binary_little_endian" || word[1] == "binary_big_endian")) {
      format = word[1];
    } else if (word.size() == 3 && word[0] == "element" && !word[2].empty() &&
               word[2].find_first_not_of("0123456789") == std::string::npos && word[2].size() <= 10) {
      elements.push_back(PlyElement{word[1], static_cast<std::size_t>(std::stoull(word[2])), {}});
    } else if (!elements.empty() && word.size() == 3 && word[0] == "property" && isType(word[1])) {
      elements.back().properties.push_back(PlyProperty{word[2], word[1], false, {}});
    } else if (!elements.empty() && word.size() == 5 && word[0] == "property" && word[1] == "list" &&
               isType(word[2]) && isType(word[3])) {
      elements.back().properties.push_back(PlyProperty{word[4], word[3], true, word[2]});
    } else {
      fail("not a valid PLY header line");
    }
  }
  if (format.empty()) {
    throw FileError(name + ": the PLY header has no 'format' line");
  }
  PlyBody body(text, offset, format, name, number + 1);
  PolygonSoup soup;
  std::vector<std::string> notes;
  std::size_t fans = 0;
  bool haveVertices = false;
  // A record takes at least one byte (binary) or two characters (ASCII): never reserve beyond the file.
  const std::size_t plausible = text.size() - offset;
  for (const PlyElement& element : elements) {
    const bool isVertex = element.name == "vertex";
    const bool isFace = element.name == "face";
    int xyz[3] = {-1, -1, -1};
    int indices = -1;
    for (std::size_t k = 0; k < element.properties.size(); ++k) {
      const std::string& property = element.properties[k].name;
      for (int axis = 0; axis < 3; ++axis) {
        if (property == std::string(1, "xyz"[axis])) {
          xyz[axis] = static_cast<int>(k);
        }
      }
      if (element.properties[k].isList && (property == "vertex_indices" || property == "vertex_index")) {
        indices = static_cast<int>(k);
      }
    }
    if (element.count > 0 && (element.properties.empty() || element.count > plausible)) {
      throw FileError(name + ": the PLY header promises " + std::to_string(element.count) + " " +
                      element.name + " records, more than the file can hold (truncated file or bad header?)");
    }
    if (isVertex) {
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) {
        throw FileError(name + ": the PLY vertex element has no x, y and z properties");
      }
      soup.points.reserve(element.count);
      haveVertices = true;
    }
    if (isFace && indices < 0) {
      throw FileError(name + ": the PLY face element has no vertex_indices list");
    }
    if (isFace && !haveVertices) {
      throw FileError(name + ": the PLY faces come before the vertices");
    }
    for (std::size_t record = 0; record < element.count; ++record) {
      Eigen::RowVector3d point = Eigen::RowVector3d::Zero();
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& property = element.properties[k];
        const std::string what =
            element.name + " " + std::to_string(record + 1) + " property " + property.name;
        if (!property.isList) {
          const double value = body.next(property.type, what);
          for (int axis = 0; axis < 3; ++axis) {
            if (isVertex && xyz[axis] == static_cast<int>(k)) {
              if (!std::isfinite(value)) {
                throw FileError(name + ", line " + std::to_string(body.line()) +
                                ": non-finite coordinate in " + what);
              }
              point(axis) = value;
            }
          }
          continue;
        }
        const double countValue = body.next(property.countType, what + " count");
        if (!(countValue >= 0.0) || countValue > 1000.0 || countValue != std::floor(countValue)) {
          throw FileError(name + ", line " + std::to_string(body.line()) + ": " + what + " count " +
                          shortNumber(countValue) + " is not a plausible number of corners");
        }
        std::vector<int> corners;
        for (int c = 0; c < static_cast<int>(countValue); ++c) {
          const double index = body.next(property.type, what);
          if (isFace && static_cast<int>(k) == indices &&
              (!(index >= 0.0) || index >= static_cast<double>(soup.points.size()) ||
               index != std::floor(index))) {
            throw FileError(name + ", line " + std::to_string(body.line()) + ": face " +
                            std::to_string(record + 1) + " refers to vertex " + shortNumber(index) +
                            ", but the file has " + std::to_string(soup.points.size()) + " vertices");
          }
          corners.push_back(static_cast<int>(index));
        }
        if (!isFace || static_cast<int>(k) != indices) {
          continue;
        }
        if (corners.size() < 3) {
          throw FileError(name + ", line " + std::to_string(body.line()) + ": face " +
                          std::to_string(record + 1) + " has " + std::to_string(corners.size()) +
                          " corners (a panel needs 3 or 4)");
        }
        if (corners.size() <= 4) {
          soup.panels.push_back(corners.size() == 3
                                    ? mesh::Panel::triangle(corners[0], corners[1], corners[2])
                                    : mesh::Panel::quad(corners[0], corners[1], corners[2], corners[3]));
          soup.lines.push_back(format == "ascii" ? body.line() : 0);
        } else {
          ++fans;
          for (std::size_t c = 1; c + 1 < corners.size(); ++c) {
            soup.panels.push_back(mesh::Panel::triangle(corners[0], corners[c], corners[c + 1]));
            soup.lines.push_back(format == "ascii" ? body.line() : 0);
          }
        }
      }
      if (isVertex) {
        soup.points.push_back(point);
      }
    }
  }
  if (fans > 0) {
    notes.push_back(name + ": " + std::to_string(fans) +
                    " faces with more than 4 corners split into triangle fans (assumes convex faces)");
  }
  if (!haveVertices || soup.panels.empty()) {
    throw FileError(name + ": the file holds no faces (empty or not a surface mesh)");
  }
  return finish(std::move(soup), name, "PLY", std::move(notes));
}

MeshFileContents readWithAssimp(const std::filesystem::path& path) {
  openForReading(path);
  const std::string name = path.string();
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(name, aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    const std::string reason = importer.GetErrorString();
    if (reason.find("mNumMeshes is 0") != std::string::npos) {
      throw FileError(name + ": the file holds no faces (empty or not a surface mesh)");
    }
    throw FileError(name + ": cannot be read as a mesh (" + reason + ")");
  }
  bool needsTriangulation = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      needsTriangulation = needsTriangulation || part->mFaces[f].mNumIndices > 4;
    }
  }
  std::vector<std::string> notes;
  if (needsTriangulation) {
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
    if (scene == nullptr) {
      throw FileError(name + ": polygons with more than 4 corners cannot be triangulated (" +
                      importer.GetErrorString() + ")");
    }
    notes.push_back(name + ": polygons with more than 4 corners found; the whole mesh was triangulated");
  }
  PolygonSoup soup;
  std::size_t skipped = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = static_cast<int>(soup.points.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& point = part->mVertices[v];
      soup.points.emplace_back(point.x, point.y, point.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices < 3) {
        ++skipped;
        continue;
      }
      const auto corner = [&](unsigned k) { return base + static_cast<int>(face.mIndices[k]); };
      soup.panels.push_back(face.mNumIndices == 3
                                ? mesh::Panel::triangle(corner(0), corner(1), corner(2))
                                : mesh::Panel::quad(corner(0), corner(1), corner(2), corner(3)));
      soup.lines.push_back(0);
    }
  }
  if (skipped > 0) {
    notes.push_back(name + ": " + std::to_string(skipped) + " points or lines ignored");
  }
  if (soup.panels.empty()) {
    throw FileError(name + ": the file holds no faces (empty or not a surface mesh)");
  }
  std::string format = lowerCase(path.extension().string());
  if (!format.empty()) {
    format = format.substr(1);
  }
  std::transform(format.begin(), format.end(), format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return finish(std::move(soup), name, format, std::move(notes));
}

namespace {

/// A minimal reader of the XML that writeVtp produces: elements found by tag name, attributes by name.
class VtpText {
 public:
  VtpText(std::string text, std::string fileName) : text_(std::move(text)), fileName_(std::move(fileName)) {}

  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    const auto line =
        1 + std::count(text_.begin(),
                       text_.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text_.size())), '\n');
    throw FileError(fileName_ + ", line " + std::to_string(line) + ": " + what);
  }

  /// Offset of the next "<tag" at or after from (followed by a space, '>' or '/'), or npos.
  std::size_t findTag(const std::string& tag, std::size_t from, std::size_t until = std::string::npos) const {
    std::size_t at = from;
    while ((at = text_.find("<" + tag, at)) != std::string::npos && at < until) {
      const char next = at + tag.size() + 1 < text_.size() ? text_[at + tag.size() + 1] : '>';
      if (next == ' ' || next == '>' || next == '/' || next == '\n' || next == '\t') {
        return at;
      }
      ++at;
    }
    return std::string::npos;
  }

  /// The value of attribute name in the start tag at offset tag, or "" when absent.
  std::string attribute(std::size_t tag, const std::string& name) const {
    const std::size_t end = text_.find('>', tag);
    const std::string head = text_.substr(tag, end == std::string::npos ? std::string::npos : end - tag);
    const std::size_t at = head.find(" " + name + "=\"");
    if (at == std::string::npos) {
      return {};
    }
    const std::size_t start = at + name.size() + 3;
    const std::size_t close = head.find('"', start);
    return close == std::string::npos ? std::string() : head.substr(start, close - start);
  }

  /// The numbers between the start tag at offset tag and the next "</DataArray>".
  std::vector<double> numbers(std::size_t tag) const {
    const std::string format = attribute(tag, "format");
    if (format != "ascii") {
      fail(tag, "DataArray format '" + format + "' is not supported (only ASCII .vtp files can be read)");
    }
    const std::size_t start = text_.find('>', tag);
    const std::size_t end = text_.find("</DataArray>", tag);
    if (start == std::string::npos || end == std::string::npos) {
      fail(tag, "DataArray is not closed (truncated file?)");
    }
    std::vector<double> values;
    std::istringstream stream(text_.substr(start + 1, end - start - 1));
    std::string token;
    while (stream >> token) {
      const auto value = parseFiniteDouble(token);
      if (!value) {
        fail(tag, "value " + shownToken(token) + " in DataArray '" + attribute(tag, "Name") +
                      "' is not a finite number");
      }
      values.push_back(*value);
    }
    return values;
  }

  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::string fileName_;
};

std::size_t countOf(const VtpText& vtp, std::size_t tag, const std::string& name) {
  const std::string text = vtp.attribute(tag, name);
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || value < 0) {
    vtp.fail(tag, "attribute " + name + "=\"" + text + "\" is not a count");
  }
  return static_cast<std::size_t>(value);
}

}  // namespace

MeshFileContents readVtp(const std::filesystem::path& path, PanelFields* fields) {
  std::ifstream stream = openForReading(path);
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  const VtpText vtp(buffer.str(), path.string());
  const std::size_t piece = vtp.findTag("Piece", 0);
  if (vtp.text().find("<VTKFile") == std::string::npos ||
      vtp.attribute(vtp.text().find("<VTKFile"), "type") != "PolyData" || piece == std::string::npos) {
    throw FileError(path.string() +
                    ": not a VTK XML PolyData file (no <VTKFile type=\"PolyData\"> with a <Piece>)");
  }
  const std::size_t pointCount = countOf(vtp, piece, "NumberOfPoints");
  const std::size_t polyCount = countOf(vtp, piece, "NumberOfPolys");
  const std::size_t pointsTag = vtp.findTag("Points", piece);
  const std::size_t pointsArray =
      pointsTag == std::string::npos ? pointsTag : vtp.findTag("DataArray", pointsTag);
  if (pointsArray == std::string::npos) {
    vtp.fail(piece, "the Piece has no <Points> DataArray");
  }
  const std::vector<double> coordinates = vtp.numbers(pointsArray);
  if (coordinates.size() != 3 * pointCount) {
    vtp.fail(pointsArray, "Points holds " + std::to_string(coordinates.size()) + " numbers, expected 3 x " +
                              std::to_string(pointCount));
  }
  const std::size_t polysTag = vtp.findTag("Polys", piece);
  const std::size_t polysEnd =
      polysTag == std::string::npos ? polysTag : vtp.text().find("</Polys>", polysTag);
  std::vector<double> connectivity;
  std::vector<double> offsets;
  for (std::size_t at = polysTag == std::string::npos ? polysTag
                                                      : vtp.findTag("DataArray", polysTag, polysEnd);
       at != std::string::npos; at = vtp.findTag("DataArray", at + 1, polysEnd)) {
    const std::string name = vtp.attribute(at, "Name");
    if (name == "connectivity") {
      connectivity = vtp.numbers(at);
    } else if (name == "offsets") {
      offsets = vtp.numbers(at);
    }
  }
  if (polysTag == std::string::npos || offsets.size() != polyCount) {
    vtp.fail(piece,
             "expected " + std::to_string(polyCount) + " polygons in <Polys> (connectivity and offsets)");
  }
  PolygonSoup soup;
  for (std::size_t i = 0; i < pointCount; ++i) {
    soup.points.emplace_back(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
  }
  std::size_t begin = 0;
  for (std::size_t p = 0; p < polyCount; ++p) {
    const double endValue = offsets[p];
    if (!(endValue >= static_cast<double>(begin)) || endValue > static_cast<double>(connectivity.size())) {
      vtp.fail(polysTag, "offset " + std::to_string(p + 1) + " is out of order or beyond the connectivity");
    }
    const auto end = static_cast<std::size_t>(endValue);
    if (end - begin < 3 || end - begin > 4) {
      vtp.fail(polysTag, "polygon " + std::to_string(p + 1) + " has " + std::to_string(end - begin) +
                             " corners (panels have 3 or 4)");
    }
    std::array<int, 4> corners{{-1, -1, -1, -1}};
    for (std::size_t k = begin; k < end; ++k) {
      const double index = connectivity[k];
      if (!(index >= 0.0) || index >= static_cast<double>(pointCount) || index != std::floor(index)) {
        vtp.fail(polysTag, "polygon " + std::to_string(p + 1) + " refers to point " + shortNumber(index) +
                               " of " + std::to_string(pointCount));
      }
      corners[k - begin] = static_cast<int>(index);
    }
    soup.panels.push_back(mesh::Panel{corners});
    soup.lines.push_back(0);
    begin = end;
  }
  MeshFileContents contents = finish(std::move(soup), path.string(), "VTP", {});
  if (fields != nullptr) {
    const std::size_t cellData = vtp.findTag("CellData", piece);
    const std::size_t cellEnd =
        cellData == std::string::npos ? cellData : vtp.text().find("</CellData>", cellData);
    for (std::size_t at = cellData == std::string::npos ? cellData
                                                        : vtp.findTag("DataArray", cellData, cellEnd);
         at != std::string::npos; at = vtp.findTag("DataArray", at + 1, cellEnd)) {
      const std::string name = vtp.attribute(at, "Name");
      const std::string components = vtp.attribute(at, "NumberOfComponents");
      const std::vector<double> values = vtp.numbers(at);
      const std::size_t width = components.empty() || components == "1" ? 1 : components == "3" ? 3 : 0;
      if (width == 0 || values.size() != width * polyCount) {
        vtp.fail(at, "cell data '" + name + "' has " + std::to_string(values.size()) + " values for " +
                         std::to_string(polyCount) + " panels");
      }
      if (width == 1) {
        fields->scalars[name] =
            Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(polyCount));
      } else {
        Eigen::MatrixX3d rows(static_cast<Eigen::Index>(polyCount), 3);
        for (std::size_t p = 0; p < polyCount; ++p) {
          rows.row(static_cast<Eigen::Index>(p)) << values[3 * p], values[3 * p + 1], values[3 * p + 2];
        }
        fields->vectors[name] = rows;
      }
    }
  }
  return contents;
}

MeshFileContents readMeshFile(const std::filesystem::path& path) {
  const std::string extension = lowerCase(path.extension().string());
  if (extension == ".vtp") {
    return readVtp(path);
  }
  if (extension == ".ply") {
    return readPly(path);
  }
  if (extension == ".gdf" || extension == ".dat") {
    std::ifstream stream = openForReading(path);
    return extension == ".gdf" ? parseGdf(stream, path.string()) : parseNemoh(stream, path.string());
  }
  Assimp::Importer importer;
  if (extension.empty() || !importer.IsExtensionSupported(extension)) {
    openForReading(path);  // a missing file is the more useful message
    throw FileError(path.string() + ": unknown mesh format '" + extension +
                    "' (supported: .stl, .obj, .ply, .off through assimp, WAMIT .gdf, NEMOH .dat)");
  }
  return readWithAssimp(path);
}

}  // namespace helmwave::io
