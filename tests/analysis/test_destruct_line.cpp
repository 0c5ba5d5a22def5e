// Destruct-line crossings on hand cases where symmetry fixes the answer. An eastbound trace
// along the equator (a geodesic, distance proportional to longitude) with time = longitude in
// degrees crosses the 3.5 E meridian at t = 3.5 s. The geodesic from (1 S, 3 E) to (1 N, 4 E)
// is mapped onto itself by the half-turn about (0, 3.5 E) (a symmetry of the ellipsoid), so it
// crosses the equator there: t = 3.5 s too. A northbound meridian trace crosses an equatorial
// line at the equator, midway in distance between +-2 deg: t = 2 s.
#include <catch2/catch.hpp>

#include "analysis/destruct_line.hpp"
#include "samples.hpp"

using namespace fp::analysis;
using test::deg;

namespace {
std::vector<TracePoint> equatorial_trace(bool eastbound) {
  std::vector<TracePoint> trace;
  for (int t = 0; t <= 10; ++t) trace.push_back({static_cast<double>(t), {0, (eastbound ? t : 10 - t) * deg}});
  return trace;
}
}  // namespace

TEST_CASE("destruct line crossing: meridian and oblique lines") {
  const auto meridian = first_crossing(equatorial_trace(true), {{-1 * deg, 3.5 * deg}, {1 * deg, 3.5 * deg}});
  REQUIRE(meridian);
  CHECK(meridian->time == Approx(3.5).margin(1e-9));
  CHECK(meridian->trace_segment == 3);
  CHECK(geodesic_distance(meridian->point, {0, 3.5 * deg}) < 1e-5);

  const auto oblique = first_crossing(equatorial_trace(true), {{-1 * deg, 3 * deg}, {1 * deg, 4 * deg}});
  REQUIRE(oblique);
  CHECK(oblique->time == Approx(3.5).margin(1e-9));
  CHECK(geodesic_distance(oblique->point, {0, 3.5 * deg}) < 1e-5);
}

TEST_CASE("destruct line crossing: the first in time of several, or none") {
  // A polyline crossing the equator at 2.5 E and 6.5 E.
  const std::vector<GeoPoint> line{{1 * deg, 2.5 * deg}, {-1 * deg, 2.5 * deg}, {-1 * deg, 6.5 * deg}, {1 * deg, 6.5 * deg}};
  const auto east = first_crossing(equatorial_trace(true), line);
  REQUIRE(east);
  CHECK(east->time == Approx(2.5).margin(1e-9));
  CHECK(east->line_segment == 0);
  const auto west = first_crossing(equatorial_trace(false), line);
  REQUIRE(west);
  CHECK(west->time == Approx(3.5).margin(1e-9));
  CHECK(west->line_segment == 2);

  CHECK_FALSE(first_crossing(equatorial_trace(true), {{1 * deg, 0}, {1 * deg, 10 * deg}}));
  CHECK_FALSE(first_crossing(equatorial_trace(true), {{-1 * deg, 10.5 * deg}, {1 * deg, 10.5 * deg}}));
  CHECK_FALSE(first_crossing({}, line));
}

TEST_CASE("destruct line crossing: northbound trace over an equatorial line") {
  const std::vector<TracePoint> trace{{0, {-2 * deg, 0.3 * deg}}, {4, {2 * deg, 0.3 * deg}}};
  const auto c = first_crossing(trace, {{0, -1 * deg}, {0, 1 * deg}});
  REQUIRE(c);
  CHECK(c->time == Approx(2.0).margin(1e-9));
  CHECK(geodesic_distance(c->point, {0, 0.3 * deg}) < 1e-5);
}
