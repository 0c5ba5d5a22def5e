#include "reconstruction/mass_schedule.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "aero/zero_lift_drag.hpp"
#include "vehicle/aero_body.hpp"
#include "vehicle/vehicle_system.hpp"

namespace fp::reconstruction {
namespace {

// Seconds from ignition at which the nominal curve has burnt `propellant` kg at Isp (the
// impulse is monotone in tau): the curve's end if it never does.
double depletion(const propulsion::ThrustCurve& curve, double propellant, double isp) {
  const double impulse = propellant * isp * propulsion::kG0;
  if (curve.total_impulse() <= impulse) return curve.end_time();
  double lo = 0.0, hi = curve.end_time();
  for (int i = 0; i < 100 && hi - lo > 1e-9; ++i) {
    const double mid = 0.5 * (lo + hi);
    (curve.impulse(mid) < impulse ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

double MassSchedule::liftoff_mass() const {
  double m = core_dry_mass;
  for (const ScheduledElement& e : elements) m += e.dry_mass;
  for (const ScheduledMotor& mo : motors) m += mo.propellant;
  return m;
}

double MassSchedule::thrust_share(std::size_t k, double t) const {
  if (!motors[k].burning(t)) return 0.0;
  double total = 0.0;
  int count = 0;
  for (const ScheduledMotor& m : motors)
    if (m.burning(t)) {
      total += m.vacuum_thrust.burning(t - m.ignition);
      ++count;
    }
  return total > 0.0 ? motors[k].vacuum_thrust.burning(t - motors[k].ignition) / total : 1.0 / count;
}

void MassSchedule::set_burnout(std::size_t k, double t) {
  motors[k].burnout = t;
  for (std::size_t n = 0; n < motors.size(); ++n) {
    if (motors[n].ignition_after != static_cast<int>(k)) continue;
    const double length = motors[n].burnout - motors[n].ignition;
    motors[n].ignition = t + motors[n].ignition_delay;
    set_burnout(n, motors[n].ignition + length);
  }
  for (ScheduledElement& e : elements)
    if (e.jettison_after_motor == static_cast<int>(k)) e.jettison = t + e.jettison_delay;
}

void MassSchedule::set_ignition(std::size_t k, double t) {
  const double length = motors[k].burnout - motors[k].ignition;
  motors[k].ignition = t;
  set_burnout(k, t + length);
}

MassSchedule nominal_schedule(const vehicle::VehicleModel& model) {
  MassSchedule s;
  s.drag_scale = model.drag_scale;
  s.cp = model.cp;
  for (const vehicle::Motor& m : model.motors) {
    ScheduledMotor o;
    o.name = m.spec.name;
    o.ignition = m.ignition_time;
    o.isp_vacuum = m.spec.isp_vacuum;
    o.exit_area = m.spec.exit_area;
    o.vacuum_thrust = m.spec.vacuum_thrust;
    o.propellant = m.propellant_mass;
    o.element = m.element;
    o.ignition_after = m.ignition_after;
    o.ignition_delay = m.ignition_delay;
    s.motors.push_back(o);
  }
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const vehicle::Element& el = model.elements[e];
    s.elements.push_back({el.name, vehicle::element_dry_mass(model, e), el.jettison_time,
                          el.jettison_after_motor, el.jettison_delay});
  }
  // Burn windows in dependency order: a motor lit by another's burnout once that one is known.
  std::vector<bool> done(s.motors.size(), false);
  for (std::size_t pass = 0; pass < s.motors.size(); ++pass) {
    for (std::size_t k = 0; k < s.motors.size(); ++k) {
      ScheduledMotor& mo = s.motors[k];
      if (done[k]) continue;
      if (mo.ignition_after >= 0) {
        if (!done[static_cast<std::size_t>(mo.ignition_after)]) continue;
        mo.ignition = s.motors[static_cast<std::size_t>(mo.ignition_after)].burnout + mo.ignition_delay;
      }
      const double own = depletion(mo.vacuum_thrust, mo.propellant, mo.isp_vacuum);
      mo.burnout = std::min(mo.ignition + own, model.motors[k].cutoff_time);
      done[k] = true;
    }
  }
  for (ScheduledElement& e : s.elements)
    if (e.jettison_after_motor >= 0)
      e.jettison = std::min(e.jettison, s.motors[static_cast<std::size_t>(e.jettison_after_motor)].burnout + e.jettison_delay);
  for (std::size_t b = 0; b < model.aero_bodies.size(); ++b) {
    s.aero_bodies.push_back(model.aero_bodies[b]);
    int owner = -1;
    for (std::size_t e = 0; e < model.elements.size(); ++e)
      if (model.elements[e].aero_body == static_cast<int>(b)) owner = static_cast<int>(e);
    s.aero_body_element.push_back(owner);
  }
  // The core: what the mass model holds beyond the elements' dry masses and the propellant.
  std::array<mass::PropellantState, vehicle::kMaxTanks> tanks{};
  for (const vehicle::Motor& m : model.motors) tanks[m.tank].mass = m.propellant_mass;
  const double stack = model.stack.evaluate(std::span<const mass::PropellantState>(tanks.data(), tanks.size())).mass;
  s.core_dry_mass = std::max(0.0, stack - s.liftoff_mass());
  return s;
}

namespace {

/// f(body, powered) for each aero body attached at t (powered: its motor burns).
template <class F>
void for_attached_bodies(const MassSchedule& s, double t, F&& f) {
  for (std::size_t b = 0; b < s.aero_bodies.size(); ++b) {
    if (!s.attached(s.aero_body_element[b], t)) continue;
    const vehicle::AeroBody& body = s.aero_bodies[b];
    f(body, body.powering_motor >= 0 && s.motors[static_cast<std::size_t>(body.powering_motor)].burning(t));
  }
}

}  // namespace

double zero_lift_drag_force(const MassSchedule& s, double t, double mach, double q) {
  double force = 0.0;
  for_attached_bodies(s, t, [&](const vehicle::AeroBody& body, bool powered) {
    const aero::BodyGeometry& g = body.aero.geometry();
    force += aero::zero_lift_drag(g, mach, q, powered).total() * q * g.reference_area();
  });
  return force * s.drag_scale;
}

Eigen::Vector3d aero_force_b(const MassSchedule& s, double t, const dynamics::FlightConditions& fc) {
  const aero::Incidence incidence = aero::incidence(fc.v_air_b, fc.airspeed);  // the same for every body
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for_attached_bodies(s, t, [&](const vehicle::AeroBody& body, bool powered) {
    force += vehicle::aero_body_wrench(body, s.cp, fc, incidence, Eigen::Vector3d::Zero(), powered, s.drag_scale).force_i;
  });
  return force;
}

}  // namespace fp::reconstruction
