#pragma once
/// @file harmonic_analysis.hpp
/// @brief Least-squares harmonic fits over whole periods and detection of the end of the start-up transient.

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace helmwave::seakeeping {

/// y(t) ~ mean + sine sin(omega t) + cosine cos(omega t).
struct HarmonicFit {
  double mean = 0.0;
  double sine = 0.0;
  double cosine = 0.0;
  /// Complex amplitude Y with y = Re{Y exp(i omega t)} (conventions.hpp time factor): Y = cosine - i sine.
  std::complex<double> complexAmplitude() const { return {cosine, -sine}; }
};

/// Least-squares fit of samples y(t_s), s in [begin, end), at frequency omega [rad/s].
HarmonicFit fitHarmonic(const std::vector<double>& times, const std::vector<double>& values, double omega,
                        std::size_t begin, std::size_t end);

/// Length of the block fits that detectSteadyWindow compares with the fit over the whole window [periods].
inline constexpr int kSteadyBlockPeriods = 2;

/// The steady part of a record: samples [begin, end) covering `periods` whole periods.
struct SteadyWindow {
  std::size_t begin = 0;
  std::size_t end = 0;
  int periods = 0;
  /// True when a window passing the tests of detectSteadyWindow was found; false when the record ended first
  /// (the last minimumPeriods periods are then used, still transient, and the caller should warn).
  bool settled = false;
  /// Time at which the steady window starts [s].
  double startTime = 0.0;
};

/// Finds the start of the steady part of a record: the earliest whole period p >= max(1, skipPeriods) such
/// that the windows [p, end) and [p + 1, end) of every signal pass two tests, and returns the window from p
/// to the last whole period.
///  1. Consistency: the harmonic fit over every block of kSteadyBlockPeriods consecutive periods inside the
///     window differs from the fit over the whole window by less than tolerance / 2 times the window fit's
///     amplitude (catches beats, reflections arriving late, growth and fast transients).
///  2. Remaining transient: the one-period fits f_j of the window are fitted by a decaying transient
///     f_j ~ F + C r^j (least squares, r on a grid in [0, 0.95], i.e. e-folding times up to 20 periods), and
///     the window fit must differ from the extrapolated steady value F by less than tolerance / 4 of the
///     amplitude (a slow transient changes little from period to period but biases the fit by many times that
///     change).
/// The window must hold at least max(minimumPeriods, 2 kSteadyBlockPeriods) periods. A transient slower than
/// the record cannot be told from a steady signal; such records may pass. When no start passes, settled is
/// false and the last minimumPeriods periods are returned. Samples are equally spaced, stepsPerPeriod (>= 4)
/// per period, starting at t = 0 (one fit over whole periods is then the mean of its one-period fits).
/// @param signals records sampled at `times` (each the size of times); relative tests per signal.
/// @param omega the fitted frequency [rad/s].
/// @param tolerance relative tolerance [-] (the solver's default is 0.01).
SteadyWindow detectSteadyWindow(const std::vector<double>& times,
                                const std::vector<std::vector<double>>& signals, double omega,
                                int stepsPerPeriod, int skipPeriods, double tolerance, int minimumPeriods);

}  // namespace helmwave::seakeeping
