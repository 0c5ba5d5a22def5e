#pragma once
/// Two-body (Kepler) quantities of a state, for the orbit tests of events and the IIP.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fp::mission {

/// Perigee radius p / (1 + e) (m) of the osculating conic of position r (m) and velocity v
/// (m/s), both inertial, about a body of gravitational parameter mu (m^3/s^2).
inline double perigee_radius(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double mu) {
  const Eigen::Vector3d h = r.cross(v);
  const double e = (v.cross(h) / mu - r / r.norm()).norm();
  return h.squaredNorm() / mu / (1.0 + e);
}

}  // namespace fp::mission
