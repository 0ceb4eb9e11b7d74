#pragma once
/// @file drift_table_cache.hpp
/// @brief Drift tables made on demand and cached by their inputs (table coupling without a table file,
/// docs/coupling.md "Tables on demand"): the rows a maneuver needs are computed once
/// (core/coupling/drift_table_builder.hpp) and stored under a name derived from everything that determines
/// them, so a second run with the same ship, wave and numerics reads the stored table instantly. An
/// interrupted computation leaves the rows it finished and is resumed by the next run.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "core/coupling/drift_table_builder.hpp"

namespace helmwave::scenario {

/// Changed when a change of the solver or of the table format makes older cached tables wrong; part of
/// every cache key (with the program version), so that such tables are recomputed, not reused.
inline constexpr int kDriftTableCacheRevision = 14;  // 4: rings by arc length; 5: trapezoidal damping;
                                                     // 6: mirror-symmetric S-175 bow face;
                                                     // 7: panel quadrature along the shorter diagonal;
                                                     // 8: ring vertices drift to even spacing gradually;
                                                     // 9: waterline potential at speed from the rings;
                                                     // 10: body velocity at the step's instant;
                                                     // 11: zero-speed grid from the hull's top row;
                                                     // 12: zero-speed beach strength 0.2;
                                                     // 13: a short zero-speed beach is stronger;
                                                     // 14: zero-speed beach at least 0.75 ship lengths

/// The cache key of a table: one line of canonical JSON with the cache revision, the program version, the
/// hull spec, a digest of the floating body (wetted panels, waterlines, mass, restoring, centre of gravity,
/// roll damping), the free modes, the numerics (every TimeDomainOptions field except the per-row slow
/// state), the amplitude, L, B and the grid.
std::string driftTableCacheKey(const std::string& hullSpec, const seakeeping::SeakeepingBody& body,
                               const coupling::DriftTableRunSettings& settings,
                               const coupling::DriftTableGrid& grid);

/// The file name of a key: "drift-table-" + 16 hexadecimal digits of its 64-bit FNV-1a hash + ".csv".
std::string driftTableCacheFileName(const std::string& key);

/// The cache directory: `given` when set, else $HELMWAVE_CACHE_DIR, else $XDG_CACHE_HOME/helmwave, else
/// $HOME/.cache/helmwave (each joined with "drift-tables" except `given`). Throws InputError when none is
/// available (no HOME).
std::filesystem::path driftTableCacheDirectory(const std::optional<std::filesystem::path>& given);

/// The cached table of an on-demand request.
struct CachedDriftTable {
  std::filesystem::path file;    ///< the table file in the cache directory
  std::size_t rows = 0;          ///< rows of the grid (all present on return)
  std::size_t rowsComputed = 0;  ///< rows computed by this call (0: the stored table was reused as is)
  std::size_t rowsReused = 0;    ///< rows read from the cache
};

/// Returns the cached table of the request, computing the rows that are missing (all of them the first
/// time). The table is written after every row (atomically), with the key in its metadata ("cache_key");
/// a cached file whose key differs (a hash collision, or a hand-edited file) is not used: it is recomputed
/// and replaced. events.rowAdded is called after the table is written. Throws FileError (cache directory
/// not writable), CancelledError (progress; the finished rows stay cached), and what computeDriftTableRow
/// throws.
CachedDriftTable cachedDriftTable(const std::filesystem::path& directory, const std::string& hullSpec,
                                  const seakeeping::SeakeepingBody& body,
                                  const coupling::DriftTableRunSettings& settings,
                                  const coupling::DriftTableGrid& grid,
                                  const coupling::DriftTableFillEvents& events = {});

/// What the cache holds for an on-demand request, without computing anything.
struct DriftTableCacheStatus {
  std::filesystem::path file;  ///< where the table is (or would be) cached
  std::size_t rows = 0;        ///< rows of the grid
  std::size_t rowsCached = 0;  ///< grid rows the cached table holds (0: no usable table, e.g. another key)
};

/// The cache status of the request of cachedDriftTable: a cached file whose key matches counts its grid rows;
/// a missing, unreadable or foreign file counts none. Reads only; never throws for the cache's contents.
DriftTableCacheStatus driftTableCacheStatus(const std::filesystem::path& directory,
                                            const std::string& hullSpec,
                                            const seakeeping::SeakeepingBody& body,
                                            const coupling::DriftTableRunSettings& settings,
                                            const coupling::DriftTableGrid& grid);

}  // namespace helmwave::scenario
