#pragma once
/// Flight event functions g(t, x) (STYLE.md point 6): ground impact (geodetic altitude above the
/// terrain height, falling, terminal), apogee (vertical Earth-relative speed, falling), and the
/// crossings of the models' breakpoints in altitude and Mach (the stepper restarts there).
#include "dynamics/environment.hpp"
#include "dynamics/event_air.hpp"
#include "dynamics/state.hpp"
#include "mission/breakpoints.hpp"
#include "propagation/propagate.hpp"

namespace fp::mission {

using dynamics::EventAir;
using dynamics::EventAirCache;
/// The event air at (t, x), formed anew.
EventAir event_air(const dynamics::Environment& env, double t, const dynamics::State& x);

enum class EventKind { ground_impact, apogee, altitude_up, altitude_down, mach_up, mach_down };

class FlightEvents {
 public:
  /// `altitudes` (m) and `machs` are the breakpoints of the models flown; `air`, the cache the
  /// flight's system stores its evaluations in (BallisticSystem::event_air_cache).
  FlightEvents(const dynamics::Environment& env, const BreakpointBracket& altitudes,
               const BreakpointBracket& machs, const EventAirCache& air)
      : env_(&env), altitude_(altitudes), mach_(machs), air_(&air) {}
  int count() const { return 6; }
  EventKind kind(int i) const { return static_cast<EventKind>(i); }
  int direction(int i) const {
    const EventKind k = kind(i);
    return k == EventKind::altitude_up || k == EventKind::mach_up ? +1 : -1;
  }
  double g(int i, double t, const dynamics::State& x) const;
  propagation::EventAction action(int i, double t, dynamics::State& x);
  /// Its only restarts are at the models' knots, kinks of the right-hand side (propagate.hpp).
  bool restart_at_kink() const { return true; }
  void initialize(double t, const dynamics::State& x);

 private:
  const EventAir& air(double t, const dynamics::State& x) const { return air_->at(*env_, t, x); }
  const dynamics::Environment* env_;
  BreakpointBracket altitude_, mach_;
  const EventAirCache* air_;
};

/// Geodetic altitude above the terrain height (m).
double height_above_terrain(const dynamics::Environment& env, double t, const dynamics::State& x);
/// Geodetic altitude above the surface (m).
double altitude(const dynamics::Environment& env, double t, const dynamics::State& x);
/// Mach number of the air-relative velocity.
double mach_number(const dynamics::Environment& env, double t, const dynamics::State& x);

}  // namespace fp::mission
