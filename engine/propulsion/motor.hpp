#pragma once
/// A thrusting element (strap-on, stage engine): thrust curve, Isp, nozzle exit area, nozzle
/// position and axis, optional gimbal. Pure kernels for its thrust, mass flow and moment.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "propulsion/thrust_curve.hpp"

namespace fp::propulsion {

constexpr double kG0 = 9.80665;  ///< m/s^2, standard gravity for Isp

struct Gimbal {
  double max_angle = 0.0;  ///< rad, about each gimbal axis; 0: fixed nozzle
  double max_rate = 0.0;   ///< rad/s
};

struct MotorSpec {
  std::string name;
  ThrustCurve vacuum_thrust;  ///< N vs s from ignition
  double isp_vacuum = 300.0;  ///< s
  double exit_area = 0.0;     ///< m^2, for T = T_vac - p_a A_e
  /// Nozzle exit centre in B relative to the core nose tip (m): x = -station.
  Eigen::Vector3d nozzle_position = Eigen::Vector3d::Zero();
  /// Thrust direction in B with the gimbal at zero (unit; +X pushes the vehicle forward).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  Gimbal gimbal;
};

/// Thrust direction in B for gimbal angles (pitch about B's Y, yaw about B's Z), rad.
/// R_z(yaw) R_y(pitch) axis, the two plane rotations written out (no rotation matrices formed).
inline Eigen::Vector3d gimballed_axis(const Eigen::Vector3d& axis, double pitch, double yaw) {
  const double cp = std::cos(pitch), sp = std::sin(pitch), cy = std::cos(yaw), sy = std::sin(yaw);
  const double x = cp * axis.x() + sp * axis.z(), z = cp * axis.z() - sp * axis.x();
  return {cy * x - sy * axis.y(), sy * x + cy * axis.y(), z};
}

/// Thrust magnitude (N) with ambient pressure p_a (Pa): T = T_vac - p_a A_e, never < 0
/// (DESIGN.md section 2, thesis T = mdot V_e + (p_e - p_a) A_e).
inline double thrust_magnitude(double vacuum_thrust, double ambient_pressure, double exit_area) {
  const double t = vacuum_thrust - ambient_pressure * exit_area;
  return t > 0.0 ? t : 0.0;
}

/// Propellant mass flow (kg/s) of a vacuum thrust: T_vac / (Isp_vac g0).
inline double mass_flow(double vacuum_thrust, double isp_vacuum) {
  return vacuum_thrust / (isp_vacuum * kG0);
}

/// Moment (N m, B) about the CM r_cm (B) of a force f (N, B) applied at r (B) (thesis Eq. 2-44).
inline Eigen::Vector3d moment_about(const Eigen::Vector3d& r, const Eigen::Vector3d& r_cm,
                                    const Eigen::Vector3d& f) {
  return (r - r_cm).cross(f);
}

}  // namespace fp::propulsion
