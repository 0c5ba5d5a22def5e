#pragma once
/// The equations of motion of a ballistic body: the wrench models summed, then the rigid-body
/// derivative. A const function object for odeint; the environment is shared and read-only.
#include <memory>

#include "dynamics/ballistic_body.hpp"
#include "dynamics/event_air.hpp"
#include "dynamics/rigid_body.hpp"

namespace fp::dynamics {

class BallisticSystem {
 public:
  BallisticSystem(std::shared_ptr<const Environment> env, BallisticBody body)
      : env_(std::move(env)), body_(std::move(body)), inertia_inverse_(body_.mass_properties.inertia.inverse()) {}

  void operator()(const State& x, State& dxdt, double t) const {
    const FlightConditions fc = flight_conditions(*env_, t, x);
    air_.store(t, x, fc);
    Wrench w = gravity_wrench(*env_, fc, body_.mass_properties.mass);
    w += aerodynamic_wrench(body_, fc);
    rigid_body_derivative(x, w, body_.mass_properties, inertia_inverse_, dxdt);
  }
  bool renormalize(State& x) const { return renormalize_quaternion(x); }

  FlightConditions conditions(double t, const State& x) const {
    return flight_conditions(*env_, t, x);
  }
  const Environment& environment() const { return *env_; }
  /// The event air of the last evaluation (event_air.hpp).
  const EventAirCache& event_air_cache() const { return air_; }
  const BallisticBody& body() const { return body_; }

 private:
  std::shared_ptr<const Environment> env_;
  BallisticBody body_;
  Eigen::Matrix3d inertia_inverse_;  // a debris body's inertia is constant: inverted once
  EventAirCache air_;
};

}  // namespace fp::dynamics
