#pragma once
/// A launch mission as plain values: the common mission settings (epoch, environment,
/// integrator, output, end time), the vehicle, and the pad (site and initial Euler angles).
#include "earth/ellipsoid.hpp"
#include "mission/mission_spec.hpp"
#include "vehicle/vehicle_model.hpp"

namespace fp::vehicle {

struct LaunchSpec {
  mission::MissionSpec mission;  ///< its initial_state and body are unused
  VehicleModel vehicle;
  earth::Geodetic site;          ///< rad, rad, m
  frames::EulerAngles attitude;  ///< initial 3-2-1 Euler angles from V (thesis: (0, 90 deg, 0))
  /// rad/s in B: inertial body rates at liftoff (a liftoff disturbance; pad_state otherwise
  /// starts the vehicle with zero inertial rate, neglecting the pad's 7.3e-5 rad/s).
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();
  double orbit_perigee_altitude = 100e3;  ///< m: a final burnout above it is an orbit
};

}  // namespace fp::vehicle
