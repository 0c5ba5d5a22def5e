#pragma once
/// What the event functions need from the flight conditions at one point (the ground impact's
/// altitude, the breakpoints' altitude and Mach, the load's q alpha, the apogee's vertical
/// speed), and a cache of it for the last point asked. The propagator evaluates every g at a
/// step's end, where dopri5's last stage (FSAL) has just evaluated the right-hand side: the
/// systems store what they computed there (store), and the events read it (at) instead of
/// forming the same flight conditions again. Each flight owns its system and so its cache.
#include "dynamics/flight_conditions.hpp"

namespace fp::dynamics {

struct EventAir {
  double altitude = 0.0;        ///< m above the surface (geodetic)
  double mach = 0.0;
  double q_alpha = 0.0;         ///< Pa rad, dynamic pressure times total angle of attack
  double vertical_speed = 0.0;  ///< m/s, geodetic-up component of the Earth-relative velocity
};

inline EventAir event_air(const FlightConditions& fc) {
  EventAir a;
  a.altitude = fc.geodetic.altitude;
  a.mach = fc.mach;
  a.q_alpha = fc.dynamic_pressure * fc.total_alpha;
  a.vertical_speed = fc.geodetic.up().dot(fc.v_g);
  return a;
}

class EventAirCache {
 public:
  /// The event air at (t, x): the stored one if (t, x) is the point stored, bit for bit.
  const EventAir& at(const Environment& env, double t, const State& x) const {
    if (!(t == t_ && x == x_)) store(t, x, flight_conditions(env, t, x));
    return air_;
  }
  /// Keeps the event air of the flight conditions fc formed at (t, x).
  void store(double t, const State& x, const FlightConditions& fc) const {
    air_ = event_air(fc);
    t_ = t;
    x_ = x;
  }

 private:
  mutable double t_ = -1e300;
  mutable State x_ = State::Constant(1e300);
  mutable EventAir air_;
};

}  // namespace fp::dynamics
