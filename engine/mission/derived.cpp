#include "mission/derived.hpp"

#include <algorithm>
#include <cmath>

namespace fp::mission {

Derived derive(const Simulation& sim, double t, const dynamics::State& x) {
  const dynamics::FlightConditions fc = sim.system.conditions(t, x);
  Derived d;
  d.t = t;
  d.r_i = fc.r_i;
  d.v_i = fc.v_i;
  d.r_g = fc.r_g;
  d.v_g = fc.v_g;
  d.geodetic = fc.geodetic.angles();
  d.q = dynamics::quaternion(x);
  d.euler = frames::euler_from_dcm(frames::dcm_from_quaternion(d.q));
  d.body_rate = dynamics::body_rate(x);
  const Eigen::Vector3d v_ned = fc.geodetic.ned_from_ecef() * fc.v_g;
  d.speed_g = v_ned.norm();
  d.flight_path_angle = d.speed_g > 0 ? std::asin(std::clamp(-v_ned.z() / d.speed_g, -1.0, 1.0)) : 0.0;
  d.heading = std::atan2(v_ned.y(), v_ned.x());
  d.mach = fc.mach;
  d.dynamic_pressure = fc.dynamic_pressure;
  d.alpha = dynamics::angle_of_attack(fc);
  d.sideslip = dynamics::sideslip(fc);
  d.total_alpha = dynamics::total_alpha(fc);
  d.airspeed = fc.airspeed;
  return d;
}

}  // namespace fp::mission
