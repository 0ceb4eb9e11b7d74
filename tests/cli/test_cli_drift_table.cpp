// helmwave-cli drift-table: the table of the fixed vertical cylinder (axisymmetric: C_YW at 90 deg equals
// C_XW at 0 deg, C_XW at 180 deg is its negative), written after every row, continued by --resume, and
// refused over an existing file without it.
#include <gtest/gtest.h>

#include <algorithm>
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

using helmwave::testing::readTableRows;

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
  auto rows = readTableRows(table);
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
  rows = readTableRows(table);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(rows[2]["C_XW"] / surge, -1.0, 1e-3);
}

// Drift angle and yaw rate columns: a coarse Wigley at Fn 0.2 in head seas, heave and pitch free, with
// beta = -8, 0, 8 deg and r = -0.036, 0, 0.036 rad/s (about 0.1 U / L). The hull is symmetric about its
// centre plane and head seas are too, so mirroring the slow state (beta, r) -> (-beta, -r) mirrors the loads:
// C_XW is even, C_YW and C_NW are odd (to 1e-9 of the largest |C_YW|, |C_NW|, in double precision: the
// single-precision default's LU rounds mirrored rows differently, 1.1e-6 here), and the straight course has
// no side force. A sign error of the sway velocity in the wave (its encounter frequency) or of the yaw rate's
// rotating stream breaks the mirror only if it breaks the symmetry of the problem; what the test does catch
// is a table that ignores beta or r (the rows would not differ) and one that mixes up the columns.
TEST(CliDriftTable, DriftAngleAndYawRateRowsMirrorInHeadSeas) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "cli_drift_table";
  std::filesystem::create_directories(directory);
  const auto table = directory / "wigley_maneuvering.csv";
  std::filesystem::remove(table);
  const double speed = 0.2 * std::sqrt(9.80665 * 3.0);
  std::ostringstream command;
  command
      << "drift-table --hull wigley:L=3,B=0.3,T=0.1875,alpha=0 --panels 200 --kg 0.17 "
         "--radii-of-gyration 0.105,0.75,0.75 --rho 1000 --dofs heave,pitch --speeds "
      << speed << " --headings 180 --wave-length-ratios 1.25 --amplitude 0.01 --drift-angles=-8,0,8 "
      << "--yaw-rates=-0.036,0,0.036"
      << " --fs-panels-per-wavelength 6 --fs-domain 1.5 --fs-beach 0.75 --periods 10 --solve-precision double"
      << " --out " << table.string();
  const CliRun run = runCli(command.str());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto rows = readTableRows(table);
  ASSERT_EQ(rows.size(), 9u);
  const auto find = [&](double beta, double r) -> const std::map<std::string, double>& {
    for (const auto& row : rows)
      if (std::abs(row.at("drift_angle_deg") - beta) < 1e-9 && std::abs(row.at("yaw_rate_rad_s") - r) < 1e-12)
        return row;
    ADD_FAILURE() << "no row beta " << beta << ", r " << r;
    return rows.front();
  };
  double sideSize = 0.0;
  for (const auto& row : rows)
    sideSize = std::max({sideSize, std::abs(row.at("C_YW")), std::abs(row.at("C_NW"))});
  ASSERT_GT(sideSize, 1e-3);
  const double unitRate = 0.036;  // about 0.1 U / L
  for (const double beta : {-8.0, 0.0, 8.0}) {
    for (const double r : {-unitRate, 0.0, unitRate}) {
      const auto& a = find(beta, r);
      const auto& b = find(-beta, -r);
      EXPECT_NEAR(a.at("C_XW"), b.at("C_XW"), 1e-9 * std::abs(a.at("C_XW"))) << beta << " " << r;
      EXPECT_NEAR(a.at("C_YW"), -b.at("C_YW"), 1e-9 * sideSize) << beta << " " << r;
      EXPECT_NEAR(a.at("C_NW"), -b.at("C_NW"), 1e-9 * sideSize) << beta << " " << r;
    }
  }
  EXPECT_NEAR(find(0.0, 0.0).at("C_YW"), 0.0, 1e-9 * sideSize);
  // The slow state changes the loads: drift angle and yaw rate each make a side force.
  EXPECT_GT(std::abs(find(8.0, 0.0).at("C_YW")), 0.05 * sideSize);
  EXPECT_GT(std::abs(find(0.0, unitRate).at("C_NW") - find(0.0, 0.0).at("C_NW")), 0.02 * sideSize);
}

// A 0-360 deg table of a mirror-symmetric hull computes the headings up to 180 deg and takes the others from
// their mirror images (chi -> 360 - chi: C_XW the same, C_YW and C_NW negated; the table says so in its
// metadata), and --no-mirror computes them. Coarse Wigley III at Fn 0.2, heave and pitch free, headings 120
// and 240 deg: the mirrored row is the exact mirror, and the computed one agrees with it to 1e-5 of the
// column's size (the solver's own symmetry, docs/drift.md), so the shortcut changes no reported digit.
TEST(CliDriftTable, HeadingsOver180AreTheMirrorImagesOfASymmetricHull) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "cli_drift_table";
  std::filesystem::create_directories(directory);
  const auto mirrored = directory / "wigley_mirrored.csv";
  const auto computed = directory / "wigley_computed.csv";
  std::filesystem::remove(mirrored);
  std::filesystem::remove(computed);
  const std::string common =
      "drift-table --hull wigley:L=3,B=0.3,T=0.1875,alpha=0 --panels 200 --kg 0.17 "
      "--radii-of-gyration 0.105,0.75,0.75 --rho 1000 --dofs heave,pitch --froude 0.2 --headings 120,240 "
      "--wave-length-ratios 1.0 --amplitude 0.01 --fs-panels-per-wavelength 6 --fs-domain 1.5 "
      "--fs-beach 0.75 --periods 8";
  const CliRun first = runCli(common + " --out " + mirrored.string(), true);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  EXPECT_NE(first.output.find("heading 240 deg, the mirror image of heading 120 deg"), std::string::npos)
      << first.output;
  std::ifstream file(mirrored);
  std::string line;
  bool noted = false;
  while (std::getline(file, line))
    noted = noted || line.rfind("# mirrored_rows:", 0) == 0;
  EXPECT_TRUE(noted) << "the table's metadata says which rows are mirror images";
  const CliRun second = runCli(common + " --no-mirror --out " + computed.string(), true);
  ASSERT_EQ(second.exitCode, 0) << second.output;
  EXPECT_EQ(second.output.find("mirror image"), std::string::npos) << second.output;
  const auto a = readTableRows(mirrored);
  const auto b = readTableRows(computed);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  const auto& oblique = a[0].at("heading_deg") == 120.0 ? a[0] : a[1];
  const auto& image = a[0].at("heading_deg") == 240.0 ? a[0] : a[1];
  const auto& solved = b[0].at("heading_deg") == 240.0 ? b[0] : b[1];
  ASSERT_EQ(image.at("heading_deg"), 240.0);
  EXPECT_EQ(image.at("C_XW"), oblique.at("C_XW"));
  EXPECT_EQ(image.at("C_YW"), -oblique.at("C_YW"));
  EXPECT_EQ(image.at("C_NW"), -oblique.at("C_NW"));
  EXPECT_EQ(image.at("omega_e_rad_s"), oblique.at("omega_e_rad_s"));
  const double size =
      std::max({std::abs(oblique.at("C_XW")), std::abs(oblique.at("C_YW")), std::abs(oblique.at("C_NW"))});
  ASSERT_GT(std::abs(oblique.at("C_YW")), 1e-2 * size);
  for (const char* column : {"C_XW", "C_YW", "C_NW"})
    EXPECT_NEAR(solved.at(column), image.at(column), 1e-5 * size) << column;
}

// Rows that share a set-up (zero speed: every heading of a wave length) are computed together by default,
// with one multi-right-hand-side solve per step; --separate-runs gives each row its own set-up. Five headings
// of a coarse fixed cylinder (300 hull panels, 8 free-surface panels per wave length, 10 periods: about 1 s;
// five columns take the gemm path of the product, RankineProblem::kManyColumnsForGemm) give the same table
// both ways to 1e-5 of each column's largest value (the single-precision product's rounding; the rows differ
// from one another by far more), and the run says that it shares the set-up.
TEST(CliDriftTable, RowsSharingASetUpEqualSeparateRuns) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "cli_drift_table";
  std::filesystem::create_directories(directory);
  const std::string shared = (directory / "cylinder_shared.csv").string();
  const std::string separate = (directory / "cylinder_separate.csv").string();
  std::filesystem::remove(shared);
  std::filesystem::remove(separate);
  const std::string common =
      "drift-table --hull cylinder:r=1,draft=4 --speeds 0 --wave-length-ratios 3.14159265 --amplitude 0.05 "
      "--dofs none --periods 10 --headings 0:120:30 --panels 300 --fs-panels-per-wavelength 8";
  const CliRun together = runCli(common + " --out " + shared, true);
  ASSERT_EQ(together.exitCode, 0) << together.output;
  EXPECT_NE(together.output.find("the next 5 rows share one set-up"), std::string::npos) << together.output;
  const CliRun alone = runCli(common + " --separate-runs --out " + separate, true);
  ASSERT_EQ(alone.exitCode, 0) << alone.output;
  EXPECT_EQ(alone.output.find("share one set-up"), std::string::npos) << alone.output;
  const auto rowsTogether = readTableRows(shared);
  const auto rowsAlone = readTableRows(separate);
  ASSERT_EQ(rowsTogether.size(), 5u);
  ASSERT_EQ(rowsAlone.size(), 5u);
  // The scale of the coefficients is the largest drift force (C_NW is round-off on the cylinder).
  double drift = 0.0;
  for (const auto& row : rowsAlone)
    drift = std::max({drift, std::abs(row.at("C_XW")), std::abs(row.at("C_YW"))});
  for (const char* column : {"C_XW", "C_YW", "C_NW", "C_XW_waterline", "omega_e_rad_s"}) {
    double largest = std::string(column) == "omega_e_rad_s" ? 0.0 : drift;
    for (const auto& row : rowsAlone)
      largest = std::max(largest, std::abs(row.at(column)));
    for (std::size_t r = 0; r < rowsAlone.size(); ++r)
      EXPECT_NEAR(rowsTogether[r].at(column), rowsAlone[r].at(column), 1e-5 * largest)
          << column << " row " << r;
  }
  // The headings are not copies of one another: on the axisymmetric cylinder the drift turns with the
  // heading, so at 90 deg C_YW carries what C_XW carries at 0 deg.
  EXPECT_GT(std::abs(rowsTogether[3].at("C_YW")), 0.5 * std::abs(rowsTogether[0].at("C_XW")));
}
