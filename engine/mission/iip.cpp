#include "mission/iip.hpp"

#include "gravity/model.hpp"
#include "mission/simulation.hpp"
#include "mission/two_body.hpp"

namespace fp::mission {

IipSolver::IipSolver(const dynamics::Environment& env, propagation::Settings integrator, double max_flight_time)
    : integrator_(integrator), max_flight_time_(max_flight_time) {
  auto vacuum = std::make_shared<dynamics::Environment>(env);
  vacuum->atmosphere = std::monostate{};
  vacuum->wind = atmosphere::WindProfile();
  vacuum_ = std::move(vacuum);
}

InstantaneousImpact IipSolver::operator()(double t, const Eigen::Vector3d& r_i, const Eigen::Vector3d& v_i) const {
  InstantaneousImpact out;
  // An orbit never lands: its two-body perigee is above the polar radius.
  const double mu = gravity::gm(vacuum_->gravity);
  const double energy = 0.5 * v_i.squaredNorm() - mu / r_i.norm();
  const double perigee = perigee_radius(r_i, v_i, mu);
  const double polar = vacuum_->earth.equatorial_radius() * (1.0 - vacuum_->earth.flattening());
  if (energy < 0.0 && perigee > polar + vacuum_->terrain_height) return out;

  dynamics::BallisticBody point;  // no area: gravity only; the attitude is carried but irrelevant
  point.mass_properties.mass = 1.0;
  const Simulation sim{vacuum_,
                       dynamics::BallisticSystem(vacuum_, point),
                       dynamics::make_state(r_i, v_i, frames::Quaternion(1.0, 0.0, 0.0, 0.0), Eigen::Vector3d::Zero()),
                       t + max_flight_time_,
                       integrator_,
                       max_flight_time_,
                       BreakpointBracket(),
                       BreakpointBracket()};
  const RunResult r = fly(sim, false, t);
  if (!r.impacted) return out;
  const auto& last = r.events.back();
  out.lands = true;
  out.time = last.t;
  out.r_g = vacuum_->rotation.c_gi(last.t) * last.x.segment<3>(dynamics::idx::position);
  out.point = vacuum_->earth.to_geodetic(out.r_g);
  return out;
}

}  // namespace fp::mission
