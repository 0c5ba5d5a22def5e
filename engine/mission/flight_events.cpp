#include "mission/flight_events.hpp"

#include <cmath>

#include "dynamics/flight_conditions.hpp"

namespace fp::mission {

double altitude(const dynamics::Environment& env, double t, const dynamics::State& x) {
  const Eigen::Vector3d r_g = env.rotation.position_to_g(dynamics::position(x), t);
  return env.earth.to_geodetic(r_g).altitude;
}

double height_above_terrain(const dynamics::Environment& env, double t,
                            const dynamics::State& x) {
  return altitude(env, t, x) - env.terrain_height;
}

double mach_number(const dynamics::Environment& env, double t, const dynamics::State& x) {
  return dynamics::flight_conditions(env, t, x).mach;
}

EventAir event_air(const dynamics::Environment& env, double t, const dynamics::State& x) {
  return dynamics::event_air(dynamics::flight_conditions(env, t, x));
}

double FlightEvents::g(int i, double t, const dynamics::State& x) const {
  switch (kind(i)) {
    case EventKind::ground_impact: return air(t, x).altitude - env_->terrain_height;
    case EventKind::apogee: return air(t, x).vertical_speed;
    case EventKind::altitude_up: return altitude_.points().empty() ? -1.0 : air(t, x).altitude - altitude_.above();
    case EventKind::altitude_down: return altitude_.points().empty() ? 1.0 : air(t, x).altitude - altitude_.below();
    case EventKind::mach_up: return mach_.points().empty() ? -1.0 : air(t, x).mach - mach_.above();
    case EventKind::mach_down: return mach_.points().empty() ? 1.0 : air(t, x).mach - mach_.below();
  }
  return 1.0;
}

propagation::EventAction FlightEvents::action(int i, double, dynamics::State&) {
  using propagation::EventAction;
  switch (kind(i)) {
    case EventKind::ground_impact: return EventAction::stop;
    case EventKind::apogee: return EventAction::proceed;
    case EventKind::altitude_up: altitude_.crossed_up(); return EventAction::restart;
    case EventKind::altitude_down: altitude_.crossed_down(); return EventAction::restart;
    case EventKind::mach_up: mach_.crossed_up(); return EventAction::restart;
    case EventKind::mach_down: mach_.crossed_down(); return EventAction::restart;
  }
  return EventAction::proceed;
}

void FlightEvents::initialize(double t, const dynamics::State& x) {
  if (!altitude_.points().empty()) altitude_.locate(altitude(*env_, t, x));
  if (!mach_.points().empty()) mach_.locate(mach_number(*env_, t, x));
}

}  // namespace fp::mission
