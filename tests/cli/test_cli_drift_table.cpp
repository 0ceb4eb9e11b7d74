// helmwave-cli drift-table: the table of the fixed vertical cylinder (axisymmetric: C_YW at 90 deg equals
// C_XW at 0 deg, C_XW at 180 deg is its negative), written after every row, continued by --resume, and
// refused over an existing file without it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.hpp"

namespace {

using helmwave::testing::CliRun;
using helmwave::testing::runCli;

/// Rows of a drift table as column name -> value.
std::vector<std::map<std::string, double>> readRows(const std::filesystem::path& file) {
  std::ifstream stream(file);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(stream, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::stringstream fields(line);
    std::string field;
    std::vector<std::string> values;
    while (std::getline(fields, field, ','))
      values.push_back(field);
    if (header.empty()) {
      header = values;
      continue;
    }
    std::map<std::string, double> row;
    for (std::size_t i = 0; i < header.size() && i < values.size(); ++i)
      row[header[i]] = std::stod(values[i]);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(CliDriftTable, CylinderTableSymmetryAndResume) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "cli_drift_table";
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  const std::string table = (directory / "cylinder.csv").string();
  const std::string common =
      "drift-table --hull cylinder:r=1,draft=4 --speeds 0 --wave-length-ratios 3.14159265 --amplitude 0.05 "
      "--dofs none --periods 20 --out " +
      table;
  const CliRun first = runCli(common + " --headings 0,90");
  ASSERT_EQ(first.exitCode, 0) << first.output;
  auto rows = readRows(table);
  ASSERT_EQ(rows.size(), 2u);
  const double surge = rows[0]["C_XW"];
  // The exact MacCamy-Fuchs drift at k a = 1 is 0.6649 rho g A^2 a, C_XW = that * L / B^2 = 0.3324; the
  // default mesh gives -1.8 % (tests/drift).
  EXPECT_NEAR(surge / 0.3324, 1.0, 0.05);
  EXPECT_NEAR(rows[1]["C_YW"] / surge, 1.0, 1e-3);
  EXPECT_LT(std::abs(rows[1]["C_XW"]), 1e-3 * surge);
  EXPECT_EQ(rows[0]["settled"], 1.0);

  const CliRun refused = runCli(common + " --headings 0,90", true);
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.output.find("--resume"), std::string::npos) << refused.output;

  const CliRun resumed = runCli(common + " --headings 0,90,180 --resume", true);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("2 rows already computed"), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed.output.find("row 1/3"), std::string::npos) << "finished rows are not recomputed";
  rows = readRows(table);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(rows[2]["C_XW"] / surge, -1.0, 1e-3);
}
