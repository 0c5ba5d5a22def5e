#include "dynamics/flight_conditions.hpp"

#include <algorithm>
#include <cmath>

namespace fp::dynamics {

double angle_of_attack(const FlightConditions& fc) {
  return fc.airspeed > 0.0 ? std::atan2(fc.v_air_b.z(), fc.v_air_b.x()) : 0.0;
}

double sideslip(const FlightConditions& fc) {
  return fc.airspeed > 0.0 ? std::asin(std::clamp(fc.v_air_b.y() / fc.airspeed, -1.0, 1.0)) : 0.0;
}

double total_alpha(const FlightConditions& fc) {
  return fc.airspeed > 0.0 ? std::acos(std::clamp(fc.v_air_b.x() / fc.airspeed, -1.0, 1.0)) : 0.0;
}

FlightConditions flight_conditions(const Environment& env, double t, const Eigen::Vector3d& r_i,
                                   const Eigen::Vector3d& v_i, const frames::Quaternion& q_bv) {
  FlightConditions fc;
  fc.t = t;
  fc.r_i = r_i;
  fc.v_i = v_i;
  fc.c_gi = env.rotation.c_gi(t);
  fc.c_bi = frames::dcm_from_quaternion(q_bv) * env.c_vi;
  fc.r_g = fc.c_gi * fc.r_i;
  fc.v_g = fc.c_gi * (fc.v_i - env.rotation.omega_inertial().cross(fc.r_i));
  fc.geodetic = env.earth.locate(fc.r_g);

  const atmosphere::Sample air = atmosphere::sample(env.atmosphere, fc.geodetic.altitude);
  fc.density = air.density * env.density_scale;
  fc.pressure = air.pressure;
  fc.temperature = air.temperature;
  fc.speed_of_sound = air.speed_of_sound;

  // The air co-rotates with the Earth; wind is given as east/north components.
  const atmosphere::Wind wind = env.wind.sample(fc.geodetic.altitude);
  Eigen::Vector3d v_air_g = fc.v_g;
  if (wind.east != 0.0 || wind.north != 0.0) {
    // north n + east e, the first two rows of ned_from_ecef (the product with its third left out).
    const earth::GeodeticPoint& g = fc.geodetic;
    v_air_g -= wind.north * Eigen::Vector3d(-g.sin_lat * g.cos_lon, -g.sin_lat * g.sin_lon, g.cos_lat) +
               wind.east * Eigen::Vector3d(-g.sin_lon, g.cos_lon, 0.0);
  }
  fc.v_air_i = fc.c_gi.transpose() * v_air_g;
  fc.v_air_b = fc.c_bi * fc.v_air_i;
  fc.airspeed = fc.v_air_b.norm();
  fc.mach = fc.airspeed / fc.speed_of_sound;
  fc.dynamic_pressure = 0.5 * fc.density * fc.airspeed * fc.airspeed;
  return fc;
}

}  // namespace fp::dynamics
