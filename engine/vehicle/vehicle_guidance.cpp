// The closed-loop guidance as events of the vehicle's flight (vehicle_events.hpp): each cycle
// models the remaining burns from the vehicle's state, model and schedule, runs UPFG, and holds
// its steering in the flight mode until the next cycle; the last cycle schedules the cutoff.
#include <array>
#include <cmath>
#include <cstdio>
#include <span>

#include "gravity/model.hpp"
#include "vehicle/vehicle_events.hpp"

namespace fp::vehicle {
namespace {

std::string at_time(const char* what, double t) {
  char b[160];
  std::snprintf(b, sizeof b, "%s at t = %.1f s", what, t);
  return b;
}
}  // namespace

guidance::Stages VehicleEvents::guidance_stages(double t, const VehicleState& x) const {
  const VehicleModel& m = *model_;
  guidance::Stages st;
  double mass = stack_mass(m, *mode_, x, t).mass;
  std::array<bool, kMaxElements> dropped{};
  auto drop = [&](std::size_t e) {
    if (!dropped[e] && mode_->attached[e]) mass -= element_dry_mass_[e], dropped[e] = true;
  };
  // A burn from `from` for `duration`, split where a scheduled jettison drops mass during it
  // (the fairing during the second stage): PEGAS's "virtual stages".
  auto burn = [&](double thrust, double ve, double from, double duration) {
    double at = from;
    const double to = from + duration;
    for (std::size_t j = next_; j < schedule_.size() && st.count < guidance::kMaxStages - 1; ++j) {
      const Scheduled& sc = schedule_[j];
      if (sc.kind != jettison_kind || sc.t <= at || sc.t >= to) continue;
      st.add({guidance::Stage::Mode::constant_thrust, thrust, ve, mass, 0.0, sc.t - at});
      mass -= thrust / ve * (sc.t - at);
      drop(static_cast<std::size_t>(sc.index));
      at = sc.t;
    }
    st.add({guidance::Stage::Mode::constant_thrust, thrust, ve, mass, 0.0, to - at});
    mass -= thrust / ve * (to - at);
  };
  // The burn now: the burning motors together, until the first of them stops. Motors lit by a
  // burnout (ignition_after) join the burns to come, their ignition predicted from it.
  struct Lighting {
    double t;
    std::size_t motor;
  };
  std::array<Lighting, kMaxTanks> lightings{};
  std::size_t count = 0;
  auto light_after = [&](std::size_t k, double burnout) {
    for (std::size_t n = 0; n < m.motors.size() && count < lightings.size(); ++n)
      if (m.motors[n].ignition_after == static_cast<int>(k)) lightings[count++] = {burnout + m.motors[n].ignition_delay, n};
  };
  double thrust = 0, flow = 0, end = kNever;
  for (std::size_t k = 0; k < m.motors.size(); ++k) {
    if (!mode_->burning[k]) continue;
    const Motor& mo = m.motors[k];
    const double f = mo.spec.vacuum_thrust(t - mode_->ignited_at[k]) * mode_->throttle[k];
    const double q = f / (mo.spec.isp_vacuum * propulsion::kG0);
    thrust += f;
    flow += q;
    double own = std::min(mo.cutoff_time, mode_->ignited_at[k] + mo.spec.vacuum_thrust.end_time());
    if (q > 0) own = std::min(own, t + x[kPropellant + mo.tank] / q);
    end = std::min(end, own);
    light_after(k, own);
  }
  double now = t;
  if (thrust > 0 && flow > 0) {
    burn(thrust, thrust / flow, t, std::max(0.0, end - t));
    now = end;
  }
  for (std::size_t s = next_; s < schedule_.size() && count < lightings.size(); ++s)
    if (schedule_[s].kind == ignition) lightings[count++] = {schedule_[s].t, static_cast<std::size_t>(schedule_[s].index)};
  // The burns still to come in the order they light, with the coasts before them and the masses
  // jettisoned on the way: the elements dropped after the current motors' burnout and those
  // scheduled before each ignition.
  for (std::size_t done = 0; done < count && st.count < guidance::kMaxStages - 1; ++done) {
    std::size_t first = done;
    for (std::size_t i = done + 1; i < count; ++i)
      if (lightings[i].t < lightings[first].t) first = i;
    std::swap(lightings[done], lightings[first]);
    const double at = lightings[done].t;
    for (std::size_t e = 0; e < m.elements.size(); ++e) {
      const int after = m.elements[e].jettison_after_motor;
      if (after >= 0 && mode_->burning[static_cast<std::size_t>(after)] && now + m.elements[e].jettison_delay <= at) drop(e);
    }
    for (std::size_t j = next_; j < schedule_.size() && schedule_[j].t <= at; ++j)
      if (schedule_[j].kind == jettison_kind) drop(static_cast<std::size_t>(schedule_[j].index));
    if (at > now + 1e-6) {
      guidance::Stage coast;
      coast.mode = guidance::Stage::Mode::coast;
      coast.burn_time = at - now;
      st.add(coast);
    }
    const std::size_t k = lightings[done].motor;
    const Motor& mo = m.motors[k];
    const double f = mo.spec.vacuum_thrust(0.0), ve = mo.spec.isp_vacuum * propulsion::kG0;
    const double duration = std::min({mo.propellant_mass * ve / f, mo.cutoff_time - at, mo.spec.vacuum_thrust.end_time()});
    burn(f, ve, at, duration);
    now = at + duration;
    light_after(k, now);
  }
  return st;
}

bool VehicleEvents::guidance_step(double t, VehicleState& x) {
  const PoweredGuidance& g = model_->upfg;
  const dynamics::Environment& env = system_->environment();
  const double mu = gravity::gm(env.gravity);
  if (mode_->guidance_frozen) return true;  // lost: no more cycles, no cutoff (the burn runs out)
  // The navigated state (true plus a navigation failure's bias).
  const Eigen::Vector3d r = x.segment<3>(dynamics::idx::position) + mode_->navigation_position_bias;
  const Eigen::Vector3d v = x.segment<3>(dynamics::idx::velocity) + mode_->navigation_velocity_bias;
  const guidance::Stages stages = guidance_stages(t, x);
  if (stages.count == 0) return true;  // nothing left to burn: the last command stays
  const bool first = !mode_->guidance_memory.started;
  guidance::Steering s;
  int iterations = 0;
  if (first) {
    s = guidance::converge(stages, g.target, t, r, v, mu, mode_->guidance_memory, g.convergence, g.max_start_iterations,
                           iterations);
    timeline_.push_back({"guidance on", t, x});
  } else {
    s = guidance::cycle(stages, g.target, t, r, v, mu, mode_->guidance_memory);
  }
  if (!s.valid || (first && iterations > g.max_start_iterations)) {
    const std::string why = at_time(s.valid ? "guidance did not converge" : "guidance found no solution", t);
    if (failed_) {  // a vehicle already failing flies on with its last command
      timeline_.push_back({why + ": command held", t, x});
      return true;
    }
    guidance_failure_ = why;
    timeline_.push_back({why, t, x});
    return false;
  }
  if (stages.count == 1 && s.over_capacity && !over_capacity_noted_) {  // the last burn cannot reach the target
    timeline_.push_back({"guidance: the target needs more than the last stage can give", t, x});
    over_capacity_noted_ = true;
  }
  // The first command blends from the attitude the vehicle holds; later ones from the command
  // flown now (the last law, or a blend to it still under way), its rate included.
  guidance::Steering from;
  if (first)
    from.lambda = c_ib(system_->environment(), x).col(0);  // the body X axis now
  else
    from = flown_steering(*mode_, t);
  start_blend(*mode_, from, s, t, g.cycle, g.slew_rate);
  mode_->guided = true;
  const bool last_burn = stages.count == 1 || s.stages_used == 1;
  if (last_burn && s.tgo < g.cycle) {
    // Cut off so that the tail-off impulse ends the burn on the target.
    const double lead = stages.stage[0].thrust > 0 ? g.shutdown_impulse / stages.stage[0].thrust : 0.0;
    schedule_at(t + std::max(0.0, s.tgo - lead), guided_cutoff_kind, 0);
  } else {
    schedule_at(t + g.cycle, guidance_kind, 0);
  }
  return true;
}

void VehicleEvents::guided_cutoff(double t, VehicleState& x) {
  timeline_.push_back({"guidance cutoff", t, x});
  const PoweredGuidance& g = model_->upfg;
  if (g.shutdown_impulse > 0) {
    const double mass = stack_mass(*model_, *mode_, x, t).mass;
    x.segment<3>(dynamics::idx::velocity) += c_ib(system_->environment(), x).col(0) * (g.shutdown_impulse / mass);  // along body X
  }
  for (std::size_t k = 0; k < model_->motors.size(); ++k) cut_off(k, t, x);
  // The vehicle is on its target: no later burn.
  schedule_.erase(std::remove_if(schedule_.begin() + static_cast<long>(next_), schedule_.end(),
                                 [](const Scheduled& s) { return s.kind == ignition || s.kind == guidance_kind; }),
                  schedule_.end());
  pending_ignitions_ = 0;
}

}  // namespace fp::vehicle
