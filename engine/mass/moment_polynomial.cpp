#include "mass/moment_polynomial.hpp"

#include <numbers>

namespace fp::mass {

using Eigen::Matrix3d;
using Eigen::Vector3d;

MomentPolynomial::MomentPolynomial() {
  first.fill(Vector3d::Zero());
  inertia.fill(Matrix3d::Zero());
}

MassMoments MomentPolynomial::coefficient(int k) const {
  MassMoments m;
  const auto i = static_cast<std::size_t>(k);
  m.mass = mass[i];
  m.first = first[i];
  m.inertia = inertia[i];
  return m;
}

void MomentPolynomial::set_coefficient(int k, const MassMoments& m) {
  const auto i = static_cast<std::size_t>(k);
  mass[i] = m.mass;
  first[i] = m.first;
  inertia[i] = m.inertia;
}

MomentPolynomial& MomentPolynomial::operator+=(const MomentPolynomial& o) {
  for (std::size_t k = 0; k < kTerms; ++k) {
    mass[k] += o.mass[k];
    first[k] += o.first[k];
    inertia[k] += o.inertia[k];
  }
  return *this;
}

void MomentPolynomial::add_to(MassMoments& total, const PropellantState& s) const {
  const double m = s.mass, r = s.rate, rr = s.rate_rate;
  // Horner: the value, d/dm_p and d2/dm_p2 of each cubic.
  const double mv = mass[0] + m * (mass[1] + m * (mass[2] + m * mass[3]));
  const double md = mass[1] + m * (2.0 * mass[2] + 3.0 * m * mass[3]);
  const double mdd = 2.0 * mass[2] + 6.0 * m * mass[3];
  total.mass += mv;
  total.mass_rate += md * r;
  total.mass_accel += mdd * r * r + md * rr;
  const Vector3d qd = first[1] + m * (2.0 * first[2] + 3.0 * m * first[3]);
  const Vector3d qdd = 2.0 * first[2] + 6.0 * m * first[3];
  total.first += first[0] + m * (first[1] + m * (first[2] + m * first[3]));
  total.first_rate += qd * r;
  total.first_accel += qdd * (r * r) + qd * rr;
  total.inertia += inertia[0] + m * (inertia[1] + m * (inertia[2] + m * inertia[3]));
  total.inertia_rate += (inertia[1] + m * (2.0 * inertia[2] + 3.0 * m * inertia[3])) * r;
}

// LiquidPropellant::evaluate expanded (thesis Eqs. 3-92..3-95 for uniform_density). The CM is at
// x = -x_c on the axis, so P(r_c) = diag(0, x_c^2, x_c^2).
MomentPolynomial moment_polynomial(const LiquidPropellant& p) {
  MomentPolynomial c;
  c.tank = p.tank;
  const double r2 = p.radius * p.radius;
  c.mass[1] = 1.0;
  if (p.model == LiquidModel::uniform_density) {
    // m = m_p at x_c = s + L/2; I = m_p diag(R^2/2, (3R^2 + L^2)/12, same) + m_p P(r_c).
    const double xc = p.station + 0.5 * p.length;
    const double t = (3.0 * r2 + p.length * p.length) / 12.0 + xc * xc;
    c.first[1] = Vector3d(-xc, 0.0, 0.0);
    c.inertia[1].diagonal() << 0.5 * r2, t, t;
  } else {
    // Column of height h = L m_p / m_p0 with its CM at x_c = a - b m_p (a = s + L, b = L / (2 m_p0)):
    // I_yy = m_p (3R^2 + h^2)/12 + m_p x_c^2 = (R^2/4 + a^2) m_p - 2ab m_p^2 + (b^2 + (2b)^2/12) m_p^3.
    const double a = p.station + p.length;
    const double b = 0.5 * p.length / p.initial_mass;
    c.first[1] = Vector3d(-a, 0.0, 0.0);
    c.first[2] = Vector3d(b, 0.0, 0.0);
    c.inertia[1].diagonal() << 0.5 * r2, 0.25 * r2 + a * a, 0.25 * r2 + a * a;
    c.inertia[2].diagonal() << 0.0, -2.0 * a * b, -2.0 * a * b;
    const double cubic = b * b + (4.0 * b * b) / 12.0;
    c.inertia[3].diagonal() << 0.0, cubic, cubic;
  }
  return c;
}

// SolidGrain::evaluate expanded (thesis Eqs. 3-57..3-60, 3-97..3-100): with r_i^2 = Ro^2 - k m_p
// (k = 1 / (rho pi L)), I_xx = Ro^2 m_p - k m_p^2 / 2 and
// I_yy = ((6 Ro^2 + L^2)/12 + x_c^2) m_p - k m_p^2 / 4, the CM fixed at x_c = s + L/2.
MomentPolynomial moment_polynomial(const SolidGrain& g) {
  MomentPolynomial c;
  c.tank = g.tank;
  const double ro2 = g.outer_radius * g.outer_radius;
  const double k = 1.0 / (g.density * std::numbers::pi * g.length);
  const double xc = g.station + 0.5 * g.length;
  c.mass[1] = 1.0;
  c.first[1] = Vector3d(-xc, 0.0, 0.0);
  const double t = (6.0 * ro2 + g.length * g.length) / 12.0 + xc * xc;
  c.inertia[1].diagonal() << ro2, t, t;
  c.inertia[2].diagonal() << -0.5 * k, -0.25 * k, -0.25 * k;
  return c;
}

}  // namespace fp::mass
