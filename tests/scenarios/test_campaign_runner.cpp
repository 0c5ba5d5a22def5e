// Campaign execution is reproducible and loses nothing: 1 vs 2 threads, two shards vs one run,
// and an interrupted journal (torn last line, as a kill -9 leaves it) resumed to completion all
// give the same records (every field but the wall time, which is not reproducible).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "campaign_fixture.hpp"
#include "scenarios/campaign_runner.hpp"

using namespace fp;
using K = vehicle::Failure::Kind;

namespace {

/// With the FTS command link observed from one isotropic station at the Cape.
scenarios::CampaignContext context() {
  scenarios::FailureModel m;
  m.modes = {test::make_mode("nominal", K::none, 1), test::make_mode("cutoff", K::thrust_termination, 1, 20, 260),
             test::make_mode("breakup", K::breakup, 1, 10, 100)};
  scenarios::CampaignContext c =
      test::ascent_context(m, {{"panels", 4, 1.0, 3.0, 1.0, dispersions::Uniform(5.0, 30.0)}}, 77);
  auto links = std::make_shared<link::LinkSystem>();
  links->stations.push_back(
      link::GroundStation::at("cape", {0.497, -1.4062, 10.0}, earth::Ellipsoid::wgs84()));
  link::LinkDefinition l;
  l.station = 0;
  l.budget.frequency_hz = 425e6;
  l.budget.eirp_dbw = 10;
  l.budget.threshold_dbm = -107;
  links->links.push_back(l);
  c.links = links;
  c.command_link.sample_interval = 0.5;
  return c;
}

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fp_runner_" + name)).string();
}

std::map<std::uint64_t, scenarios::RunRecord> run(const std::string& name, unsigned threads, std::uint64_t shard = 0,
                                                  std::uint64_t shards = 1, std::uint64_t runs = 18) {
  const std::string path = temp(name);
  std::filesystem::remove(path);
  {
    scenarios::JournalWriter j(path);
    scenarios::RunnerOptions o;
    o.runs = runs;
    o.threads = threads;
    o.shard = shard;
    o.shard_count = shards;
    o.batch = 4;
    std::atomic<bool> stop{false};
    scenarios::run_campaign(context(), o, {}, j, stop);
  }
  return scenarios::read_journal(path);
}

void same(const std::map<std::uint64_t, scenarios::RunRecord>& a, const std::map<std::uint64_t, scenarios::RunRecord>& b) {
  REQUIRE(a.size() == b.size());
  for (const auto& [id, ra] : a) {
    const auto& rb = b.at(id);
    scenarios::RunRecord x = ra, y = rb;
    x.wall_time = y.wall_time = 0.0;
    CHECK(scenarios::journal_line(x) == scenarios::journal_line(y));
  }
}

}  // namespace

TEST_CASE("journal lines read back exactly") {
  const auto rec = scenarios::fly_run(context(), 3);
  REQUIRE(rec.command_link);
  CHECK(rec.command_link->samples > 100);
  scenarios::RunRecord back;
  REQUIRE(scenarios::parse_journal_line(scenarios::journal_line(rec), back));
  CHECK(scenarios::journal_line(back) == scenarios::journal_line(rec));
  std::string torn = scenarios::journal_line(rec);
  torn.resize(torn.size() / 2);
  CHECK_FALSE(scenarios::parse_journal_line(torn, back));
}

TEST_CASE("1 and 2 threads give identical records; so do two shards merged") {
  const auto one = run("t1", 1);
  const auto two = run("t2", 2);
  REQUIRE(one.size() == 18);
  same(one, two);
  auto s0 = run("s0", 2, 0, 2), s1 = run("s1", 2, 1, 2);
  CHECK(s0.size() == 9);
  s0.merge(s1);
  same(one, s0);
}

TEST_CASE("a torn journal (kill -9) resumed gives the uninterrupted result") {
  const auto full = run("full", 2);
  const std::string path = temp("torn");
  {
    std::ifstream in(temp("full"));
    std::ofstream out(path);
    std::string line;
    for (int i = 0; i < 7 && std::getline(in, line); ++i) out << line << "\n";
    std::getline(in, line);
    out << line.substr(0, line.size() / 3);  // a write cut by the kill
  }
  const auto partial = scenarios::read_journal(path);
  CHECK(partial.size() == 7);
  std::set<std::uint64_t> done;
  for (const auto& [id, r] : partial) done.insert(id);
  {
    scenarios::JournalWriter j(path);  // cuts the torn line
    scenarios::RunnerOptions o;
    o.runs = 18;
    o.threads = 2;
    o.batch = 4;
    std::atomic<bool> stop{false};
    const auto s = scenarios::run_campaign(context(), o, done, j, stop);
    CHECK(s.progress.done == 11);
  }
  same(full, scenarios::read_journal(path));
}
