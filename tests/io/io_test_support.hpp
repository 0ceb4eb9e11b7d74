#pragma once
/// @file io_test_support.hpp
/// @brief Helpers shared by the tests/io files: data paths, scratch directories, independent volume
/// integrals, and checking that a call throws a given error type with a given text.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/io/hull_loader.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::io::testing {

inline std::filesystem::path meshData(const std::string& name) {
  return std::filesystem::path(HELMWAVE_SOURCE_DIR) / "tests" / "data" / "meshes" / name;
}

/// Load options that keep a mesh file's rows as the file has them (no automatic waterline strip), for tests
/// of what a file holds.
inline HullLoadOptions fileRowsKept() {
  HullLoadOptions options;
  options.waterlineRowDepth = 0.0;
  return options;
}

/// A fresh scratch directory under the build tree, removed at the end of the test.
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& name)
      : path_(std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_io_scratch" / name) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  std::filesystem::path file(const std::string& name) const { return path_ / name; }
  /// Writes text to name in this directory and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream out(file(name), std::ios::binary);
    out << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

/// Volume and centre of the region enclosed by a surface and the plane z = 0 (normals out of the body),
/// by the divergence theorem with fields that vanish on z = 0:
///   V = sum over panels of the integral of z n_z,  V x_B = integral of x z n_z,  V y_B = integral of y z
///   n_z, V z_B = integral of z^2 / 2 n_z.
/// The integrands are at most quadratic, so the 3-point edge-midpoint rule on each triangle (quads split
/// along 0-2) is exact. Independent of core/mesh/mesh_checks and of the hydrostatics module.
struct VolumeIntegrals {
  double volume = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

inline VolumeIntegrals volumeIntegrals(const mesh::PanelMesh& surface) {
  VolumeIntegrals result;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const auto triangle = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d areaVector = 0.5 * (b - a).cross(c - a);
    for (const Eigen::Vector3d& m :
         {Eigen::Vector3d(0.5 * (a + b)), Eigen::Vector3d(0.5 * (b + c)), Eigen::Vector3d(0.5 * (c + a))}) {
      const double weight = areaVector(2) / 3.0;
      result.volume += weight * m(2);
      moment(0) += weight * m(0) * m(2);
      moment(1) += weight * m(1) * m(2);
      moment(2) += weight * 0.5 * m(2) * m(2);
    }
  };
  for (Eigen::Index p = 0; p < surface.panelCount(); ++p) {
    const bool isTriangle = surface.panels()[static_cast<std::size_t>(p)].isTriangle();
    triangle(surface.corner(p, 0), surface.corner(p, 1), surface.corner(p, 2));
    if (!isTriangle) {
      triangle(surface.corner(p, 0), surface.corner(p, 2), surface.corner(p, 3));
    }
  }
  result.centre = moment / result.volume;
  return result;
}

/// Area [m^2] enclosed by a closed polyline in the plane z = 0, positive when counter-clockwise seen from
/// above (shoelace formula).
inline double signedPlanArea(const mesh::VertexMatrix& loop) {
  double twice = 0.0;
  for (Eigen::Index i = 0; i < loop.rows(); ++i) {
    const Eigen::Index j = (i + 1) % loop.rows();
    twice += loop(i, 0) * loop(j, 1) - loop(j, 0) * loop(i, 1);
  }
  return 0.5 * twice;
}

/// Expects call() to throw exactly ErrorType (or a subclass) whose message contains every fragment.
template <typename ErrorType>
void expectErrorMentioning(const std::function<void()>& call, const std::vector<std::string>& fragments) {
  try {
    call();
    ADD_FAILURE() << "no exception thrown; expected a message with '" << fragments.front() << "'";
  } catch (const ErrorType& error) {
    const std::string message = error.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "message: " << message << "\nmissing: " << fragment;
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << "a message is one line: " << message;
  } catch (const std::exception& error) {
    ADD_FAILURE() << "wrong exception type, message: " << error.what();
  }
}

}  // namespace helmwave::io::testing
