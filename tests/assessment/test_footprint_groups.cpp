// Footprint groups of larger samples: impacts drawn from a known bivariate normal (one per run)
// get contours holding about their fraction, ellipses holding about 1 - exp(-k^2/2), the
// zero-failure adequacy C = 1 - p^runs and runs_needed (230 runs show 99 % at 90 %); the ship
// hazard contour comes from normal-flight runs only. Locating impacts on a stretch of the
// nominal track gives the same downrange and crossrange as the whole GroundTrack.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "../analysis/samples.hpp"
#include "analysis/ground_track.hpp"
#include "analysis/sample_adequacy.hpp"
#include "assessment/assessment.hpp"

using namespace fp;
using analysis::test::deg;

namespace {

/// n runs; run i has one "debris" impact from a normal cloud (3 km x 1 km, major axis at 60 deg)
/// about (28 N, 79 W); every fifth run is a normal flight (kind nominal).
assessment::CampaignResults normal_cloud(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto x = analysis::test::normal_plane(rng, n, 3000, 1000, 60 * deg);
  const auto p = analysis::test::from_plane({28 * deg, -79 * deg}, x);
  assessment::CampaignResults r;
  r.source_file = "cloud";
  for (std::size_t i = 0; i < n; ++i) {
    const bool nominal = i % 5 == 0;
    r.runs.push_back({i, nominal ? 0 : 1, nominal ? "nominal" : "cutoff", nominal ? "nominal" : "thrust_termination",
                      nominal ? INFINITY : 10.0 + static_cast<double>(i % 100), "impact"});
    r.impacts.push_back({i, "fragment", 3, "debris", 100, p[i].latitude, p[i].longitude, 10, 1e6, 1});
  }
  return r;
}

}  // namespace

TEST_CASE("contours and ellipses of a normal cloud hold their fractions, with their adequacy", "[assessment]") {
  const std::size_t n = 2000;
  assessment::Settings s;
  s.groupings = {{true, false, false}};
  const auto a = assessment::assess(normal_cloud(n, 11), s);
  REQUIRE(a.groups.size() == 1);
  const auto& g = a.groups[0];
  CHECK(g.count == n);
  CHECK(g.runs == n);
  REQUIRE(g.contours.size() == 3);
  // Held-out points from the same cloud.
  const auto held_out = normal_cloud(4000, 12);
  const analysis::TangentPlane plane(g.mean);
  for (const auto& c : g.contours) {
    CHECK(c.confidence == Approx(analysis::containment_confidence(c.fraction, static_cast<long>(n))));
    REQUIRE(!c.rings.empty());
    CHECK(c.parent[0] == -1);
    std::vector<analysis::Ring> rings;
    for (const auto& ring : c.rings) rings.push_back(plane.to_plane(ring));
    std::size_t inside = 0;
    for (const auto& im : held_out.impacts) inside += analysis::inside_rings(rings, plane.to_plane(analysis::GeoPoint{im.latitude, im.longitude}));
    const double fraction = static_cast<double>(inside) / 4000.0;
    CHECK(fraction == Approx(c.fraction).margin(4 * std::sqrt(c.fraction * (1 - c.fraction) / 4000) + 0.01));
  }
  REQUIRE(g.ellipses.size() == 3);
  for (const auto& e : g.ellipses)
    CHECK(e.observed == Approx(e.ellipse.containment).margin(4 * std::sqrt(e.ellipse.containment * (1 - e.ellipse.containment) / n)));
  CHECK(g.ellipses[0].ellipse.semi_major == Approx(3000).epsilon(0.05));
  CHECK(g.ellipses[0].ellipse.semi_minor == Approx(1000).epsilon(0.05));
  CHECK(g.ellipses[0].ellipse.azimuth == Approx(60 * deg).margin(2 * deg));
  CHECK(analysis::runs_for_containment(0.99, 0.9) == 230);
  // Ship hazard: the 400 normal-flight impacts, their 97 % contour.
  REQUIRE(a.ship_hazard.size() == 1);
  CHECK(a.ship_hazard[0].count == n / 5);
  REQUIRE(a.ship_hazard[0].contours.size() == 1);
  CHECK(a.ship_hazard[0].contours[0].fraction == 0.97);
  CHECK(a.ship_hazard[0].contours[0].confidence == Approx(1 - std::pow(0.97, 400)));
}

TEST_CASE("impacts are located on a stretch of the track as on the whole track", "[assessment]") {
  auto r = normal_cloud(50, 3);
  // A curved track of 10 km steps (kept whole by the 5 km decimation), and impacts up to 300 km
  // off it anywhere along it.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<analysis::GeoPoint> vertices;
  for (int k = 0; k < 300; ++k) {
    const double lon = -80.5 + 0.1 * k / std::cos(28.5 * deg) * 0.9;
    const double lat = 28.5 + 2.0 * std::sin(k / 80.0);
    r.nominal.push_back({double(k), lat * deg, lon * deg, 0, 0});
    vertices.push_back({lat * deg, lon * deg});
  }
  for (auto& im : r.impacts) {
    const auto& v = vertices[static_cast<std::size_t>((u(rng) + 1) * 149)];
    im.latitude = v.latitude + u(rng) * 2.7 * deg;
    im.longitude = v.longitude + u(rng) * 2.7 * deg;
  }
  assessment::Settings s;
  s.groupings = {{true, false, false}};
  s.grid_cell_size = 0.5 * deg;
  const auto a = assessment::assess(r, s);
  const analysis::GroundTrack whole(vertices);
  for (const auto& im : a.impacts) {
    const auto tp = whole.position(im.point);
    CHECK(im.downrange == Approx(tp.downrange).margin(1e-3));
    CHECK(im.crossrange == Approx(tp.crossrange).margin(1e-3));
  }
}
