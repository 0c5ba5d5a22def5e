#pragma once
/// The shared, read-only environment of a flight: Earth shape and rotation, gravity,
/// atmosphere, wind, terrain height and the launch frame V. Built once before any run and
/// shared (const) by every run and thread.
#include <Eigen/Core>
#include <memory>

#include "atmosphere/model.hpp"
#include "atmosphere/wind_profile.hpp"
#include "earth/ellipsoid.hpp"
#include "frames/earth_rotation.hpp"
#include "gravity/model.hpp"
#include "time/epoch.hpp"

namespace fp::dynamics {

struct Environment {
  time::Epoch epoch;
  earth::Ellipsoid earth = earth::Ellipsoid::wgs84();
  frames::EarthRotation rotation{Eigen::Matrix3d::Identity(), frames::kEarthRotationRate};
  gravity::Model gravity;
  atmosphere::Model atmosphere;
  atmosphere::WindProfile wind;
  double density_scale = 1.0;   ///< multiplies the atmosphere model's density
  double terrain_height = 0.0;  ///< m above the ellipsoid, where ground impact is declared
  /// C_VI: the launch frame V (NED at the initial point, frozen in I at t = 0).
  Eigen::Matrix3d c_vi = Eigen::Matrix3d::Identity();
};

/// C_VI for a launch frame at geodetic (lat, lon) at t = 0 (DESIGN.md section 1).
inline Eigen::Matrix3d launch_frame(const Environment& env, double latitude, double longitude) {
  return earth::Ellipsoid::ned_from_ecef(latitude, longitude) * env.rotation.c_gi(0.0);
}

}  // namespace fp::dynamics
