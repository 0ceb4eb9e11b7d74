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

/// Least-squares fit of y(t) ~ mean + slope t + sine sin(omega t) + cosine cos(omega t) over samples [begin,
/// end): the harmonic of a free mode without restoring (surge, sway, yaw), whose start-up leaves a steady
/// drift velocity that a plain fit would fold into the sine part. Returns the harmonic part (mean at the
/// window start, the slope dropped).
HarmonicFit fitHarmonicWithTrend(const std::vector<double>& times, const std::vector<double>& values,
                                 double omega, std::size_t begin, std::size_t end);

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
/// @param quadratureWise when true, both tests hold for each quadrature of the fit separately (the cosine and
///        the sine part), each against its own size but at least a tenth of the amplitude: a forced-motion
///        record whose damping part is a tenth of its added-mass part then settles to the tolerance of the
///        damping (the hemisphere's heave at K a = 3, docs/radiation-curves.md). false: against the
///        amplitude.
SteadyWindow detectSteadyWindow(const std::vector<double>& times,
                                const std::vector<std::vector<double>>& signals, double omega,
                                int stepsPerPeriod, int skipPeriods, double tolerance, int minimumPeriods,
                                bool quadratureWise = false);

/// First-harmonic amplitudes of a field (many values per time step, e.g. a potential at every panel),
/// accumulated one period at a time so that the steady window, known only after the run
/// (detectSteadyWindow), can be chosen afterwards without storing the time series.
///
/// Samples are those of the solver: y_n at t_n = n dt, dt = 2 pi / (omega stepsPerPeriod). Period block p
/// holds samples [p stepsPerPeriod, (p + 1) stepsPerPeriod); its amplitude is
///   Y_p = (2 / stepsPerPeriod) sum_n y_n exp(-i omega t_n),
/// the exact one-period least-squares fit of y ~ mean + Re{Y exp(i omega t)} (fitHarmonic) for equally
/// spaced samples over a whole period. A sample of an unfinished last period is ignored.
class PeriodHarmonics {
 public:
  PeriodHarmonics() = default;
  /// size values per sample; omega [rad/s] the fitted (encounter) frequency; at least 4 steps per period.
  PeriodHarmonics(Eigen::Index size, double omega, int stepsPerPeriod, int periods);

  /// Adds sample n (t_n = n dt) of the field (size values).
  void add(int n, const Eigen::Ref<const Eigen::VectorXd>& values);
  /// Adds sample n of a field given as base + columns * weights (e.g. a potential plus the
  /// infinite-frequency potentials times the body velocities) without forming it.
  void add(int n, const Eigen::Ref<const Eigen::VectorXd>& base,
           const Eigen::Ref<const Eigen::MatrixXd>& columns,
           const Eigen::Ref<const Eigen::VectorXd>& weights);

  Eigen::Index size() const { return blocks_.rows(); }
  /// Completed period blocks.
  int periods() const { return completed_; }
  /// One-period amplitudes, one column per period block (size x periods).
  const Eigen::MatrixXcd& blocks() const { return blocks_; }
  /// Mean of the one-period amplitudes over periods [first, last) = the fit over that window.
  Eigen::VectorXcd amplitude(int first, int last) const;

 private:
  Eigen::MatrixXcd blocks_;
  double omega_ = 0.0;
  double dt_ = 0.0;
  int stepsPerPeriod_ = 0;
  int completed_ = 0;
  /// Work buffer of the two-part add (size values).
  Eigen::VectorXd combined_;
};

}  // namespace helmwave::seakeeping
