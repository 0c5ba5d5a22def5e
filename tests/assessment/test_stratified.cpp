// The stratified estimator in the assessment (DESIGN.md sect. 8; Cochran, "Sampling
// Techniques", eqs. 5.1 and 5.6): (1) a 3-stratum problem worked out by hand; (3) unbiasedness
// and interval coverage over many seeds for normal impact clouds over a half-plane population,
// whose Ec is analytic; oversampling the failures narrows the interval per run; (4) the
// sampling-share weighting of older results is reproduced when asked for.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

#include "assessment/assessment.hpp"

using namespace fp;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

/// 100 people/km^2 east of lon0 (deg), 0 west of it, over 20-36 N, 90-70 W in 0.1 deg cells.
analysis::PopulationGrid half_plane(double lon0_deg) {
  const analysis::LatLonGrid g{20 * kDeg, -90 * kDeg, 0.1 * kDeg, 160, 200};
  std::vector<float> d(g.size(), 0.0f);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c)
      if (-90 + 0.1 * c >= lon0_deg - 1e-9) d[static_cast<std::size_t>(r) * g.cols + c] = 100.0f;
  return {g, d};
}

assessment::Settings settings() {
  assessment::Settings s;
  s.groupings = {{true, false, false}};
  s.ship_hazard = false;
  s.casualty_areas["debris"] = 10.0;
  s.risk_points.push_back({"east", {28.0 * kDeg, -79.0 * kDeg}});
  return s;
}

struct Builder {
  assessment::CampaignResults r;
  Builder() {
    r.source_file = "memory";
    r.campaign_name = "strata";
    r.probability_model = "stratified";
    r.pf = 0.1;
    r.pf_source = "stated";
  }
  void stratum(const std::string& label, double p, std::uint64_t runs, bool nominal) {
    r.strata.push_back({label, nominal ? "nominal" : label, nominal ? "nominal" : "ascent", nominal, 0, nominal ? 0.0 : 100.0, p, runs});
  }
  std::uint64_t run(int stratum) {
    const std::uint64_t id = r.runs.size();
    const auto& st = r.strata[static_cast<std::size_t>(stratum)];
    r.runs.push_back({id, stratum, st.mode_name, st.nominal ? "nominal" : "thrust_termination", st.nominal ? INFINITY : 50.0,
                      "impact", stratum, st.probability / static_cast<double>(st.runs)});
    return id;
  }
  void impact(std::uint64_t run, double lat_deg, double lon_deg) {
    r.impacts.push_back({run, "fragment", 5, "debris", 100, lat_deg * kDeg, lon_deg * kDeg, 100, 1e6, 1.0});
  }
};

}  // namespace

TEST_CASE("stratified Ec and its variance, worked out by hand", "[assessment][strata]") {
  // Strata P = 0.9 / 0.06 / 0.04 with 2 / 3 / 2 runs; A_c 10 m^2 on 1e-4 people/m^2: each
  // impact adds 1e-3 casualties. Runs' casualties: nominal {1, 0}, A {2, 0, 1}, B {3, 1} x 1e-3.
  Builder b;
  b.stratum("nominal", 0.9, 2, true);
  b.stratum("A", 0.06, 3, false);
  b.stratum("B", 0.04, 2, false);
  const int counts[] = {1, 0, 2, 0, 1, 3, 1};
  const int strata[] = {0, 0, 1, 1, 1, 2, 2};
  for (int i = 0; i < 7; ++i) {
    const auto id = b.run(strata[i]);
    for (int k = 0; k < counts[i]; ++k) b.impact(id, 27 + 0.3 * i, -80 + 0.2 * k);
  }
  const auto a = assessment::assess(b.r, settings(), half_plane(-90));
  REQUIRE(a.casualty);
  const auto& e = a.casualty->estimate;
  // Ec = 0.9 x 5e-4 + 0.06 x 1e-3 + 0.04 x 2e-3.
  CHECK(e.value == Approx(5.9e-4).epsilon(1e-6));
  CHECK(a.casualty->total == Approx(5.9e-4).epsilon(1e-6));
  // Var = 0.81 x 5e-7 / 2 + 0.0036 x 1e-6 / 3 + 0.0016 x 2e-6 / 2.
  CHECK(e.standard_error == Approx(std::sqrt(2.053e-7)).epsilon(1e-6));
  CHECK(e.upper == Approx(5.9e-4 + 1.959963984540054 * std::sqrt(2.053e-7)).epsilon(1e-6));
  CHECK(e.lower == 0.0);
  CHECK(a.casualty->raw_verdict == "undecided at 95 %");
  REQUIRE(a.strata.size() == 3);
  CHECK(a.strata[1].raw_conditional_ec.value == Approx(1e-3).epsilon(1e-6));
  CHECK(a.strata[1].raw_conditional_ec.standard_error == Approx(std::sqrt(1e-6 / 3)).epsilon(1e-6));
  // B: 2e-3 +- 1.96 x 1e-3 straddles the 1e-3 conditional limit.
  CHECK(a.strata[2].raw_verdict == "undecided at 95 %");
  CHECK(a.strata[2].raw_conditional_ec.lower == Approx(2e-3 - 1.959963984540054e-3).epsilon(1e-6));
  CHECK(a.impacts[0].weight == Approx(0.45));
  CHECK(a.weighting == "stratified");
}

TEST_CASE("the stratified estimate is unbiased and its interval covers", "[assessment][strata]") {
  // Two failure strata (P 0.03 and 0.02) of normal impact clouds, lon ~ N(-80.5, 0.5) and
  // N(-79.5, 0.5) deg, over people east of 80 W: Ec = sum P A_c rho Phi((mu - lon0) / sigma).
  const auto pop = half_plane(-80);
  const double rho = 1e-4, ac = 10;
  const auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double exact = 0.03 * ac * rho * phi(-1.0) + 0.02 * ac * rho * phi(1.0);
  const auto campaign = [&](unsigned seed, std::uint64_t n_nominal, std::uint64_t n_fail) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> lat(28, 0.5), lon(0, 0.5);
    Builder b;
    b.stratum("nominal", 0.95, n_nominal, true);
    b.stratum("A", 0.03, n_fail, false);
    b.stratum("B", 0.02, n_fail, false);
    for (std::uint64_t i = 0; i < n_nominal; ++i) b.run(0);
    for (int s = 1; s <= 2; ++s)
      for (std::uint64_t i = 0; i < n_fail; ++i) b.impact(b.run(s), lat(g), (s == 1 ? -80.5 : -79.5) + lon(g));
    return assessment::assess(b.r, settings(), pop).casualty->estimate;
  };
  const int seeds = 120;
  double sum = 0, se2 = 0;
  int covered = 0;
  for (int k = 0; k < seeds; ++k) {
    const auto e = campaign(static_cast<unsigned>(k + 1), 10, 15);
    sum += e.value;
    se2 += e.standard_error * e.standard_error;
    covered += e.lower <= exact && exact <= e.upper;
  }
  const double mean = sum / seeds, se_of_mean = std::sqrt(se2) / seeds;
  CHECK(std::abs(mean - exact) < 4 * se_of_mean);
  CHECK(covered >= static_cast<int>(0.85 * seeds));
  // The same 40 runs spread in proportion to P (38 nominal, 1 per failure stratum would lose
  // the variance; 36 + 2 + 2) against failures oversampled (10 + 15 + 15): a narrower interval.
  double se_prop = 0, se_over = 0;
  for (int k = 0; k < 40; ++k) {
    se_prop += campaign(static_cast<unsigned>(1000 + k), 36, 2).standard_error;
    se_over += campaign(static_cast<unsigned>(1000 + k), 10, 15).standard_error;
  }
  CHECK(se_over < 0.6 * se_prop);
}

TEST_CASE("the conditional Ec per stratum is the density-based estimator's, the raw beside it", "[assessment][strata]") {
  // Stratum B: impacts lon ~ N(-79.5, 0.5) deg over people east of 80 W, so E[C | B] =
  // A_c rho Phi(1) (the kernel widens the cloud by its bandwidth h: Phi(1 / sqrt(1 + h^2 / sigma^2))
  // moves by under 2 % for h < sigma / 4, which Scott's rule gives 20 points).
  const auto pop = half_plane(-80);
  const double exact_b = 10 * 1e-4 * 0.5 * std::erfc(-1.0 / std::sqrt(2.0));
  double sum = 0, sum2 = 0, raw_sum = 0;
  const int seeds = 40;
  for (int k = 0; k < seeds; ++k) {
    std::mt19937_64 g(static_cast<unsigned>(500 + k));
    std::normal_distribution<double> lat(28, 0.5), lon(0, 0.5);
    Builder b;
    b.stratum("nominal", 0.95, 5, true);
    b.stratum("A", 0.03, 20, false);
    b.stratum("B", 0.02, 20, false);
    for (int i = 0; i < 5; ++i) b.run(0);
    for (int st = 1; st <= 2; ++st)
      for (int i = 0; i < 20; ++i) b.impact(b.run(st), lat(g), (st == 1 ? -80.5 : -79.5) + lon(g));
    const auto a = assessment::assess(b.r, settings(), pop);
    REQUIRE(a.casualty);
    double total = 0;
    for (std::size_t s = 0; s < a.strata.size(); ++s) {
      const auto& st = a.strata[s];
      // A second formulation: the stratum mean of the runs' own smoothed and raw casualties.
      double smoothed = 0, raw = 0;
      for (const auto& r : a.run_info)
        if (r.stratum == static_cast<int>(s)) smoothed += r.casualties_smoothed, raw += r.casualties;
      CHECK(st.conditional_ec.value == Approx(smoothed / st.runs).epsilon(1e-12).margin(1e-300));
      CHECK(st.raw_conditional_ec.value == Approx(raw / st.runs).epsilon(1e-12).margin(1e-300));
      // The primary interval covers every bandwidth's.
      REQUIRE(st.conditional_by_bandwidth.size() == 3);
      for (const auto& e : st.conditional_by_bandwidth) {
        CHECK(st.conditional_ec.lower <= e.lower);
        CHECK(st.conditional_ec.upper >= e.upper);
      }
      total += st.probability * st.conditional_ec.value;
    }
    CHECK(total == Approx(a.casualty->smoothed_estimate.value).epsilon(1e-12));
    CHECK(a.strata[2].verdict == analysis::verdict(a.strata[2].conditional_ec, 1e-3));
    CHECK(a.strata[2].raw_verdict == analysis::verdict(a.strata[2].raw_conditional_ec, 1e-3));
    const double v = a.strata[2].conditional_ec.value;
    sum += v, sum2 += v * v, raw_sum += a.strata[2].raw_conditional_ec.value;
  }
  const double mean = sum / seeds, sd = std::sqrt((sum2 - seeds * mean * mean) / (seeds - 1));
  CHECK(std::abs(mean - exact_b) < 4 * sd / std::sqrt(double(seeds)) + 0.02 * exact_b);
  CHECK(std::abs(raw_sum / seeds - exact_b) < 0.1 * exact_b);
}

TEST_CASE("the casualty part alone finds what the whole assessment finds", "[assessment][strata]") {
  std::mt19937_64 g(77);
  std::normal_distribution<double> lat(28, 0.5), lon(-80, 0.5);
  Builder b;
  b.stratum("nominal", 0.95, 4, true);
  b.stratum("A", 0.03, 12, false);
  b.stratum("B", 0.02, 12, false);
  for (int i = 0; i < 4; ++i) b.run(0);
  for (int st = 1; st <= 2; ++st)
    for (int i = 0; i < 12; ++i) {
      const auto id = b.run(st);
      for (int k = 0; k < 3; ++k) b.impact(id, lat(g), lon(g));
    }
  const auto pop = half_plane(-80);
  const auto whole = assessment::assess(b.r, settings(), pop);
  const auto part = assessment::assess_casualty(b.r, settings(), analysis::PopulationLayers(pop));
  REQUIRE(whole.casualty);
  REQUIRE(part.casualty);
  CHECK(part.casualty->primary.value == whole.casualty->primary.value);
  CHECK(part.casualty->primary.upper == whole.casualty->primary.upper);
  CHECK(part.casualty->estimate.upper == whole.casualty->estimate.upper);
  for (std::size_t k = 0; k < whole.strata.size(); ++k) {
    CHECK(part.strata[k].conditional_ec.upper == whole.strata[k].conditional_ec.upper);
    CHECK(part.strata[k].run_bound == whole.strata[k].run_bound);
  }
  CHECK(part.groups.empty());
}

TEST_CASE("sampling-share weights reproduce the older analysis", "[assessment][strata]") {
  Builder b;
  b.stratum("nominal", 0.9, 2, true);
  b.stratum("A", 0.1, 2, false);
  for (int s : {0, 0, 1, 1}) b.impact(b.run(s), 28, -79);
  auto st = settings();
  st.weighting = assessment::Settings::Weighting::sampling_share;
  const auto a = assessment::assess(b.r, st, half_plane(-90));
  CHECK(a.weighting == "sampling_share");
  CHECK(a.run_weight == 0.25);
  // Ec = 4 impacts x 0.25 x 10 m^2 x 1e-4.
  CHECK(a.casualty->total == Approx(1e-3));
  CHECK(a.casualty->estimate.value == Approx(1e-3));
  CHECK_FALSE(a.notes.empty());
  // A file with no weights at all is analysed the same way, with a note.
  b.r.probability_model.clear();
  b.r.strata.clear();
  const auto old = assessment::assess(b.r, settings(), half_plane(-90));
  CHECK(old.weighting == "sampling_share");
  CHECK(old.casualty->total == Approx(1e-3));
  CHECK_THAT(old.notes.front(), Catch::Contains("predates the probability model"));
}

TEST_CASE("a stratum with probability and no runs leaves the verdict open", "[assessment][strata]") {
  Builder b;
  b.stratum("nominal", 0.9, 2, true);
  b.stratum("A", 0.1, 2, false);
  b.impact(b.run(0), 28.2, -79);
  b.run(0);
  const auto id = b.run(1);
  b.impact(id, 28, -79);
  b.r.runs.back().end = "nan_state";  // the only run of A failed
  b.run(1);
  b.r.runs.back().end = "step_limit";
  const auto a = assessment::assess(b.r, settings(), half_plane(-90));
  CHECK(a.missing_probability == Approx(0.1));
  CHECK(a.casualty->verdict == "undecided (strata without runs)");
  CHECK(a.casualty->raw_verdict == "undecided (strata without runs)");
  CHECK(a.strata[1].errors == 2);
}

TEST_CASE("a sample in which every run gave 0 is bounded by the people within reach", "[assessment][strata]") {
  // All impacts far west of the populated half-plane: every run's casualties are 0, so are the
  // estimate and its standard error, and nobody is within reach: the bound is 0 too.
  {
    Builder b;
    b.stratum("nominal", 0.9, 2, true);
    b.stratum("A", 0.1, 2, false);
    for (int s : {0, 0, 1, 1}) b.impact(b.run(s), 28, -85);
    const auto a = assessment::assess(b.r, settings(), half_plane(-80));
    CHECK(a.casualty->estimate.value == 0.0);
    CHECK(a.strata[1].run_bound == 0.0);
    CHECK(a.casualty->estimate.upper == 0.0);
    CHECK(a.casualty->raw_verdict == "within");
  }
  // Impacts in the last empty cell before the populated half (80.05 W, the edge at 80.0 W): the
  // cell next door, 100 per km^2, is within reach. A run's bound b = A_c D = 10 m^2 x 1e-4 m^-2.
  // With 2 + 2 runs: ln 20 max(0.9 b / 2, 0.1 b / 2) = 1.35e-3, over the 1e-4 limit; with 100
  // nominal and 4 failure runs: ln 20 max(0.9 b / 100, 0.1 b / 4) = 7.5e-5, within it.
  for (const auto& [nominal_runs, failure_runs, expected, verdict] :
       {std::tuple{2, 2, std::log(20.0) * 0.9e-3 / 2, "undecided at 95 %"},
        std::tuple{100, 4, std::log(20.0) * 0.1e-3 / 4, "within"}}) {
    Builder b;
    b.stratum("nominal", 0.9, static_cast<std::uint64_t>(nominal_runs), true);
    b.stratum("A", 0.1, static_cast<std::uint64_t>(failure_runs), false);
    for (int k = 0; k < nominal_runs; ++k) b.impact(b.run(0), 28, -80.05);
    for (int k = 0; k < failure_runs; ++k) b.impact(b.run(1), 28, -80.05);
    const auto a = assessment::assess(b.r, settings(), half_plane(-80));
    CHECK(a.casualty->estimate.value == 0.0);
    CHECK(a.strata[1].run_bound == Approx(1e-3).epsilon(1e-6));
    CHECK(a.casualty->estimate.zero_bound == Approx(expected).epsilon(1e-6));
    CHECK(a.casualty->raw_verdict == verdict);
    CHECK(a.strata[1].raw_conditional_ec.upper == Approx(std::log(20.0) * 1e-3 / failure_runs).epsilon(1e-6));
  }
  // Without a bound an all-zero sample never reads "within".
  CHECK(analysis::verdict({}, 1e-4) == "undecided (every sampled run gives 0)");
  CHECK(analysis::verdict({1e-5, 1e-6, 8e-6, 1.2e-5}, 1e-4) == "within");
}

TEST_CASE("the FTS command link per stratum and mode, worked out by hand", "[assessment][strata][link]") {
  // Stratum A's three runs: least margins 20, 8 and -inf dB (out of every view for 30 s, 2 dB
  // at the least in view); two destructs due, one received (3 dB at the command), one lost
  // (-5 dB: the vehicle flew on, its two impacts 2e-3 casualties). The nominal stratum's two
  // runs hold 30 dB.
  Builder b;
  b.stratum("nominal", 0.9, 2, true);
  b.stratum("A", 0.06, 3, false);
  b.r.link = b.r.link_in_the_loop = true;
  const double least[] = {30, 30, 20, 8, -INFINITY};
  const double at_command[] = {NAN, NAN, NAN, 3, -5};
  const char* outcome[] = {"none", "none", "none", "received", "lost"};
  for (int i = 0; i < 5; ++i) {
    const auto id = b.run(i < 2 ? 0 : 1);
    auto& row = b.r.runs.back();
    row.link_min_margin = least[i];
    row.link_margin_at_command = at_command[i];
    row.link_min_margin_in_view = i == 4 ? 2.0 : least[i];
    row.link_seconds_out_of_view = i == 4 ? 30.0 : 0.0;
    row.fts_command = outcome[i];
    if (i == 4)
      for (int k = 0; k < 2; ++k) b.impact(id, 27.5, -80 + 0.2 * k);
  }
  const auto a = assessment::assess(b.r, settings(), half_plane(-90));
  REQUIRE(a.command_link);
  const auto& c = *a.command_link;
  REQUIRE(c.strata.size() == 2);
  const auto& s = c.strata[1];
  CHECK(s.label == "A");
  CHECK(s.runs == 3);
  CHECK(s.closed_share == Approx(2.0 / 3));
  CHECK(s.worst_case_share == Approx(2.0 / 3));
  CHECK(s.nominal_share == Approx(1.0 / 3));
  CHECK(s.commanded == 2);
  CHECK(s.received_share == Approx(0.5));
  CHECK(s.lost == 1);
  CHECK(s.lost_probability == Approx(0.02));
  CHECK(s.lost_ec == Approx(0.02 * 2e-3));
  CHECK(s.out_of_view_share == Approx(1.0 / 3));
  CHECK(s.worst_run == 4);  // the deepest dropout in view
  CHECK(s.worst_margin == 2.0);
  CHECK(c.strata[0].out_of_view_share == 0.0);
  CHECK(c.strata[0].closed_share == 1.0);
  CHECK(c.strata[0].nominal_share == 1.0);
  CHECK(std::isnan(c.strata[0].received_share));  // nothing commanded
  CHECK(c.lost == 1);
  CHECK(c.lost_ec == Approx(s.lost_ec));
  REQUIRE(a.casualty);
  CHECK(c.lost_ec_share == Approx(1.0));  // the only casualties are the lost run's
  REQUIRE(c.modes.size() == 2);
  CHECK(c.modes[1].phase_name == "all");
  CHECK(c.modes[1].lost_probability == Approx(0.02));
}
