#pragma once
/// Unified Powered Flight Guidance (Jaggers 1977, "An explicit solution to the exoatmospheric
/// powered flight guidance and trajectory optimization problem for rocket propelled vehicles";
/// the Space Shuttle's PEG 4 cycle as described openly in Noiredd/PEGAS docs): a
/// predictor-corrector on the velocity to be gained v_go. Each cycle
///  (1) updates v_go by the velocity gained from thrust since the last cycle (the navigated
///      velocity change less gravity's, trapezoidal; the plain velocity change would count
///      gravity as gained and tilt the last cycles' steering by g dt / |v_go|),
///  (2) finds the time to go t_go from the stages' rocket equations (the last stage's burn solved),
///  (3) forms the thrust integrals L, J, S, Q, P, H of the remaining burns,
///  (4) solves the linear-tangent steering i_F(t) = unit(lambda + lambda_dot (t - t_lambda)),
///      lambda along v_go, lambda_dot from the position to be gained r_go,
///  (5) predicts gravity's share (v_grav, r_grav) by a conic extrapolation of a state biased
///      by the thrust's (Jaggers' 0.1 / 1/30 / 1.2 rules),
///  (6) projects the predicted cutoff position into the target plane, puts the desired radius,
///      speed and flight-path angle there, and corrects v_go = v_d - v - v_grav + v_bias.
/// Repeated cycles converge t_go (2-3 at activation). Plain values, fixed-size arrays: a cycle
/// allocates nothing.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace fp::guidance {

constexpr int kMaxStages = 6;

/// One remaining burn (or coast) of the vehicle, as the guidance models it.
struct Stage {
  enum class Mode { constant_thrust, constant_acceleration, coast };
  Mode mode = Mode::constant_thrust;
  double thrust = 0;             ///< N, vacuum (constant_thrust)
  double exhaust_velocity = 0;   ///< m/s, Isp g0 (constant_thrust)
  double mass = 0;               ///< kg at the stage's start (the current stage: the vehicle's now)
  double acceleration = 0;       ///< m/s^2 (constant_acceleration)
  double burn_time = 0;          ///< s: this stage's (remaining) duration; the last stage's maximum
};

struct Stages {
  std::array<Stage, kMaxStages> stage{};
  int count = 0;
  void add(const Stage& s) { stage[static_cast<std::size_t>(count++)] = s; }
};

/// Cutoff conditions: radius, inertial speed and flight-path angle (above the local horizontal),
/// in the plane whose unit normal is along the target orbit's angular momentum r x v.
struct Target {
  double radius = 0;             ///< m
  double speed = 0;              ///< m/s
  double flight_path_angle = 0;  ///< rad
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// s: with less time to go the steering is held (lambda, lambda_dot of the last full cycle)
  /// and only t_go is updated from the velocity still to be gained: the terminal phase, where
  /// the turning rate that the position constraint asks for grows like 1 / t_go (the Saturn
  /// IGM's "chi freeze", the Shuttle PEG's last cycles). 0: never; 4 s by default.
  double freeze_tgo = 4.0;
};

/// What a cycle carries to the next (Jaggers' "previous" quantities).
struct Memory {
  bool started = false;
  double t = 0;                                        ///< s, time of the last cycle
  double tgo = 0;                                      ///< s
  Eigen::Vector3d r = Eigen::Vector3d::Zero();         ///< m, position at the last cycle
  Eigen::Vector3d v = Eigen::Vector3d::Zero();         ///< m/s, velocity at the last cycle
  Eigen::Vector3d vgo = Eigen::Vector3d::Zero();       ///< m/s, velocity to be gained
  Eigen::Vector3d rd = Eigen::Vector3d::Zero();        ///< m, desired cutoff position
  Eigen::Vector3d rgrav = Eigen::Vector3d::Zero();     ///< m, gravity's share of the position
  Eigen::Vector3d rbias = Eigen::Vector3d::Zero();     ///< m
  bool frozen = false;                                 ///< in the terminal phase (Target::freeze_tgo)
  Eigen::Vector3d lambda = Eigen::Vector3d::UnitX();   ///< the steering law of the last full cycle,
  Eigen::Vector3d lambda_dot = Eigen::Vector3d::Zero();  ///< held in the terminal phase
  double t_lambda = 0;
};

/// The steering of one cycle: i_F(t) = unit(lambda + lambda_dot (t - t_lambda)).
struct Steering {
  Eigen::Vector3d lambda = Eigen::Vector3d::UnitX();
  Eigen::Vector3d lambda_dot = Eigen::Vector3d::Zero();  ///< 1/s
  double t_lambda = 0;      ///< s
  double tgo = 0;           ///< s, time to go to cutoff from the cycle's time
  double t = 0;             ///< s, the cycle's time
  Eigen::Vector3d vgo = Eigen::Vector3d::Zero();
  int stages_used = 0;      ///< the burns needed (fewer than given if an earlier one suffices)
  bool over_capacity = false;  ///< the last stage would need more than its burn time
  bool valid = false;       ///< finite and physical (positive t_go and thrust integrals)
  /// Unit thrust direction at time t.
  Eigen::Vector3d direction(double time) const { return (lambda + lambda_dot * (time - t_lambda)).normalized(); }
};

/// The first guess of a new guidance: the desired position `ahead` (rad) down the target plane
/// from r, v_go to the target velocity there. cycle() calls it on a fresh Memory with the angle
/// the burn's t_go implies (Jaggers' and PEGAS's fixed 20 deg is right only for orbit-sized burns).
void initialise(Memory& m, const Target& target, double t, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                double ahead);

/// One guidance cycle at time t with the vehicle at (r, v) (inertial, m, m/s) about a point mass
/// mu. Updates m.
Steering cycle(const Stages& stages, const Target& target, double t, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
               double mu, Memory& m);

/// Cycles at the same instant until t_go changes by less than the fraction `tolerance` of
/// itself (PEGAS and the Shuttle: 0.01); returns the last
/// steering and, in iterations, how many cycles it took (max_iterations + 1 if it did not
/// converge).
Steering converge(const Stages& stages, const Target& target, double t, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                  double mu, Memory& m, double tolerance, int max_iterations, int& iterations);

}  // namespace fp::guidance
