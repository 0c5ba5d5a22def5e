// Geodesy: distances and tangent-plane ranges/azimuths against GeographicLib's published test
// geodesics (testcases[] of geographiclib/tests/geodtest.cpp, drawn from Karney's GeodTest.dat
// set; s12 good to 1e-8 m there) and the JFK -> LHR distance of TOOLCHAIN.md; tangent-plane
// round trips; the mean impact point of symmetric sets and of two weighted points (it must lie
// on their geodesic at the weighted fraction, by the definition of the mean in the projection
// about it); point-in-polygon on hand rings.
#include <catch2/catch.hpp>

#include <GeographicLib/Geodesic.hpp>

#include "analysis/geo.hpp"
#include "samples.hpp"

using namespace fp::analysis;
using test::deg;

namespace {
struct Published {
  double lat1, lon1, azi1, lat2, lon2, s12;  // deg, m
};
// geodtest.cpp testcases 1, 3, 8, 15 and 18.
constexpr Published published[] = {
    {35.60777, -139.44815, 111.098748429560326, -11.17491, -69.95921, 8935244.5604818305},
    {-21.97856, 142.59065, -32.44456876433189, 41.84138, 98.56635, 8394328.894657671},
    {-50.56724, -16.30485, -105.439679907590164, -33.56571, -94.97412, 6455670.5118668696},
    {-87.85331, 85.66836, -65.120313040242748, 66.48646, 16.09921, 17286615.3147144645},
    {-41.22777, 122.32875, 14.285113402275739, -7.57291, 130.37946, 3812686.035106021},
};
}  // namespace

TEST_CASE("geodesic distance and tangent-plane range/azimuth match published geodesics") {
  for (const auto& c : published) {
    const GeoPoint a{c.lat1 * deg, c.lon1 * deg}, b{c.lat2 * deg, c.lon2 * deg};
    CHECK(geodesic_distance(a, b) == Approx(c.s12).margin(1e-7));
    const PlanePoint x = TangentPlane(a).to_plane(b);
    CHECK(x.norm() == Approx(c.s12).margin(1e-6));  // azimuthal equidistant: range is exact
    CHECK(std::atan2(x.x(), x.y()) == Approx(c.azi1 * deg).margin(1e-12));
  }
  // JFK (40.6 N, 73.8 W) -> LHR (51.6 N, 0.5 W): 5 551 759.400 m (TOOLCHAIN.md).
  CHECK(geodesic_distance({40.6 * deg, -73.8 * deg}, {51.6 * deg, -0.5 * deg}) == Approx(5551759.400).margin(1e-3));
}

TEST_CASE("tangent plane round trips to 1 um out to 1000 km, at the pole and the antimeridian") {
  std::mt19937_64 rng(7);
  for (const GeoPoint origin : {GeoPoint{28.5 * deg, -80.6 * deg}, GeoPoint{89.9 * deg, 10 * deg},
                                GeoPoint{-34.6 * deg, 179.95 * deg}, GeoPoint{0, 0}}) {
    const TangentPlane plane(origin);
    CHECK(plane.to_plane(origin).norm() < 1e-9);
    for (const auto& x : test::normal_plane(rng, 200, 400e3, 200e3, 0.3)) {
      const GeoPoint p = plane.to_geodetic(x);
      CHECK((plane.to_plane(p) - x).norm() < 1e-6);
      CHECK(geodesic_distance(p, test::from_plane(origin, x)) < 1e-6);
    }
  }
}

TEST_CASE("mean impact point: symmetric sets, two weighted points, bad input") {
  const GeoPoint o{45 * deg, 30 * deg};
  std::vector<GeoPoint> cross;
  for (const PlanePoint& x : {PlanePoint(50e3, 0), PlanePoint(-50e3, 0), PlanePoint(0, 80e3), PlanePoint(0, -80e3)})
    cross.push_back(test::from_plane(o, x));
  CHECK(geodesic_distance(mean_impact_point(cross), o) < 1e-3);

  // Weights 1 and 3: the mean is 3/4 of the way from a to b along their geodesic.
  const GeoPoint a{10 * deg, -50 * deg}, b{12 * deg, -47 * deg};
  const auto& g = GeographicLib::Geodesic::WGS84();
  double s12, azi1, azi2, lat, lon;
  g.Inverse(10, -50, 12, -47, s12, azi1, azi2);
  g.Direct(10, -50, azi1, 0.75 * s12, lat, lon);
  CHECK(geodesic_distance(mean_impact_point({a, b}, {1, 3}), {lat * deg, lon * deg}) < 1e-3);
  CHECK(geodesic_distance(mean_impact_point({a}), a) < 1e-6);

  CHECK_THROWS_AS(mean_impact_point({}), std::invalid_argument);
  CHECK_THROWS_AS(mean_impact_point({a, b}, {1}), std::invalid_argument);
  CHECK_THROWS_AS(mean_impact_point({a, b}, {1, -1}), std::invalid_argument);
  CHECK_THROWS_AS(mean_impact_point({a, b}, {0, 0}), std::invalid_argument);
}

TEST_CASE("point in rings by the even-odd rule, and ring area") {
  const Ring outer{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Ring hole{{4, 4}, {4, 6}, {6, 6}, {6, 4}};  // clockwise
  CHECK(inside_rings({outer}, {5, 5}));
  CHECK_FALSE(inside_rings({outer, hole}, {5, 5}));
  CHECK(inside_rings({outer, hole}, {2, 5}));
  CHECK_FALSE(inside_rings({outer, hole}, {11, 5}));
  CHECK_FALSE(inside_rings({outer}, {-0.1, 5}));
  CHECK(ring_area(outer) == Approx(100));
  CHECK(ring_area(hole) == Approx(-4));
}
