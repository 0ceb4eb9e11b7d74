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

/// The angular function S(theta) and dS/dtheta of the total potential on the wall r = a (see above).
inline std::pair<std::complex<double>, std::complex<double>> macCamyFuchsWall(double ka, double theta) {
  using Complex = std::complex<double>;
  const double pi = 3.14159265358979323846;
  const int modes = static_cast<int>(ka) + 30;
  Complex s = 0.0, derivative = 0.0;
  for (int m = 0; m < modes; ++m) {
    const auto j = [&](int n) {
      return n < 0 ? std::pow(-1.0, n) * std::cyl_bessel_j(-n, ka) : std::cyl_bessel_j(n, ka);
    };
    const auto y = [&](int n) {
      return n < 0 ? std::pow(-1.0, n) * std::cyl_neumann(-n, ka) : std::cyl_neumann(n, ka);
    };
    const Complex hankelDerivative(0.5 * (j(m - 1) - j(m + 1)), -0.5 * (y(m - 1) - y(m + 1)));
    const Complex c = (m == 0 ? 1.0 : 2.0) * std::pow(Complex(0.0, -1.0), m) *
                      Complex(0.0, -2.0 / (pi * ka)) / hankelDerivative;
    s += c * std::cos(m * theta);
    derivative -= c * (m * std::sin(m * theta));
  }
  return {s, derivative};
}

/// Mean drift force F_x / (rho g A^2 a) [-] on the deep vertical cylinder at k a.
inline double macCamyFuchsDriftCoefficient(double ka) {
  using Complex = std::complex<double>;
  const double pi = 3.14159265358979323846;
  const int modes = static_cast<int>(ka) + 30;
  const int angles = 4 * modes + 64;
  // Coefficients c_m of S = sum c_m cos(m theta).
  std::vector<Complex> coefficients;
  for (int m = 0; m < modes; ++m) {
    const auto j = [&](int n) {
      return n < 0 ? std::pow(-1.0, n) * std::cyl_bessel_j(-n, ka) : std::cyl_bessel_j(n, ka);
    };
    const auto y = [&](int n) {
      return n < 0 ? std::pow(-1.0, n) * std::cyl_neumann(-n, ka) : std::cyl_neumann(n, ka);
    };
    const Complex hankelDerivative(0.5 * (j(m - 1) - j(m + 1)), -0.5 * (y(m - 1) - y(m + 1)));
    const double neumannFactor = m == 0 ? 1.0 : 2.0;
    coefficients.push_back(neumannFactor * std::pow(Complex(0.0, -1.0), m) * Complex(0.0, -2.0 / (pi * ka)) /
                           hankelDerivative);
  }
  double integral = 0.0;
  for (int a = 0; a < angles; ++a) {
    const double theta = 2.0 * pi * a / angles;
    Complex s = 0.0, derivative = 0.0;
    for (int m = 0; m < modes; ++m) {
      s += coefficients[static_cast<std::size_t>(m)] * std::cos(m * theta);
      derivative -= coefficients[static_cast<std::size_t>(m)] * (m * std::sin(m * theta));
    }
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
  const auto bessel = [](int n, double x) {
    return n < 0 ? std::pow(-1.0, n) * std::cyl_bessel_j(-n, x) : std::cyl_bessel_j(n, x);
  };
  const auto neumann = [](int n, double x) {
    return n < 0 ? std::pow(-1.0, n) * std::cyl_neumann(-n, x) : std::cyl_neumann(n, x);
  };
  // Radial functions R_m(kr) = J_m - (J_m'(ka) / H_m'(ka)) H_m and their derivatives in kr, times
  // eps_m (-i)^m. Phi / (i g A / omega) = e^{kz} sum R_m cos(m theta).
  std::vector<Complex> radial, radialDerivative;
  for (int m = 0; m < modes; ++m) {
    const Complex hankelDerivativeBody(0.5 * (bessel(m - 1, ka) - bessel(m + 1, ka)),
                                       -0.5 * (neumann(m - 1, ka) - neumann(m + 1, ka)));
    const double besselDerivativeBody = 0.5 * (bessel(m - 1, ka) - bessel(m + 1, ka));
    const Complex ratio = besselDerivativeBody / hankelDerivativeBody;
    const Complex hankel(bessel(m, kr), -neumann(m, kr));
    const Complex hankelDerivative(0.5 * (bessel(m - 1, kr) - bessel(m + 1, kr)),
                                   -0.5 * (neumann(m - 1, kr) - neumann(m + 1, kr)));
    const Complex factor = (m == 0 ? 1.0 : 2.0) * std::pow(Complex(0.0, -1.0), m);
    radial.push_back(factor * (bessel(m, kr) - ratio * hankel));
    radialDerivative.push_back(factor *
                               (0.5 * (bessel(m - 1, kr) - bessel(m + 1, kr)) - ratio * hankelDerivative));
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
