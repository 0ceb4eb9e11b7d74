// WAMIT .1 files: Helmwave's writer read back in WAMIT's column layout (PER I J Abar Bbar, the WAMIT
// normalisations), and WAMIT's own tanker.1 read to SI values the tanker comparison quotes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/common/errors.hpp"
#include "core/io/wamit_numeric.hpp"

using namespace helmwave;

TEST(WamitNumeric, RadiationTableRoundTripsWithWamitNormalisation) {
  io::WamitRadiationPeriod limit;
  limit.period = 0.0;
  limit.addedMass(2, 2) = 1.5e8;
  limit.present(2, 2) = true;
  io::WamitRadiationPeriod entry;
  entry.period = 9.49;
  for (int i = 0; i < 6; ++i) {
    entry.addedMass(i, 4) = (i + 1) * 1.0e7 * std::pow(-1.0, i);
    entry.damping(i, 4) = (i + 2) * 3.0e6;
    entry.present(i, 4) = true;
  }
  const auto file = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "wamit_roundtrip.1";
  std::filesystem::create_directories(file.parent_path());
  const double rho = 1025.0, length = 2.0;
  writeFileAtomically(file, [&](std::ostream& stream) {
    io::writeWamitRadiation(stream, {limit, entry}, rho, length);
  });
  // WAMIT's layout: period, I, J, Abar, Bbar with Abar = A / (rho L^k), Bbar = B / (rho L^k omega).
  std::ifstream text(file);
  std::string first;
  std::getline(text, first);
  std::istringstream fields(first);
  double period = -1.0, abar = 0.0;
  int i = 0, j = 0;
  fields >> period >> i >> j >> abar;
  EXPECT_EQ(period, 0.0);
  EXPECT_EQ(i, 3);
  EXPECT_EQ(j, 3);
  EXPECT_NEAR(abar, 1.5e8 / (rho * 8.0), 1e-6 * abar);
  std::string second;
  std::getline(text, second);
  std::istringstream secondFields(second);
  double bbar = 0.0;
  secondFields >> period >> i >> j >> abar >> bbar;
  EXPECT_NEAR(period, 9.49, 1e-9);
  EXPECT_EQ(i, 1);
  EXPECT_EQ(j, 5);  // surge force due to pitch: one rotation, k = 4
  EXPECT_NEAR(abar, 1.0e7 / (rho * 16.0), 1e-6 * std::abs(abar));
  EXPECT_NEAR(bbar, 2 * 3.0e6 / (rho * 16.0 * 2.0 * M_PI / 9.49), 1e-6 * bbar);
  const auto periods = io::readWamitRadiation(file, rho, length);
  ASSERT_EQ(periods.size(), 2u);
  EXPECT_TRUE(periods[0].present(2, 2));
  EXPECT_FALSE(periods[0].present(2, 4));
  EXPECT_NEAR(periods[0].addedMass(2, 2), 1.5e8, 1e-6 * 1.5e8);
  for (int row = 0; row < 6; ++row) {
    EXPECT_NEAR(periods[1].addedMass(row, 4), entry.addedMass(row, 4),
                1e-6 * std::abs(entry.addedMass(row, 4)));
    EXPECT_NEAR(periods[1].damping(row, 4), entry.damping(row, 4), 1e-6 * entry.damping(row, 4));
  }
}

TEST(WamitNumeric, ReadsWamitsOwnTankerFile) {
  const auto file = std::filesystem::path(HELMWAVE_RESOURCE_DIR) / "reference" / "tanker-wamit" / "tanker.1";
  const auto periods = io::readWamitRadiation(file, 1025.0);
  ASSERT_GE(periods.size(), 60u);
  // PER = -1 (zero frequency) and 0 (infinite frequency) first, then the 60 periods.
  EXPECT_EQ(periods[0].period, -1.0);
  EXPECT_EQ(periods[1].period, 0.0);
  bool found = false;
  for (const auto& entry : periods) {
    if (std::abs(entry.period - 9.49) < 1e-6) {
      found = true;
      // The values docs/mesh-import-wamit.md quotes: A33 1.479e8 kg, B33 5.54e7 kg/s, A53 1.706e8 kg m.
      EXPECT_NEAR(entry.addedMass(2, 2) / 1.479e8, 1.0, 1e-3);
      EXPECT_NEAR(entry.damping(2, 2) / 5.54e7, 1.0, 1e-3);
      EXPECT_NEAR(entry.addedMass(4, 2) / 1.706e8, 1.0, 1e-3);
    }
  }
  EXPECT_TRUE(found);
}

TEST(WamitNumeric, MalformedLineNamesFileAndLine) {
  const auto file = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "wamit_bad.1";
  std::filesystem::create_directories(file.parent_path());
  {
    std::ofstream out(file);
    out << " 0.1E+02 1 1 2.0E+00 3.0E+00\n 0.1E+02 7 1 2.0 3.0\n";
  }
  try {
    io::readWamitRadiation(file, 1025.0);
    FAIL() << "no error";
  } catch (const FileError& error) {
    EXPECT_NE(std::string(error.what()).find("wamit_bad.1:2"), std::string::npos) << error.what();
  }
}
