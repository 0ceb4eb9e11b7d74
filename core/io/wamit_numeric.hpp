#pragma once
/// @file wamit_numeric.hpp
/// @brief WAMIT numeric output files (.1 added mass and damping) written and read in WAMIT's own layout,
/// so that BEMRosetta, MSS and similar tools load Helmwave's curves (docs/radiation-curves.md).
///
/// .1 file: one line per (period, i, j): `PER I J Abar Bbar` (modes 1..6), with the WAMIT normalisation
/// A = Abar rho L^k, B = Bbar rho L^k omega, k = 3 when i and j are both translations, 4 for one rotation,
/// 5 for both; L = ULEN. PER = 0 marks the infinite-frequency limit (zero period) and PER = -1 the zero
/// frequency (infinite period); those lines carry Abar only. Rotations about the reference point of the run,
/// axes x forward, y to port, z up (docs/conventions.md), as WAMIT's body axes.

#include <Eigen/Core>
#include <filesystem>
#include <iosfwd>
#include <vector>

namespace helmwave::io {

/// One period of a radiation table [SI]: A_ij and B_ij (force on mode i due to motion of mode j), with
/// `present(i, j)` the entries that were computed (a run of one mode fills one column).
struct WamitRadiationPeriod {
  /// Period [s]; 0 = infinite frequency (B unused), -1 = zero frequency (B unused).
  double period = 0.0;
  Eigen::Matrix<double, 6, 6> addedMass = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> damping = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<bool, 6, 6> present = Eigen::Matrix<bool, 6, 6>::Constant(false);
};

/// Writes periods (in the given order) as a WAMIT .1 table to stream, normalised with rho [kg/m^3] and
/// length ULEN [m].
void writeWamitRadiation(std::ostream& stream, const std::vector<WamitRadiationPeriod>& periods, double rho,
                         double length = 1.0);

/// Reads a WAMIT .1 file (Helmwave's or WAMIT's own) back to SI with rho and ULEN; periods in file order,
/// entries not in the file not present. Throws FileError naming the file and line on a malformed line.
std::vector<WamitRadiationPeriod> readWamitRadiation(const std::filesystem::path& path, double rho,
                                                     double length = 1.0);

}  // namespace helmwave::io
