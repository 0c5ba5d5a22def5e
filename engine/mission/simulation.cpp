#include "mission/simulation.hpp"

#include <chrono>
#include <cmath>

#include "gravity/coefficient_file.hpp"
#include "propagation/sampler.hpp"

namespace fp::mission {
gravity::Model make_gravity(const GravitySpec& g) {
  switch (g.kind) {
    case GravitySpec::Kind::point_mass: {
      const gravity::Coefficients c = gravity::builtin_zonal();
      return gravity::PointMass{c.gm};
    }
    case GravitySpec::Kind::zonal: {
      gravity::Coefficients c = gravity::builtin_zonal();
      for (int n = g.degree + 1; n <= c.degree; ++n) c.c[c.index(n, 0)] = 0.0;
      return gravity::Zonal::from(c);
    }
    case GravitySpec::Kind::spherical_harmonics:
    default: {
      auto c = g.coefficients ? g.coefficients
                              : std::make_shared<const gravity::Coefficients>(
                                    gravity::read_coefficient_file(g.file, g.degree));
      return gravity::SphericalHarmonic(c, g.degree, g.order);
    }
  }
}

namespace {

atmosphere::Model make_atmosphere(const AtmosphereSpec& a) {
  switch (a.kind) {
    case AtmosphereSpec::Kind::none: return std::monostate{};
    case AtmosphereSpec::Kind::exponential:
      return atmosphere::Exponential(a.surface_density, a.scale_height, a.temperature);
    case AtmosphereSpec::Kind::us76:
    default: return atmosphere::Us76();
  }
}

/// Records the history at a fixed interval and the events (an observer, not physics).
class Recorder {
 public:
  Recorder(const FlightEvents& ev, double t0, double dt, bool keep, RunResult& out)
      : events_(ev), keep_(keep), out_(out), sampler_(t0, dt, Sink{&out}) {}
  template <class Dense>
  void on_step(const Dense& d, double t0, double t1) {
    if (keep_) sampler_.on_step(d, t0, t1);
  }
  void on_event(int i, double t, const dynamics::State& x) {
    const EventKind k = events_.kind(i);
    if (k == EventKind::ground_impact || k == EventKind::apogee)
      out_.events.push_back({k == EventKind::ground_impact ? "impact" : "apogee", t, x});
  }

 private:
  struct Sink {
    RunResult* out;
    void operator()(double t, const dynamics::State& x) const { out->history.push_back({t, x}); }
  };
  const FlightEvents& events_;
  bool keep_;
  RunResult& out_;
  propagation::FixedRateSampler<dynamics::State, Sink> sampler_;
};

}  // namespace

std::shared_ptr<const dynamics::Environment> build_environment(const MissionSpec& spec) {
  auto env = std::make_shared<dynamics::Environment>();
  const EnvironmentSpec& e = spec.environment;
  env->epoch = spec.epoch;
  env->earth = e.shape == EnvironmentSpec::Shape::wgs84 ? earth::Ellipsoid::wgs84()
                                                        : earth::Ellipsoid::sphere(e.sphere_radius);
  env->rotation = frames::EarthRotation(spec.epoch, e.rotation);
  env->gravity = make_gravity(e.gravity);
  env->atmosphere = make_atmosphere(e.atmosphere);
  env->density_scale = e.atmosphere.density_scale;
  std::vector<atmosphere::WindPoint> wind;
  for (const WindPoint& w : e.wind) wind.push_back({w.altitude, w.east, w.north});
  env->wind = atmosphere::WindProfile(std::move(wind));
  env->terrain_height = e.terrain_height;
  env->c_vi = dynamics::launch_frame(*env, spec.initial.latitude, spec.initial.longitude);
  return env;
}

BreakpointBracket altitude_breakpoints(const dynamics::Environment& env) {
  std::vector<double> altitudes;
  for (double h : atmosphere::breakpoints(env.atmosphere)) altitudes.push_back(h);
  for (const auto& w : env.wind.points()) altitudes.push_back(w.altitude);
  return BreakpointBracket(std::move(altitudes));
}

dynamics::State initial_state(const MissionSpec& spec, const dynamics::Environment& env) {
  const InitialStateSpec& s = spec.initial;
  const Eigen::Vector3d r_g = env.earth.to_ecef({s.latitude, s.longitude, s.altitude});
  const Eigen::Matrix3d c_ng = earth::Ellipsoid::ned_from_ecef(s.latitude, s.longitude);
  const double cg = std::cos(s.flight_path_angle);
  const Eigen::Vector3d v_ned(s.speed * cg * std::cos(s.heading), s.speed * cg * std::sin(s.heading),
                              -s.speed * std::sin(s.flight_path_angle));
  const Eigen::Vector3d v_g = c_ng.transpose() * v_ned;
  return dynamics::make_state(env.rotation.position_to_i(r_g, 0.0),
                              env.rotation.velocity_to_i(r_g, v_g, 0.0),
                              frames::quaternion_from_euler(s.attitude), s.body_rate);
}

Simulation build_simulation(const MissionSpec& spec,
                            std::shared_ptr<const dynamics::Environment> env) {
  dynamics::BallisticBody body;
  body.mass_properties.mass = spec.body.mass;
  body.mass_properties.inertia = spec.body.inertia;
  body.reference_area = spec.body.reference_area;
  body.drag = dynamics::DragCoefficient(spec.body.cd_mach, spec.body.cd);
  body.lift_slope = spec.body.lift_slope;
  body.cp_offset = spec.body.cp_offset;
  const dynamics::State x0 = initial_state(spec, *env);
  std::vector<double> machs(spec.body.cd_mach.size() > 1 ? spec.body.cd_mach : std::vector<double>{});
  return Simulation{env,
                    dynamics::BallisticSystem(env, std::move(body)),
                    x0,
                    spec.max_time,
                    spec.integrator,
                    spec.output.sample_interval,
                    altitude_breakpoints(*env),
                    BreakpointBracket(std::move(machs))};
}

RunResult fly(const Simulation& sim, bool record_history, double t0) {
  const auto start = std::chrono::steady_clock::now();
  RunResult out;
  out.events.reserve(8);
  const bool kinks = sim.integrator.restart_at_kinks;
  FlightEvents events(*sim.environment, kinks ? sim.altitude_breakpoints : BreakpointBracket(),
                      kinks ? sim.mach_breakpoints : BreakpointBracket(), sim.system.event_air_cache());
  Recorder rec(events, t0, sim.sample_interval, record_history, out);
  if (record_history) {
    // A start, not the bound: t_end is a debris flight's 4 x max_time, hours of samples that a
    // fall of minutes never fills (3 MB a dropped element, reserved and unused).
    out.history.reserve(static_cast<std::size_t>(std::min((sim.t_end - t0) / sim.sample_interval, 1024.0)) + 2);
    out.history.push_back({t0, sim.x0});
  }
  out.events.push_back({"start", t0, sim.x0});
  const auto o =
      propagation::propagate(sim.system, events, rec, sim.x0, t0, sim.t_end, sim.integrator);
  out.status = o.status;
  out.reason = o.reason;
  out.steps = o.steps;
  out.rhs_evaluations = o.rhs_evaluations;
  out.impacted = o.status == propagation::Status::completed && o.final_event == 0;
  if (o.status != propagation::Status::completed)
    out.events.push_back({propagation::to_string(o.status), o.t, o.x});
  else if (!out.impacted)
    out.events.push_back({"end", o.t, o.x});
  if (record_history && (out.history.empty() || out.history.back().t < o.t))
    out.history.push_back({o.t, o.x});
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace fp::mission
