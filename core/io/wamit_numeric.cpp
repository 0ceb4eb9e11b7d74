#include "core/io/wamit_numeric.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::io {
namespace {

int lengthPower(int i, int j) {
  return 3 + (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0);
}

bool isLimit(double period) {
  return period <= 0.0;
}

}  // namespace

void writeWamitRadiation(std::ostream& stream, const std::vector<WamitRadiationPeriod>& periods, double rho,
                         double length) {
  char line[160];
  for (const WamitRadiationPeriod& entry : periods) {
    const double omega = isLimit(entry.period) ? 0.0 : 2.0 * kPi / entry.period;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        if (!entry.present(i, j))
          continue;
        const double scale = rho * std::pow(length, lengthPower(i, j));
        if (isLimit(entry.period)) {
          std::snprintf(line, sizeof line, " %13.6E %5d %5d %13.6E\n", entry.period, i + 1, j + 1,
                        entry.addedMass(i, j) / scale);
        } else {
          std::snprintf(line, sizeof line, " %13.6E %5d %5d %13.6E %13.6E\n", entry.period, i + 1, j + 1,
                        entry.addedMass(i, j) / scale, entry.damping(i, j) / (scale * omega));
        }
        stream << line;
      }
    }
  }
}

std::vector<WamitRadiationPeriod> readWamitRadiation(const std::filesystem::path& path, double rho,
                                                     double length) {
  std::ifstream file(path);
  if (!file)
    throw FileError(path.string() + ": cannot open the WAMIT .1 file");
  std::vector<WamitRadiationPeriod> periods;
  std::map<double, std::size_t> index;
  std::string text;
  int lineNumber = 0;
  while (std::getline(file, text)) {
    ++lineNumber;
    if (text.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    std::istringstream fields(text);
    double period = 0.0, abar = 0.0, bbar = 0.0;
    int i = 0, j = 0;
    if (!(fields >> period >> i >> j >> abar) || i < 1 || i > 6 || j < 1 || j > 6) {
      throw FileError(path.string() + ":" + std::to_string(lineNumber) +
                      ": not a WAMIT .1 line (PER I J Abar [Bbar] with I, J in 1..6)");
    }
    const bool limit = isLimit(period);
    if (!limit && !(fields >> bbar)) {
      throw FileError(path.string() + ":" + std::to_string(lineNumber) +
                      ": a WAMIT .1 line at a finite period needs Bbar");
    }
    auto found = index.find(period);
    if (found == index.end()) {
      found = index.emplace(period, periods.size()).first;
      WamitRadiationPeriod entry;
      entry.period = period;
      periods.push_back(entry);
    }
    WamitRadiationPeriod& entry = periods[found->second];
    const double scale = rho * std::pow(length, lengthPower(i - 1, j - 1));
    entry.addedMass(i - 1, j - 1) = abar * scale;
    entry.damping(i - 1, j - 1) = limit ? 0.0 : bbar * scale * 2.0 * kPi / period;
    entry.present(i - 1, j - 1) = true;
  }
  return periods;
}

}  // namespace helmwave::io
