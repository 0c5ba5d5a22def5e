#pragma once
/// What the event functions need from the flight conditions at one point (the ground impact's
/// altitude, the breakpoints' altitude and Mach, the load's q alpha, the apogee's vertical
/// speed), and a cache of it for the last point asked. The propagator evaluates every g at a
/// step's end, where dopri5's last stage (FSAL) has just evaluated the right-hand side: the
/// systems store what they computed there (store), and the events read it (at) instead of
/// forming the same flight conditions again. Each flight owns its system and so its cache.
#include <algorithm>
#include <cmath>

#include "dynamics/flight_conditions.hpp"

namespace fp::dynamics {

struct EventAir {
  double altitude = 0.0;        ///< m above the surface (geodetic)
  double mach = 0.0;
  double q_alpha = 0.0;         ///< Pa rad, dynamic pressure times total angle of attack
  double vertical_speed = 0.0;  ///< m/s, geodetic-up component of the Earth-relative velocity
};

/// What event_air needs of fc, without its arc cosine: the systems store this at every
/// right-hand side, and the events use one in six of them.
struct EventAirInputs {
  double altitude = 0.0, mach = 0.0, dynamic_pressure = 0.0;
  double alpha_cosine = 1.0;  ///< u / V clamped to [-1, 1]; 1 at rest (total_alpha's argument)
  double vertical_speed = 0.0;
};

inline EventAirInputs event_air_inputs(const FlightConditions& fc) {
  EventAirInputs in;
  in.altitude = fc.geodetic.altitude;
  in.mach = fc.mach;
  in.dynamic_pressure = fc.dynamic_pressure;
  if (fc.airspeed > 0.0) in.alpha_cosine = std::clamp(fc.v_air_b.x() / fc.airspeed, -1.0, 1.0);
  in.vertical_speed = fc.geodetic.up().dot(fc.v_g);
  return in;
}

/// The event air from its inputs: q alpha with alpha = total_alpha(fc), bit for bit.
inline EventAir event_air(const EventAirInputs& in) {
  EventAir a;
  a.altitude = in.altitude;
  a.mach = in.mach;
  a.q_alpha = in.dynamic_pressure * std::acos(in.alpha_cosine);
  a.vertical_speed = in.vertical_speed;
  return a;
}

inline EventAir event_air(const FlightConditions& fc) { return event_air(event_air_inputs(fc)); }

class EventAirCache {
 public:
  /// The event air at (t, x): the stored one if (t, x) is the point stored, bit for bit.
  const EventAir& at(const Environment& env, double t, const State& x) const {
    if (!(t == t_ && x == x_)) store(t, x, flight_conditions(env, t, x));
    if (!formed_) {
      air_ = event_air(inputs_);
      formed_ = true;
    }
    return air_;
  }
  /// Keeps what the event air needs of the flight conditions fc formed at (t, x).
  void store(double t, const State& x, const FlightConditions& fc) const {
    inputs_ = event_air_inputs(fc);
    formed_ = false;
    t_ = t;
    x_ = x;
  }

 private:
  mutable double t_ = -1e300;
  mutable State x_ = State::Constant(1e300);
  mutable EventAirInputs inputs_;
  mutable EventAir air_;
  mutable bool formed_ = false;
};

}  // namespace fp::dynamics
