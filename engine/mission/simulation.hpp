#pragma once
/// Builds a simulation from a MissionSpec (cheap: shared data is loaded once) and flies it.
#include <memory>
#include <string>
#include <vector>

#include "dynamics/ballistic_system.hpp"
#include "mission/flight_events.hpp"
#include "mission/mission_spec.hpp"

namespace fp::mission {

/// A ready-to-fly trajectory: shared environment, equations of motion, initial state.
struct Simulation {
  std::shared_ptr<const dynamics::Environment> environment;
  dynamics::BallisticSystem system;
  dynamics::State x0;
  double t_end = 0.0;
  propagation::Settings integrator;
  double sample_interval = 1.0;
  BreakpointBracket altitude_breakpoints;  ///< m: kinks of the atmosphere and wind models
  BreakpointBracket mach_breakpoints;      ///< knots of the C_D table
};

/// The gravity model of a spec (reads the coefficient file unless the spec holds it).
gravity::Model make_gravity(const GravitySpec& spec);
/// The environment of a spec (reads the gravity file if one is named).
std::shared_ptr<const dynamics::Environment> build_environment(const MissionSpec& spec);
/// Simulation from a spec and an environment built for it (shared between runs).
Simulation build_simulation(const MissionSpec& spec,
                            std::shared_ptr<const dynamics::Environment> env);
/// Altitudes (m) where the environment's models have kinks: atmosphere layers, wind knots.
BreakpointBracket altitude_breakpoints(const dynamics::Environment& env);
/// Initial state of the spec in I (CM position, velocity, quaternion B/V, body rate).
dynamics::State initial_state(const MissionSpec& spec, const dynamics::Environment& env);

struct EventRecord {
  std::string name;  ///< start, apogee, impact, end, or the failure status
  double t = 0.0;    ///< s from the epoch
  dynamics::State x;
};

struct Sample {
  double t = 0.0;
  dynamics::State x;
};

struct RunResult {
  propagation::Status status = propagation::Status::completed;
  std::string reason;
  bool impacted = false;
  std::vector<EventRecord> events;
  std::vector<Sample> history;  ///< at the sample interval, plus start and final states
  std::int64_t steps = 0;
  std::int64_t rhs_evaluations = 0;
  double seconds = 0.0;  ///< wall time of the flight (for the cost accounts; not reproducible)
};

/// Flies the simulation from t0 (s from the epoch; x0 is the state there); records the history
/// at the sample interval if asked.
RunResult fly(const Simulation& sim, bool record_history = true, double t0 = 0.0);

}  // namespace fp::mission
