// Downrange/crossrange against hand values. Equatorial track: the equator is a geodesic and
// meridians cross it at right angles, so the foot of (lat, lon) is (0, lon), downrange is
// a lon (a = 6 378 137 m) and crossrange the meridian arc to lat, negative north of an eastbound
// track. The meridian arc m(lat) = integral of a (1 - e^2) / (1 - e^2 sin^2)^(3/2) is integrated
// here by Simpson's rule (independent of GeographicLib). Meridian track: crossrange is the
// parallel arc N cos(lat) dlon (less by R dlon^3 cos sin^2 / 6, 5 um here) and the foot lies
// north of lat by sin cos dlon^2 / 2 (rad; spherical right triangle tan lat_f = tan lat / cos
// dlon), 0.21 m here; the ellipsoid changes that by O(f), under 1 mm.
#include <catch2/catch.hpp>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "analysis/ground_track.hpp"
#include "samples.hpp"

using namespace fp::analysis;
using test::deg;

namespace {

constexpr double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);

double meridian_arc(double lat) {
  const int n = 2000;
  const double h = lat / n;
  const auto m = [](double p) { return a * (1 - e2) / std::pow(1 - e2 * std::sin(p) * std::sin(p), 1.5); };
  double s = m(0) + m(lat);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4 : 2) * m(k * h);
  return s * h / 3;
}

}  // namespace

TEST_CASE("equatorial track: downrange a lon, crossrange the meridian arc") {
  const std::vector<GeoPoint> track{{0, 0}, {0, 5 * deg}, {0, 10 * deg}};
  CHECK(GroundTrack(track).length() == Approx(a * 10 * deg).margin(1e-6));
  const auto north = track_position(track, {0.3 * deg, 7 * deg});
  CHECK(north.downrange == Approx(a * 7 * deg).margin(1e-4));
  CHECK(north.crossrange == Approx(-meridian_arc(0.3 * deg)).margin(1e-4));
  CHECK(north.segment == 1);
  CHECK(north.foot.latitude == Approx(0).margin(1e-12));
  CHECK(north.foot.longitude == Approx(7 * deg).margin(1e-12));

  const auto south = track_position(track, {-0.2 * deg, 2 * deg});
  CHECK(south.downrange == Approx(a * 2 * deg).margin(1e-4));
  CHECK(south.crossrange == Approx(meridian_arc(0.2 * deg)).margin(1e-4));
  CHECK(south.segment == 0);

  // Past the end and before the start the end segments extend.
  const auto beyond = track_position(track, {0.1 * deg, 12 * deg});
  CHECK(beyond.downrange == Approx(a * 12 * deg).margin(1e-4));
  CHECK(beyond.crossrange == Approx(-meridian_arc(0.1 * deg)).margin(1e-4));
  CHECK(track_position(track, {0, -1 * deg}).downrange == Approx(-a * deg).margin(1e-4));

  const TrackExtent e = track_extent(GroundTrack(track), {{0.3 * deg, 7 * deg}, {-0.2 * deg, 2 * deg}, {0.1 * deg, 12 * deg}});
  CHECK(e.min_downrange == Approx(a * 2 * deg).margin(1e-4));
  CHECK(e.max_downrange == Approx(a * 12 * deg).margin(1e-4));
  CHECK(e.min_crossrange == Approx(-meridian_arc(0.3 * deg)).margin(1e-4));
  CHECK(e.max_crossrange == Approx(meridian_arc(0.2 * deg)).margin(1e-4));
}

TEST_CASE("meridian track: crossrange the parallel arc, positive to the east of a northbound track") {
  const std::vector<GeoPoint> track{{0, 0}, {10 * deg, 0}};
  const double lat = 5 * deg, dlon = 0.05 * deg;
  const double n_radius = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  const double m_radius = a * (1 - e2) / std::pow(1 - e2 * std::sin(lat) * std::sin(lat), 1.5);
  const double foot_shift = m_radius * std::sin(lat) * std::cos(lat) * dlon * dlon / 2;
  const auto east = track_position(track, {lat, dlon});
  CHECK(east.crossrange == Approx(n_radius * std::cos(lat) * dlon).margin(1e-3));
  CHECK(east.downrange == Approx(meridian_arc(lat) + foot_shift).margin(1e-3));
  const auto west = track_position(track, {lat, -dlon});
  CHECK(west.crossrange == Approx(-n_radius * std::cos(lat) * dlon).margin(1e-3));
  // On the track itself.
  const auto on = track_position(track, {3 * deg, 0});
  CHECK(on.crossrange == Approx(0).margin(1e-6));
  CHECK(on.downrange == Approx(meridian_arc(3 * deg)).margin(1e-4));
}

TEST_CASE("a bent track takes the nearest segment, and bad tracks are rejected") {
  // East along the equator to 5 E, then north along the 5 E meridian.
  const std::vector<GeoPoint> track{{0, 0}, {0, 5 * deg}, {4 * deg, 5 * deg}};
  const auto p = track_position(track, {2 * deg, 5.01 * deg});
  CHECK(p.segment == 1);
  CHECK(p.downrange == Approx(a * 5 * deg + meridian_arc(2 * deg)).margin(0.05));
  CHECK(p.crossrange > 0);
  CHECK_THROWS_AS(track_position({{0, 0}}, {0, 0}), std::invalid_argument);
  CHECK_THROWS_AS(track_position({{0, 0}, {0, 0}}, {0, 0}), std::invalid_argument);
}

TEST_CASE("the nearest segment of a long track is never skipped: no sample of the track is closer") {
  // A curved 300-vertex ascent track from the Cape; points up to 800 km off it and past its
  // ends. Whatever segments the bound skips, the reported foot is at the reported distance and
  // no point sampled on any segment (every 1/8 of it, by GeographicLib's own geodesics) is
  // closer, so the skipped ones could not hold the nearest point.
  const auto& g = GeographicLib::Geodesic::WGS84();
  std::vector<GeoPoint> track;
  double lat = 28.5, lon = -80.6, azi = 100.0;
  for (int k = 0; k < 300; ++k) {
    track.push_back({lat * deg, lon * deg});
    double azi2;
    g.Direct(lat, lon, azi, 10e3, lat, lon, azi2);
    azi = azi2 + 0.05 * std::sin(k / 20.0);
  }
  const GroundTrack t(track);
  std::uint64_t seed = 12345;
  auto uniform = [&] { return (seed = seed * 6364136223846793005ull + 1442695040888963407ull) / 18446744073709551616.0; };
  for (int n = 0; n < 200; ++n) {
    const GeoPoint& v = track[static_cast<std::size_t>(uniform() * 299)];
    double plat, plon, azi2;
    g.Direct(v.latitude / deg, v.longitude / deg, 360 * uniform(), 800e3 * uniform(), plat, plon, azi2);
    const GeoPoint p{plat * deg, plon * deg};
    const TrackPosition pos = t.position(p);
    CHECK(std::abs(pos.crossrange) == Approx(geodesic_distance(p, pos.foot)).margin(1e-6));
    double nearest_sample = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < track.size(); ++k) {
      double s12, a1, a2;
      g.Inverse(track[k].latitude / deg, track[k].longitude / deg, track[k + 1].latitude / deg,
                track[k + 1].longitude / deg, s12, a1, a2);
      const GeographicLib::GeodesicLine line = g.Line(track[k].latitude / deg, track[k].longitude / deg, a1);
      for (int j = 0; j <= 8; ++j) {
        double slat, slon;
        line.Position(s12 * j / 8, slat, slon);
        nearest_sample = std::min(nearest_sample, geodesic_distance(p, {slat * deg, slon * deg}));
      }
    }
    CHECK(std::abs(pos.crossrange) <= nearest_sample + 1e-6);
  }
}
