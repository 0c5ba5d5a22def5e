#include "vehicle/vehicle_events.hpp"

#include <algorithm>
#include <cmath>

#include "aero/zero_lift_drag.hpp"
#include "mission/flight_events.hpp"
#include "mission/kepler_iip.hpp"
#include "mission/two_body.hpp"

namespace fp::vehicle {

Orbit osculating_orbit(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double gm, double req) {
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d e = v.cross(h) / gm - r.normalized();
  const double a = 1.0 / (2.0 / r.norm() - v.squaredNorm() / gm);
  const double ecc = e.norm();
  Orbit o;
  o.semi_major_axis = a;
  o.eccentricity = ecc;
  o.perigee_altitude = a * (1 - ecc) - req;
  o.apogee_altitude = a > 0 ? a * (1 + ecc) - req : INFINITY;
  o.inclination = std::acos(std::clamp(h.z() / h.norm(), -1.0, 1.0));
  return o;
}

VehicleEvents::VehicleEvents(const VehicleSystem& system, VehicleMode& mode,
                             mission::BreakpointBracket altitudes, bool restart_at_kinks)
    : system_(&system), model_(&system.model()), mode_(&mode) {
  const VehicleModel& m = *model_;
  if (restart_at_kinks) {
    altitude_ = std::move(altitudes);
    std::vector<double> machs;
    for (const AeroBody& b : m.aero_bodies)
      for (double mach : aero::drag_mach_breakpoints(b.aero.geometry())) machs.push_back(mach);
    mach_ = mission::BreakpointBracket(std::move(machs));
  }
  for (std::size_t k = 0; k < m.motors.size(); ++k) {
    const Motor& mo = m.motors[k];
    if (mo.ignition_after >= 0) {
      ++pending_ignitions_;  // scheduled when its predecessor burns out (cut_off)
      continue;
    }
    if (mo.ignition_time > 0.0) schedule_at(mo.ignition_time, ignition, static_cast<int>(k));
    schedule_burn(k, mo.ignition_time);
  }
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    if (std::isfinite(m.elements[e].jettison_time) && separates(e))
      schedule_at(m.elements[e].jettison_time, jettison_kind, static_cast<int>(e));
  using FK = Failure::Kind;
  const Failure& f = m.failure;
  if (f.kind != FK::none && f.kind != FK::no_separation && std::isfinite(f.time) && f.time > 0.0)
    schedule_at(f.time, failure_kind, 0);
  for (std::size_t k = 0; k < m.fts.gates.size(); ++k) schedule_at(m.fts.gates[k].by, fts_gate_kind, static_cast<int>(k));
  if (m.upfg.enabled) {
    schedule_at(m.upfg.start, guidance_kind, 0);
    for (std::size_t e = 0; e < m.elements.size(); ++e) element_dry_mass_[e] = element_dry_mass(m, e);
  }
  separations_.reserve(m.elements.size());
  timeline_.reserve(4 * m.motors.size() + 2 * m.elements.size() + 8);
}

void VehicleEvents::schedule_burn(std::size_t k, double t) {
  const Motor& mo = model_->motors[k];
  // Cutoff at the programmed time or at the end of the thrust curve, whichever comes first;
  // propellant depletion (an event of its own) may come earlier still.
  schedule_at(std::min(mo.cutoff_time, t + mo.spec.vacuum_thrust.end_time()), cutoff, static_cast<int>(k));
  for (double knot : mo.spec.vacuum_thrust.knots())
    if (t + knot > 0.0) schedule_at(t + knot, corner, static_cast<int>(k));
}

void VehicleEvents::schedule_at(double t, int kind, int index) {
  const Scheduled s{t, kind, index};
  if (kind == ignition) ++pending_ignitions_;
  // Same time: cutoffs, then jettisons, then ignitions (a stage separates before the next lights).
  auto order = [](const Scheduled& a, const Scheduled& b) {
    // A guidance cycle after the ignitions of its instant (it models the burns that follow); a
    // destruct before anything else of its instant, a gate's check after everything.
    static constexpr int rank[9] = {0, 3, 1, 2, 4, 5, 1, 0, 6};
    return a.t < b.t || (a.t == b.t && rank[a.kind] < rank[b.kind]);
  };
  schedule_.insert(std::upper_bound(schedule_.begin() + static_cast<long>(next_), schedule_.end(), s, order), s);
}

bool VehicleEvents::separates(std::size_t e) const {
  const Failure& f = model_->failure;
  return !(f.kind == Failure::Kind::no_separation && f.element == static_cast<int>(e));
}

void VehicleEvents::apply_failure(double t, VehicleState& x) {
  using FK = Failure::Kind;
  const Failure& f = model_->failure;
  const std::size_t entry = timeline_.size();
  timeline_.push_back({"failure " + to_string(f.kind), t, x});
  failed_ = true;
  auto affected = [&](std::size_t k) { return f.motor < 0 ? mode_->burning[k] : static_cast<int>(k) == f.motor; };
  switch (f.kind) {
    case FK::thrust_termination:
      for (std::size_t k = 0; k < model_->motors.size(); ++k)
        if (affected(k)) cut_off(k, t, x);
      if (f.motor < 0) {  // the whole vehicle is terminated: no later ignition either
        schedule_.erase(std::remove_if(schedule_.begin() + static_cast<long>(next_), schedule_.end(),
                                       [](const Scheduled& s) { return s.kind == ignition; }),
                        schedule_.end());
        pending_ignitions_ = 0;
      }
      break;
    case FK::partial_thrust_loss:
      for (std::size_t k = 0; k < model_->motors.size(); ++k)
        if (affected(k)) mode_->throttle[k] *= f.thrust_fraction;
      break;
    case FK::tvc_hardover:
      mode_->control_active = false;
      mode_->hardover = true;
      mode_->hardover_azimuth = f.hardover_azimuth;
      break;
    case FK::stuck_nozzle: mode_->control_active = false; break;
    case FK::tumble:
      mode_->control_active = false;
      x.segment<3>(dynamics::idx::rate) += f.rate_impulse;
      break;
    case FK::premature_separation:
      if (f.element >= 0) jettison(static_cast<std::size_t>(f.element), t, x);
      break;
    case FK::breakup: mode_->broken_up = true; break;
    case FK::guidance_freeze: {
      // The thrust direction of the moment, held in inertial space from now on.
      const Eigen::Vector3d d = mode_->guided ? guided_direction(*mode_, t)
                                              : Eigen::Vector3d(c_ib(system_->environment(), x).col(0));
      mode_->steering = guidance::Steering{};
      mode_->steering.lambda = d;
      mode_->steering.valid = true;
      mode_->previous_steering = mode_->steering;
      mode_->guidance_frozen = true;
      mode_->guided = true;
      break;
    }
    case FK::malfunction_turn: {
      const Eigen::Matrix3d cib = c_ib(system_->environment(), x);
      mode_->turning = true;
      mode_->turn_from = cib;
      mode_->turn_rate = f.rate_impulse.norm();
      mode_->turn_axis = mode_->turn_rate > 0 ? Eigen::Vector3d(cib * f.rate_impulse / mode_->turn_rate) : cib.col(2);
      mode_->turn_start = t;
      mode_->guidance_frozen = true;  // no more guidance cycles: the turn commands
      break;
    }
    case FK::navigation_error:
      mode_->navigation_position_bias = f.navigation_position_bias;
      mode_->navigation_velocity_bias = f.navigation_velocity_bias;
      break;
    case FK::none:
    case FK::no_separation: break;
  }
  timeline_[entry].x = x;  // the state after the onset (a tumble's new rate)
}

bool VehicleEvents::fts_violation(const std::string& rule, double t, const VehicleState& x) {
  fts_rule_ = rule;
  fts_time_ = t;
  timeline_.push_back({"fts rule " + rule, t, x});
  command_due_ = t + model_->fts.delay;
  if (!(model_->fts.delay > 0)) return send_destruct(t, x);
  schedule_at(command_due_, fts_destruct_kind, 0);
  return true;
}

bool VehicleEvents::send_destruct(double t, const VehicleState& x) {
  if (!command_received || command_received(t, x)) {
    mode_->broken_up = terminated_ = true;
    timeline_.push_back({"flight termination", t, x});
    return false;
  }
  const double next = t + command_retry_step;
  if (next <= command_due_ + command_retry_window * (1 + 1e-12)) {
    schedule_at(next, fts_destruct_kind, 0);
    return true;
  }
  command_lost_ = true;
  timeline_.push_back({"fts command not received", t, x});
  return true;
}

bool VehicleEvents::fts_armed() const {
  return fts_rule_.empty() && !(model_->fts.safe_after_burnout && all_burned_out());
}

mission::KeplerImpact VehicleEvents::rule_iip(double t, const VehicleState& x) const {
  const dynamics::Environment& env = system_->environment();
  return mission::kepler_impact(env, gravity::gm(env.gravity), t, x.segment<3>(dynamics::idx::position),
                                x.segment<3>(dynamics::idx::velocity), 2);
}

double VehicleEvents::destruct_line_side(double t, const VehicleState& x) const {
  const mission::KeplerImpact iip = rule_iip(t, x);
  if (!iip.lands) return 1.0;
  double least = 1.0;
  for (const mission::GroundLine& l : model_->fts.destruct_lines) least = std::min(least, l.side_of(iip.unit));
  return least;
}

bool VehicleEvents::past_gate(const mission::GroundLine& gate, double t, const VehicleState& x) const {
  const mission::KeplerImpact iip = rule_iip(t, x);
  return !iip.lands || gate.side_of(iip.unit) < 0;
}

int VehicleEvents::direction(int i) const {
  return i == altitude_up || i == mach_up || i == schedule || i == insertion ? +1 : -1;
}

double VehicleEvents::g(int i, double t, const VehicleState& x) const {
  switch (i) {
    case impact: return air(t, x).altitude - system_->environment().terrain_height;
    case apogee: return air(t, x).vertical_speed;
    case altitude_up: return altitude_.points().empty() ? -1.0 : air(t, x).altitude - altitude_.above();
    case altitude_down: return altitude_.points().empty() ? 1.0 : air(t, x).altitude - altitude_.below();
    case mach_up: return mach_.points().empty() ? -1.0 : air(t, x).mach - mach_.above();
    case mach_down: return mach_.points().empty() ? 1.0 : air(t, x).mach - mach_.below();
    case load: {
      const bool mode_limit = model_->failure.kind == Failure::Kind::breakup;
      const double limit = std::min(model_->structural_q_alpha_limit,
                                    mode_limit ? model_->failure.q_alpha_limit : kNever);
      if (!std::isfinite(limit)) return 1.0;
      return limit - air(t, x).q_alpha;
    }
    case insertion: {
      if (!std::isfinite(model_->cutoff_perigee_altitude) || model_->upfg.enabled || !last_stage_burning()) return -1.0;
      const dynamics::Environment& env = system_->environment();
      return mission::perigee_radius(x.segment<3>(dynamics::idx::position), x.segment<3>(dynamics::idx::velocity),
                                     gravity::gm(env.gravity)) -
             env.earth.equatorial_radius() - model_->cutoff_perigee_altitude;
    }
    case fts:
      return std::isfinite(model_->fts.rate_limit) && fts_armed()
                 ? model_->fts.rate_limit - x.segment<3>(dynamics::idx::rate).norm()
                 : 1.0;
    case fts_line: return model_->fts.destruct_lines.empty() || !fts_armed() ? 1.0 : destruct_line_side(t, x);
    case schedule: return next_ < schedule_.size() ? t - schedule_[next_].t : -1.0;
    default: {
      const std::size_t k = static_cast<std::size_t>(i - kFixed);
      return mode_->burning[k] ? x[kPropellant + model_->motors[k].tank] : 1.0;
    }
  }
}

void VehicleEvents::initialize(double t, const VehicleState& x) {
  if (!altitude_.points().empty()) altitude_.locate(mission::altitude(system_->environment(), t, rigid_part(x)));
  if (!mach_.points().empty()) mach_.locate(mission::mach_number(system_->environment(), t, rigid_part(x)));
  timeline_.push_back({"liftoff", t, x});
}

bool VehicleEvents::last_stage_burning() const {
  if (pending_ignitions_ > 0) return false;
  for (std::size_t k = 0; k < model_->motors.size(); ++k)
    if (mode_->burning[k]) return true;
  return false;
}

bool VehicleEvents::all_burned_out() const {
  for (std::size_t k = 0; k < model_->motors.size(); ++k)
    if (mode_->burning[k]) return false;
  for (std::size_t s = next_; s < schedule_.size(); ++s)
    if (schedule_[s].kind == ignition) return false;
  return true;
}

void VehicleEvents::cut_off(std::size_t k, double t, const VehicleState& x) {
  if (!mode_->burning[k]) return;
  mode_->burning[k] = false;
  timeline_.push_back({"burnout " + model_->motors[k].spec.name, t, x});
  for (std::size_t n = 0; n < model_->motors.size(); ++n)
    if (model_->motors[n].ignition_after == static_cast<int>(k)) {
      schedule_at(t + model_->motors[n].ignition_delay, ignition, static_cast<int>(n));
      --pending_ignitions_;  // counted as pending since liftoff
    }
  for (std::size_t e = 0; e < model_->elements.size(); ++e)
    if (model_->elements[e].jettison_after_motor == static_cast<int>(k) && mode_->attached[e] && separates(e))
      schedule_at(t + model_->elements[e].jettison_delay, jettison_kind, static_cast<int>(e));
}

void VehicleEvents::jettison(std::size_t e, double t, VehicleState& x) {
  if (!mode_->attached[e]) return;
  const Element& el = model_->elements[e];
  const auto tanks = propellant_states(*model_, *mode_, x, t);
  const std::span<const mass::PropellantState> all(tanks.data(), tanks.size());
  const mass::MassState before = mode_->stack.evaluate(all);
  mass::Assembly piece;
  for (std::size_t c : el.components) {
    mass::Component comp = mode_->stack.component(c);
    comp.attached = true;
    piece.add(comp);
    mode_->stack.set_attached(c, false);
  }
  mode_->attached[e] = false;
  for (std::size_t k = 0; k < model_->motors.size(); ++k)
    if (model_->motors[k].element == static_cast<int>(e)) cut_off(k, t, x);
  const mass::MassState own = piece.evaluate(all);
  const mass::MassState after = mode_->stack.evaluate(all);

  const Eigen::Matrix3d cib = c_ib(system_->environment(), x);
  const Eigen::Vector3d w = x.segment<3>(dynamics::idx::rate);
  Separation sep;
  sep.element = static_cast<int>(e);
  sep.t = t;
  sep.mass = own;
  sep.x = rigid_part(x);
  const Eigen::Vector3d d_sep = own.cm - before.cm, d_stack = after.cm - before.cm;
  sep.x.segment<3>(dynamics::idx::position) += cib * d_sep;
  sep.x.segment<3>(dynamics::idx::velocity) += cib * w.cross(d_sep);
  separations_.push_back(sep);
  // The remaining stack's CM moves: the state carries it (a state reset).
  x.segment<3>(dynamics::idx::position) += cib * d_stack;
  x.segment<3>(dynamics::idx::velocity) += cib * w.cross(d_stack);
  timeline_.push_back({"jettison " + el.name, t, x});
}

bool VehicleEvents::run_due(double t, VehicleState& x) {
  while (next_ < schedule_.size() && schedule_[next_].t <= t) {
    const Scheduled s = schedule_[next_++];
    const std::size_t k = static_cast<std::size_t>(s.index);
    if (s.kind != corner && s.kind != guidance_kind) kink_ = false;
    if (s.kind == ignition) {
      --pending_ignitions_;
      mode_->burning[k] = true;
      mode_->ignited_at[k] = s.t;
      if (model_->motors[k].ignition_after >= 0) schedule_burn(k, s.t);
      timeline_.push_back({"ignition " + model_->motors[k].spec.name, t, x});
    } else if (s.kind == cutoff) {
      cut_off(k, t, x);
    } else if (s.kind == jettison_kind) {
      jettison(k, t, x);
    } else if (s.kind == guidance_kind) {
      // A cycle after the first blends its law in C1; the first starts from the attitude held.
      if (!mode_->guided || !(model_->upfg.slew_rate > 0)) kink_ = false;
      if (!guidance_step(t, x)) return false;
    } else if (s.kind == guided_cutoff_kind) {
      guided_cutoff(t, x);
    } else if (s.kind == fts_destruct_kind) {
      if (!send_destruct(t, x)) return false;
    } else if (s.kind == fts_gate_kind) {
      const mission::GroundLine& gate = model_->fts.gates[k].line;
      if (fts_armed() && !past_gate(gate, t, x) && !fts_violation("gate " + gate.name(), t, x)) return false;
    } else if (s.kind == failure_kind) {
      apply_failure(t, x);
      if (mode_->broken_up) {
        timeline_.push_back({"breakup", t, x});
        return false;
      }
      if (g(fts, t, x) < 0.0 && !fts_violation("rate", t, x)) return false;  // a tumble's rate jump past the limit
    }
  }
  return true;
}

propagation::EventAction VehicleEvents::action(int i, double t, VehicleState& x) {
  using propagation::EventAction;
  kink_ = i == altitude_up || i == altitude_down || i == mach_up || i == mach_down || i == schedule;
  switch (i) {
    case impact:
      impacted_ = true;
      timeline_.push_back({"impact", t, x});
      return EventAction::stop;
    case apogee: timeline_.push_back({"apogee", t, x}); return EventAction::proceed;
    case altitude_up: altitude_.crossed_up(); return EventAction::restart;
    case altitude_down: altitude_.crossed_down(); return EventAction::restart;
    case mach_up: mach_.crossed_up(); return EventAction::restart;
    case mach_down: mach_.crossed_down(); return EventAction::restart;
    case load:
      mode_->broken_up = true;
      timeline_.push_back({"breakup q-alpha", t, x});
      return EventAction::stop;
    case insertion:
      timeline_.push_back({"insertion cutoff", t, x});
      for (std::size_t k = 0; k < model_->motors.size(); ++k) cut_off(k, t, x);
      break;
    case fts:
      if (!fts_violation("rate", t, x)) return EventAction::stop;
      break;
    case fts_line: {
      // The line the IIP crossed: the one whose side is least (negative) now.
      std::string name;
      double least = kNever;
      const mission::KeplerImpact iip = rule_iip(t, x);
      for (const mission::GroundLine& l : model_->fts.destruct_lines) {
        const double side = iip.lands ? l.side_of(iip.unit) : kNever;
        if (side < least) least = side, name = l.name();
      }
      if (!fts_violation("destruct_line " + name, t, x)) return EventAction::stop;
      break;
    }
    case schedule: break;  // the entries due run below
    default: {
      const std::size_t k = static_cast<std::size_t>(i - kFixed);
      x[kPropellant + model_->motors[k].tank] = 0.0;
      cut_off(k, t, x);
      break;
    }
  }
  // Every scheduled entry due by now runs here: at its own crossing (the schedule event, located
  // just past the entry's time), and with any other event found a hair past it (a depletion),
  // whose restart would otherwise leave that crossing behind, where no sign change shows it.
  if (!run_due(t, x)) return EventAction::stop;
  if (all_burned_out()) {
    const dynamics::Environment& env = system_->environment();
    const Orbit o = osculating_orbit(x.segment<3>(dynamics::idx::position), x.segment<3>(dynamics::idx::velocity),
                                     gravity::gm(env.gravity),
                                     env.earth.equatorial_radius());
    if (o.perigee_altitude > orbit_perigee_altitude) {
      in_orbit_ = true;
      timeline_.push_back({"orbit", t, x});
      return EventAction::stop;
    }
  }
  // Kinks alone at a scheduled time (thrust-curve corners, guidance cycles blended in C1): the
  // step already ends on it, half the event tolerance past (propagate.hpp), and the derivative
  // it carries there (FSAL) is the right-hand side after the kink to within the kink's change
  // of slope over that 5e-10 s, so the stepper goes on without a restart or a new evaluation.
  return kink_ && i == schedule ? EventAction::proceed : EventAction::restart;
}

}  // namespace fp::vehicle
