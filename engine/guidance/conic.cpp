#include "guidance/conic.hpp"

#include <cmath>

namespace fp::guidance {

double stumpff_c(double z) {
  if (z > 1e-6) return (1.0 - std::cos(std::sqrt(z))) / z;
  if (z < -1e-6) return (std::cosh(std::sqrt(-z)) - 1.0) / -z;
  return 0.5 - z / 24.0 + z * z / 720.0;
}

double stumpff_s(double z) {
  if (z > 1e-6) {
    const double s = std::sqrt(z);
    return (s - std::sin(s)) / (s * s * s);
  }
  if (z < -1e-6) {
    const double s = std::sqrt(-z);
    return (std::sinh(s) - s) / (s * s * s);
  }
  return 1.0 / 6.0 - z / 120.0 + z * z / 5040.0;
}

ConicState propagate_conic(const Eigen::Vector3d& r0, const Eigen::Vector3d& v0, double dt, double mu) {
  ConicState out;
  const double rn = r0.norm(), sqmu = std::sqrt(mu);
  const double sigma = r0.dot(v0) / sqmu;        // r v_r / sqrt(mu)
  const double alpha = 2.0 / rn - v0.squaredNorm() / mu;  // 1 / a
  // Universal Kepler equation F(chi) = sigma chi^2 C + (1 - alpha r0) chi^3 S + r0 chi - sqrt(mu) dt.
  double chi = alpha > 1e-12 ? sqmu * dt * alpha : sqmu * dt / rn;
  double c = 0, s = 0, r = rn;
  for (int it = 0; it < 50; ++it) {
    const double z = alpha * chi * chi;
    c = stumpff_c(z);
    s = stumpff_s(z);
    const double chi2 = chi * chi;
    const double f = sigma * chi2 * c + (1.0 - alpha * rn) * chi2 * chi * s + rn * chi - sqmu * dt;
    r = sigma * chi * (1.0 - z * s) + (1.0 - alpha * rn) * chi2 * c + rn;  // dF/dchi = |r|
    const double step = f / r;
    chi -= step;
    if (std::abs(step) <= 1e-12 * std::max(1.0, std::abs(chi))) {
      out.converged = true;
      break;
    }
  }
  const double z = alpha * chi * chi;
  c = stumpff_c(z);
  s = stumpff_s(z);
  const double chi2 = chi * chi;
  const double f = 1.0 - chi2 / rn * c, g = dt - chi2 * chi / sqmu * s;  // Lagrange coefficients
  out.r = f * r0 + g * v0;
  const double rf = out.r.norm();
  const double fdot = sqmu / (rf * rn) * (alpha * chi2 * chi * s - chi), gdot = 1.0 - chi2 / rf * c;
  out.v = fdot * r0 + gdot * v0;
  return out;
}

}  // namespace fp::guidance
