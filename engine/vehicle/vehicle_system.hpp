#pragma once
/// Equations of motion of the launch vehicle (thesis Eqs. 2-28, 2-33, 2-44, 2-46, 2-47 with
/// DESIGN.md's corrections): the propellant state gives the mass properties (mass model), the
/// state the flight conditions, the motors thrust and moment, the aerodynamic bodies drag,
/// normal force and moment, gravity acts at the CM, the TVC law moves the actuator; then
/// m a_C = F (the state carries the instantaneous CM) and I w' + I' w + w x I w = M.
#include <memory>

#include "dynamics/environment.hpp"
#include "dynamics/event_air.hpp"
#include "dynamics/flight_conditions.hpp"
#include "mass/mass_properties.hpp"
#include "vehicle/vehicle_mode.hpp"

namespace fp::vehicle {

/// Everything the right-hand side computes at one instant, for output and tests.
struct VehicleDiagnostics {
  dynamics::FlightConditions fc;
  mass::MassState mass;
  Eigen::Vector3d thrust_b = Eigen::Vector3d::Zero();      ///< N, body axes
  Eigen::Vector3d aero_force_b = Eigen::Vector3d::Zero();  ///< N
  Eigen::Vector3d torque_b = Eigen::Vector3d::Zero();      ///< N m about the CM
  double vacuum_thrust = 0.0;                              ///< N, all motors
  double mass_flow = 0.0;                                  ///< kg/s, all motors
  Eigen::Vector2d gimbal_command = Eigen::Vector2d::Zero();  ///< rad
};

class VehicleSystem {
 public:
  VehicleSystem(std::shared_ptr<const dynamics::Environment> env,
                std::shared_ptr<const VehicleModel> model, const VehicleMode* mode)
      : env_(std::move(env)), model_(std::move(model)), mode_(mode) {}

  void operator()(const VehicleState& x, VehicleState& dxdt, double t) const;
  /// The same computation, keeping every intermediate (not used while integrating).
  VehicleDiagnostics diagnose(const VehicleState& x, double t) const;
  bool renormalize(VehicleState& x) const;

  const dynamics::Environment& environment() const { return *env_; }
  const VehicleModel& model() const { return *model_; }
  const VehicleMode& mode() const { return *mode_; }
  /// The event air of the last evaluation (event_air.hpp).
  const dynamics::EventAirCache& event_air_cache() const { return air_; }

 private:
  void evaluate(const VehicleState& x, double t, VehicleState& dxdt, VehicleDiagnostics* d) const;
  std::shared_ptr<const dynamics::Environment> env_;
  std::shared_ptr<const VehicleModel> model_;
  const VehicleMode* mode_;
  dynamics::EventAirCache air_;
};

/// Propellant states (mass, rate, rate of rate) of every tank for state x at time t.
std::array<mass::PropellantState, kMaxTanks> propellant_states(const VehicleModel& model,
                                                               const VehicleMode& mode,
                                                               const VehicleState& x, double t);
/// The same, and the vacuum thrust of each motor's curve at t (ThrustCurve::burning; 0 for a
/// motor not burning), which the thrust then uses without searching the curve again.
std::array<mass::PropellantState, kMaxTanks> propellant_states(const VehicleModel& model,
                                                               const VehicleMode& mode,
                                                               const VehicleState& x, double t,
                                                               std::array<double, kMaxTanks>& curve_thrust);

/// Mass properties of the attached stack for state x at time t (its tanks' propellant states).
mass::MassState stack_mass(const VehicleModel& model, const VehicleMode& mode, const VehicleState& x, double t);

/// Mass of element e without propellant (its components, as if attached).
double element_dry_mass(const VehicleModel& model, std::size_t e);

/// C_IB, body to inertial, of state x (its attitude is held relative to the launch frame V).
Eigen::Matrix3d c_ib(const dynamics::Environment& env, const VehicleState& x);

}  // namespace fp::vehicle
