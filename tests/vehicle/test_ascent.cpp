// The guided Delta II ascent (configs/delta2-ascent.yaml): reaches a low orbit (perigee >= 150 km,
// the requirement) with a bounded angle of attack in the dense atmosphere, its MECO in
// the published window (Mars Odyssey 263.4 s, GRAIL 263.2 s; DESIGN.md section 4), and its
// strap-ons, first stage and fairing flown to impact.
#include <catch2/catch.hpp>

#include <cmath>

#include "vehicle_fixture.hpp"

using namespace fp;

TEST_CASE("the Delta II ascent reaches orbit with bounded alpha; MECO in the published window") {
  const test::Launch l = test::load_launch("delta2-ascent.yaml");
  const auto r = test::fly(l, l.spec.mission.max_time, 0.5, true);
  REQUIRE(r.status == propagation::Status::completed);
  REQUIRE(r.in_orbit);
  const auto& x = r.final_state;
  const vehicle::Orbit o = vehicle::osculating_orbit(x.segment<3>(0), x.segment<3>(3), gravity::gm(l.env->gravity),
                                                     l.env->earth.equatorial_radius());
  CHECK(o.perigee_altitude >= 150e3);
  CHECK(o.apogee_altitude < 1500e3);
  CHECK(o.inclination * 180 / 3.14159265358979 == Approx(28.5).margin(1.0));
  double max_alpha = 0.0;
  for (const auto& s : r.history)
    if (s.diagnostics.fc.dynamic_pressure > 5e3) max_alpha = std::max(max_alpha, dynamics::total_alpha(s.diagnostics.fc));
  CHECK(max_alpha * 180 / 3.14159265358979 < 3.0);
  double meco = 0.0;
  for (const auto& e : r.timeline)
    if (e.name == "burnout first_stage") meco = e.t;
  CHECK(meco >= 263.2);
  CHECK(meco <= 263.4);
  int impacted = 0;
  for (const auto& d : r.debris) impacted += d.run.impacted ? 1 : 0;
  CHECK(r.debris.size() == 6);  // four strap-ons, the first stage, the fairing
  CHECK(impacted == 6);
}
