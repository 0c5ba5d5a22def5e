#pragma once
/// Equations of motion of a rigid body whose state carries its centre of mass (DESIGN.md
/// section 2): translation m a = F (thesis Eq. 2-28 with the centre of mass as reference point,
/// so the r_c terms vanish), rotation with the full, possibly time-varying inertia tensor
/// (thesis Eq. 2-33 with dI/dt: I w' + I' w + w x (I w) = M) and the quaternion kinematics of
/// thesis Eq. 2-22.
#include <Eigen/LU>

#include "dynamics/state.hpp"

namespace fp::dynamics {

/// Body angular acceleration (rad/s^2, B) from the torque about the CM (N m, B), with the
/// inverse inertia `inertia_inverse` (= mp.inertia.inverse(), formed once where it is constant).
/// Eigen's closed-form 3x3 inverse (cofactors) is cheaper than an LDLT factorisation and solve,
/// and its relative error, the tensor's condition number times 1e-16 (the Delta II's is ~170,
/// its length over its radius squared), is far below the integrator's.
inline Eigen::Vector3d angular_acceleration(const MassProperties& mp, const Eigen::Matrix3d& inertia_inverse,
                                            const Eigen::Vector3d& w, const Eigen::Vector3d& torque_b) {
  // thesis Eq. 2-33, with the inertia-rate term kept
  const Eigen::Vector3d rhs = torque_b - w.cross(mp.inertia * w) - mp.inertia_rate * w;
  return inertia_inverse * rhs;
}

inline Eigen::Vector3d angular_acceleration(const MassProperties& mp, const Eigen::Vector3d& w,
                                            const Eigen::Vector3d& torque_b) {
  return angular_acceleration(mp, mp.inertia.inverse(), w, torque_b);
}

/// Time derivative of the state from the summed wrench (the inverse inertia as above).
inline void rigid_body_derivative(const State& x, const Wrench& wrench, const MassProperties& mp,
                                  const Eigen::Matrix3d& inertia_inverse, State& dxdt) {
  const Eigen::Vector3d w = x.segment<3>(idx::rate);
  dxdt.segment<3>(idx::position) = x.segment<3>(idx::velocity);
  dxdt.segment<3>(idx::velocity) = wrench.force_i / mp.mass;
  dxdt.segment<4>(idx::quaternion) =
      frames::quaternion_rate(x.segment<4>(idx::quaternion), w);  // thesis Eq. 2-22
  dxdt.segment<3>(idx::rate) = angular_acceleration(mp, inertia_inverse, w, wrench.torque_b);
}

inline void rigid_body_derivative(const State& x, const Wrench& wrench,
                                  const MassProperties& mp, State& dxdt) {
  rigid_body_derivative(x, wrench, mp, mp.inertia.inverse(), dxdt);
}

/// Renormalises the quaternion in place when its norm has drifted; true if it changed.
inline bool renormalize_quaternion(State& x, double tolerance = 1e-6) {
  const double n = x.segment<4>(idx::quaternion).norm();
  if (std::abs(n - 1.0) <= tolerance) return false;
  x.segment<4>(idx::quaternion) /= n;
  return true;
}

}  // namespace fp::dynamics
