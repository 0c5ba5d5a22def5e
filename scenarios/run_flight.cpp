#include "scenarios/run_flight.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gravity/model.hpp"
#include "mission/derived.hpp"
#include "vehicle/vehicle_events.hpp"

namespace fp::scenarios {
namespace {

Impact impact_of(const dynamics::Environment& env, double t, const dynamics::State& x, double mass, double beta,
                 double area) {
  Impact im;
  im.t = t;
  const dynamics::FlightConditions fc = dynamics::flight_conditions(env, t, x);
  im.latitude = fc.geodetic.latitude();
  im.longitude = fc.geodetic.longitude();
  im.r_g = fc.r_g;
  const Eigen::Vector3d v_ned = fc.geodetic.ned_from_ecef() * fc.v_g;
  im.speed = v_ned.norm();
  im.flight_path_angle = im.speed > 0 ? std::asin(std::clamp(-v_ned.z() / im.speed, -1.0, 1.0)) : 0.0;
  im.mass = mass;
  im.kinetic_energy = 0.5 * mass * im.speed * im.speed;
  im.ballistic_coefficient = beta;
  im.area = area;
  return im;
}

}  // namespace

namespace {

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

bool same_link(const std::optional<link::CommandLinkRecord>& a, const std::optional<link::CommandLinkRecord>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return same_value(a->min_margin_db, b->min_margin_db) && same_value(a->min_margin_time, b->min_margin_time) &&
         same_value(a->first_below_nominal, b->first_below_nominal) &&
         same_value(a->first_below_worst, b->first_below_worst) && a->seconds_below_nominal == b->seconds_below_nominal &&
         a->seconds_below_worst == b->seconds_below_worst && same_value(a->margin_at_command_db, b->margin_at_command_db) &&
         a->command == b->command && same_value(a->command_time, b->command_time) && a->samples == b->samples &&
         same_value(a->min_in_view_margin_db, b->min_in_view_margin_db) &&
         same_value(a->min_in_view_time, b->min_in_view_time) && a->seconds_out_of_view == b->seconds_out_of_view;
}

}  // namespace

bool same_outcome(const RunRecord& a, const RunRecord& b) {
  if (a.dispersed != b.dispersed || a.impacts.size() != b.impacts.size() || a.end != b.end) return false;
  if (!same_link(a.command_link, b.command_link)) return false;
  for (std::size_t i = 0; i < a.impacts.size(); ++i) {
    const Impact &x = a.impacts[i], &y = b.impacts[i];
    if (x.body_id != y.body_id || x.t != y.t || x.r_g != y.r_g || x.mass != y.mass || x.speed != y.speed) return false;
  }
  return true;
}

CampaignContext campaign_context(const vehicle::LaunchSpec& mission) {
  CampaignContext c;
  c.mission = mission;
  c.launch = vehicle::prepare_launch(mission);
  c.integrator = c.element_integrator = c.fragment_integrator = c.launch.flight.integrator;
  return c;
}

RunRecord fly_run(const CampaignContext& ctx, std::uint64_t run, RunFlight* flight, double sample_interval) {
  RunRecord rec;
  rec.run = run;
  const auto start = std::chrono::steady_clock::now();
  try {
    const Scenario sc = ctx.strata.empty() ? sample_scenario(ctx.failures, ctx.seed, run)
                                           : sample_scenario(ctx.failures, ctx.strata, ctx.seed, run);
    rec.mode = sc.mode;
    rec.mode_name = ctx.failures.modes[static_cast<std::size_t>(sc.mode)].name;
    rec.failure = sc.failure;
    vehicle::PreparedLaunch dispersed;
    const vehicle::PreparedLaunch* launch = &ctx.launch;
    if (!ctx.dispersions.empty()) {
      rec.dispersed = draw_values(ctx.dispersions, ctx.seed, run);  // recorded even if the mission refuses them
      vehicle::LaunchSpec spec = dispersed_mission(ctx.dispersions, ctx.mission, rec.dispersed, ctx.seed, run);
      spec.vehicle.failure = sc.failure;
      dispersed = vehicle::prepare_launch(spec, ctx.launch, ctx.mission);
      launch = &dispersed;
    } else if (sc.failure.kind != vehicle::Failure::Kind::none) {
      dispersed = ctx.launch;
      vehicle::VehicleModel m = *ctx.launch.vehicle;
      m.failure = sc.failure;
      dispersed.vehicle = std::make_shared<const vehicle::VehicleModel>(std::move(m));
      launch = &dispersed;
    }
    const std::shared_ptr<const vehicle::VehicleModel>& model = launch->vehicle;
    const dynamics::Environment& env = *launch->environment;
    vehicle::VehicleFlightSettings settings = launch->flight;
    settings.integrator = ctx.integrator;
    settings.debris_integrator = ctx.element_integrator;
    if (ctx.max_time > 0.0) settings.max_time = ctx.max_time;
    settings.record_history = flight != nullptr;
    settings.sample_interval = sample_interval;
    if (ctx.links) {
      settings.command_link = ctx.command_link;
      settings.command_link.links = ctx.links.get();
    }
    if (flight) flight->environment = launch->environment;
    vehicle::VehicleRunResult local;
    vehicle::VehicleRunResult& r = flight ? flight->vehicle : local;
    const auto flight_start = std::chrono::steady_clock::now();
    r = vehicle::fly_vehicle(launch->environment, model, launch->pad, settings, launch->altitude_breakpoints);
    const double vehicle_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - flight_start).count();
    BodyCost& elements = rec.cost[static_cast<int>(BodyKind::elements)];
    for (const auto& d : r.debris) elements += {d.run.steps, d.run.rhs_evaluations, d.run.seconds};
    rec.cost[static_cast<int>(BodyKind::vehicle)] = {r.steps - elements.steps, r.rhs_evaluations - elements.rhs_evaluations,
                                                     vehicle_seconds - elements.seconds};
    rec.status = r.status;
    rec.reason = r.reason;
    rec.steps = r.steps;
    rec.fts_rule = r.fts_rule;
    rec.fts_time = r.fts_time;
    rec.rhs_evaluations = r.rhs_evaluations;
    rec.command_link = r.command_link;
    rec.end = r.status != propagation::Status::completed ? propagation::to_string(r.status)
              : r.impacted                               ? "impact"
              : r.in_orbit                               ? "orbit"
              : r.terminated                             ? "terminated"
              : r.broken_up                              ? "breakup"
                                                         : "end";
    if (r.in_orbit) {
      const vehicle::Orbit o = vehicle::osculating_orbit(r.final_state.segment<3>(dynamics::idx::position),
                                                         r.final_state.segment<3>(dynamics::idx::velocity),
                                                         gravity::gm(env.gravity), env.earth.equatorial_radius());
      rec.orbit = {o.perigee_altitude, o.apogee_altitude, o.inclination};
    }
    if (r.impacted) {
      // The intact vehicle: the reference areas of the bodies still attached at impact.
      double frontal = 0.0;
      for (std::size_t e = 0; e < model->elements.size(); ++e) {
        const int b = model->elements[e].aero_body;
        bool separated = false;
        for (const auto& d : r.debris) separated = separated || d.element == static_cast<int>(e);
        if (b >= 0 && !separated) frontal += model->aero_bodies[static_cast<std::size_t>(b)].aero.geometry().reference_area();
      }
      Impact im = impact_of(env, r.final_time, vehicle::rigid_part(r.final_state), r.final_mass.mass, 0.0, frontal);
      im.body = Impact::Body::vehicle;
      im.body_name = model->name;
      rec.impacts.push_back(im);
    }
    int id = 1;
    for (const auto& d : r.debris) {
      const auto& el = model->elements[static_cast<std::size_t>(d.element)];
      if (d.run.impacted) {
        const auto& last = d.run.events.back();
        Impact im = impact_of(env, last.t, last.x, d.separation.mass.mass,
                              d.separation.mass.mass / (el.debris_drag_coefficient * el.debris_reference_area),
                              el.debris_reference_area);
        im.body = Impact::Body::element;
        im.body_name = d.name;
        im.body_id = id;
        rec.impacts.push_back(im);
      }
      ++id;
    }
    if (r.broken_up && r.status == propagation::Status::completed) {
      const auto frags = make_fragments(ctx.fragments, r.final_mass.mass, vehicle::rigid_part(r.final_state),
                                        ctx.seed, run);
      for (const Fragment& f : frags) {
        const FragmentClass& fc = ctx.fragments[static_cast<std::size_t>(f.fragment_class)];
        dynamics::BallisticBody body;
        body.mass_properties.mass = f.mass;
        body.mass_properties.inertia = Eigen::Matrix3d::Identity() * f.mass;  // no torques act
        body.reference_area = fc.area;
        body.drag = dynamics::DragCoefficient(fc.drag_coefficient);
        const mission::Simulation sim{launch->environment,
                                      dynamics::BallisticSystem(launch->environment, std::move(body)),
                                      f.x,
                                      r.final_time + 4 * settings.max_time,
                                      ctx.fragment_integrator,
                                      sample_interval,
                                      launch->altitude_breakpoints,
                                      {}};
        mission::RunResult local_fragment;
        mission::RunResult& fr = flight ? flight->fragments.emplace_back() : local_fragment;
        fr = mission::fly(sim, flight != nullptr, r.final_time);
        if (flight) flight->fragment_names.push_back(fc.name);
        rec.steps += fr.steps;
        rec.rhs_evaluations += fr.rhs_evaluations;
        rec.cost[static_cast<int>(BodyKind::fragments)] += {fr.steps, fr.rhs_evaluations, fr.seconds};
        if (fr.impacted) {
          const auto& last = fr.events.back();
          Impact im = impact_of(env, last.t, last.x, f.mass, f.mass / (fc.drag_coefficient * fc.area), fc.area);
          im.body = Impact::Body::fragment;
          im.body_name = fc.name;
          im.body_id = id;
          rec.impacts.push_back(im);
        }
        ++id;
      }
    }
  } catch (const std::exception& e) {
    rec.status = propagation::Status::integrator_error;
    rec.reason = e.what();
    rec.end = "error";
  }
  rec.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rec;
}

}  // namespace fp::scenarios
