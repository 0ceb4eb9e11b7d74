#pragma once
/// @file regular_wave.hpp
/// @brief The incident regular (Airy) wave seen in the horizontal body frame moving at forward speed U.
///
/// Frame and signs follow core/common/conventions.hpp: body frame o-xyz (x forward, y to port, z up,
/// calm water z = 0) moving at constant speed U along +x; relative heading chi = chi0 - psi (pi = head
/// seas). The frame may also move sideways at the sway speed v along +y (a maneuvering ship frozen over a
/// maneuvering step, core/coupling). With phase theta = omega_e t - k (x cos chi + y sin chi) + theta_0 and
/// omega_e = omega - k (U cos chi + v sin chi):
///   elevation  zeta_I = A cos(theta)
///   potential  phi_I  = -(g A / omega) Z(z) sin(theta),  Z = cosh(k (z + h)) / cosh(k h)  (e^{k z} deep)
/// so that zeta_I = -(1/g) D phi_I / Dt on z = 0 with D/Dt = d/dt|body - U d/dx - v d/dy the earth-fixed time
/// derivative, and the linear dynamic pressure is p_I = -rho D phi_I / Dt = rho g A Z(z) cos(theta).

#include <Eigen/Core>

#include "core/waves/dispersion.hpp"

namespace helmwave::waves {

/// Parameters of a regular incident wave.
struct RegularWaveParameters {
  /// Wave amplitude A [m] (> 0).
  double amplitude = 1.0;
  /// Wave (absolute) frequency omega [rad/s] (> 0).
  double omega = 1.0;
  /// Relative heading chi [rad]: direction of propagation relative to the ship's x axis (pi = head seas).
  double heading = 3.14159265358979323846;
  /// Forward speed U [m/s] of the body frame along +x.
  double speed = 0.0;
  /// Sway speed v [m/s] of the body frame along +y (to port); 0 on a straight course.
  double sway = 0.0;
  /// Phase offset theta_0 [rad] added to the phase (0: crest at the body-frame origin at t = 0). A
  /// maneuvering ship sets it from its earth position so that the earth-fixed wave stays continuous.
  double phase = 0.0;
  /// Water depth h [m]; kInfiniteDepth for deep water.
  double depth = kInfiniteDepth;
};

/// An incident regular wave evaluated in the body frame (positions [m] in the body frame, time t [s]).
class RegularWave {
 public:
  /// Throws InputError for a non-positive amplitude or frequency, or a bad depth.
  explicit RegularWave(const RegularWaveParameters& parameters);

  const RegularWaveParameters& parameters() const { return parameters_; }
  /// Wave number k [rad/m].
  double waveNumber() const { return k_; }
  /// Wave length [m].
  double waveLength() const;
  /// Encounter frequency omega_e [rad/s].
  double encounterFrequency() const { return omegaE_; }

  /// Phase theta = omega_e t - k (x cos chi + y sin chi) + theta_0 [rad].
  double phase(double x, double y, double t) const;
  /// Elevation zeta_I [m] at (x, y) and time t.
  double elevation(double x, double y, double t) const;
  /// Horizontal gradient (d zeta_I/dx, d zeta_I/dy) of the elevation at (x, y) and time t [-].
  Eigen::Vector2d elevationGradient(double x, double y, double t) const;
  /// Potential phi_I [m^2/s] at point p (z <= 0).
  double potential(const Eigen::Vector3d& p, double t) const;
  /// Fluid velocity grad(phi_I) [m/s] at point p.
  Eigen::Vector3d velocity(const Eigen::Vector3d& p, double t) const;
  /// Time derivative of phi_I at a point fixed in the moving body frame [m^2/s^2].
  double potentialRateInBodyFrame(const Eigen::Vector3d& p, double t) const;
  /// Linear dynamic pressure p_I = -rho D phi_I / Dt [Pa] for density rho [kg/m^3].
  double dynamicPressure(const Eigen::Vector3d& p, double t, double rho) const;

 private:
  /// Depth factor Z(z) and its z-derivative.
  double depthFactor(double z) const;
  double depthFactorDerivative(double z) const;

  RegularWaveParameters parameters_;
  double k_ = 0.0;
  double omegaE_ = 0.0;
  double cosHeading_ = 1.0;
  double sinHeading_ = 0.0;
};

}  // namespace helmwave::waves
