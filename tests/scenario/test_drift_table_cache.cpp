/// Drift tables made on demand and cached by their inputs (core/scenario/drift_table_cache.hpp): the key
/// follows every input that changes a row, a cached table is reused without computing, an interrupted
/// table is resumed, and a file whose key does not match is recomputed instead of being trusted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/conventions.hpp"
#include "core/coupling/drift_table.hpp"
#include "core/scenario/drift_table_cache.hpp"
#include "tests/seakeeping/wigley_support.hpp"

namespace helmwave {
namespace {

constexpr double kRho = 1000.0;

/// The coarse Wigley III at 0.5 m/s (Fn 0.09) in waves of lambda/L 1.2: 200 hull panels, coarse free
/// surface, 6 periods; heave and pitch free.
coupling::DriftTableRunSettings coarseSettings() {
  coupling::DriftTableRunSettings settings;
  settings.modes.free[2] = settings.modes.free[4] = true;
  settings.numerics.rho = kRho;
  settings.numerics.stepsPerPeriod = 0;
  settings.numerics.periods = 6;
  settings.numerics.grid.panelsPerWavelength = 6.0;
  settings.numerics.grid.domainWavelengths = 1.5;
  settings.numerics.grid.beachWavelengths = 0.75;
  settings.amplitude = 0.036;
  settings.length = 3.0;
  settings.beam = 0.3;
  return settings;
}

coupling::DriftTableGrid headSeaAndFollowingGrid() {
  coupling::DriftTableGrid grid;
  grid.speeds = {0.5};
  grid.headingsDeg = {0.0, 180.0};
  grid.waveLengths = {3.6};
  return grid;
}

std::filesystem::path freshDirectory(const std::string& name) {
  const auto directory = std::filesystem::temp_directory_path() / ("helmwave_drift_cache_" + name);
  std::filesystem::remove_all(directory);
  return directory;
}

}  // namespace

// Every input that changes a row changes the key (and so the file), and equal inputs give equal keys.
TEST(DriftTableCache, KeyFollowsEveryInputOfTheRows) {
  const seakeeping::SeakeepingBody body = testing::coarseWigleyIII(120, kRho);
  const coupling::DriftTableRunSettings settings = coarseSettings();
  const coupling::DriftTableGrid grid = headSeaAndFollowingGrid();
  const std::string key = scenario::driftTableCacheKey("wigley", body, settings, grid);
  EXPECT_EQ(key, scenario::driftTableCacheKey("wigley", body, settings, grid));
  EXPECT_EQ(scenario::driftTableCacheFileName(key), scenario::driftTableCacheFileName(key));
  EXPECT_EQ(scenario::driftTableCacheFileName(key).size(), std::string("drift-table-.csv").size() + 16);

  std::vector<std::string> keys{key};
  {
    seakeeping::SeakeepingBody other = body;
    other.reference.z() += 0.01;  // another KG
    keys.push_back(scenario::driftTableCacheKey("wigley", other, settings, grid));
  }
  keys.push_back(scenario::driftTableCacheKey("wigley", testing::coarseWigleyIII(200, kRho), settings, grid));
  keys.push_back(scenario::driftTableCacheKey("wigley:B=0.3", body, settings, grid));
  {
    coupling::DriftTableRunSettings other = settings;
    other.numerics.grid.panelsPerWavelength = 8.0;
    keys.push_back(scenario::driftTableCacheKey("wigley", body, other, grid));
    other = settings;
    other.numerics.periods = 10;
    keys.push_back(scenario::driftTableCacheKey("wigley", body, other, grid));
    other = settings;
    other.modes.free[3] = true;
    keys.push_back(scenario::driftTableCacheKey("wigley", body, other, grid));
    other = settings;
    other.numerics.rho = 1025.0;
    keys.push_back(scenario::driftTableCacheKey("wigley", body, other, grid));
  }
  {
    coupling::DriftTableGrid other = grid;
    other.headingsDeg = {0.0, 90.0, 180.0};
    keys.push_back(scenario::driftTableCacheKey("wigley", body, settings, other));
    other = grid;
    other.yawRates = {-0.1, 0.0, 0.1};
    keys.push_back(scenario::driftTableCacheKey("wigley", body, settings, other));
  }
  for (std::size_t i = 0; i < keys.size(); ++i)
    for (std::size_t j = i + 1; j < keys.size(); ++j)
      EXPECT_NE(scenario::driftTableCacheFileName(keys[i]), scenario::driftTableCacheFileName(keys[j]))
          << "inputs " << i << " and " << j;
}

// The first call computes both rows and writes them with the key; the second computes nothing and returns
// the same file; a table cut back to its first row (an interrupted computation) is completed by computing
// the missing row only, to the same numbers; a file at the key's name whose stored key differs is
// recomputed. The head-sea row has the added resistance (C_XW < 0). About 5 s.
TEST(DriftTableCache, ReusesResumesAndDistrustsAForeignFile) {
  const seakeeping::SeakeepingBody body = testing::coarseWigleyIII(200, kRho);
  const coupling::DriftTableRunSettings settings = coarseSettings();
  const coupling::DriftTableGrid grid = headSeaAndFollowingGrid();
  const auto directory = freshDirectory("reuse");
  // What the cache holds, without computing (the GUI's status line): nothing, all, one row, nothing again.
  const auto cachedRows = [&]() {
    return scenario::driftTableCacheStatus(directory, "wigley", body, settings, grid).rowsCached;
  };
  EXPECT_EQ(cachedRows(), 0u);

  const scenario::CachedDriftTable first =
      scenario::cachedDriftTable(directory, "wigley", body, settings, grid);
  EXPECT_EQ(first.rows, 2u);
  EXPECT_EQ(first.rowsComputed, 2u);
  EXPECT_EQ(first.rowsReused, 0u);
  ASSERT_TRUE(std::filesystem::exists(first.file));
  EXPECT_EQ(first.file.parent_path(), directory);
  const coupling::DriftTable computed = coupling::readDriftTable(first.file);
  ASSERT_EQ(computed.rows.size(), 2u);
  const coupling::DriftTableRow& headSeas = computed.rows[1];
  EXPECT_EQ(headSeas.headingDeg, 180.0);
  EXPECT_LT(headSeas.cxw, 0.0);
  EXPECT_EQ(headSeas.amplitude, settings.amplitude);
  EXPECT_EQ(cachedRows(), 2u);
  EXPECT_EQ(scenario::driftTableCacheStatus(directory, "wigley", body, settings, grid).file, first.file);

  const scenario::CachedDriftTable second =
      scenario::cachedDriftTable(directory, "wigley", body, settings, grid);
  EXPECT_EQ(second.file, first.file);
  EXPECT_EQ(second.rowsComputed, 0u);
  EXPECT_EQ(second.rowsReused, 2u);

  // Interrupted after the first row: the second one is computed again, to the same value.
  coupling::DriftTable cut = computed;
  cut.rows.resize(1);
  coupling::writeDriftTable(cut, first.file);
  EXPECT_EQ(cachedRows(), 1u);
  const scenario::CachedDriftTable resumed =
      scenario::cachedDriftTable(directory, "wigley", body, settings, grid);
  EXPECT_EQ(resumed.rowsReused, 1u);
  EXPECT_EQ(resumed.rowsComputed, 1u);
  const coupling::DriftTable completed = coupling::readDriftTable(first.file);
  ASSERT_EQ(completed.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(completed.rows[1].cxw, headSeas.cxw);

  // A file at the name whose key is another one is not trusted.
  coupling::DriftTable foreign = completed;
  for (auto& [name, value] : foreign.metadata.other)
    if (name == "cache_key")
      value = "{\"another\":\"table\"}";
  foreign.rows[1].cxw = 1234.0;
  coupling::writeDriftTable(foreign, first.file);
  EXPECT_EQ(cachedRows(), 0u);
  const scenario::CachedDriftTable replaced =
      scenario::cachedDriftTable(directory, "wigley", body, settings, grid);
  EXPECT_EQ(replaced.rowsReused, 0u);
  EXPECT_EQ(replaced.rowsComputed, 2u);
  EXPECT_DOUBLE_EQ(coupling::readDriftTable(first.file).rows[1].cxw, headSeas.cxw);
  std::filesystem::remove_all(directory);
}

}  // namespace helmwave
