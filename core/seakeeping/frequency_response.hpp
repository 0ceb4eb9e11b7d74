#pragma once
/// @file frequency_response.hpp
/// @brief From the transient records of a broadband (pulse) run to frequency curves: Fourier transforms of
/// sampled records at chosen frequencies, the added mass and damping they give, and the retardation function
/// of the Cummins equation from a damping curve (docs/radiation-curves.md).
///
/// Transform convention (conventions.hpp time factor exp(i omega t)): X(omega) = int x(t) exp(-i omega t) dt,
/// so that a record x(t) = Re{X0 exp(i omega t)} corresponds to the complex amplitude X0.

#include <complex>
#include <string>
#include <vector>

namespace helmwave::seakeeping {

/// The band of frequencies [rad/s] within which a curve is trustworthy, and the limit that set each end
/// ("requested" while no limit is tighter than the requested band).
struct UsableRange {
  double min = 0.0;
  double max = 0.0;
  std::string minLimit = "requested";
  std::string maxLimit = "requested";
  /// Raises min to omega when omega is finite and above it, naming why.
  void raiseMin(double omega, const char* why);
  /// Lowers max to omega when omega is finite and below it, naming why.
  void lowerMax(double omega, const char* why);
  /// Whether omega lies within [min, max] (relative round-off allowed).
  bool contains(double omega) const;
};

/// Trapezoidal Fourier transform X(omega) = int x(t) exp(-i omega t) dt of samples x_n at t_n = n dt,
/// n = 0..N-1 [units of x times s]. The record is taken as zero outside [t_0, t_{N-1}].
std::complex<double> fourierTransform(const std::vector<double>& samples, double dt, double omega);

/// Displacement pulse of a broadband radiation run, a Gaussian wave packet
/// xi(t) = amplitude exp(-((t - centre)/width)^2) cos(carrier (t - centre)) [m or rad, s, rad/s]; carrier 0
/// gives the plain Gaussian. Its velocity spectrum is concentrated around the carrier, so that little energy
/// goes into waves longer than the band's (which the beach, sized for the band, would reflect).
struct GaussianPulse {
  double amplitude = 1.0;
  double centre = 0.0;
  double width = 1.0;
  double carrier = 0.0;
  double displacement(double t) const;
  double velocity(double t) const;
  /// |V(omega)| of the velocity: omega amplitude width sqrt(pi)/2 (exp(-((omega - carrier) width/2)^2) +
  /// exp(-((omega + carrier) width/2)^2)) [m or rad].
  double velocitySpectrum(double omega) const;
  /// The frequency at which velocitySpectrum peaks [rad/s].
  double peakFrequency() const;
};

/// Watches the force level of a broadband (pulse or packet) run once its excitation is over, step by step,
/// and says when to end the record: when the response has decayed below tailTolerance of its peak (the
/// transform is then complete), or when it grows again although the excitation has passed (a slow
/// free-surface instability, docs/radiation-curves.md): then the record should be cut at the quietest
/// step seen, before the growing part enters the transform. The level is the largest |force| over the last
/// tailSteps steps (a sliding window), so that one zero crossing does not count as decay.
class DecayMonitor {
 public:
  enum class Verdict {
    Continue,  ///< keep stepping
    Decayed,   ///< the level fell below tailTolerance of the peak: end the record here
    Growth,    ///< the level grew growthFactor-fold above its quietest, itself below passedFraction of the
               ///< peak: cut the record at quietestStep()
  };
  /// tailTolerance and passedFraction relative to the peak level, growthFactor relative to the quietest
  /// level; tailSteps >= 1.
  DecayMonitor(double tailTolerance, int tailSteps, double growthFactor = 10.0, double passedFraction = 0.05);
  /// Records the force level of step `step` (steps in increasing order, from 0) [any force unit].
  /// excitationOver: the pulse or packet has passed the body, so decay and growth are judged.
  Verdict observe(int step, double level, bool excitationOver);
  /// The largest level seen.
  double peak() const { return peak_; }
  /// The windowed level at the last judged step (after a Growth verdict: the quietest one).
  double tailLevel() const { return tailLevel_; }
  /// tailLevel() / peak() (0 before anything was seen).
  double tailRatio() const { return peak_ > 0.0 ? tailLevel_ / peak_ : 0.0; }
  /// The step of the quietest windowed level after the excitation (-1 before any was judged).
  int quietestStep() const { return quietestStep_; }

 private:
  double tailTolerance_;
  int tailSteps_;
  double growthFactor_;
  double passedFraction_;
  std::vector<double> window_;  // the last tailSteps levels, circular
  int seen_ = 0;
  double peak_ = 0.0;
  double tailLevel_ = 0.0;
  double quietest_ = 0.0;
  int quietestStep_ = -1;
};

/// Added mass and damping at omega from the transforms of the radiation force F_i(t) and of the velocity
/// v(t) of the forced mode: F(omega) = -(i omega A + B) V(omega), so B = Re(-F/V), A = Im(-F/V) / omega.
struct AddedMassDamping {
  double addedMass = 0.0;
  double damping = 0.0;
};
AddedMassDamping addedMassDampingFromTransforms(std::complex<double> force, std::complex<double> velocity,
                                                double omega);

/// Retardation function K(t) = (2/pi) int_0^inf B(omega) cos(omega t) domega of a damping curve B(omega_k)
/// (omega increasing, > 0), taken as linear between the points, falling linearly to 0 at omega = 0 and zero
/// above the last point (a truncation: K is then smoothed on the scale 2 pi / omega_max). Exact integration
/// of the piecewise-linear curve. Returns K at the given times [SI per unit of B per s].
std::vector<double> retardationFunction(const std::vector<double>& omegas, const std::vector<double>& damping,
                                        const std::vector<double>& times);

}  // namespace helmwave::seakeeping
