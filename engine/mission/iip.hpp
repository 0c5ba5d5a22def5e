#pragma once
/// The instantaneous impact point (IIP): where a body would come down if its thrust stopped now,
/// in vacuum (DESIGN.md section 5). The state is flown as a ballistic point under the
/// environment's gravity model, over its rotating Earth, to the terrain height; no air.
#include <Eigen/Core>
#include <memory>

#include "dynamics/environment.hpp"
#include "earth/ellipsoid.hpp"
#include "propagation/settings.hpp"

namespace fp::mission {

struct InstantaneousImpact {
  /// false if the vacuum arc does not reach the ground: its two-body perigee is above the
  /// Earth's polar radius plus the terrain height (an orbit), or nothing landed within the limit.
  bool lands = false;
  double time = 0.0;           ///< s from the epoch, at impact
  earth::Geodetic point;       ///< rad, rad, m (the terrain height)
  Eigen::Vector3d r_g = Eigen::Vector3d::Zero();  ///< m, ECEF
};

/// Computes IIPs for states of one environment (the vacuum copy is built once).
class IipSolver {
 public:
  /// `integrator`: tolerances of the vacuum arcs; `max_flight_time`: s, the longest arc flown.
  IipSolver(const dynamics::Environment& env, propagation::Settings integrator, double max_flight_time = 7200.0);
  /// IIP of the CM at time t (s from the epoch) with inertial position r_i (m) and velocity v_i (m/s).
  InstantaneousImpact operator()(double t, const Eigen::Vector3d& r_i, const Eigen::Vector3d& v_i) const;

 private:
  std::shared_ptr<const dynamics::Environment> vacuum_;
  propagation::Settings integrator_;
  double max_flight_time_;
};

}  // namespace fp::mission
