// The FTS command link along a flight (vehicle/command_link.hpp) on the Delta II ascent
// (configs/delta2-ascent.yaml), against what the flight shows independently:
// - the observer's samples are the margins a second formulation computes afterwards from the
//   history sampled on the same grid (the link budget of footprint link, and for an isotropic
//   antenna the closed form EIRP + 30 - (32.45 + 20 log10 f[MHz] + 20 log10 d[km]) - losses -
//   threshold): the least margin, when it fell below each threshold and for how long;
// - observing changes nothing: the flight with the link watched is the flight without it;
// - the link in the loop: a command that closes is received when due (the same termination as
//   without the link); one that never closes is lost and the vehicle flies on; the margin that
//   closes it decides on either side of the margin at the command; a command due while the
//   tumbling vehicle turns its antenna away is retried and received at the first retry whose
//   margin closes it, and lost if the retry window ends before.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "link/free_space.hpp"
#include "vehicle_fixture.hpp"

using namespace fp;
using Kind = vehicle::Failure::Kind;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const test::Launch& base() { return test::delta2_ascent(); }

/// One command station 3.8 km from the pad (as in configs/link-delta2.yaml), a UHF uplink whose
/// margin crosses 12 and 6 dB within the first stage's flight.
link::LinkSystem cape(double eirp_dbw, bool directional = false) {
  link::LinkSystem s;
  const earth::Ellipsoid shape = earth::Ellipsoid::wgs84();
  s.stations.push_back(link::GroundStation::at("cape", {28.48 * kDeg, -80.57 * kDeg, 10.0}, shape));
  link::LinkDefinition l;
  l.name = "fts";
  l.station = 0;
  l.budget.frequency_hz = 425e6;
  l.budget.eirp_dbw = eirp_dbw;
  l.budget.losses_db = 3;
  l.budget.threshold_dbm = -107;
  if (directional) {
    // +3 dBi over the forward hemisphere, -30 dBi aft of it: a tumble swings the station in and out.
    s.antenna_names.push_back("forward");
    s.antennas.emplace_back(std::vector<double>{0, 80 * kDeg, 100 * kDeg, std::numbers::pi},
                            std::vector<double>{0, std::numbers::pi}, std::vector<double>{3, 3, 3, 3, -30, -30, -30, -30});
    l.antennas = {0};
  }
  s.links.push_back(l);
  return s;
}

test::Launch with(const vehicle::Failure& f, const vehicle::FtsRules& fts) {
  test::Launch l = base();
  vehicle::VehicleModel m = *l.model;
  m.structural_q_alpha_limit = vehicle::kNever;  // the tumbling vehicle lives through the retries
  m.failure = f;
  m.fts = fts;
  l.model = std::make_shared<const vehicle::VehicleModel>(m);
  return l;
}

vehicle::VehicleRunResult fly(const test::Launch& l, double max_time, double dt, const vehicle::CommandLinkSettings& link,
                              bool history = true) {
  vehicle::VehicleFlightSettings s;
  s.integrator = l.spec.mission.integrator;
  s.max_time = max_time;
  s.sample_interval = dt;
  s.record_history = history;
  s.fly_debris = false;
  s.orbit_perigee_altitude = l.spec.orbit_perigee_altitude;
  s.command_link = link;
  return vehicle::fly_vehicle(l.env, l.model, l.x0, s, mission::altitude_breakpoints(*l.env));
}

/// The margin of a state as footprint link computes it from a history: position and attitude
/// in the Earth-fixed frame, the link budget of the link's antennas.
link::LinkSample sample_of(const link::LinkSystem& s, const test::Launch& l, double t, const vehicle::VehicleState& x) {
  const Eigen::Matrix3d c_gi = l.env->rotation.c_gi(t);
  const Eigen::Vector3d r_g = c_gi * x.segment<3>(dynamics::idx::position);
  const Eigen::Matrix3d c_bg = (c_gi * vehicle::c_ib(*l.env, x)).transpose();
  return s.evaluate(0, t, r_g, c_bg, false, s.patterns(0));
}

vehicle::Failure hardover() {
  vehicle::Failure f;
  f.kind = Kind::tvc_hardover;
  f.time = 100.0;
  return f;
}

vehicle::FtsRules rate_rule(double delay = 0.0) {
  vehicle::FtsRules fts;
  fts.rate_limit = 10 * kDeg;
  fts.delay = delay;
  return fts;
}

}  // namespace

TEST_CASE("Command link: the observer's samples are the margins of the history on the same grid") {
  const link::LinkSystem links = cape(8.0);
  vehicle::CommandLinkSettings cl;
  cl.links = &links;
  cl.sample_interval = 1.0;
  const auto r = fly(with({}, {}), 300.0, 1.0, cl);
  REQUIRE(r.command_link);
  const link::CommandLinkRecord& c = *r.command_link;

  // The history's samples on the grid k * 1 s (its last one, at the flight's end, is off it).
  double least = INFINITY, least_t = NAN, first12 = NAN, first6 = NAN, below12 = 0, below6 = 0;
  long n = 0;
  for (const auto& h : r.history) {
    if (h.t != std::round(h.t)) continue;
    const link::LinkSample s = sample_of(links, base(), h.t, h.x);
    REQUIRE(s.visible);
    // An isotropic antenna: the closed form of the budget from the range alone.
    const double closed = 8.0 + 30.0 - (32.45 + 20 * std::log10(425.0) + 20 * std::log10(s.range_m / 1e3)) - 3 + 107;
    CHECK(s.margin_db == Approx(closed).margin(0.01));  // 32.45 is 20 log10(4 pi 1e9 / c) to 0.01 dB
    ++n;
    if (s.margin_db < least) least = s.margin_db, least_t = h.t;
    if (s.margin_db < 12) {
      below12 += 1;
      if (std::isnan(first12)) first12 = h.t;
    }
    if (s.margin_db < 6) {
      below6 += 1;
      if (std::isnan(first6)) first6 = h.t;
    }
  }
  REQUIRE(n == 301);
  CHECK(c.samples == n);
  CHECK(c.min_margin_db == Approx(least).margin(1e-9));
  CHECK(c.min_margin_time == least_t);
  REQUIRE(std::isfinite(first12));  // the test's geometry crosses both thresholds
  REQUIRE(std::isfinite(first6));
  CHECK(first12 < first6);
  CHECK(c.first_below_nominal == first12);
  CHECK(c.first_below_worst == first6);
  CHECK(c.seconds_below_nominal == below12);
  CHECK(c.seconds_below_worst == below6);
  CHECK(c.seconds_out_of_view == 0);  // always in the Cape's view
  CHECK(c.min_in_view_margin_db == c.min_margin_db);
  CHECK(c.min_in_view_time == c.min_margin_time);
  CHECK(std::isnan(c.margin_at_command_db));  // no rule, no command
  CHECK(c.command == link::CommandOutcome::none);

  // Watching the link changes nothing in the flight.
  const auto plain = fly(with({}, {}), 300.0, 1.0, {});
  CHECK(!plain.command_link);
  CHECK(plain.final_time == r.final_time);
  CHECK(plain.final_state == r.final_state);
  CHECK(plain.rhs_evaluations == r.rhs_evaluations);
}

TEST_CASE("Command link in the loop: received when it closes, lost when it does not") {
  const link::LinkSystem good = cape(50.0), dead = cape(-80.0);
  const auto without = fly(with(hardover(), rate_rule()), 200.0, 0.5, {});
  REQUIRE(without.terminated);

  vehicle::CommandLinkSettings watch;
  watch.links = &good;
  watch.sample_interval = 0.5;
  const auto watched = fly(with(hardover(), rate_rule()), 200.0, 0.5, watch);
  REQUIRE(watched.terminated);
  CHECK(watched.final_time == without.final_time);
  const double m_c = watched.command_link->margin_at_command_db;
  CHECK(m_c == Approx(sample_of(good, base(), watched.final_time, watched.final_state).margin_db).margin(1e-9));
  CHECK(watched.command_link->command == link::CommandOutcome::received);
  CHECK(watched.command_link->command_time == watched.final_time);

  vehicle::CommandLinkSettings loop = watch;
  loop.in_the_loop = true;
  const auto received = fly(with(hardover(), rate_rule()), 200.0, 0.5, loop);
  CHECK(received.terminated);
  CHECK(received.final_time == without.final_time);

  loop.links = &dead;
  const auto lost = fly(with(hardover(), rate_rule()), 200.0, 0.5, loop);
  CHECK(!lost.terminated);
  CHECK(lost.fts_rule == "rate");
  CHECK(lost.command_link->command == link::CommandOutcome::lost);
  CHECK(std::isnan(lost.command_link->command_time));
  CHECK(lost.final_time > without.final_time + 10);  // it flew on
  bool noted = false;
  for (const auto& e : lost.timeline) noted = noted || e.name == "fts command not received";
  CHECK(noted);

  // The margin that closes the link decides, on either side of the margin at the command.
  loop.links = &good;
  loop.closes_at_db = m_c - 0.01;
  CHECK(fly(with(hardover(), rate_rule()), 200.0, 0.5, loop, false).terminated);
  loop.closes_at_db = m_c + 0.01;
  const auto short_of = fly(with(hardover(), rate_rule()), 200.0, 0.5, loop, false);
  CHECK(!short_of.terminated);
  CHECK(short_of.command_link->command == link::CommandOutcome::lost);
}

TEST_CASE("Command link in the loop: a command due in the antenna's null is retried until it closes") {
  const link::LinkSystem links = cape(10.0, true);
  vehicle::CommandLinkSettings watch;
  watch.links = &links;
  // The tumble without a rule, sampled every 0.05 s: the margin swings by the pattern's 33 dB.
  const auto free = fly(with(hardover(), {}), 140.0, 0.05, watch);
  const auto ruled = fly(with(hardover(), rate_rule()), 200.0, 0.5, {});
  const double t_rule = ruled.fts_time;
  REQUIRE(std::isfinite(t_rule));
  // The first sample after the rule fires with the station in the aft null, and the best margin
  // of the 5 s after it.
  double t_null = NAN, m_null = NAN, m_best = -INFINITY;
  for (const auto& h : free.history) {
    if (h.t <= t_rule || h.t > t_rule + 5) continue;
    const double m = sample_of(links, base(), h.t, h.x).margin_db;
    if (std::isnan(t_null) && m < 0) t_null = h.t, m_null = m;
    if (!std::isnan(t_null)) m_best = std::max(m_best, m);
  }
  REQUIRE(std::isfinite(t_null));
  REQUIRE(m_best > m_null + 20);

  // Due at t_null (the rule's delay), closing only at 10 dB above the null's margin.
  vehicle::CommandLinkSettings loop = watch;
  loop.in_the_loop = true;
  loop.closes_at_db = m_null + 10;
  loop.retry_window = 5;
  loop.retry_step = 0.1;
  const double delay = t_null - t_rule;
  const auto r = fly(with(hardover(), rate_rule(delay)), 200.0, 0.05, loop);
  REQUIRE(r.terminated);
  const link::CommandLinkRecord& c = *r.command_link;
  CHECK(c.margin_at_command_db < loop.closes_at_db);
  const double attempts = (r.final_time - t_null) / loop.retry_step;
  CHECK(attempts >= 1);
  CHECK(std::abs(attempts - std::round(attempts)) < 1e-6);  // on the retry grid
  CHECK(c.command_time == r.final_time);
  // Received where the state's margin closes the link; every earlier attempt did not (the
  // free tumble's history at those times: the same flight until the destruct).
  CHECK(sample_of(links, base(), r.final_time, r.final_state).margin_db >= loop.closes_at_db);
  for (const auto& h : free.history) {
    const double k = (h.t - t_null) / loop.retry_step;
    if (h.t >= t_null - 1e-9 && h.t < r.final_time - 1e-6 && std::abs(k - std::round(k)) < 1e-6)
      CHECK(sample_of(links, base(), h.t, h.x).margin_db < loop.closes_at_db + 1e-3);
  }

  // A retry window that ends before that attempt: the command is lost.
  loop.retry_window = r.final_time - t_null - 0.5 * loop.retry_step;
  const auto lost = fly(with(hardover(), rate_rule(delay)), 200.0, 0.5, loop, false);
  CHECK(!lost.terminated);
  CHECK(lost.command_link->command == link::CommandOutcome::lost);
}
