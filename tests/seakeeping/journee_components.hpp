#pragma once
/// @file journee_components.hpp
/// @brief The Wigley III heave and pitch RAOs in head seas that Journee's (1992) component tests imply: his
/// forced-oscillation coefficients (Tables 2-III, 3-III) and restrained wave loads (Table 6-III) through the
/// linear equation of motion, with his mass 78 kg, k_yy 0.75 m and the report's restoring (C33 6119 N/m,
/// C55 2874 N m/rad, to which its added masses are reduced). The same computation as
/// scripts/wigley-component-check (docs/seakeeping-wigley.md, "Journee's motions against his own
/// components"); data in resources/reference (provenance in their headers).

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/common/conventions.hpp"

namespace helmwave::testing {

/// Rows of a reference CSV (lines starting with '#' skipped), each a column-name -> text map.
inline std::vector<std::map<std::string, std::string>> readReferenceCsv(const std::string& name) {
  std::ifstream file(std::string(HELMWAVE_RESOURCE_DIR) + "/reference/" + name);
  if (!file)
    throw std::runtime_error("cannot open resources/reference/" + name);
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> header;
  std::string line;
  const auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::stringstream stream(text);
    std::string field;
    while (std::getline(stream, field, ','))
      fields.push_back(field);
    return fields;
  };
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const std::vector<std::string> fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i)
      row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

/// Journee's heave and pitch RAOs implied by his components at Froude number froude and wave length
/// lambdaOverL ship lengths (L 3 m): heave z_a / zeta_a [-] and pitch theta_a L / (2 pi zeta_a) [-].
/// Throws std::runtime_error when Table 6-III has no row there or omega' lies outside the forced tests.
inline std::pair<double, double> journeeComponentRao(double froude, double lambdaOverL) {
  constexpr double kLength = 3.0, kMass = 78.0, kPitchRadius = 0.75, kC33 = 6119.0, kC55 = 2874.0;
  const auto near = [](const std::string& text, double value) {
    return std::abs(std::stod(text) - value) < 1e-9;
  };
  // Forced oscillation: term -> (omega', value), the two amplitude groups of a row averaged.
  std::map<std::pair<std::string, std::string>, std::vector<std::map<std::string, std::string>>> byLine;
  for (const auto& row : readReferenceCsv("wigley3_journee1992_tables2_3_forced_oscillation.csv"))
    if (near(row.at("Fn"), froude))
      byLine[{row.at("driven"), row.at("source_line")}].push_back(row);
  std::map<std::string, std::vector<std::pair<double, double>>> curves;
  for (const auto& [key, group] : byLine) {
    const bool heaveDriven = key.first == "3";
    const char* names[4] = {heaveDriven ? "A33" : "A55", heaveDriven ? "B33" : "B55",
                            heaveDriven ? "A53" : "A35", heaveDriven ? "B53" : "B35"};
    const char* columns[4] = {"A_self", "B_self", "A_cross", "B_cross"};
    double omega = 0.0;
    for (const auto& row : group)
      omega += std::stod(row.at("w_nd")) / static_cast<double>(group.size());
    for (int c = 0; c < 4; ++c) {
      double value = 0.0;
      for (const auto& row : group)
        value += std::stod(row.at(columns[c])) / static_cast<double>(group.size());
      curves[names[c]].push_back({omega, value});
    }
  }
  const double k = 2.0 * kPi / (lambdaOverL * kLength);
  const double omega = std::sqrt(kGravity * k);
  const double omegaE = omega + k * froude * std::sqrt(kGravity * kLength);
  const double omegaNd = omegaE * std::sqrt(kLength / kGravity);
  const auto interpolate = [&](const std::string& name) {
    std::vector<std::pair<double, double>> points = curves.at(name);
    std::sort(points.begin(), points.end());
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const auto [x0, y0] = points[i];
      const auto [x1, y1] = points[i + 1];
      if (x0 <= omegaNd && omegaNd <= x1)
        return x1 > x0 ? y0 + (omegaNd - x0) / (x1 - x0) * (y1 - y0) : y0;
    }
    throw std::runtime_error("omega' outside Journee's forced-oscillation frequencies");
  };
  const double root = std::sqrt(kLength / kGravity);
  const double a33 = interpolate("A33") * kMass, b33 = interpolate("B33") * kMass / root;
  const double a53 = interpolate("A53") * kMass * kLength, b53 = interpolate("B53") * kMass * kLength / root;
  const double a35 = interpolate("A35") * kMass * kLength, b35 = interpolate("B35") * kMass * kLength / root;
  const double a55 = interpolate("A55") * kMass * kLength * kLength;
  const double b55 = interpolate("B55") * kMass * kLength * kLength / root;
  // Restrained loads: the mean amplitude of the groups with their mean phase lag (the phase of Q in
  // q = Re{Q exp(i omega_e t)}; Helmwave's own phases agree with that reading within 7 deg).
  double force3Amplitude = 0.0, moment5Amplitude = 0.0;
  std::complex<double> force3Phase = 0.0, moment5Phase = 0.0;
  int groups = 0;
  for (const auto& row : readReferenceCsv("wigley3_journee1992_table6_restrained_wave_loads.csv")) {
    if (!near(row.at("Fn"), froude) || !near(row.at("lambda_L"), lambdaOverL))
      continue;
    force3Amplitude += std::stod(row.at("force3")) * kC33;
    moment5Amplitude += std::stod(row.at("moment5")) * kC55 * k;
    force3Phase += std::polar(1.0, degreesToRadians(std::stod(row.at("force3_deg"))));
    moment5Phase += std::polar(1.0, degreesToRadians(std::stod(row.at("moment5_deg"))));
    ++groups;
  }
  if (groups == 0)
    throw std::runtime_error("Table 6-III has no row at this Froude number and wave length");
  const std::complex<double> force3 = std::polar(force3Amplitude / groups, std::arg(force3Phase));
  const std::complex<double> moment5 = std::polar(moment5Amplitude / groups, std::arg(moment5Phase));
  const std::complex<double> i(0.0, 1.0);
  const double w2 = omegaE * omegaE;
  const std::complex<double> k33 = -w2 * (kMass + a33) + i * omegaE * b33 + kC33;
  const std::complex<double> k35 = -w2 * a35 + i * omegaE * b35;
  const std::complex<double> k53 = -w2 * a53 + i * omegaE * b53;
  const std::complex<double> k55 =
      -w2 * (kMass * kPitchRadius * kPitchRadius + a55) + i * omegaE * b55 + kC55;
  const std::complex<double> determinant = k33 * k55 - k35 * k53;
  const std::complex<double> heave = (force3 * k55 - k35 * moment5) / determinant;
  const std::complex<double> pitch = (k33 * moment5 - k53 * force3) / determinant;
  return {std::abs(heave), std::abs(pitch) * kLength / (2.0 * kPi)};
}

}  // namespace helmwave::testing
