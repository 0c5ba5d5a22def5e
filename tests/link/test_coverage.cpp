// A station's coverage ring (engine/link/coverage.hpp) against the spherical closed form: a
// vehicle at height h seen at elevation e lies a central angle acos(R cos e / (R + h)) - e from
// the station; with an azimuth mask, each azimuth at its own mask elevation; on WGS84 each ring
// point at the mask elevation and the ring between points seen and not seen.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "link/coverage.hpp"
#include "link/geometry.hpp"

using namespace fp;
using namespace fp::link;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

/// m along the sphere of radius r from a station on it to the sub-vehicle point of a vehicle at
/// height h seen at elevation e.
double spherical_distance(double r, double h, double e) { return r * (std::acos(r * std::cos(e) / (r + h)) - e); }
}  // namespace

TEST_CASE("coverage ring on a sphere: the closed form, per azimuth with a mask", "[link]") {
  const earth::Ellipsoid sphere = earth::Ellipsoid::sphere();
  const double r = sphere.equatorial_radius();
  GroundStation s = GroundStation::at("s", {28 * kDeg, -80 * kDeg, 0}, sphere, 2 * kDeg);
  for (double h : {50e3, 100e3, 400e3}) {
    const auto ring = coverage_ring(s, h, sphere, 36);
    REQUIRE(ring.size() == 36);
    for (const auto& c : ring) CHECK(c.distance == Approx(spherical_distance(r, h, 2 * kDeg)).margin(0.5));
  }
  // 10 deg towards the east, 2 deg elsewhere (the minimum elevation), interpolated between.
  s.mask = {{80 * kDeg, 0}, {90 * kDeg, 10 * kDeg}, {100 * kDeg, 0}};
  const auto ring = coverage_ring(s, 200e3, sphere, 36);
  CHECK(ring[9].azimuth == Approx(90 * kDeg));
  CHECK(ring[9].distance == Approx(spherical_distance(r, 200e3, 10 * kDeg)).margin(0.5));
  CHECK(ring[0].distance == Approx(spherical_distance(r, 200e3, 2 * kDeg)).margin(0.5));
  CHECK(ring[18].distance == Approx(spherical_distance(r, 200e3, 2 * kDeg)).margin(0.5));
  // A vehicle no higher than the station: no ring.
  CHECK(coverage_ring(GroundStation::at("hill", {0, 0, 3000}, sphere), 2000, sphere).empty());
}

TEST_CASE("coverage ring on WGS84: each point at the mask elevation, seen inside, not outside", "[link]") {
  const earth::Ellipsoid wgs84 = earth::Ellipsoid::wgs84();
  const GroundStation s = GroundStation::at("antigua", {17.14 * kDeg, -61.79 * kDeg, 30}, wgs84, 2 * kDeg);
  const auto ring = coverage_ring(s, 150e3, wgs84, 24);
  REQUIRE(ring.size() == 24);
  for (const auto& c : ring) {
    const Eigen::Vector3d p = wgs84.to_ecef(c.point);
    CHECK(elevation(s.position, s.up, p) == Approx(2 * kDeg).margin(1e-8));
    CHECK_FALSE(earth_blocks(s.position, p, wgs84));
    // About half-way to the station at the ring's height: well above the mask.
    const earth::Geodetic mid{0.5 * (c.point.latitude + 17.14 * kDeg), 0.5 * (c.point.longitude - 61.79 * kDeg), 150e3};
    CHECK(elevation(s.position, s.up, wgs84.to_ecef(mid)) > 4 * kDeg);
  }
  // The ring is the sphere's to within the flattening's effect (a few km of ~1 200 km).
  CHECK(ring[0].distance == Approx(spherical_distance(6371e3, 150e3 - 30, 2 * kDeg)).epsilon(0.01));
}
