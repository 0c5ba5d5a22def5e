// The flight termination rules on the Delta II ascent (configs/delta2-ascent.yaml), each
// against what the flight itself shows:
// - a destruct line across the nominal IIP's path (a meridian downrange): the vehicle is
//   terminated where its Kepler IIP meets the line (the IIP of the terminal state on it to
//   1e-9 rad), between the two history samples whose IIPs straddle it; the rule and the time
//   are recorded; with a delay, the destruct comes that much later, the rule at the crossing;
// - a gate the nominal IIP passes in time: no termination; a vehicle at half thrust from 60 s
//   has its IIP short of it at the gate's time: terminated there, rule "gate NAME";
// - the rate rule keeps its name and, with a delay, destroys the vehicle the delay after the
//   crossing of the limit (the structural limit lifted: the turning vehicle would break up on
//   q alpha first, 1.4 s after the rule fires);
// - safed after the last burnout (the default): a coasting vehicle past the rate limit flies
//   on to impact; armed, the same flight is terminated.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "gravity/model.hpp"
#include "mission/kepler_iip.hpp"
#include "vehicle_fixture.hpp"

using namespace fp;
using Kind = vehicle::Failure::Kind;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const test::Launch& base() { return test::delta2_ascent(); }

/// The ascent with failure f and the rules; without `structure`, no q-alpha limit (so that a
/// malfunction turn lives through a destruct delay in the atmosphere).
test::Launch with(const vehicle::Failure& f, const vehicle::FtsRules& fts, bool structure = true) {
  test::Launch l = base();
  vehicle::VehicleModel m = *l.model;
  if (!structure) m.structural_q_alpha_limit = vehicle::kNever;
  m.failure = f;
  m.fts = fts;
  for (auto& line : m.fts.destruct_lines) line.set_reference(l.spec.site.latitude, l.spec.site.longitude);
  for (auto& g : m.fts.gates) g.line.set_reference(l.spec.site.latitude, l.spec.site.longitude);
  l.model = std::make_shared<const vehicle::VehicleModel>(m);
  return l;
}

/// The IIP as the rules see it (two passes of the radius iteration).
mission::KeplerImpact iip_of(const test::Launch& l, double t, const vehicle::VehicleState& x) {
  return mission::kepler_impact(*l.env, gravity::gm(l.env->gravity), t, x.segment<3>(dynamics::idx::position),
                                x.segment<3>(dynamics::idx::velocity), 2);
}

/// A meridian line at `lon_deg` from 20 to 36 N.
mission::GroundLine meridian(const std::string& name, double lon_deg) {
  return mission::GroundLine(name, {{20 * kDeg, lon_deg * kDeg}, {36 * kDeg, lon_deg * kDeg}});
}

const vehicle::TimelineEntry* entry(const vehicle::VehicleRunResult& r, const std::string& name) {
  for (const auto& e : r.timeline)
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace

TEST_CASE("FTS: a destruct line across the IIP's path terminates the flight where the IIP meets it") {
  // Where the nominal IIP crosses 78 W: between two samples of its history.
  const test::Launch nominal = with({}, {});
  const auto free = test::fly(nominal, 400.0, 0.5, false);
  double before = NAN, after = NAN;
  for (std::size_t k = 1; k < free.history.size(); ++k) {
    const auto a = iip_of(nominal, free.history[k - 1].t, free.history[k - 1].x);
    const auto b = iip_of(nominal, free.history[k].t, free.history[k].x);
    if (a.lands && b.lands && a.longitude < -78 * kDeg && b.longitude >= -78 * kDeg) {
      before = free.history[k - 1].t, after = free.history[k].t;
      break;
    }
  }
  REQUIRE(std::isfinite(before));

  vehicle::FtsRules fts;
  fts.destruct_lines = {meridian("downrange_78w", -78)};
  const test::Launch l = with({}, fts);
  const auto r = test::fly(l, 400.0, 0.5, false);
  REQUIRE(r.terminated);
  CHECK(r.fts_rule == "destruct_line downrange_78w");
  CHECK(r.fts_time >= before);
  CHECK(r.fts_time <= after);
  const auto& last = r.timeline.back();
  CHECK(last.name == "flight termination");
  CHECK(last.t == r.fts_time);
  const auto at = iip_of(l, last.t, last.x);
  REQUIRE(at.lands);
  CHECK(std::abs(at.longitude + 78 * kDeg) < 1e-9);

  // With a 3 s decision and command delay: the rule at the crossing, the destruct 3 s later.
  fts.delay = 3.0;
  const auto d = test::fly(with({}, fts), 400.0, 0.5, false);
  REQUIRE(d.terminated);
  CHECK(d.fts_time == Approx(r.fts_time).margin(1e-6));
  REQUIRE(entry(d, "fts rule destruct_line downrange_78w"));
  CHECK(d.timeline.back().name == "flight termination");
  CHECK(d.timeline.back().t == Approx(r.fts_time + 3.0).margin(1e-9));
}

TEST_CASE("FTS: a gate the nominal passes in time, and an underperforming vehicle misses") {
  // The nominal IIP's longitude at 150 s; the gate 1 deg short of it, due then.
  const test::Launch nominal = with({}, {});
  const auto free = test::fly(nominal, 150.0, 0.5, false);
  const auto iip = iip_of(nominal, free.timeline.back().t, free.timeline.back().x);
  REQUIRE(iip.lands);
  vehicle::FtsRules fts;
  fts.gates = {{meridian("gate", iip.longitude / kDeg - 1.0), 150.0}};
  fts.delay = 2.0;
  const auto pass = test::fly(with({}, fts), 300.0, 0.5, false);
  CHECK_FALSE(pass.terminated);
  CHECK(pass.fts_rule.empty());
  CHECK(std::isnan(pass.fts_time));

  vehicle::Failure half;
  half.kind = Kind::partial_thrust_loss;
  half.time = 60.0;
  half.thrust_fraction = 0.5;
  const auto miss = test::fly(with(half, fts), 300.0, 0.5, false);
  REQUIRE(miss.terminated);
  CHECK(miss.fts_rule == "gate gate");
  CHECK(miss.fts_time == Approx(150.0).margin(1e-9));
  CHECK(miss.timeline.back().t == Approx(152.0).margin(1e-9));
}

TEST_CASE("FTS: the rate rule is named, and with a delay destroys the vehicle that much after the limit") {
  vehicle::Failure f;
  f.kind = Kind::tvc_hardover;
  f.time = 100.0;
  vehicle::FtsRules fts;
  fts.rate_limit = 10 * kDeg;
  const auto at_once = test::fly(with(f, fts, false), 200.0, 0.5, false);
  REQUIRE(at_once.terminated);
  CHECK(at_once.fts_rule == "rate");
  fts.delay = 1.5;
  const auto later = test::fly(with(f, fts, false), 200.0, 0.5, false);
  REQUIRE(later.terminated);
  CHECK(later.fts_rule == "rate");
  CHECK(later.fts_time == Approx(at_once.fts_time).margin(1e-6));
  CHECK(later.timeline.back().t == Approx(at_once.fts_time + 1.5).margin(1e-9));
  CHECK(later.timeline.back().x.segment<3>(dynamics::idx::rate).norm() > 10 * kDeg);  // still turning faster
}

TEST_CASE("FTS: safed after the last burnout: a coasting vehicle is not terminated, unless the rules say so") {
  vehicle::Failure cut;  // every motor cut off at 100 s, no ignition after: the vehicle coasts to impact
  cut.kind = Kind::thrust_termination;
  cut.time = 100.0;
  vehicle::FtsRules fts;
  fts.rate_limit = 2 * kDeg;  // a coasting vehicle weathervanes past it as it falls back
  fts.safe_after_burnout = false;
  const auto armed = test::fly(with(cut, fts), 1000.0, 0.5, false);
  REQUIRE(armed.terminated);
  CHECK(armed.fts_rule == "rate");
  CHECK(armed.fts_time > 100.0);
  fts.safe_after_burnout = true;
  const auto safed = test::fly(with(cut, fts), 1000.0, 0.5, false);
  CHECK_FALSE(safed.terminated);
  CHECK(safed.fts_rule.empty());
  CHECK(safed.timeline.back().name != "flight termination");  // it ends by itself (impact or the structure)
  CHECK((safed.impacted || safed.broken_up));
}
