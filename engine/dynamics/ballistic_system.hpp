#pragma once
/// The equations of motion of a ballistic body: the wrench models summed, then the rigid-body
/// derivative. A const function object for odeint; the environment is shared and read-only.
#include <memory>

#include "dynamics/ballistic_body.hpp"
#include "dynamics/rigid_body.hpp"

namespace fp::dynamics {

class BallisticSystem {
 public:
  BallisticSystem(std::shared_ptr<const Environment> env, BallisticBody body)
      : env_(std::move(env)), body_(std::move(body)), inertia_ldlt_(body_.mass_properties.inertia) {}

  void operator()(const State& x, State& dxdt, double t) const {
    const FlightConditions fc = flight_conditions(*env_, t, x);
    Wrench w = gravity_wrench(*env_, fc, body_.mass_properties.mass);
    w += aerodynamic_wrench(body_, fc);
    rigid_body_derivative(x, w, body_.mass_properties, inertia_ldlt_, dxdt);
  }
  bool renormalize(State& x) const { return renormalize_quaternion(x); }

  FlightConditions conditions(double t, const State& x) const {
    return flight_conditions(*env_, t, x);
  }
  const Environment& environment() const { return *env_; }
  const BallisticBody& body() const { return body_; }

 private:
  std::shared_ptr<const Environment> env_;
  BallisticBody body_;
  Eigen::LDLT<Eigen::Matrix3d> inertia_ldlt_;  // a debris body's inertia is constant: factorised once
};

}  // namespace fp::dynamics
