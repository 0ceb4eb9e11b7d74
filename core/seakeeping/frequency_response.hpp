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
