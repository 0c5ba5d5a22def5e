#pragma once
// A point-mass closed loop for the guidance tests: the truth (central gravity, the stages'
// actual thrust and exhaust velocity, RK4 with a fixed step) flown with the steering of UPFG
// cycles at a fixed major cycle, the command held in between, cutoff at the t_go of the last
// cycle. Independent of the 6-DOF engine.
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "guidance/upfg.hpp"

namespace upfg_test {

using Eigen::Vector3d;
using fp::guidance::Stage;

struct TruthStage {
  Stage::Mode mode = Stage::Mode::constant_thrust;
  double thrust = 0, exhaust_velocity = 0, acceleration = 0;
  double duration = 0;        ///< s (the last stage: its maximum)
  double mass_drop = 0;       ///< kg jettisoned at the stage's start (a spent stage)
};

struct Flight {
  double mu = 3.986004418e14;
  double cycle = 1.0;         ///< s
  double step = 0.05;         ///< s, RK4
  std::vector<TruthStage> truth;
  std::vector<Stage> model;   ///< what the guidance believes (masses at each stage's start)
  fp::guidance::Target target;
};

struct Result {
  Vector3d r, v;
  double t_cutoff = 0, mass = 0;
  int first_iterations = 0;
  bool ok = false;
  std::vector<double> tgo_history;            ///< t + t_go at each cycle (the predicted cutoff)
  std::vector<std::pair<double, Vector3d>> steering;  ///< (t, i_F) at every step
};

inline Result fly(const Flight& f, Vector3d r, Vector3d v, double mass) {
  Result out;
  fp::guidance::Memory memory;
  fp::guidance::Steering steer;
  double t = 0, t_cutoff = 1e300, next_cycle = 0;
  std::size_t stage = 0;
  double stage_start = 0;
  bool holding = false;
  auto accel = [&](const Vector3d& x, double m, const Vector3d& dir) {
    const TruthStage& s = f.truth[stage];
    Vector3d a = -f.mu * x / std::pow(x.norm(), 3);
    if (s.mode == Stage::Mode::constant_thrust) a += s.thrust / m * dir;
    if (s.mode == Stage::Mode::constant_acceleration) a += s.acceleration * dir;
    return a;
  };
  auto flow = [&]() {
    const TruthStage& s = f.truth[stage];
    return s.mode == Stage::Mode::constant_thrust ? s.thrust / s.exhaust_velocity : 0.0;
  };
  while (t < t_cutoff) {
    if (stage + 1 < f.truth.size() && t >= stage_start + f.truth[stage].duration - 1e-9) {
      stage_start += f.truth[stage].duration;
      ++stage;
      mass -= f.truth[stage].mass_drop;
    }
    if (!holding && t >= next_cycle - 1e-9) {
      fp::guidance::Stages st;
      for (std::size_t k = stage; k < f.model.size(); ++k) {
        Stage s = f.model[k];
        if (k == stage) {
          s.burn_time -= t - stage_start;
          // The current stage from the sensed acceleration (truth thrust over truth mass).
          if (s.mode == Stage::Mode::constant_thrust) s.thrust = f.truth[stage].thrust, s.mass = mass;
        }
        st.add(s);
      }
      if (!memory.started) {
        steer = fp::guidance::converge(st, f.target, t, r, v, f.mu, memory, 0.01, 20, out.first_iterations);
        if (out.first_iterations > 20) return out;
      } else {
        steer = fp::guidance::cycle(st, f.target, t, r, v, f.mu, memory);
      }
      if (!steer.valid) return out;
      out.tgo_history.push_back(t + steer.tgo);
      if (steer.tgo < f.cycle && steer.stages_used == 1) {  // the next cycle would come after cutoff
        t_cutoff = t + steer.tgo;
        holding = true;
      }
      next_cycle += f.cycle;
    }
    double h = std::min({f.step, t_cutoff - t, next_cycle - t});
    if (stage + 1 < f.truth.size()) h = std::min(h, stage_start + f.truth[stage].duration - t);
    if (h <= 1e-12) h = 1e-12;
    const double mdot = flow();
    auto dir = [&](double tt) { return steer.direction(tt); };
    out.steering.emplace_back(t, dir(t));
    const Vector3d k1r = v, k1v = accel(r, mass, dir(t));
    const Vector3d k2r = v + 0.5 * h * k1v, k2v = accel(r + 0.5 * h * k1r, mass - 0.5 * h * mdot, dir(t + 0.5 * h));
    const Vector3d k3r = v + 0.5 * h * k2v, k3v = accel(r + 0.5 * h * k2r, mass - 0.5 * h * mdot, dir(t + 0.5 * h));
    const Vector3d k4r = v + h * k3v, k4v = accel(r + h * k3r, mass - h * mdot, dir(t + h));
    r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    mass -= h * mdot;
    t += h;
    if (t > 5000) return out;
  }
  out.r = r;
  out.v = v;
  out.t_cutoff = t;
  out.mass = mass;
  out.ok = true;
  return out;
}

/// Cutoff errors against the target: radius (m), speed (m/s), flight-path angle (rad), plane (rad).
struct Errors {
  double radius, speed, flight_path_angle, plane;
};
inline Errors errors(const Result& x, const fp::guidance::Target& t) {
  const double fpa = std::asin(x.r.normalized().dot(x.v.normalized()));
  const double plane = std::acos(std::clamp(x.r.cross(x.v).normalized().dot(t.normal), -1.0, 1.0));
  return {x.r.norm() - t.radius, x.v.norm() - t.speed, fpa - t.flight_path_angle, plane};
}

}  // namespace upfg_test
