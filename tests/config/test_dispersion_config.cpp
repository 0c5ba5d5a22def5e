// Campaign dispersions read from YAML and applied to the base mission: list items by index or
// name; the applied values follow their distributions (mean and variance over many runs) and
// land where the key path says, in the file's units; the loaded propellant stays nominal when
// the Isp is dispersed; invalid dispersions are refused at load with their key path; a run whose
// draw the mission refuses is recorded as failed with the reason, not thrown.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

#include "config/campaign_config.hpp"
#include "config/config_error.hpp"
#include "config/launch_config.hpp"
#include "config/overrides.hpp"
#include "scenarios/run_flight.hpp"

using namespace fp;
using Catch::Contains;

namespace {

std::string campaign_file(const std::string& name, const std::string& body) {
  const auto path = std::filesystem::temp_directory_path() / ("fp_disp_" + name + ".yaml");
  std::ofstream(path) << "campaign:\n  mission: " << FOOTPRINT_SOURCE_DIR << "/configs/delta2-ascent.yaml\n"
                      << "  runs: 10\n  seed: 5\n  failures:\n    - {name: nominal, kind: none, weight: 1}\n"
                      << body;
  return path.string();
}

config::ConfigError error_of(const std::string& body) {
  try {
    config::load_campaign(campaign_file("bad", body));
  } catch (const config::ConfigError& e) {
    return e;
  }
  FAIL("no ConfigError");
  throw;
}

}  // namespace

TEST_CASE("key paths address list items by index or by name") {
  YAML::Node root = YAML::Load("v: {elements: [{name: a, m: 1}, {name: b, m: [5, 6]}]}");
  const auto paths = config::apply_overrides(root, {"v.elements[b].m[1]=7", "v.elements[0].m=2", "v.new.key=3"});
  CHECK(paths == std::vector<std::string>{"v.elements[1].m[1]", "v.elements[0].m", "v.new.key"});
  CHECK(root["v"]["elements"][1]["m"][1].as<double>() == 7.0);
  CHECK(root["v"]["elements"][0]["m"].as<double>() == 2.0);
  CHECK(root["v"]["new"]["key"].as<double>() == 3.0);
  CHECK_THROWS_WITH(config::apply_overrides(root, {"v.elements[c].m=1"}), Contains("has no item [c]"));
  CHECK_THROWS_WITH(config::apply_overrides(root, {"v.elements[9].m=1"}), Contains("2 items"));
  CHECK_THROWS_WITH(config::apply_overrides(root, {"v.elements[0].m[0]=1"}), Contains("is not a list"));
  const auto found = config::find_key_path(root, "v.elements[b].m[0]");
  REQUIRE(found);
  CHECK(found->second == "v.elements[1].m[0]");
  CHECK(found->first.as<double>() == 5.0);
  CHECK_FALSE(config::find_key_path(root, "v.elements[a].missing"));
}

TEST_CASE("dispersed values follow their distributions and land on their key paths") {
  const config::CampaignSpec c = config::load_campaign(campaign_file("good", R"(  dispersions:
    - {key: "vehicle.elements[first_stage].motor.isp", relative: {normal: [0, 0.01]}}
    - {key: "launch.attitude_deg.yaw", absolute: {uniform: [-1, 1]}}
    - {key: environment.atmosphere.density_scale, value: {truncated_normal: [1, 0.1, 0.8, 1.2]}}
    - {key: launch.window_offset, value: {uniform: [0, 600]}}
)"));
  REQUIRE(c.dispersions.keys.size() == 4);
  CHECK(c.dispersions.keys[0].dispersion.key_path == "vehicle.elements[3].motor.isp");
  CHECK(c.dispersions.keys[0].nominal == 302.0);
  CHECK(c.dispersions.columns() == std::vector<std::string>{"vehicle.elements[3].motor.isp", "launch.attitude_deg.yaw",
                                                             "environment.atmosphere.density_scale", "launch.window_offset"});
  const auto& motors = c.mission.vehicle.motors;
  std::size_t first = 0;
  while (motors[first].spec.name != "first_stage") ++first;
  const int n = 600;
  double sum = 0, sum2 = 0, ymax = -9, ymin = 9;
  for (int run = 0; run < n; ++run) {
    const auto dm = scenarios::disperse(c.dispersions, c.mission, c.seed, static_cast<std::uint64_t>(run));
    const double isp = dm.values[0];
    sum += isp;
    sum2 += isp * isp;
    CHECK(dm.spec.vehicle.motors[first].spec.isp_vacuum == isp);
    // The tank holds the nominal propellant whatever the Isp (it was resolved before dispersing).
    CHECK(dm.spec.vehicle.motors[first].propellant_mass == motors[first].propellant_mass);
    CHECK(dm.spec.attitude.yaw == Approx(dm.values[1] * std::numbers::pi / 180).epsilon(1e-15));  // deg in the file
    ymax = std::max(ymax, dm.values[1] - 85.0);  // the nominal (85 deg) plus a uniform(-1, 1) draw
    ymin = std::min(ymin, dm.values[1] - 85.0);
    CHECK(dm.spec.mission.environment.atmosphere.density_scale == dm.values[2]);
    CHECK(dm.values[2] >= 0.8);
    CHECK(dm.values[2] <= 1.2);
    const double shift = ((dm.spec.mission.epoch.tt1 - c.mission.mission.epoch.tt1) +
                          (dm.spec.mission.epoch.tt2 - c.mission.mission.epoch.tt2)) * 86400.0;
    CHECK(shift == Approx(dm.values[3]).margin(1e-4));  // Julian-date resolution
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::abs(mean - 302.0) < 4 * 3.02 / std::sqrt(n));
  CHECK(sd == Approx(3.02).epsilon(0.12));  // chi-square: 4 sigma of sd at n = 600 is 11.5 %
  CHECK(ymax > 0.97);  // the uniform(-1, 1) range is covered: P(max < 0.97) = 0.985^600 = 1e-4
  CHECK(ymax <= 1.0);
  CHECK(ymin < -0.97);
  CHECK(ymin >= -1.0);
  // A pure function of (seed, run).
  const auto a = scenarios::disperse(c.dispersions, c.mission, c.seed, 17);
  const auto b = scenarios::disperse(c.dispersions, c.mission, c.seed, 17);
  CHECK(a.values == b.values);
}

TEST_CASE("thrust and wind dispersions: every copy of a ring, the stated columns") {
  const config::CampaignSpec c = config::load_campaign(campaign_file("typed", R"(  thrust:
    - {motor: strap_on, scale: {normal: [1, 0.01]}}
    - {motor: first_stage, stretch: {uniform: [0.99, 1.01]}, noise: {sigma: 0.01, correlation_time: 4}}
  wind: {scale: {uniform: [0.5, 1.5]}, rotation_deg: {normal: [0, 10]}, noise: {sigma: 2}}
)"));
  REQUIRE(c.dispersions.thrust.size() == 5);
  CHECK(c.dispersions.columns() == std::vector<std::string>{"thrust.strap_on_1.scale", "thrust.strap_on_2.scale",
                                                             "thrust.strap_on_3.scale", "thrust.strap_on_4.scale",
                                                             "thrust.first_stage.stretch", "wind.scale", "wind.rotation"});
  const auto dm = scenarios::disperse(c.dispersions, c.mission, c.seed, 3);
  CHECK(dm.values[0] != dm.values[1]);  // each strap-on its own draw
  CHECK_FALSE(dm.spec.mission.environment.wind.empty());
}

TEST_CASE("invalid dispersions are refused at load, naming the key path") {
  CHECK_THAT(std::string(error_of("  dispersions:\n    - {key: vehicle.drag_scale, relative: {normal: [0, 0.1]}}\n").what()), Contains("can only be dispersed with value"));
  CHECK_THAT(std::string(error_of("  dispersions:\n    - {key: vehicle.name, relative: {normal: [0, 0.1]}}\n").what()), Contains("not a number"));
  CHECK_THAT(std::string(error_of("  dispersions:\n    - {key: vehicle.drag_scal, value: {normal: [1, 0.1]}}\n").what()), Contains("vehicle.drag_scal"));
  CHECK_THAT(std::string(error_of("  dispersions:\n    - {key: \"vehicle.elements[nope].motor.isp\", relative: {normal: [0, 1]}}\n").what()), Contains("has no item [nope]"));
  CHECK_THAT(std::string(error_of("  dispersions:\n    - {key: launch.site, relative: {normal: [0, 1]}, absolute: {normal: [0, 1]}}\n").what()), Contains("give one of"));
  CHECK_THAT(std::string(error_of("  thrust:\n    - {motor: third_stage, scale: {normal: [1, 0.1]}}\n").what()), Contains("no motor 'third_stage'"));
  const config::ConfigError e = error_of("  dispersions:\n    - {key: vehicle.drag_scale, value: {normal: [1]}}\n");
  CHECK(e.where().line == 8);  // the dispersion's own line
  CHECK(e.key_path() == "campaign.dispersions[0].value.normal");
}

TEST_CASE("a run whose draw the mission refuses is recorded as failed, with the key path") {
  const config::CampaignSpec c = config::load_campaign(campaign_file("negative", R"(  dispersions:
    - {key: "vehicle.elements[first_stage].parts[0].shell.mass", absolute: {uniform: [-2e4, -1e4]}}
)"));
  scenarios::CampaignContext ctx = scenarios::campaign_context(c.mission);
  ctx.failures = c.failures;
  ctx.dispersions = c.dispersions;
  ctx.seed = c.seed;
  const scenarios::RunRecord r = scenarios::fly_run(ctx, 0);
  CHECK(r.end == "error");
  CHECK_THAT(r.reason, Contains("vehicle.elements[3].parts[0].shell.mass"));
  CHECK(r.impacts.empty());
  // What it drew is recorded, so the run has its row in the runs table like any other.
  REQUIRE(r.dispersed.size() == 1);
  CHECK(r.dispersed[0] == scenarios::draw_values(c.dispersions, c.seed, 0)[0]);
  CHECK(r.dispersed[0] < 0.0);
}

TEST_CASE("a dispersed mission read from a pooled tree equals a fresh parse, whatever the tree held before") {
  // The runs' rebuilds share scanned trees (a pool, any thread): each must give what reading the
  // file with the run's values set gives, after any other runs, a refused draw among them, and
  // on two threads at once.
  const config::CampaignSpec c = config::load_campaign(campaign_file("pool", R"(  dispersions:
    - {key: "vehicle.elements[first_stage].motor.isp", relative: {normal: [0, 0.01]}}
    - {key: "vehicle.elements[first_stage].parts[0].shell.mass", relative: {normal: [0, 0.02]}}
    - {key: environment.atmosphere.density_scale, value: {truncated_normal: [1, 0.1, 0.8, 1.2]}}
)"));
  const std::string path = std::string(FOOTPRINT_SOURCE_DIR) + "/configs/delta2-ascent.yaml";
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fresh = [&](const std::vector<double>& v) {
    std::vector<std::string> o;
    for (std::size_t k = 0; k < v.size(); ++k) {
      char b[40];
      std::snprintf(b, sizeof b, "=%.17g", v[k]);
      o.push_back(c.dispersions.keys[k].dispersion.key_path + b);
    }
    config::ParseOptions options;
    options.dispersed = true;
    return config::parse_launch(text, path, FOOTPRINT_SOURCE_DIR "/configs", o, nullptr, options);
  };
  // (The fresh parse lacks the campaign's fixed loads, the nominal propellant of each motor the
  // file leaves to its burn; those are held to the nominal's instead.)
  auto same = [&](const vehicle::LaunchSpec& a, const vehicle::LaunchSpec& b) {
    bool ok = a.mission.environment.atmosphere.density_scale == b.mission.environment.atmosphere.density_scale &&
              a.vehicle.motors.size() == b.vehicle.motors.size() && a.vehicle.elements.size() == b.vehicle.elements.size();
    for (std::size_t m = 0; ok && m < a.vehicle.motors.size(); ++m)
      ok = a.vehicle.motors[m].spec.isp_vacuum == b.vehicle.motors[m].spec.isp_vacuum &&
           a.vehicle.motors[m].propellant_mass == c.mission.vehicle.motors[m].propellant_mass;
    // The structure: the stack's mass moments with its tanks empty.
    const std::vector<mass::PropellantState> empty(a.vehicle.stack.tank_count());
    return ok && a.vehicle.stack.tank_count() == b.vehicle.stack.tank_count() &&
           a.vehicle.stack.moments(empty).mass == b.vehicle.stack.moments(empty).mass &&
           a.vehicle.stack.moments(empty).inertia == b.vehicle.stack.moments(empty).inertia;
  };
  // Run 3 after the others and after a refused draw (a negative shell mass: the tree goes back
  // to the pool with the refused value in it, and the next rebuild overwrites it).
  std::vector<std::pair<std::string, double>> refused;
  for (const auto& k : c.dispersions.keys) refused.emplace_back(k.dispersion.key_path, k.nominal);
  refused[1].second = -1.0;
  CHECK_THROWS(c.dispersions.rebuild(refused));
  for (std::uint64_t run = 0; run < 8; ++run) {
    const auto values = scenarios::draw_values(c.dispersions, c.seed, run);
    const auto pooled = scenarios::disperse(c.dispersions, c.mission, c.seed, run);
    CHECK(pooled.values == values);
    CHECK(same(pooled.spec, fresh(values)));
  }
  // Two threads rebuilding at once each get their own run's mission.
  std::vector<vehicle::LaunchSpec> got(40);
  auto work = [&](std::uint64_t first) {
    for (std::uint64_t run = first; run < got.size(); run += 2) got[run] = scenarios::disperse(c.dispersions, c.mission, c.seed, run).spec;
  };
  std::thread t0(work, 0), t1(work, 1);
  t0.join();
  t1.join();
  for (std::uint64_t run = 0; run < got.size(); run += 7) CHECK(same(got[run], fresh(scenarios::draw_values(c.dispersions, c.seed, run))));
}

TEST_CASE("correlated draws: the copula's correlation, the marginals kept, refused matrices") {
  // A solid motor's burn-rate trade-off: thrust scale and burn-time stretch, each N(1, 2 %), with
  // correlation -0.97, so the total impulse (scale x stretch) varies by only
  // sigma_I = 2 % sqrt(2 (1 - 0.97)) = 0.49 %; and a uniform key correlated with a normal one.
  const config::CampaignSpec c = config::load_campaign(campaign_file("corr", R"(  dispersions:
    - {key: "vehicle.elements[first_stage].motor.isp", relative: {normal: [0, 0.01]}}
    - {key: launch.window_offset, value: {uniform: [0, 600]}}
  thrust:
    - {motor: strap_on, scale: {normal: [1, 0.02]}, stretch: {normal: [1, 0.02]}}
  correlations:
    - {values: [thrust.strap_on_1.scale, thrust.strap_on_1.stretch], matrix: [[1, -0.97], [-0.97, 1]]}
    - {values: ["vehicle.elements[first_stage].motor.isp", launch.window_offset], matrix: [[1, 0.8], [0.8, 1]]}
)"));
  REQUIRE(c.dispersions.correlations.size() == 2);
  const int n = 4000;
  double s[6] = {0, 0, 0, 0, 0, 0}, impulse = 0, impulse2 = 0;
  double rank_sum = 0;
  std::vector<double> isp, window;
  for (int run = 0; run < n; ++run) {
    const auto v = scenarios::draw_values(c.dispersions, c.seed, static_cast<std::uint64_t>(run));
    // columns: isp, window, strap_on_1 scale, stretch, strap_on_2 scale, stretch, ...
    const double a = v[2], b = v[3];
    s[0] += a, s[1] += b, s[2] += a * a, s[3] += b * b, s[4] += a * b;
    impulse += a * b, impulse2 += a * b * a * b;
    isp.push_back(v[0]);
    window.push_back(v[1]);
    CHECK(v[1] >= 0.0);
    CHECK(v[1] <= 600.0);
  }
  const double ma = s[0] / n, mb = s[1] / n, va = s[2] / n - ma * ma, vb = s[3] / n - mb * mb;
  const double rho = (s[4] / n - ma * mb) / std::sqrt(va * vb);
  CHECK(rho == Approx(-0.97).margin(0.005));            // SE of r near -0.97 at n = 4000: ~1e-3
  CHECK(std::sqrt(va) == Approx(0.02).epsilon(0.05));   // the marginals keep their sigma
  CHECK(std::sqrt(vb) == Approx(0.02).epsilon(0.05));
  const double mi = impulse / n, si = std::sqrt(impulse2 / n - mi * mi);
  CHECK(si == Approx(0.02 * std::sqrt(2 * 0.03)).epsilon(0.08));
  // A uniform marginal stays uniform (mean 300, sd 600 / sqrt 12) and the pair's normal scores
  // have correlation 0.8: the Spearman rank correlation of a Gaussian copula is
  // (6 / pi) asin(0.8 / 2) = 0.786.
  double wm = 0, wv = 0;
  for (double w : window) wm += w / n;
  for (double w : window) wv += (w - wm) * (w - wm) / n;
  CHECK(wm == Approx(300).epsilon(0.03));
  CHECK(std::sqrt(wv) == Approx(600 / std::sqrt(12.0)).epsilon(0.03));
  auto ranks = [](const std::vector<double>& x) {
    std::vector<std::size_t> idx(x.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](std::size_t p, std::size_t q) { return x[p] < x[q]; });
    std::vector<double> r(x.size());
    for (std::size_t i = 0; i < idx.size(); ++i) r[idx[i]] = static_cast<double>(i);
    return r;
  };
  const auto ri = ranks(isp), rw = ranks(window);
  const double mr = (n - 1) / 2.0;
  double cov = 0, var = 0;
  for (int i = 0; i < n; ++i) cov += (ri[i] - mr) * (rw[i] - mr), var += (ri[i] - mr) * (ri[i] - mr);
  rank_sum = cov / var;
  CHECK(rank_sum == Approx(6 / M_PI * std::asin(0.4)).margin(0.02));
  // The first value of a group is drawn exactly as without the group; other strap-ons untouched.
  const config::CampaignSpec plain = config::load_campaign(campaign_file("plain", R"(  dispersions:
    - {key: "vehicle.elements[first_stage].motor.isp", relative: {normal: [0, 0.01]}}
    - {key: launch.window_offset, value: {uniform: [0, 600]}}
  thrust:
    - {motor: strap_on, scale: {normal: [1, 0.02]}, stretch: {normal: [1, 0.02]}}
)"));
  const auto p = scenarios::draw_values(plain.dispersions, c.seed, 9), q = scenarios::draw_values(c.dispersions, c.seed, 9);
  CHECK(p[0] == q[0]);
  CHECK(p[2] == q[2]);
  CHECK(p[3] != q[3]);
  for (std::size_t k = 4; k < p.size(); ++k) CHECK(p[k] == q[k]);
  // Refused: not positive definite, not symmetric, unknown values, a value in two groups.
  CHECK_THAT(std::string(error_of("  thrust:\n    - {motor: first_stage, scale: {normal: [1, 0.01]}, stretch: {normal: [1, 0.01]}}\n"
                                  "  dispersions:\n    - {key: vehicle.drag_scale, value: {normal: [1, 0.05]}}\n"
                                  "  correlations:\n    - {values: [thrust.first_stage.scale, thrust.first_stage.stretch, vehicle.drag_scale], "
                                  "matrix: [[1, 0.9, -0.9], [0.9, 1, 0.9], [-0.9, 0.9, 1]]}\n").what()),
             Contains("not positive definite (its leading 3 x 3 minor)"));
  CHECK_THAT(std::string(error_of("  thrust:\n    - {motor: first_stage, scale: {normal: [1, 0.01]}, stretch: {normal: [1, 0.01]}}\n"
                                  "  correlations:\n    - {values: [thrust.first_stage.scale, thrust.first_stage.stretch], matrix: [[1, 0.5], [0.4, 1]]}\n").what()),
             Contains("not symmetric"));
  CHECK_THAT(std::string(error_of("  thrust:\n    - {motor: first_stage, scale: {normal: [1, 0.01]}}\n"
                                  "  correlations:\n    - {values: [thrust.first_stage.scale, wind.scale], matrix: [[1, 0.5], [0.5, 1]]}\n").what()),
             Contains("'wind.scale' is no dispersed value"));
}
