#include "mass/mass_properties.hpp"

#include <stdexcept>

namespace fp::mass {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// P(c) = |c|^2 1 - c c^T (m^2).
Matrix3d P(const Vector3d& c) { return c.squaredNorm() * Matrix3d::Identity() - c * c.transpose(); }

/// Directional derivative of P at c along v: 2 (c.v) 1 - (v c^T + c v^T).
Matrix3d dP(const Vector3d& c, const Vector3d& v) {
  return 2.0 * c.dot(v) * Matrix3d::Identity() - (v * c.transpose() + c * v.transpose());
}

}  // namespace

MassMoments& MassMoments::operator+=(const MassMoments& o) {
  mass += o.mass;
  mass_rate += o.mass_rate;
  mass_accel += o.mass_accel;
  first += o.first;
  first_rate += o.first_rate;
  first_accel += o.first_accel;
  inertia += o.inertia;
  inertia_rate += o.inertia_rate;
  return *this;
}

Matrix3d point_mass_inertia(double mass, const Vector3d& d) { return mass * P(d); }

Matrix3d parallel_axis_tensor(const Vector3d& d) { return P(d); }

MassMoments moments(const MassProperties& p) {
  MassMoments r;
  r.mass = p.mass;
  r.first = p.mass * p.cm;
  r.inertia = p.inertia + point_mass_inertia(p.mass, p.cm);
  return r;
}

MassMoments moments(const PrimitiveEvaluation& e, const PropellantState& s) {
  const MassProperties& v = e.value;
  const PropellantSensitivity& d = e.sensitivity;
  // moments(v), with P(c) formed once for it and for dJ.
  const Matrix3d pc = P(v.cm);
  MassMoments r;
  r.mass = v.mass;
  r.first = v.mass * v.cm;
  r.inertia = v.inertia + v.mass * pc;
  // Derivatives with respect to m_p.
  const Vector3d dq = d.dmass * v.cm + v.mass * d.dcm;
  const Vector3d d2q = 2.0 * d.dmass * d.dcm + v.mass * d.d2cm;
  const Matrix3d dJ = d.dinertia + d.dmass * pc + v.mass * dP(v.cm, d.dcm);
  // Time derivatives.
  r.mass_rate = d.dmass * s.rate;
  r.mass_accel = d.dmass * s.rate_rate;
  r.first_rate = dq * s.rate;
  r.first_accel = d2q * (s.rate * s.rate) + dq * s.rate_rate;
  r.inertia_rate = dJ * s.rate;
  return r;
}

MassState mass_state(const MassMoments& m) {
  if (!(m.mass > 0.0)) throw std::domain_error("fp::mass::mass_state: mass is not positive");
  MassState s;
  s.mass = m.mass;
  s.mass_rate = m.mass_rate;
  s.cm = m.first / m.mass;
  s.cm_rate = (m.first_rate - m.mass_rate * s.cm) / m.mass;
  s.cm_accel = (m.first_accel - m.mass_accel * s.cm - 2.0 * m.mass_rate * s.cm_rate) / m.mass;
  const Matrix3d pc = P(s.cm);
  s.inertia = m.inertia - m.mass * pc;
  s.inertia_rate = m.inertia_rate - m.mass_rate * pc - m.mass * dP(s.cm, s.cm_rate);
  return s;
}

}  // namespace fp::mass
