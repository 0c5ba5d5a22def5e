#include "vehicle/vehicle_flight.hpp"

#include <cmath>
#include <span>

#include "propagation/sampler.hpp"

namespace fp::vehicle {
namespace {

/// Samples the history at a fixed rate with what the equations of motion computed there.
struct HistorySink {
  const VehicleSystem* sys;
  std::vector<VehicleSample>* out;
  void operator()(double t, const VehicleState& x) const { out->push_back({t, x, sys->diagnose(x, t)}); }
};

/// Samples the FTS command link's margin at a fixed rate.
struct LinkSink {
  link::CommandLinkWatch* watch;
  const dynamics::Environment* env;
  const VehicleMode* mode;
  void operator()(double t, const VehicleState& x) const { watch->sample(t, command_margin(*watch, *env, *mode, t, x)); }
};

/// The flight's observers: the history and the command link (each only when asked for).
class Recorder {
 public:
  Recorder(const VehicleSystem& sys, double dt, bool keep, std::vector<VehicleSample>& out,
           link::CommandLinkWatch* watch, const VehicleMode& mode)
      : keep_(keep),
        sampler_(0.0, dt, HistorySink{&sys, &out}),
        watch_(watch),
        link_(0.0, watch ? watch->sample_interval() : 1.0, LinkSink{watch, &sys.environment(), &mode}) {}
  template <class Dense>
  void on_step(const Dense& d, double t0, double t1) {
    if (keep_) sampler_.on_step(d, t0, t1);
    if (watch_) link_.on_step(d, t0, t1);
  }
  void on_event(int, double, const VehicleState&) {}

 private:
  bool keep_;
  propagation::FixedRateSampler<VehicleState, HistorySink> sampler_;
  link::CommandLinkWatch* watch_;
  propagation::FixedRateSampler<VehicleState, LinkSink> link_;
};

}  // namespace

VehicleState pad_state(const VehicleModel& model, const dynamics::Environment& env,
                       const frames::EulerAngles& attitude, const earth::Geodetic& site) {
  VehicleState x = VehicleState::Zero();
  std::array<mass::PropellantState, kMaxTanks> tanks{};
  for (const Motor& m : model.motors) {
    x[kPropellant + m.tank] = m.propellant_mass;
    tanks[m.tank].mass = m.propellant_mass;
  }
  const mass::MassState ms =
      model.stack.evaluate(std::span<const mass::PropellantState>(tanks.data(), tanks.size()));
  // The vehicle stands on its aft-most station: the CM is that far from the pad along the body
  // X axis. The launch frame V is the site's NED frame at t = 0.
  const double cm_above_base = ms.cm.x() + model.pad_height;
  const Eigen::Vector3d offset_ned = frames::dcm_from_euler(attitude).transpose() *
                                     Eigen::Vector3d(cm_above_base, 0.0, 0.0);
  const Eigen::Matrix3d c_ng = earth::Ellipsoid::ned_from_ecef(site.latitude, site.longitude);
  const Eigen::Vector3d r_g = env.earth.to_ecef(site) + c_ng.transpose() * offset_ned;
  x.head<kRigid>() = dynamics::make_state(env.rotation.position_to_i(r_g, 0.0),
                                          env.rotation.velocity_to_i(r_g, Eigen::Vector3d::Zero(), 0.0),
                                          frames::quaternion_from_euler(attitude), Eigen::Vector3d::Zero());
  return x;
}

VehicleRunResult fly_vehicle(std::shared_ptr<const dynamics::Environment> env,
                             std::shared_ptr<const VehicleModel> model, const VehicleState& x0,
                             const VehicleFlightSettings& settings,
                             const mission::BreakpointBracket& altitude_breakpoints) {
  VehicleRunResult out;
  VehicleMode mode = initial_mode(*model);
  const VehicleSystem system(env, model, &mode);
  VehicleEvents events(system, mode, altitude_breakpoints, settings.integrator.restart_at_kinks);
  events.orbit_perigee_altitude = settings.orbit_perigee_altitude;
  const CommandLinkSettings& cl = settings.command_link;
  std::optional<link::CommandLinkWatch> watch;
  if (cl.links) {
    watch.emplace(*cl.links, cl.sample_interval);
    watch->sample(0.0, command_margin(*watch, *env, mode, 0.0, x0));
    link::CommandLinkRecord& r = watch->record();
    // The margin when the command is first due; with the link in the loop it decides.
    events.command_received = [&watch, &r, &mode, &cl, env = env.get()](double t, const VehicleState& x) {
      const double m = command_margin(*watch, *env, mode, t, x);
      if (std::isnan(r.margin_at_command_db)) r.margin_at_command_db = m;
      const bool received = !cl.in_the_loop || m >= cl.closes_at_db;
      if (received) r.command_time = t;
      return received;
    };
    events.command_retry_window = cl.retry_window;
    events.command_retry_step = cl.retry_step;
  }
  Recorder rec(system, settings.sample_interval, settings.record_history, out.history, watch ? &*watch : nullptr, mode);
  if (settings.record_history) {
    out.history.reserve(static_cast<std::size_t>(std::min(settings.max_time / settings.sample_interval, 1024.0)) + 2);
    out.history.push_back({0.0, x0, system.diagnose(x0, 0.0)});
  }
  const auto o = propagation::propagate(system, events, rec, x0, 0.0, settings.max_time, settings.integrator);
  out.status = o.status;
  out.reason = o.reason;
  if (!events.guidance_failure().empty()) {
    out.status = propagation::Status::guidance_failure;
    out.reason = events.guidance_failure();
  }
  out.steps = o.steps;
  out.rhs_evaluations = o.rhs_evaluations;
  out.impacted = events.impacted();
  out.in_orbit = events.in_orbit();
  out.broken_up = events.broken_up();
  out.terminated = events.terminated();
  out.fts_rule = events.fts_rule();
  out.fts_time = events.fts_time();
  if (watch) {
    out.command_link = watch->record();
    out.command_link->command = events.terminated()      ? link::CommandOutcome::received
                                : events.command_lost() ? link::CommandOutcome::lost
                                                        : link::CommandOutcome::none;
  }
  out.final_state = o.x;
  out.final_time = o.t;
  try {
    out.final_mass = system.diagnose(o.x, o.t).mass;
  } catch (const std::exception&) {
    // a failed run may end in a state the models cannot evaluate; its status says why
  }
  out.timeline = events.timeline();
  if (o.status != propagation::Status::completed)
    out.timeline.push_back({propagation::to_string(o.status), o.t, o.x});
  else if (!out.impacted && !out.in_orbit && !out.broken_up)
    out.timeline.push_back({"end", o.t, o.x});
  if (settings.record_history && out.history.back().t < o.t)
    out.history.push_back({o.t, o.x, system.diagnose(o.x, o.t)});

  if (!settings.fly_debris) return out;
  for (const Separation& sep : events.separations()) {
    const Element& el = model->elements[static_cast<std::size_t>(sep.element)];
    dynamics::BallisticBody body;
    body.mass_properties.mass = sep.mass.mass;
    body.mass_properties.inertia = sep.mass.inertia;
    body.reference_area = el.debris_reference_area;
    body.drag = dynamics::DragCoefficient(el.debris_drag_coefficient);
    mission::Simulation sim{env,
                            dynamics::BallisticSystem(env, std::move(body)),
                            sep.x,
                            sep.t + settings.max_time * 4,
                            settings.debris_integrator.value_or(settings.integrator),
                            settings.sample_interval,
                            altitude_breakpoints,
                            {}};
    DebrisResult d;
    d.element = sep.element;
    d.name = el.name;
    d.separation = sep;
    d.run = mission::fly(sim, settings.record_history, sep.t);
    out.steps += d.run.steps;
    out.rhs_evaluations += d.run.rhs_evaluations;
    out.debris.push_back(std::move(d));
  }
  return out;
}

}  // namespace fp::vehicle
