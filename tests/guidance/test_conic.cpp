// Conic state extrapolation (guidance/conic.hpp) against independent references: the period of
// a circular orbit, a fine RK4 integration of the two-body equations (ellipse and hyperbola),
// the conservation of energy and angular momentum, and time reversal.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "guidance/conic.hpp"

using fp::guidance::propagate_conic;
using Eigen::Vector3d;

namespace {

constexpr double kMu = 3.986004418e14;

/// Two-body motion by classical RK4 with a small fixed step (the reference).
void rk4(Vector3d& r, Vector3d& v, double dt, int steps) {
  const double h = dt / steps;
  auto acc = [](const Vector3d& x) { return Vector3d(-kMu * x / std::pow(x.norm(), 3)); };
  for (int k = 0; k < steps; ++k) {
    const Vector3d k1r = v, k1v = acc(r);
    const Vector3d k2r = v + 0.5 * h * k1v, k2v = acc(r + 0.5 * h * k1r);
    const Vector3d k3r = v + 0.5 * h * k2v, k3v = acc(r + 0.5 * h * k2r);
    const Vector3d k4r = v + h * k3v, k4v = acc(r + h * k3r);
    r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
}

}  // namespace

TEST_CASE("a circular orbit returns after its period", "[guidance][conic]") {
  const double r0 = 6578e3, v0 = std::sqrt(kMu / r0), period = 2 * M_PI * std::sqrt(r0 * r0 * r0 / kMu);
  const Vector3d r(r0, 0, 0), v(0, v0 * std::cos(0.5), v0 * std::sin(0.5));
  const auto c = propagate_conic(r, v, period, kMu);
  REQUIRE(c.converged);
  CHECK((c.r - r).norm() < 1e-6 * r0);
  CHECK((c.v - v).norm() < 1e-6 * v0);
  const auto q = propagate_conic(r, v, period / 4, kMu);  // a quarter turn: r along the old v
  CHECK((q.r.normalized() - v.normalized()).norm() < 1e-9);
}

TEST_CASE("ellipses and hyperbolas agree with a numerical integration", "[guidance][conic]") {
  struct Case {
    Vector3d r, v;
    double dt;
  };
  const Case cases[] = {
      {{6678e3, 0, 0}, {0, 9000, 1500}, 3000},            // e ~ 0.3 ellipse
      {{7000e3, 1000e3, 0}, {-2000, 12500, 800}, 2000},   // hyperbola
      {{6400e3, 0, 300e3}, {300, 4000, 200}, 900},        // a suborbital arc falling back
      {{6578e3, 0, 0}, {0, 7784, 0}, -1200},              // backwards in time
  };
  for (const Case& k : cases) {
    Vector3d r = k.r, v = k.v;
    rk4(r, v, k.dt, 20000);
    const auto c = propagate_conic(k.r, k.v, k.dt, kMu);
    REQUIRE(c.converged);
    CHECK((c.r - r).norm() < 1e-3);  // m: RK4 with 0.1 s steps is good to ~1e-5 m here
    CHECK((c.v - v).norm() < 1e-6);
    const double e0 = 0.5 * k.v.squaredNorm() - kMu / k.r.norm(), e1 = 0.5 * c.v.squaredNorm() - kMu / c.r.norm();
    CHECK(e1 == Approx(e0).epsilon(1e-11));
    CHECK((c.r.cross(c.v) - k.r.cross(k.v)).norm() < 1e-10 * k.r.cross(k.v).norm());
    const auto back = propagate_conic(c.r, c.v, -k.dt, kMu);
    CHECK((back.r - k.r).norm() < 1e-4);
  }
}
