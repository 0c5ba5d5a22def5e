// Instantaneous impact point against the vacuum Kepler conic over a spherical, non-rotating
// Earth with point-mass gravity: the range angle from the true anomalies at the state and at
// the surface (descending leg), the impact direction in the orbit plane, and the time of flight
// from Kepler's equation. An orbit gives no IIP.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "../support/mission_fixture.hpp"
#include "mission/iip.hpp"

using namespace fp;

namespace {

constexpr double kMu = 3.986004415e14;
constexpr double kPi = std::numbers::pi;

/// Eccentric from true anomaly nu in (0, 2 pi), continuous over the whole orbit.
double eccentric(double nu, double e) {
  return 2 * std::atan2(std::sqrt(1 - e) * std::sin(nu / 2), std::sqrt(1 + e) * std::cos(nu / 2));
}

}  // namespace

TEST_CASE("the IIP matches the vacuum Kepler conic on a spherical non-rotating Earth") {
  mission::MissionSpec s = test::vacuum_sphere_spec();
  const double radius = 6371008.8;
  s.environment.sphere_radius = radius;
  const auto env = mission::build_environment(s);
  propagation::Settings integ;
  integ.rel_tol = 1e-12;
  integ.abs_tol = 1e-9;
  const mission::IipSolver iip(*env, integ);
  int n = 0;
  for (double alt : {80e3, 250e3}) {
    for (double v : {2500.0, 6000.0}) {
      for (double fpa_deg : {-20.0, 5.0, 35.0}) {
        // State at (10 deg, 30 deg) in I's spherical coordinates, heading 60 deg from north.
        const double lat = 10 * test::kDeg, lon = 30 * test::kDeg, head = 60 * test::kDeg, g = fpa_deg * test::kDeg;
        const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
        const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
        const Eigen::Vector3d north = up.cross(east);
        const Eigen::Vector3d r0 = (radius + alt) * up;
        const Eigen::Vector3d v0 =
            v * (std::cos(g) * (std::cos(head) * north + std::sin(head) * east) + std::sin(g) * up);
        const mission::InstantaneousImpact hit = iip(100.0, r0, v0);
        REQUIRE(hit.lands);
        // The conic: p, e; true anomalies at r0 (sign of the radial velocity) and at R descending.
        const Eigen::Vector3d h = r0.cross(v0);
        const double p = h.squaredNorm() / kMu;
        const double a = 1.0 / (2.0 / r0.norm() - v0.squaredNorm() / kMu);
        const double e = std::sqrt(1 - p / a);
        const double c0 = std::acos(std::clamp((p / r0.norm() - 1) / e, -1.0, 1.0));
        const double nu0 = r0.dot(v0) >= 0 ? c0 : 2 * kPi - c0;
        const double nu1 = 2 * kPi - std::acos((p / radius - 1) / e);
        const double range = nu1 - nu0;
        const Eigen::Vector3d along = h.normalized().cross(up);
        // In I; the Earth-fixed frame does not turn (no rotation) but is the epoch's orientation.
        const Eigen::Vector3d expect =
            env->rotation.c_gi(hit.time) * (radius * (std::cos(range) * up + std::sin(range) * along));
        CHECK((hit.r_g - expect).norm() < 1e-6 * radius * range + 1e-3);  // m
        CHECK(hit.point.altitude == Approx(0.0).margin(1e-3));
        const double e0 = eccentric(nu0, e), e1 = eccentric(nu1 < 2 * kPi ? nu1 : nu1 - 2 * kPi, e);
        double dm = (e1 - e * std::sin(e1)) - (e0 - e * std::sin(e0));
        if (dm < 0) dm += 2 * kPi;
        CHECK(hit.time - 100.0 == Approx(dm * std::sqrt(a * a * a / kMu)).epsilon(1e-8));
        ++n;
      }
    }
  }
  CHECK(n == 12);
}

TEST_CASE("a state in orbit has no IIP") {
  mission::MissionSpec s = test::vacuum_sphere_spec();
  const auto env = mission::build_environment(s);
  const double r = s.environment.sphere_radius + 300e3;
  const mission::IipSolver iip(*env, {});
  CHECK_FALSE(iip(0.0, Eigen::Vector3d(r, 0, 0), Eigen::Vector3d(0, std::sqrt(kMu / r), 0)).lands);
  CHECK(iip(0.0, Eigen::Vector3d(r, 0, 0), Eigen::Vector3d(0, 0.9 * std::sqrt(kMu / r), 0)).lands);
}
