#include "reconstruction/mass_recursion.hpp"

#include <algorithm>
#include <cmath>

namespace fp::reconstruction {
namespace {

// What Eq. 4-5 needs of the burning motors at t: the exit area they share, and each one's share
// of the mass flow per newton of vacuum thrust (split by their nominal vacuum thrusts).
struct Burning {
  double exit_area = 0.0;
  double flow_per_newton = 0.0;  // kg/s per N of vacuum thrust: sum_i f_i / (g0 Isp_i)
  std::vector<double> share;     // of the mass flow, per motor
};

Burning burning_at(const MassSchedule& s, double t) {
  Burning b;
  b.share.assign(s.motors.size(), 0.0);
  for (std::size_t i = 0; i < s.motors.size(); ++i) {
    const ScheduledMotor& m = s.motors[i];
    if (!m.burning(t)) continue;
    b.exit_area += m.exit_area;
    b.share[i] = propulsion::mass_flow(s.thrust_share(i, t), m.isp_vacuum);
    b.flow_per_newton += b.share[i];
  }
  if (b.flow_per_newton > 0.0)
    for (double& x : b.share) x /= b.flow_per_newton;
  return b;
}

struct Thrust {
  double value = 0.0, per_kg = 0.0;  // T and dT/dm
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
};

Thrust thrust_at(const ForcePoint& p, double m) {
  Thrust t;
  const Eigen::Vector3d v = m * p.specific_force - p.aero_force;
  if (p.direction.squaredNorm() > 0.0) {
    t.value = v.dot(p.direction);
    t.per_kg = p.specific_force.dot(p.direction);
    t.vector = t.value * p.direction;
  } else {
    t.value = v.norm();
    t.per_kg = t.value > 0.0 ? p.specific_force.dot(v) / t.value : p.specific_force.norm();
    t.vector = v;
  }
  return t;
}

}  // namespace

MassHistory mass_recursion(std::span<const ForcePoint> points, const MassSchedule& vehicle, const MassOptions& o) {
  const std::size_t n = points.size(), nm = vehicle.motors.size();
  std::vector<Burning> burning(n);
  for (std::size_t k = 0; k < n; ++k) burning[k] = burning_at(vehicle, points[k].time);
  // What point k gives at mass m: the thrust, the vacuum thrust, the mass flow, and whether it
  // flows (where it does not, its derivatives are 0).
  struct AtMass {
    Thrust thrust;
    double vacuum = 0.0, flow = 0.0;
    bool flowing = false;
  };
  const auto at_mass = [&](std::size_t k, double m) {
    AtMass a;
    a.thrust = thrust_at(points[k], m);
    a.vacuum = a.thrust.value + points[k].pressure * burning[k].exit_area;
    a.flow = burning[k].flow_per_newton * std::max(0.0, a.vacuum);
    a.flowing = burning[k].flow_per_newton > 0.0 && a.vacuum > 0.0;
    return a;
  };
  // d(mass flow)/dm of motor i's share at point k, and per unit of f's error.
  const auto flow_per_kg = [&](std::size_t k, const AtMass& a, std::size_t i) {
    return a.flowing ? burning[k].flow_per_newton * burning[k].share[i] * a.thrust.per_kg : 0.0;
  };
  const auto flow_per_sd = [&](std::size_t k, const AtMass& a, double m, std::size_t i) {
    return a.flowing ? burning[k].flow_per_newton * burning[k].share[i] * m * points[k].specific_force_sd : 0.0;
  };

  // Per motor: propellant burnt, its sensitivity to the liftoff mass and its error from the
  // data (fully correlated in time), so that what a jettisoned stage burnt leaves with it.
  MassHistory h;
  std::vector<double> consumed(nm, 0.0), sens(nm, 0.0), data_sd(nm, 0.0);
  std::vector<bool> gone(vehicle.elements.size(), false);
  double m = vehicle.liftoff_mass();
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      const double t0 = points[k - 1].time, t1 = points[k].time, dt = t1 - t0;
      double dm = 0.0;
      if (dt > o.max_step) {
        for (const ScheduledMotor& mo : vehicle.motors)
          if (mo.ignition < t1 && mo.burnout > t0)
            h.warnings.push_back("the data has a gap from " + std::to_string(t0) + " s to " + std::to_string(t1) +
                                 " s in which " + mo.name + " burns nominally: the mass is carried across it as a coast");
      } else {
        const AtMass a0 = at_mass(k - 1, m);
        const double f0 = a0.flow;
        const double m1 = m - dt * f0;
        const AtMass a1 = at_mass(k, m1);
        const double f1 = a1.flow;
        double attached_sens = 1.0;  // dm(t0)/dm(0)
        for (std::size_t i = 0; i < nm; ++i)
          if (vehicle.attached(vehicle.motors[i].element, t0)) attached_sens -= sens[i];
        for (std::size_t i = 0; i < nm; ++i) {
          const double step = 0.5 * dt * (f0 * burning[k - 1].share[i] + f1 * burning[k].share[i]);
          consumed[i] += step;
          dm += step;
          sens[i] += 0.5 * dt * (flow_per_kg(k - 1, a0, i) + flow_per_kg(k, a1, i)) * attached_sens;
          data_sd[i] += 0.5 * dt * (flow_per_sd(k - 1, a0, m, i) + flow_per_sd(k, a1, m1, i));
        }
      }
      m -= dm;
      for (std::size_t e = 0; e < vehicle.elements.size(); ++e) {
        const ScheduledElement& el = vehicle.elements[e];
        if (gone[e] || !(el.jettison > t0 && el.jettison <= t1)) continue;
        gone[e] = true;
        m -= el.dry_mass;
        for (std::size_t i = 0; i < nm; ++i)
          if (vehicle.motors[i].element == static_cast<int>(e)) m -= vehicle.motors[i].propellant - consumed[i];
      }
    }
    double sensitivity = 1.0, sd_data = 0.0;
    for (std::size_t i = 0; i < nm; ++i)
      if (vehicle.attached(vehicle.motors[i].element, points[k].time)) {
        sensitivity -= sens[i];
        sd_data += data_sd[i];
      }
    const double m_sd = std::hypot(sensitivity * o.liftoff_mass_sd, sd_data);
    const AtMass a = at_mass(k, m);
    const Thrust& t = a.thrust;
    h.mass.push_back(m);
    h.mass_sd.push_back(m_sd);
    h.thrust.push_back(t.value);
    h.thrust_vector.push_back(t.vector);
    h.thrust_sd.push_back(std::hypot(m * points[k].specific_force_sd, t.per_kg * m_sd));
    h.vacuum_thrust.push_back(a.vacuum);
    h.mass_flow.push_back(a.flow);
  }
  h.consumed = consumed;
  h.consumed_sd = data_sd;
  return h;
}

}  // namespace fp::reconstruction
