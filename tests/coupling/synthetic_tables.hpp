#pragma once
/// @file synthetic_tables.hpp
/// @brief Drift tables made from formulas for the coupling tests (grids over speed, heading, wave length and,
/// optionally, drift angle and yaw rate).

#include <cmath>
#include <functional>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/coupling/drift_table.hpp"

namespace helmwave::testing {

/// Coefficients at a grid point: (speed [m/s], heading [deg], wave length [m], drift angle [deg], yaw rate
/// [rad/s]).
using CoefficientFormula = std::function<coupling::DriftCoefficients(double, double, double, double, double)>;

/// The grid of a synthetic table.
struct SyntheticGrid {
  std::vector<double> speeds{2.0, 8.0};
  std::vector<double> headings;  ///< [deg]; default 0, 15, ..., 345
  std::vector<double> waveLengths{175.0};
  std::vector<double> driftAngles{0.0};
  std::vector<double> yawRates{0.0};
};

inline std::vector<double> headingsEvery(double step, double last) {
  std::vector<double> headings;
  for (double h = 0.0; h <= last + 1e-9; h += step) {
    headings.push_back(h);
  }
  return headings;
}

/// A table for the S-175 (L 175 m, B 25.4 m) with the coefficients of `formula` at every grid point.
inline coupling::DriftTable syntheticTable(const CoefficientFormula& formula, SyntheticGrid grid = {}) {
  if (grid.headings.empty()) {
    grid.headings = headingsEvery(15.0, 345.0);
  }
  coupling::DriftTable table;
  table.metadata = {"s175", 175.0, 25.4, kSeaWaterDensity, kGravity, {{"created_by", "tests/coupling"}}};
  table.comments = {"synthetic table: coefficients from a formula"};
  for (double speed : grid.speeds) {
    for (double heading : grid.headings) {
      for (double waveLength : grid.waveLengths) {
        for (double drift : grid.driftAngles) {
          for (double yaw : grid.yawRates) {
            coupling::DriftTableRow row;
            row.speed = speed;
            row.headingDeg = heading;
            row.waveLength = waveLength;
            row.omega = std::sqrt(2.0 * kPi * kGravity / waveLength);
            row.omegaE = row.omega;
            row.driftAngleDeg = drift;
            row.yawRate = yaw;
            row.amplitude = 1.0;
            const auto c = formula(speed, heading, waveLength, drift, yaw);
            row.cxw = c.cxw;
            row.cyw = c.cyw;
            row.cnw = c.cnw;
            table.rows.push_back(row);
          }
        }
      }
    }
  }
  return table;
}

}  // namespace helmwave::testing
