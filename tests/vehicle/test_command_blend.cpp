// The guidance's command blended in at each update (vehicle_mode.hpp): continuous with its rate
// through the update and at the blend's end (C1), its turn rate within the slew rate, and an
// update while a blend is under way starting from the command flown, not from the last law.
#include <catch2/catch.hpp>

#include <cmath>

#include "vehicle/vehicle_mode.hpp"

using namespace fp;
using fp::vehicle::VehicleMode;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

guidance::Steering law(const Eigen::Vector3d& lambda, const Eigen::Vector3d& lambda_dot, double t_lambda) {
  guidance::Steering s;
  s.lambda = lambda.normalized();
  s.lambda_dot = lambda_dot;
  s.t_lambda = t_lambda;
  s.valid = true;
  return s;
}

Eigen::Vector3d at(const VehicleMode& m, double t) { return vehicle::guided_direction(m, t); }

/// One-sided rates (1/s) of the command just before and just after t.
double rate_jump(const VehicleMode& before, const VehicleMode& after, double t) {
  constexpr double h = 1e-5;
  const Eigen::Vector3d left = (at(before, t) - at(before, t - h)) / h;
  const Eigen::Vector3d right = (at(after, t + h) - at(after, t)) / h;
  return (right - left).norm();
}

double rate(const VehicleMode& m, double t) {
  constexpr double h = 1e-5;
  return ((at(m, t + h) - at(m, t - h)) / (2 * h)).norm();
}

}  // namespace

TEST_CASE("an update blends the new law in with the command and its rate continuous") {
  const double cycle = 2.0, slew = 2.0 * kDeg;
  VehicleMode m;
  m.steering = law({1, 0, 0}, {0, 0.01, 0}, 0.0);  // the law flown whole (no blend under way)
  const VehicleMode old = m;
  // A new law 0.5 deg off, turning the other way: the blend lasts the cycle.
  const guidance::Steering b = law({1, 0.5 * kDeg + 0.1, 0.002}, {0, -0.004, 0.003}, 10.0);
  vehicle::start_blend(m, vehicle::flown_steering(m, 10.0), b, 10.0, cycle, slew);
  CHECK(m.blend_time == cycle);
  CHECK((at(m, 10.0) - at(old, 10.0)).norm() < 1e-15);
  CHECK(rate_jump(old, m, 10.0) < 1e-6);  // the law's rates differ by ~0.015 /s
  // At the blend's end the new law, and its rate, from there on.
  VehicleMode flown_b = m;
  flown_b.blend_time = 0;
  CHECK((at(m, 12.0) - b.direction(12.0)).norm() < 1e-15);
  CHECK(rate_jump(m, flown_b, 12.0) < 1e-6);
  CHECK((at(m, 13.0) - b.direction(13.0)).norm() == 0.0);
}

TEST_CASE("a large change turns at the slew rate at most, over more than a cycle") {
  const double cycle = 2.0, slew = 2.0 * kDeg;
  VehicleMode m;
  m.steering = law({1, 0, 0}, {0, 0, 0}, 0.0);
  const Eigen::Vector3d target(std::cos(30 * kDeg), std::sin(30 * kDeg), 0.0);
  vehicle::start_blend(m, vehicle::flown_steering(m, 5.0), law(target, {0, 0, 0}, 5.0), 5.0, cycle, slew);
  // Fixed laws: the turn alone, 1.5 angle / blend_time at its peak (the smoothstep's middle).
  CHECK(m.blend_time == Approx(1.5 * 30 * kDeg / slew).epsilon(1e-12));
  double peak = 0;
  for (double t = 5.0; t <= 5.0 + m.blend_time; t += 0.01) peak = std::max(peak, rate(m, t));
  CHECK(peak <= slew * (1 + 1e-6));
  CHECK(peak >= slew * 0.999);
  CHECK((at(m, 5.0 + m.blend_time) - target).norm() < 1e-14);
}

TEST_CASE("an update during a blend starts from the command flown, its value and its rate") {
  const double cycle = 2.0, slew = 2.0 * kDeg;
  VehicleMode m;
  m.steering = law({1, 0, 0}, {0, 0.002, 0}, 0.0);
  // 20 deg: a blend of 15 s, a seventh of it flown when the next cycle comes.
  const Eigen::Vector3d far(std::cos(20 * kDeg), 0.0, std::sin(20 * kDeg));
  vehicle::start_blend(m, vehicle::flown_steering(m, 0.0), law(far, {0, 0.002, 0}, 0.0), 0.0, cycle, slew);
  REQUIRE(m.blend_time > 7 * cycle);
  const VehicleMode mid = m;
  const double t = cycle;
  const Eigen::Vector3d near(std::cos(18 * kDeg), 0.01, std::sin(18 * kDeg));
  vehicle::start_blend(m, vehicle::flown_steering(m, t), law(near, {0, 0.002, 0.001}, t), t, cycle, slew);
  // Starting from the last law instead (the law blended to) would step the command by the
  // ~19 deg still to turn, and its rate by the turn's.
  CHECK((at(m, t) - at(mid, t)).norm() < 1e-12);
  CHECK(rate_jump(mid, m, t) < 1e-6);
  CHECK(rate(mid, t) > 0.3 * slew);  // the blend was turning: the rate checked is not nil
}
