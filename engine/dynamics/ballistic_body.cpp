#include "dynamics/ballistic_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fp::dynamics {

DragCoefficient::DragCoefficient(std::vector<double> mach, std::vector<double> cd)
    : mach_(std::move(mach)), cd_(std::move(cd)) {
  if (mach_.empty() || mach_.size() != cd_.size())
    throw std::invalid_argument("drag table needs matching, non-empty Mach and C_D columns");
  for (std::size_t i = 0; i < mach_.size(); ++i) {
    if (!std::isfinite(mach_[i]) || mach_[i] < 0.0)
      throw std::invalid_argument("drag table Mach values must be finite and >= 0");
    if (!std::isfinite(cd_[i]) || cd_[i] < 0.0)
      throw std::invalid_argument("drag table C_D values must be finite and >= 0");
    if (i > 0 && !(mach_[i] > mach_[i - 1]))
      throw std::invalid_argument("drag table Mach values must be strictly increasing");
  }
}

double DragCoefficient::operator()(double mach) const {
  if (mach <= mach_.front()) return cd_.front();
  if (mach >= mach_.back()) return cd_.back();
  const auto it = std::upper_bound(mach_.begin(), mach_.end(), mach);
  const std::size_t i = static_cast<std::size_t>(it - mach_.begin());
  const double f = (mach - mach_[i - 1]) / (mach_[i] - mach_[i - 1]);
  return cd_[i - 1] + f * (cd_[i] - cd_[i - 1]);
}

Wrench aerodynamic_wrench(const BallisticBody& body, const FlightConditions& fc) {
  Wrench w;
  if (fc.airspeed <= 0.0 || fc.dynamic_pressure <= 0.0) return w;
  const Eigen::Vector3d v_hat_b = fc.v_air_b / fc.airspeed;
  Eigen::Vector3d f_b =
      drag_force(fc.dynamic_pressure, body.reference_area, body.drag(fc.mach), v_hat_b);
  if (body.lift_slope != 0.0) {
    // Lift lies along the part of the body X axis normal to the air velocity.
    const Eigen::Vector3d x_perp = Eigen::Vector3d::UnitX() - v_hat_b.x() * v_hat_b;
    const double n = x_perp.norm();
    if (n > 1e-12) {
      const double alpha = total_alpha(fc);
      const double cl = body.lift_slope * std::sin(alpha) * std::cos(alpha);
      f_b += fc.dynamic_pressure * body.reference_area * cl * (x_perp / n);
    }
  }
  w.force_i = fc.c_bi.transpose() * f_b;
  w.torque_b = Eigen::Vector3d(body.cp_offset, 0.0, 0.0).cross(f_b);  // thesis Eq. 2-41
  return w;
}

Wrench gravity_wrench(const Environment& env, const FlightConditions& fc, double mass) {
  Wrench w;
  w.force_i = mass * (fc.c_gi.transpose() * gravity::acceleration(env.gravity, fc.r_g));
  return w;  // no gravity torque about the CM (thesis Eq. 2-43)
}

}  // namespace fp::dynamics
