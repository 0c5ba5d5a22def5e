// Attitude command and TVC law: the small-angle error against known rotations, the gravity-turn
// command along the air velocity, and the gimbal command producing the wanted torque through
// the thrust-moment kernel of thesis Eq. 2-44 (an independent path: motor.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "control/attitude_command.hpp"
#include "control/tvc.hpp"
#include "propulsion/motor.hpp"

using namespace fp;

TEST_CASE("attitude error of a small rotation is its rotation vector in B") {
  const frames::EulerAngles cmd{0.3, 1.2, 0.0};
  const Eigen::Matrix3d c_cv = frames::dcm_from_euler(cmd);
  const Eigen::Vector3d theta(1e-4, -2e-4, 3e-4);
  // Body = command rotated by theta about body axes: C_BC = I - [theta x] (first order).
  const Eigen::Matrix3d c_bc = Eigen::AngleAxisd(theta.norm(), theta.normalized()).toRotationMatrix().transpose();
  const Eigen::Vector3d e = control::attitude_error(c_bc * c_cv, c_cv);
  CHECK((e - theta).norm() < 1e-10);
}

TEST_CASE("programme interpolation and the gravity turn command") {
  control::AttitudeProgramme p;
  p.mode = control::AttitudeProgramme::Mode::gravity_turn;
  p.time = {0.0, 10.0, 20.0};
  p.pitch = {std::numbers::pi / 2, std::numbers::pi / 2, 1.4};
  p.yaw = {1.6, 1.6, 1.6};
  p.turn_start = 20.0;
  CHECK(p.programmed(15.0).pitch == Approx(0.5 * (std::numbers::pi / 2 + 1.4)));
  CHECK(p.programmed(-5.0).pitch == Approx(std::numbers::pi / 2));
  // After turn_start: body X along the air velocity (here 30 deg above the horizon, due east).
  const Eigen::Vector3d v(0.0, 100.0 * std::cos(0.5236), -100.0 * std::sin(0.5236));
  const Eigen::Matrix3d c = control::commanded_dcm(p, 30.0, v, 100.0);
  CHECK((c.transpose() * Eigen::Vector3d::UnitX() - v / 100.0).norm() < 1e-12);
  // Before it: the programme.
  CHECK((control::commanded_dcm(p, 5.0, v, 100.0) - frames::dcm_from_euler({1.6, std::numbers::pi / 2, 0})).norm() < 1e-12);
}

TEST_CASE("the gimbal command produces the wanted torque through Eq. 2-44") {
  const double thrust = 1e6, arm = 12.0, max = 8.0 * std::numbers::pi / 180;
  const Eigen::Vector3d cm(-10.0, 0.0, 0.0), nozzle(-22.0, 0.0, 0.0);
  const Eigen::Vector3d wanted(0.0, 3e5, -2e5);
  const Eigen::Vector2d d = control::gimbal_command(wanted, arm * thrust, max);
  const Eigen::Vector3d f = thrust * propulsion::gimballed_axis(Eigen::Vector3d::UnitX(), d[0], d[1]);
  const Eigen::Vector3d m = propulsion::moment_about(nozzle, cm, f);
  CHECK(m.y() == Approx(wanted.y()).epsilon(1e-3));  // cos(delta) cross-coupling is second order
  CHECK(m.z() == Approx(wanted.z()).epsilon(2e-3));
  // Saturation at the gimbal limit.
  const Eigen::Vector2d s = control::gimbal_command({0.0, 1e9, 0.0}, arm * thrust, max);
  CHECK(s[0] == Approx(-max));
  CHECK(control::gimbal_command(wanted, 0.0, max).isZero());
  CHECK(control::gimbal_rate(0.0, 1.0, 0.05, 0.2) == Approx(0.2));
  CHECK(control::gimbal_rate(0.0, 0.001, 0.05, 0.2) == Approx(0.02));
}

TEST_CASE("the PD law closes a single-axis loop with the designed frequency and damping") {
  // Double integrator theta'' = a_wanted(theta, w): the response to an initial error is that of
  // a second-order system; check the overshoot exp(-pi zeta / sqrt(1 - zeta^2)).
  control::TvcGains g{2.0, 0.5};
  double th = 0.01, w = 0.0, peak = 0.0;
  const double h = 1e-4;
  for (int i = 0; i < 100000; ++i) {
    const double a = control::wanted_angular_acceleration(g, {th, 0, 0}, {w, 0, 0}).x();
    w += h * a;
    th += h * w;
    peak = std::min(peak, th);
  }
  const double overshoot = std::exp(-std::numbers::pi * 0.5 / std::sqrt(1 - 0.25));
  CHECK(-peak / 0.01 == Approx(overshoot).epsilon(1e-2));
}

TEST_CASE("the gravity turn in the launch plane: zero alpha in pitch, the crosswind as sideslip") {
  control::AttitudeProgramme p;
  p.mode = control::AttitudeProgramme::Mode::gravity_turn;
  p.time = {0.0, 100.0};
  const double az = 85.0 * std::numbers::pi / 180;
  p.pitch = {std::numbers::pi / 2, std::numbers::pi / 2};
  p.yaw = {az, az};
  p.turn_start = 10.0;
  p.turn_in_plane = true;
  // Air velocity: 300 m/s along the azimuth at 40 deg above the horizon, plus 30 m/s across it.
  const Eigen::Vector3d along(std::cos(az), std::sin(az), 0.0), across(-std::sin(az), std::cos(az), 0.0);
  const double g = 40.0 * std::numbers::pi / 180;
  const Eigen::Vector3d v = 300.0 * (std::cos(g) * along - std::sin(g) * Eigen::Vector3d::UnitZ()) + 30.0 * across;
  const Eigen::Vector3d x = control::commanded_dcm(p, 50.0, v, v.norm()).transpose() * Eigen::Vector3d::UnitX();
  // Body X in the vertical plane of the azimuth, along the air velocity's part in that plane:
  // its pitch is the in-plane flight-path angle (40 deg), the sideslip atan(30 / 300).
  CHECK(std::abs(x.dot(across)) < 1e-12);
  CHECK(std::atan2(-x.z(), x.dot(along)) == Approx(g).epsilon(1e-12));
  CHECK(std::acos(x.dot(v.normalized())) == Approx(std::atan2(30.0, 300.0)).epsilon(1e-9));
  // Free (the default): along the air velocity itself.
  p.turn_in_plane = false;
  CHECK((control::commanded_dcm(p, 50.0, v, v.norm()).transpose() * Eigen::Vector3d::UnitX() - v.normalized()).norm() < 1e-12);
}

TEST_CASE("turn relief blends the reference attitude with the air-relative velocity") {
  control::AttitudeProgramme p;
  p.mode = control::AttitudeProgramme::Mode::gravity_turn;
  p.time = {0.0, 100.0};
  p.pitch = {0.8, 0.8};  // the reference: 0.8 rad above the horizon, due north
  p.yaw = {0.0, 0.0};
  p.turn_start = 10.0;
  p.turn_relief = 0.5;
  // The air velocity 0.6 rad above the horizon, due north: the command halfway between
  // (equal unit vectors' normalised mean bisects the angle): 0.7 rad.
  const Eigen::Vector3d v(std::cos(0.6), 0.0, -std::sin(0.6));
  const Eigen::Vector3d x = control::commanded_dcm(p, 50.0, 250.0 * v, 250.0).transpose() * Eigen::Vector3d::UnitX();
  CHECK(std::atan2(-x.z(), x.x()) == Approx(0.7).epsilon(1e-12));
  p.turn_relief = 0.0;  // the reference alone
  const Eigen::Vector3d y = control::commanded_dcm(p, 50.0, 250.0 * v, 250.0).transpose() * Eigen::Vector3d::UnitX();
  CHECK(std::atan2(-y.z(), y.x()) == Approx(0.8).epsilon(1e-12));
}

TEST_CASE("the load-relief limit turns a command onto the cone about the relative wind") {
  const Eigen::Vector3d u = Eigen::Vector3d(1, 2, -3).normalized();
  const Eigen::Vector3d d = Eigen::Vector3d(2, -1, 0.5).normalized();
  const double cone = 5 * std::numbers::pi / 180;
  const Eigen::Vector3d l = control::limit_angle_to(d, u, cone);
  CHECK(l.norm() == Approx(1.0));
  CHECK(std::acos(l.dot(u)) == Approx(cone));
  // In the plane of d and u, on d's side of u.
  CHECK(std::abs(l.dot(d.cross(u).normalized())) < 1e-12);
  CHECK((l - u).dot(d - d.dot(u) * u) > 0);
  // Inside the cone: unchanged.
  const Eigen::Vector3d inside = control::limit_angle_to(d, u, std::acos(d.dot(u)) + 1e-9);
  CHECK((inside - d).norm() == 0.0);
  // Opposite directions still end on the cone.
  CHECK(std::acos(control::limit_angle_to(-u, u, cone).dot(u)) == Approx(cone));
}

TEST_CASE("a command along a direction is thesis Eq. 2-7 at that direction's yaw and pitch, bank 0") {
  // The second formulation: the angles of the direction, then the Euler-angle DCM.
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -0.5, -0.8), Eigen::Vector3d(-0.2, 0.1, 0.9),
                                  Eigen::Vector3d(-1, -1e-9, 0), Eigen::Vector3d(1e-7, 2e-7, -1)}) {
    const Eigen::Vector3d u = d.normalized();
    frames::EulerAngles e;
    e.yaw = std::atan2(u.y(), u.x());
    e.pitch = std::atan2(-u.z(), std::hypot(u.x(), u.y()));  // asin(-z) loses ~1e-8 near vertical
    const Eigen::Matrix3d c = control::dcm_along(d);
    INFO(d.transpose());
    CHECK((c - frames::dcm_from_euler(e)).cwiseAbs().maxCoeff() < 2e-15);  // a few ulps of the angle path
    CHECK((c.row(0).transpose() - u).norm() < 1e-15);  // body X along d
    CHECK((c * c.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
  }
  // Straight up or down: yaw 0.
  CHECK((control::dcm_along(Eigen::Vector3d(0, 0, -2)) - frames::dcm_from_euler({0.0, std::numbers::pi / 2, 0.0})).norm() < 1e-15);
}
