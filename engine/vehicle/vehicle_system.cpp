#include "vehicle/vehicle_system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include "dynamics/rigid_body.hpp"
#include "vehicle/aero_body.hpp"

namespace fp::vehicle {

std::array<mass::PropellantState, kMaxTanks> propellant_states(const VehicleModel& model,
                                                               const VehicleMode& mode,
                                                               const VehicleState& x, double t,
                                                               std::array<double, kMaxTanks>& curve_thrust) {
  std::array<mass::PropellantState, kMaxTanks> tanks{};
  curve_thrust.fill(0.0);
  for (std::size_t k = 0; k < static_cast<std::size_t>(kMaxTanks); ++k) tanks[k].mass = x[kPropellant + k];
  for (std::size_t k = 0; k < model.motors.size(); ++k) {
    const Motor& m = model.motors[k];
    if (!mode.burning[k]) continue;
    const double tau = t - mode.ignited_at[k];
    const double f = mode.throttle[k] / (m.spec.isp_vacuum * propulsion::kG0);
    const propulsion::ThrustCurve::Sample s = m.spec.vacuum_thrust.burning_sample(tau);
    curve_thrust[k] = s.thrust;
    tanks[m.tank].rate -= s.thrust * f;
    tanks[m.tank].rate_rate -= s.slope * f;
  }
  return tanks;
}

std::array<mass::PropellantState, kMaxTanks> propellant_states(const VehicleModel& model,
                                                               const VehicleMode& mode,
                                                               const VehicleState& x, double t) {
  std::array<double, kMaxTanks> unused;
  return propellant_states(model, mode, x, t, unused);
}

mass::MassState stack_mass(const VehicleModel& model, const VehicleMode& mode, const VehicleState& x, double t) {
  const auto tanks = propellant_states(model, mode, x, t);
  return mode.stack.evaluate(std::span<const mass::PropellantState>(tanks.data(), mode.stack.tank_count()));
}

double element_dry_mass(const VehicleModel& model, std::size_t e) {
  std::array<mass::PropellantState, kMaxTanks> empty{};
  mass::Assembly piece;
  for (std::size_t c : model.elements[e].components) {
    mass::Component comp = model.stack.component(c);
    comp.attached = true;
    piece.add(comp);
  }
  if (model.elements[e].components.empty()) return 0.0;
  return piece.evaluate(std::span<const mass::PropellantState>(empty.data(), empty.size())).mass;
}

Eigen::Matrix3d c_ib(const dynamics::Environment& env, const VehicleState& x) {
  return (frames::dcm_from_quaternion(x.segment<4>(dynamics::idx::quaternion)) * env.c_vi).transpose();
}

void VehicleSystem::operator()(const VehicleState& x, VehicleState& dxdt, double t) const {
  evaluate(x, t, dxdt, nullptr);
}

VehicleDiagnostics VehicleSystem::diagnose(const VehicleState& x, double t) const {
  VehicleDiagnostics d;
  VehicleState dxdt;
  evaluate(x, t, dxdt, &d);
  return d;
}

bool VehicleSystem::renormalize(VehicleState& x) const {
  dynamics::State r = rigid_part(x);
  if (!dynamics::renormalize_quaternion(r)) return false;
  x.head<kRigid>() = r;
  return true;
}

void VehicleSystem::evaluate(const VehicleState& x, double t, VehicleState& dxdt,
                             VehicleDiagnostics* diag) const {
  const VehicleModel& model = *model_;
  const VehicleMode& mode = *mode_;
  std::array<double, kMaxTanks> curve_thrust;
  const auto tanks = propellant_states(model, mode, x, t, curve_thrust);  // their rates are the state's derivatives too
  const mass::MassState ms =
      mode.stack.evaluate(std::span<const mass::PropellantState>(tanks.data(), mode.stack.tank_count()));
  const dynamics::FlightConditions fc = dynamics::flight_conditions(*env_, t, x);
  air_.store(t, rigid_part(x), fc);
  const Eigen::Vector3d w = x.segment<3>(dynamics::idx::rate);
  const double gimbal_pitch = x[kGimbal], gimbal_yaw = x[kGimbal + 1];

  // Thrust of every burning motor and its moment about the CM (thesis Eqs. 2-34, 2-44).
  Eigen::Vector3d force_b = Eigen::Vector3d::Zero(), torque_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d disturbance_b = Eigen::Vector3d::Zero();  // what the autopilot cancels (torque_feedforward)
  double effectiveness = 0.0, vacuum_total = 0.0, flow_total = 0.0;
  for (std::size_t k = 0; k < model.motors.size(); ++k) {
    const Motor& m = model.motors[k];
    // A motor burns until the depletion event turns it off (VehicleEvents): within a step the
    // thrust goes on smoothly past an empty tank, as its mass flow does. Cutting it here, on the
    // sign of the stage's propellant, was a jump no step could straddle, which the error control
    // met by halving the step towards it (below min_step at rel 1e-11).
    if (!mode.burning[k]) continue;
    const double vac = curve_thrust[k] * mode.throttle[k];
    if (vac <= 0.0) continue;
    const double thrust = propulsion::thrust_magnitude(vac, fc.pressure, m.spec.exit_area);
    const Eigen::Vector3d dir =
        m.gimballed ? propulsion::gimballed_axis(m.spec.axis, gimbal_pitch, gimbal_yaw) : m.spec.axis;
    const Eigen::Vector3d f = thrust * dir;
    force_b += f;
    torque_b += propulsion::moment_about(m.spec.nozzle_position, ms.cm, f);
    if (model.torque_feedforward)  // the motor's moment with its nozzle at zero gimbal
      disturbance_b += propulsion::moment_about(m.spec.nozzle_position, ms.cm, thrust * m.spec.axis);
    const double flow = propulsion::mass_flow(vac, m.spec.isp_vacuum);
    vacuum_total += vac;
    flow_total += flow;
    if (m.gimballed) effectiveness += thrust * (ms.cm.x() - m.spec.nozzle_position.x());
    if (model.jet_damping) {
      // Jet damping: the exhaust carries away the angular momentum of the nozzle's motion.
      const Eigen::Vector3d arm = m.spec.nozzle_position - ms.cm;
      torque_b -= flow * arm.cross(w.cross(arm));
      if (model.torque_feedforward) disturbance_b -= flow * arm.cross(w.cross(arm));
    }
  }

  // Aerodynamics of every attached body (drag, normal force, moment about the CM).
  Eigen::Vector3d aero_b = Eigen::Vector3d::Zero();
  const aero::Incidence incidence = aero::incidence(fc.v_air_b, fc.airspeed);  // the same for every body
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const int b = model.elements[e].aero_body;
    if (b < 0 || !mode.attached[e]) continue;
    const AeroBody& body = model.aero_bodies[static_cast<std::size_t>(b)];
    const bool powered = body.powering_motor >= 0 && mode.burning[static_cast<std::size_t>(body.powering_motor)];
    const dynamics::Wrench a = aero_body_wrench(body, model.cp, fc, incidence, ms.cm, powered, model.drag_scale);
    aero_b += a.force_i;  // body axes here
    torque_b += a.torque_b;
    if (model.torque_feedforward) disturbance_b += a.torque_b;
  }
  force_b += aero_b;

  // TVC: PD law on the attitude error, gimbal command, rate-limited actuator.
  Eigen::Vector2d command = Eigen::Vector2d::Zero();
  if (mode.control_active && (mode.guided || mode.turning || model.guidance.mode != control::AttitudeProgramme::Mode::none)) {
    const Eigen::Matrix3d c_bv = fc.c_bi * env_->c_vi.transpose();
    const Eigen::Vector3d v_air_v = env_->c_vi * fc.v_air_i;
    // Closed loop: the thrust direction of the guidance's last cycle (held linear-tangent law).
    Eigen::Matrix3d c_cv = mode.guided ? control::dcm_along(env_->c_vi * guided_direction(mode, t))
                                       : control::commanded_dcm(model.guidance, t, v_air_v, fc.airspeed);
    // Load relief: the command kept within q_alpha / q of the relative wind.
    if (fc.dynamic_pressure * std::numbers::pi > model.command_q_alpha_limit && fc.airspeed > model.guidance.turn_min_airspeed) {
      const Eigen::Vector3d wanted_x = c_cv.row(0).transpose();
      const Eigen::Vector3d limited =
          control::limit_angle_to(wanted_x, v_air_v / fc.airspeed, model.command_q_alpha_limit / fc.dynamic_pressure);
      if (limited != wanted_x) c_cv = control::dcm_along(limited);
    }
    // A malfunction turn commands past any relief (the failure is in the command itself).
    if (mode.turning) c_cv = turn_attitude(mode, t).transpose() * env_->c_vi.transpose();
    const Eigen::Vector3d e = control::attitude_error(c_bv, c_cv);
    Eigen::Vector3d wanted = ms.inertia * control::wanted_angular_acceleration(model.gains, e, w);
    if (model.torque_feedforward) wanted.tail<2>() -= disturbance_b.tail<2>();
    command = control::gimbal_command(wanted, effectiveness, model.max_gimbal);
    if (model.max_roll_torque > 0.0) torque_b.x() += std::clamp(wanted.x(), -model.max_roll_torque, model.max_roll_torque);
  }
  // Without thrust on a gimballed motor the actuator holds (no control authority, and no stiff
  // actuator mode to integrate through a coast).
  bool actuate = mode.control_active && model.max_gimbal_rate > 0.0 && effectiveness > 0.0;
  if (mode.hardover) {
    // TVC hard-over (malfunction turn): the nozzle runs to its limit at its rate limit.
    command = model.max_gimbal * Eigen::Vector2d(std::cos(mode.hardover_azimuth), std::sin(mode.hardover_azimuth));
    actuate = model.max_gimbal_rate > 0.0;
  }
  dxdt[kGimbal] = actuate ? control::gimbal_rate(gimbal_pitch, command[0], model.actuator_time_constant,
                                                model.max_gimbal_rate)
                          : 0.0;
  dxdt[kGimbal + 1] = actuate ? control::gimbal_rate(gimbal_yaw, command[1], model.actuator_time_constant,
                                                    model.max_gimbal_rate)
                              : 0.0;

  // Equations of motion: the state carries the instantaneous CM (thesis Eq. 2-28 about C),
  // rotation with the time-varying tensor (thesis Eq. 2-33 with dI/dt).
  dynamics::Wrench total;
  total.force_i = fc.c_bi.transpose() * force_b +
                  ms.mass * (fc.c_gi.transpose() * gravity::acceleration(env_->gravity, fc.r_g));
  total.torque_b = torque_b;
  dynamics::MassProperties mp;
  mp.mass = ms.mass;
  mp.inertia = ms.inertia;
  mp.inertia_rate = ms.inertia_rate;
  dynamics::State rigid_dot;
  dynamics::rigid_body_derivative(rigid_part(x), total, mp, rigid_dot);
  dxdt.head<kRigid>() = rigid_dot;
  for (int k = 0; k < kMaxTanks; ++k) dxdt[kPropellant + k] = tanks[static_cast<std::size_t>(k)].rate;

  if (diag) {
    diag->fc = fc;
    diag->mass = ms;
    diag->thrust_b = force_b - aero_b;
    diag->aero_force_b = aero_b;
    diag->torque_b = torque_b;
    diag->vacuum_thrust = vacuum_total;
    diag->mass_flow = flow_total;
    diag->gimbal_command = command;
  }
}

}  // namespace fp::vehicle
