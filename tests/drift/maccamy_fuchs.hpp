#pragma once
/// @file maccamy_fuchs.hpp
/// @brief Analytic oracle for the tests: the mean horizontal drift force on a fixed vertical circular
/// cylinder of radius a extending through deep water (MacCamy & Fuchs 1954 scattering, deep-water form),
/// from the exact first-order solution integrated over the cylinder (near-field formula: waterline term plus
/// the quadratic velocity term, the only two for a fixed body).
///
/// With the time factor e^{i omega t} and zeta_I = A cos(omega t - k x), the total potential on r = a is
///   Phi = (i g A / omega) e^{k z} S(theta),  S = sum_m eps_m (-i)^m (-2 i / (pi k a)) cos(m theta) / H_m'(k
///   a)
/// (H = H^(2), outgoing; the Wronskian J_m Y_m' - J_m' Y_m = 2 / (pi k a) removes J), zeta = A S(theta) and
/// d Phi/dr = 0. Integrating e^{2 k z} over z in (-inf, 0) gives
///   F_x = 1/4 rho g A^2 a  int_0^{2 pi} [ -1/2 |S|^2 + |S'|^2 / (2 (k a)^2) ] cos(theta) d theta,
/// which tends to the short-wave limit 2/3 rho g A^2 a (total reflection on the lit half).

#include <cmath>
#include <complex>
#include <utility>
#include <vector>

namespace helmwave::drift::testing {

/// J_n(x) and Y_n(x) for any integer order (J_{-n} = (-1)^n J_n, likewise Y).
inline double besselJ(int n, double x) {
  return n < 0 ? std::pow(-1.0, n) * std::cyl_bessel_j(-n, x) : std::cyl_bessel_j(n, x);
}
inline double besselY(int n, double x) {
  return n < 0 ? std::pow(-1.0, n) * std::cyl_neumann(-n, x) : std::cyl_neumann(n, x);
}
/// H_m^(2)(x) = J_m - i Y_m (outgoing waves for the time factor e^{i omega t}) and its derivative.
inline std::complex<double> hankel(int m, double x) {
  return {besselJ(m, x), -besselY(m, x)};
}
inline std::complex<double> hankelDerivative(int m, double x) {
  return {0.5 * (besselJ(m - 1, x) - besselJ(m + 1, x)), -0.5 * (besselY(m - 1, x) - besselY(m + 1, x))};
}
/// Coefficients c_m of S(theta) = sum_m c_m cos(m theta) on the wall, m = 0..modes-1.
inline std::vector<std::complex<double>> wallCoefficients(double ka, int modes) {
  const double pi = 3.14159265358979323846;
  std::vector<std::complex<double>> coefficients;
  for (int m = 0; m < modes; ++m) {
    coefficients.push_back((m == 0 ? 1.0 : 2.0) * std::pow(std::complex<double>(0.0, -1.0), m) *
                           std::complex<double>(0.0, -2.0 / (pi * ka)) / hankelDerivative(m, ka));
  }
  return coefficients;
}

/// The angular function S(theta) and dS/dtheta of the total potential on the wall r = a (see above).
inline std::pair<std::complex<double>, std::complex<double>> macCamyFuchsWall(double ka, double theta) {
  const std::vector<std::complex<double>> coefficients = wallCoefficients(ka, static_cast<int>(ka) + 30);
  std::complex<double> s = 0.0, derivative = 0.0;
  for (std::size_t m = 0; m < coefficients.size(); ++m) {
    s += coefficients[m] * std::cos(static_cast<double>(m) * theta);
    derivative -= coefficients[m] * (static_cast<double>(m) * std::sin(static_cast<double>(m) * theta));
  }
  return {s, derivative};
}

/// Mean drift force F_x / (rho g A^2 a) [-] on the deep vertical cylinder at k a.
inline double macCamyFuchsDriftCoefficient(double ka) {
  const double pi = 3.14159265358979323846;
  const int angles = 4 * (static_cast<int>(ka) + 30) + 64;
  double integral = 0.0;
  for (int a = 0; a < angles; ++a) {
    const double theta = 2.0 * pi * a / angles;
    const auto [s, derivative] = macCamyFuchsWall(ka, theta);
    integral += (-0.5 * std::norm(s) + std::norm(derivative) / (2.0 * ka * ka)) * std::cos(theta);
  }
  return 0.25 * integral * 2.0 * pi / angles;
}

/// The same force from the far-field (momentum-flux) formula of core/drift/mean_drift.hpp evaluated with the
/// exact scattered field on a control cylinder of radius R = ratio * a (> 1): an independent check of that
/// formula's terms and signs, F_x / (rho g A^2 a) [-]. Deep water: every term carries e^{2 k z}, whose
/// depth integral is 1 / (2 k).
inline double macCamyFuchsFarFieldCoefficient(double ka, double radiusRatio) {
  using Complex = std::complex<double>;
  const double pi = 3.14159265358979323846;
  const double kr = ka * radiusRatio;
  const int modes = static_cast<int>(kr) + 30;
  const int angles = 4 * modes + 64;
  // Radial functions R_m(kr) = J_m - (J_m'(ka) / H_m'(ka)) H_m and their derivatives in kr, times
  // eps_m (-i)^m. Phi / (i g A / omega) = e^{kz} sum R_m cos(m theta).
  std::vector<Complex> radial, radialDerivative;
  for (int m = 0; m < modes; ++m) {
    const Complex ratio = 0.5 * (besselJ(m - 1, ka) - besselJ(m + 1, ka)) / hankelDerivative(m, ka);
    const Complex factor = (m == 0 ? 1.0 : 2.0) * std::pow(Complex(0.0, -1.0), m);
    radial.push_back(factor * (besselJ(m, kr) - ratio * hankel(m, kr)));
    radialDerivative.push_back(
        factor * (0.5 * (besselJ(m - 1, kr) - besselJ(m + 1, kr)) - ratio * hankelDerivative(m, kr)));
  }
  // In units of C = i g A / omega, |C|^2 = g A^2 / k; zeta = -(i omega / g) Phi = A e^{..} sum R_m cos.
  double waterline = 0.0, flux = 0.0;
  for (int a = 0; a < angles; ++a) {
    const double theta = 2.0 * pi * a / angles;
    Complex phi = 0.0, phiR = 0.0, phiTheta = 0.0;
    for (int m = 0; m < modes; ++m) {
      phi += radial[static_cast<std::size_t>(m)] * std::cos(m * theta);
      phiR += radialDerivative[static_cast<std::size_t>(m)] * std::cos(m * theta);       // d/d(kr)
      phiTheta -= radial[static_cast<std::size_t>(m)] * (m * std::sin(m * theta)) / kr;  // (1/(kr)) d/dtheta
    }
    // Gradient / k in units of C: (phiR, phiTheta, phi) in (r, theta, z).
    const Complex phiX = phiR * std::cos(theta) - phiTheta * std::sin(theta);
    const double squared = std::norm(phiR) + std::norm(phiTheta) + std::norm(phi);
    waterline += std::norm(phi) * std::cos(theta);
    flux += 0.5 * squared * std::cos(theta) - std::real(phiX * std::conj(phiR));
  }
  const double dTheta = 2.0 * pi / angles;
  const double radius = radiusRatio;  // in units of a
  // Waterline: -1/2 rho g <zeta^2> = -1/4 rho g A^2 |S|^2. Flux: the depth integral of |grad Phi|^2 is
  // |C|^2 k^2 / (2 k) = g A^2 / 2 times the sums, and 1/2 rho <|grad phi|^2> - rho <phi_x phi_r> = 1/4 rho
  // (|grad Phi|^2 cos - 2 Re{Phi_x conj(Phi_r)}), so both together are rho g A^2 / 4 times the sums.
  return -0.25 * waterline * radius * dTheta + 0.25 * flux * radius * dTheta;
}

}  // namespace helmwave::drift::testing
