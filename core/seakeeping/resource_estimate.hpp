#pragma once
/// @file resource_estimate.hpp
/// @brief Memory and wall-clock estimate of a time-domain Rankine panel run, made once the free-surface grid
/// is built and before the N x N influence matrix is assembled, so that a run that cannot fit the machine is
/// refused in milliseconds instead of swapping or being killed after minutes (docs/seakeeping.md, "Outputs
/// and the resource estimate").
///
/// Model (N = hull + free-surface panels, R = output rows = free-surface + hull (x 2 at forward speed)):
///   memory   the process's resident size before assembly, plus s N^2 (LU factors) + 4 N (pivots) + s R N
///   (output rows) + kBytesPerUnknown N (grid, operators, with s = 4 bytes in single precision, 8 in double;
///            per-panel arrays and snapshots). The double-body basic flow's 2 x 8 N_hull^2 matrices are freed
///            before the Rankine matrix is assembled, so they never add to the peak.
///   time     assembly N^2 influence evaluations at kInfluencePerSecond, LU (2/3) N^3 flops at kLuFlops,
///            each solve 2 N^2 + 2 R N flops at kSolveFlops (memory-bandwidth bound), both rates twice as
///            high in single precision (half the bytes; sgetrf 2.1-2.3 times dgetrf), for the power iteration
///            (40 solves), the infinite-frequency potentials (6) and every time step; the double-body basic
///            flow adds 2 N_hull^2 evaluations and (2/3) N_hull^3 flops. In the transfer form of the
///            regular-wave runs (TimeDomainOptions::transferSolve) a step is 2 F N flops (F free-surface
///            rows) at the same rate, the transfer itself 2 N^2 F flops at the LU rate, and its transposed
///            copy of the free-surface rows (s F N) adds to the peak memory. The time-step count uses the
///            continuous Dirichlet-to-Neumann estimate lambda_max = pi / dx_min in place of the power
///            iteration the solver runs after the LU.
/// The rates are stated constants measured on the project's 2-core machine (docs/seakeeping.md).

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "core/seakeeping/free_surface_grid.hpp"

namespace helmwave::seakeeping {

struct TimeDomainOptions;

/// Influence evaluations (one source panel at one collocation point, potential and gradient) per second of
/// the parallel assembly [1/s] (S-175, N = 5616: 31.5e6 in 2.2-3.4 s on 2 cores).
inline constexpr double kInfluencePerSecond = 1.0e7;
/// LU factorisation rate, OpenBLAS dgetrf on 2 cores [flop/s] (measured 26-39 GFLOP/s idle, 8 under load).
inline constexpr double kLuFlops = 20.0e9;
/// Back-substitution + output product rate [flop/s] (memory-bound: measured 3.1-6.4 GFLOP/s).
inline constexpr double kSolveFlops = 4.0e9;
/// Bytes per unknown besides the two dense matrices [bytes] (meshes, operators, per-panel arrays,
/// last-period snapshots).
inline constexpr std::size_t kBytesPerUnknown = 1024;

/// What a run will need, estimated before assembly.
struct ResourceEstimate {
  /// Order N of the mixed system (hull + free-surface panels) [-].
  Eigen::Index unknowns = 0;
  /// Rows of the output matrix [-].
  Eigen::Index outputRows = 0;
  /// Memory the run allocates [bytes]: what must fit in the available memory.
  std::size_t runBytes = 0;
  /// Expected peak resident size of the process [bytes]: its resident size when the estimate was made (code,
  /// libraries, meshes) plus runBytes; what getrusage's ru_maxrss measures.
  std::size_t memoryBytes = 0;
  /// Memory available on the machine when the estimate was made [bytes]; 0 = unknown (no check).
  std::size_t availableBytes = 0;
  /// Estimated time steps (all periods) [-].
  long long steps = 0;
  /// Estimated wall-clock times [s]: assembly (with the basic flow), LU factorisation, solves (power
  /// iteration and time stepping), and their sum.
  double assemblySeconds = 0.0;
  double factorSeconds = 0.0;
  /// The transfer of the free-surface rows (transfer form only, else 0) [s].
  double transferSeconds = 0.0;
  double steppingSeconds = 0.0;
  double seconds = 0.0;
};

/// Resident size of this process now [bytes] (/proc/self/statm); 0 when unreadable.
std::size_t residentMemoryBytes();

/// Memory available for a new run [bytes]: the environment variable HELMWAVE_AVAILABLE_MEMORY_BYTES when it
/// is set to a non-negative integer (tests, or a user who wants a tighter limit), else MemAvailable of
/// /proc/meminfo; 0 when neither is readable (then no run is refused).
std::size_t availableMemoryBytes();

/// The estimate for a run on grid with hullPanels hull panels at encounter frequency omegaE [rad/s] and the
/// given options (speed, linearisation, steps per period, periods, step fractions).
/// transferForm: the run steps in the transfer form (a regular-wave run with
/// TimeDomainOptions::transferSolve).
ResourceEstimate estimateResources(const FreeSurfaceGrid& grid, Eigen::Index hullPanels, double omegaE,
                                   const TimeDomainOptions& options, bool transferForm = false);

/// One line for logs and progress reports, e.g. "N = 5616 unknowns, about 0.58 GB of memory and 65 s".
std::string describeEstimate(const ResourceEstimate& estimate);

/// Throws InputError when estimate.runBytes exceeds estimate.availableBytes (known), naming the sizes
/// and the options that reduce N: --fs-panels-per-wavelength, --fs-domain, --fs-beach, --panels.
void refuseIfMemoryExceeded(const ResourceEstimate& estimate, const FreeSurfaceGridOptions& grid,
                            Eigen::Index hullPanels);

}  // namespace helmwave::seakeeping
