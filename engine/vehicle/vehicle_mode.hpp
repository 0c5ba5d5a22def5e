#pragma once
/// The discrete state of one flight: which motors burn and since when, their throttle, which
/// elements are still attached, whether the controller acts. Changed only by event actions
/// (ignition, cutoff, jettison, failure onset) between integration segments, read by the
/// equations of motion; each run owns its own.
#include <array>

#include "vehicle/vehicle_model.hpp"

namespace fp::vehicle {


struct VehicleMode {
  mass::Assembly stack;  ///< the model's, with the attached flags of this flight
  std::array<bool, kMaxTanks> burning{};
  std::array<double, kMaxTanks> ignited_at{};   ///< s
  std::array<double, kMaxTanks> throttle{};     ///< thrust (and mass flow) factor, 1 nominal
  std::array<bool, kMaxElements> attached{};
  bool control_active = true;  ///< false: gimbals hold (thesis: no control at all)
  bool hardover = false;       ///< the actuator runs to its limit at hardover_azimuth
  double hardover_azimuth = 0.0;
  bool broken_up = false;
  bool guided = false;                 ///< the closed-loop guidance steers (after its first cycle)
  bool guidance_frozen = false;        ///< loss of guidance: no more cycles, the direction held
  Eigen::Vector3d navigation_position_bias = Eigen::Vector3d::Zero();  ///< m, navigated - true
  Eigen::Vector3d navigation_velocity_bias = Eigen::Vector3d::Zero();  ///< m/s
  guidance::Memory guidance_memory;    ///< what its cycles carry from one to the next
  guidance::Steering steering;         ///< the command of the last cycle, held until the next
  guidance::Steering previous_steering;  ///< the command flown at the last update: the blend's start
  double blend_start = 0;   ///< s: time of the last update
  double blend_time = 0;    ///< s the blend to the new law lasts (0: the new law at once)
  /// A malfunction turn: the attitude at onset (`turn_from`, C_IB) turned about `turn_axis`
  /// (inertial unit vector) at `turn_rate` (rad/s) since `turn_start` (s).
  bool turning = false;
  Eigen::Matrix3d turn_from = Eigen::Matrix3d::Identity();
  Eigen::Vector3d turn_axis = Eigen::Vector3d::UnitZ();
  double turn_rate = 0, turn_start = 0;
};

/// The malfunction turn's commanded attitude at t, C_IC (commanded body axes to inertial): the
/// whole frame turns, so the roll command does not change (a direction alone would leave the
/// bank to an Euler convention that spins it near the vertical).
Eigen::Matrix3d turn_attitude(const VehicleMode& mode, double t);

/// The guidance's thrust direction at t (inertial): the last cycle's law, reached from the
/// command flown at the update (previous_steering) by a turn through the angle between them
/// weighted by the smoothstep 3u^2 - 2u^3 of u = (t - blend_start) / blend_time. The command is
/// continuous with its rate at both ends of the blend (C1): an update neither steps the attitude
/// command (a step kicks the attitude loop and the actuator) nor steps its rate (a kink kicks
/// the actuator's 0.1 s lag, whose transient the integrator must then resolve at every cycle).
/// blend_time is the guidance cycle, or longer for a large change (the first command, a
/// guidance that changes its mind) so that the turn's peak rate, 1.5 angle / blend_time, stays
/// within the slew rate the structure and the flight termination system accept.
Eigen::Vector3d guided_direction(const VehicleMode& mode, double t);

/// The command flown at t as a law of its own: its direction and rate there (a blend under way
/// included), the start of the next blend.
guidance::Steering flown_steering(const VehicleMode& mode, double t);

/// A guidance update at t: the command blends from `from` (flown_steering, or the attitude held
/// at the first) to `to` over `cycle`, or longer where the turn's peak rate would pass
/// `slew_rate` (rad/s); slew_rate 0: `to` at once.
void start_blend(VehicleMode& mode, const guidance::Steering& from, const guidance::Steering& to, double t,
                 double cycle, double slew_rate);

/// The mode at liftoff: everything attached, motors ignited at t = 0 burning.
VehicleMode initial_mode(const VehicleModel& model);

}  // namespace fp::vehicle
