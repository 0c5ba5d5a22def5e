#pragma once
/// Flight conditions, computed once per derivative call and passed by value to every force,
/// torque and event model (STYLE.md point 4).
#include <Eigen/Core>

#include "dynamics/environment.hpp"
#include "dynamics/state.hpp"

namespace fp::dynamics {

struct FlightConditions {
  double t = 0.0;                ///< s from the epoch
  Eigen::Vector3d r_i, v_i;      ///< m, m/s (CM, inertial)
  Eigen::Matrix3d c_gi;          ///< G from I at t
  Eigen::Matrix3d c_bi;          ///< B from I
  Eigen::Vector3d r_g;           ///< m, ECEF
  Eigen::Vector3d v_g;           ///< m/s, Earth-relative, in G
  earth::GeodeticPoint geodetic;  ///< latitude and longitude (sines, cosines), m above the ellipsoid
  Eigen::Vector3d v_air_i;       ///< m/s, air-relative velocity in I: v - omega_E x r - wind
  Eigen::Vector3d v_air_b;       ///< the same in B
  double airspeed = 0.0;         ///< m/s
  double density = 0.0;          ///< kg/m^3
  double pressure = 0.0;         ///< Pa
  double temperature = 0.0;      ///< K
  double speed_of_sound = 1.0;   ///< m/s
  double mach = 0.0;
  double dynamic_pressure = 0.0;  ///< Pa
};

/// Angle of attack atan2(w, u) and sideslip asin(v / V) of the air velocity in B (rad; 0 at
/// rest). Outputs only: the force models use the total angle of attack, so the right-hand side
/// does not pay for these two.
double angle_of_attack(const FlightConditions& fc);
double sideslip(const FlightConditions& fc);
/// Total angle of attack acos(u / V) in [0, pi], the angle between body X and the air velocity
/// (0 at rest): for events and outputs. The vehicle's aerodynamics take its sine and cosine from
/// the air velocity itself (aero::incidence), so the right-hand side pays for no arc cosine.
double total_alpha(const FlightConditions& fc);

/// Conditions at time t for CM position and velocity in I and attitude q (B relative to V).
FlightConditions flight_conditions(const Environment& env, double t, const Eigen::Vector3d& r_i,
                                   const Eigen::Vector3d& v_i, const frames::Quaternion& q_bv);

/// The same from a state vector whose first 13 components follow the State layout.
template <class Vec>
FlightConditions flight_conditions(const Environment& env, double t, const Vec& x) {
  return flight_conditions(env, t, x.template segment<3>(idx::position),
                           x.template segment<3>(idx::velocity),
                           x.template segment<4>(idx::quaternion).normalized());
}

}  // namespace fp::dynamics
