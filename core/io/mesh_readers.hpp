#pragma once
/// @file mesh_readers.hpp
/// @brief Reading panel meshes from files: STL (ASCII and binary), OBJ and OFF through assimp; PLY,
/// WAMIT low-order .gdf, NEMOH .dat and ASCII .vtp by our own parsers. Each reader returns the surface as the
/// file describes it (symmetry copies expanded, coincident vertices merged, file units), and throws FileError
/// with a message naming the file and, where known, the line, panel or vertex at fault.

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

#include "core/io/mesh_writers.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::io {

/// Vertices closer than this fraction of the mesh's bounding-box diagonal are welded into one [-]
/// (patch-built meshes repeat seam vertices with round-off of about 1e-6 m).
inline constexpr double kWeldRelative = 1e-6;

/// The surface read from a mesh file.
struct MeshFileContents {
  /// The panels in file units, symmetry copies included, vertices merged. Vertex order as in the file
  /// (not yet oriented: see mesh::orientPanels).
  mesh::PanelMesh mesh;
  /// "WAMIT GDF", "NEMOH", "STL", "OBJ", ...
  std::string format;
  /// Things the user should know ("ISY = 1: mirror copy in y = 0 added", ...).
  std::vector<std::string> notes;
  /// Per panel, the 1-based line of the file where it is defined (0 when unknown, e.g. through assimp).
  std::vector<int> sourceLines;
};

/// Reads a mesh file, choosing the reader by extension (.gdf, .dat, .vtp; anything assimp knows otherwise).
/// Throws FileError for a missing, unreadable, empty or malformed file and for degenerate panels.
MeshFileContents readMeshFile(const std::filesystem::path& path);

/// Parses WAMIT low-order geometry: header line; ULEN GRAV; ISX ISY; NPAN; then 12 numbers per panel
/// (4 vertices x, y, z), over as many lines as the writer chose. ISX = 1 (ISY = 1) means the plane x = 0
/// (y = 0) is a plane of symmetry and only one half is given: the mirror copies are added. A panel with a
/// repeated vertex is a triangle. fileName is used in messages only.
MeshFileContents parseGdf(std::istream& input, const std::string& fileName);

/// Parses a NEMOH mesh (.dat): first line "2 ISYM"; vertex lines "id x y z" ending with "0 0. 0. 0.";
/// panel lines of 4 vertex ids ending with "0 0 0 0". ISYM = 1: only the half y >= 0 is given and the
/// mirror copy in y = 0 is added. fileName is used in messages only.
MeshFileContents parseNemoh(std::istream& input, const std::string& fileName);

/// Reads a PLY file (ASCII, binary little- or big-endian): element "vertex" with x, y, z and element
/// "face" with a "vertex_indices" (or "vertex_index") list; other elements and properties are skipped.
/// Our own parser rather than assimp's, because assimp 5.2 hangs or crashes on some malformed PLY files.
/// Faces with more than 4 corners are split into triangle fans, with a note.
MeshFileContents readPly(const std::filesystem::path& path);
/// Same, from the file's bytes in memory; fileName is used in messages only.
MeshFileContents parsePly(const std::string& bytes, const std::string& fileName);

/// Reads any format assimp knows (STL, OBJ, PLY, OFF, ...); quads stay quads, polygons with more than
/// 4 corners are triangulated. Assimp's errors become FileError naming the file.
MeshFileContents readWithAssimp(const std::filesystem::path& path);

/// Reads an ASCII VTK XML PolyData file as writeVtp writes it (inline ASCII DataArrays; appended or
/// binary data is refused with a FileError). The cell-data arrays with 1 or 3 components come back in
/// fields when it is not null ("panel_area" and "panel_normal" included).
MeshFileContents readVtp(const std::filesystem::path& path, PanelFields* fields = nullptr);

}  // namespace helmwave::io
