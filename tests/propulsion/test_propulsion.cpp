// Propulsion kernels against hand results: the thrust curve and its exact impulse, the ambient
// pressure correction, mass flow from Isp, and the moment of an offset or gimballed nozzle
// (thesis Eq. 2-44) computed by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "propulsion/motor.hpp"

using namespace fp::propulsion;

TEST_CASE("thrust curve interpolation and exact impulse") {
  const ThrustCurve c({0.0, 10.0, 30.0}, {1000.0, 2000.0, 0.0});
  CHECK(c(-1.0) == 0.0);
  CHECK(c(5.0) == Approx(1500.0));
  CHECK(c(20.0) == Approx(1000.0));
  CHECK(c(31.0) == 0.0);
  // Trapezoids by hand: 0..10: 15000 N s; 10..30: 20000 N s.
  CHECK(c.total_impulse() == Approx(35000.0));
  CHECK(c.impulse(20.0) == Approx(15000.0 + 15000.0));
  CHECK(ThrustCurve::constant(889644.0, 269.0).total_impulse() == Approx(889644.0 * 269.0));
  CHECK_THROWS_AS(ThrustCurve({0.0, 0.0}, {1.0, 1.0}), std::invalid_argument);
  CHECK_THROWS_AS(ThrustCurve({0.0, 1.0}, {1.0, -1.0}), std::invalid_argument);
}

TEST_CASE("ambient pressure and mass flow") {
  CHECK(thrust_magnitude(1.05e6, 101325.0, 1.2) == Approx(1.05e6 - 121590.0));
  CHECK(thrust_magnitude(10.0, 101325.0, 1.0) == 0.0);
  CHECK(mass_flow(302.0 * kG0 * 100.0, 302.0) == Approx(100.0));
}

TEST_CASE("moment of an offset and of a gimballed nozzle (thesis Eq. 2-44) by hand") {
  const Eigen::Vector3d cm(-10.0, 0.0, 0.0);
  // A strap-on nozzle 1.7 m off the axis at +Y, 8 m aft of the CM, thrusting along +X with
  // 400 kN: moment = r x F = (-8, 1.7, 0) x (4e5, 0, 0) = (0, 0, -1.7 * 4e5).
  const Eigen::Vector3d m = moment_about({-18.0, 1.7, 0.0}, cm, {4e5, 0, 0});
  CHECK((m - Eigen::Vector3d(0, 0, -6.8e5)).norm() < 1e-6);
  // A core nozzle 12 m aft of the CM gimballed 2 deg in pitch: F = T (cos d, 0, -sin d),
  // moment about Y = -(-12) * (-T sin d) ... = -12 T sin d.
  const double d = 2.0 * std::numbers::pi / 180.0, t = 1e6;
  const Eigen::Vector3d f = t * gimballed_axis(Eigen::Vector3d::UnitX(), d, 0.0);
  CHECK(f.x() == Approx(t * std::cos(d)));
  CHECK(f.z() == Approx(-t * std::sin(d)));
  const Eigen::Vector3d mg = moment_about({-22.0, 0.0, 0.0}, cm, f);
  CHECK(mg.y() == Approx(-12.0 * t * std::sin(d)));
  CHECK(mg.x() == Approx(0.0).margin(1e-9));
  // Yaw: F = T (cos, sin, 0): moment about Z = (-12) * T sin d.
  const Eigen::Vector3d my = moment_about({-22.0, 0.0, 0.0}, cm, t * gimballed_axis(Eigen::Vector3d::UnitX(), 0.0, d));
  CHECK(my.z() == Approx(-12.0 * t * std::sin(d)));
}

TEST_CASE("a burning motor's thrust runs on along the curve's last piece past its end, never below 0") {
  const ThrustCurve tail({0.0, 10.0, 12.0}, {1000.0, 1000.0, 400.0});  // tails off at -300 N/s
  CHECK(tail.burning(11.0) == tail(11.0));
  CHECK(tail(12.5) == 0.0);
  CHECK(tail.burning(12.5) == Approx(250.0));
  CHECK(tail.burning_slope(12.5) == Approx(-300.0));
  CHECK(tail.burning(20.0) == 0.0);
  CHECK(tail.burning_slope(20.0) == 0.0);
  const ThrustCurve flat = ThrustCurve::constant(5000.0, 60.0);
  CHECK(flat.burning(60.0 + 1e-9) == 5000.0);  // continuous across the end: no jump to straddle
  CHECK(flat.burning_slope(61.0) == 0.0);
}

TEST_CASE("a burning motor's thrust and slope from one search are burning() and burning_slope(), bit for bit") {
  const ThrustCurve c({0.5, 2.0, 3.0, 7.5}, {1000.0, 1800.0, 1750.0, 200.0});
  // Before, on and between the knots, past the end along the last piece and past its zero.
  for (double tau : {-1.0, 0.0, 0.5, 0.7, 2.0, 2.0000001, 2.9999999, 3.0, 5.1, 7.5, 7.6, 8.0, 8.3, 9.0, 100.0}) {
    const ThrustCurve::Sample s = c.burning_sample(tau);
    INFO("tau " << tau);
    CHECK(s.thrust == c.burning(tau));
    CHECK(s.slope == c.burning_slope(tau));
  }
  const ThrustCurve empty;
  CHECK(empty.burning_sample(1.0).thrust == 0.0);
  CHECK(empty.burning_sample(1.0).slope == 0.0);
}

TEST_CASE("the gimballed axis is the nozzle axis turned by pitch about Y, then by yaw about Z") {
  // The second formulation: Eigen's angle-axis rotations composed.
  for (const Eigen::Vector3d& a : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.99, 0.1, -0.05).normalized()})
    for (double p : {0.0, 0.03, -0.1})
      for (double y : {0.0, 0.07, -0.02}) {
        const Eigen::Vector3d want = Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * (Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) * a);
        CHECK((gimballed_axis(a, p, y) - want).norm() < 1e-15);
      }
}
