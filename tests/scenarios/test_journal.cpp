// The journal finds what a disk fault, a bad copy or a second writer does to it: a
// flipped digit in an impact, a dispersed value or the end text, random bit flips, a run id
// outside the campaign or its shard, a second different record of a run. Each such record is
// dropped (its run is flown again on resume), identical repeats are harmless, and compaction
// leaves the accepted records only. Records here are synthetic: the journal does not care
// what flew them.
#include <catch2/catch.hpp>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "scenarios/journal.hpp"

using namespace fp;

namespace {

scenarios::RunRecord record(std::uint64_t run) {
  scenarios::RunRecord r;
  r.run = run;
  r.mode = static_cast<int>(run % 3);
  r.mode_name = "mode" + std::to_string(r.mode);
  r.failure.time = 10.0 + 0.37 * run;
  r.end = "impact";
  r.wall_time = 0.25;
  r.steps = 100 + static_cast<std::int64_t>(run);
  r.dispersed = {1.0 + 1e-3 * run, -0.5};
  if (run % 4 == 1) {  // terminated by a destruct line 2 s before it broke up
    r.end = "terminated";
    r.fts_rule = "destruct_line north limit";
    r.fts_time = 90.125 + run;
  }
  if (run % 3 != 0) {  // a campaign's command link: one with no transmitter in view at some sample
    link::CommandLinkRecord c;
    c.min_margin_db = run % 3 == 1 ? -INFINITY : 4.0625 + run;
    c.min_margin_time = 12.5 + run;
    c.first_below_nominal = 3.0 + run;
    c.seconds_below_nominal = 7.5;
    c.seconds_below_worst = 0.5 * run;
    c.margin_at_command_db = r.fts_rule.empty() ? NAN : 1.0 / 3.0;
    c.command = r.fts_rule.empty() ? link::CommandOutcome::none : link::CommandOutcome::lost;
    c.samples = 400 + static_cast<long>(run);
    c.min_in_view_margin_db = 5.25 + run;
    c.min_in_view_time = 13.5;
    c.seconds_out_of_view = run % 3 == 1 ? 4.5 : 0.0;
    r.command_link = c;
  }
  for (int k = 0; k < 2; ++k) {
    scenarios::Impact im;
    im.body_id = k;
    im.body_name = k ? "first_stage" : "vehicle";
    im.t = 100.0 + run + k;
    im.latitude = 0.4958 + 1e-4 * run;
    im.longitude = -1.4 - 1e-4 * k;
    im.r_g = {913000.0 + run, -5530000.0, 3020000.0};
    im.mass = 1234.5;
    r.impacts.push_back(im);
  }
  return r;
}

std::string temp(const std::string& name) { return (std::filesystem::temp_directory_path() / ("fp_journal_" + name)).string(); }

/// A journal of `runs` synthetic records, as lines, header first.
std::vector<std::string> lines(std::uint64_t runs) {
  std::vector<std::string> out{scenarios::journal_header("0123456789abcdef")};
  for (std::uint64_t i = 0; i < runs; ++i) out.push_back(scenarios::journal_line(record(i)));
  return out;
}

std::string write(const std::string& name, const std::vector<std::string>& ls) {
  const std::string path = temp(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (const auto& l : ls) out << l;
  return path;
}

/// Changes the first digit after `field` in a line to another digit.
std::string flip_digit_after(std::string line, const std::string& field) {
  std::size_t at = line.find(field);
  REQUIRE(at != std::string::npos);
  at = line.find_first_of("123456789", at + field.size());
  line[at] = line[at] == '9' ? '8' : static_cast<char>(line[at] + 1);
  return line;
}

}  // namespace

TEST_CASE("CRC-32C is the Castagnoli check") {
  CHECK(scenarios::crc32c("123456789") == 0xe3069283u);  // the standard check value (RFC 3720)
  CHECK(scenarios::crc32c("") == 0u);
}

TEST_CASE("a clean journal reads back every record exactly") {
  const std::string path = write("clean", lines(20));
  const auto index = scenarios::index_journal(path, {20, 0, 1});
  CHECK(index.records.size() == 20);
  CHECK(index.dropped() == 0);
  CHECK(index.summary().empty());
  const auto all = scenarios::read_journal(path, {20, 0, 1});
  for (const auto& [id, r] : all) {
    CHECK(scenarios::journal_line(r) == scenarios::journal_line(record(id)));
    CHECK(r.fts_rule == record(id).fts_rule);
    CHECK((r.fts_time == record(id).fts_time || (std::isnan(r.fts_time) && std::isnan(record(id).fts_time))));
    const scenarios::RunRecord expected = record(id);
    REQUIRE(r.command_link.has_value() == expected.command_link.has_value());
    if (r.command_link) {
      const link::CommandLinkRecord &c = *r.command_link, &e = *expected.command_link;
      CHECK(c.min_margin_db == e.min_margin_db);  // -inf too
      CHECK(c.min_margin_time == e.min_margin_time);
      CHECK(std::isnan(c.first_below_worst));
      CHECK(c.seconds_below_worst == e.seconds_below_worst);
      CHECK((c.margin_at_command_db == e.margin_at_command_db || std::isnan(e.margin_at_command_db)));
      CHECK(c.command == e.command);
      CHECK(c.samples == e.samples);
      CHECK(c.min_in_view_margin_db == e.min_in_view_margin_db);
      CHECK(c.seconds_out_of_view == e.seconds_out_of_view);
    }
  }
  CHECK(index.records.at(7).check == scenarios::journal_check(record(7)));
}

TEST_CASE("a changed digit in an impact, a dispersed value or the end text fails the record's check") {
  auto ls = lines(20);
  std::ostringstream lat;
  lat.precision(17);
  lat << record(3).impacts[0].latitude;
  ls[1 + 3] = flip_digit_after(ls[1 + 3], lat.str().substr(0, 4));  // the latitude of run 3's first impact
  ls[1 + 8] = flip_digit_after(ls[1 + 8], "\t2\t1.");  // the first of its two dispersed values
  std::string& end = ls[1 + 11];
  end.replace(end.find("\timpact\t"), 8, "\timpacu\t");
  const auto index = scenarios::index_journal(write("digits", ls), {20, 0, 1});
  CHECK(index.failed_check == 3);
  CHECK(index.records.size() == 17);
  for (std::uint64_t id : {3, 8, 11}) CHECK(index.records.count(id) == 0);
  CHECK(index.summary().find("3 records dropped: 3 fail their check") == 0);
}

TEST_CASE("random bit flips in three records are all found") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    auto ls = lines(20);
    std::vector<std::size_t> hit;
    while (hit.size() < 3) {
      const std::size_t k = 1 + rng() % 20;
      if (std::find(hit.begin(), hit.end(), k) != hit.end()) continue;
      std::string& l = ls[k];
      const std::size_t at = rng() % (l.size() - 1);  // not the newline itself
      const char flipped = static_cast<char>(l[at] ^ (1 << (rng() % 8)));
      if (flipped == '\n') continue;  // would split the line in two: a different fault
      l[at] = flipped;
      hit.push_back(k);
    }
    const auto index = scenarios::index_journal(write("flips", ls), {20, 0, 1});
    REQUIRE(index.failed_check == 3);
    REQUIRE(index.records.size() == 17);
  }
}

TEST_CASE("run ids outside the campaign or the shard are refused") {
  auto ls = lines(20);
  ls.push_back(scenarios::journal_line(record(93)));  // a valid record of a run a 20-run campaign has not
  const std::string path = write("scope", ls);
  const auto all = scenarios::index_journal(path, {20, 0, 1});
  CHECK(all.out_of_scope == 1);
  CHECK(all.records.size() == 20);
  const auto shard = scenarios::index_journal(path, {20, 1, 2});  // shard 1/2 holds the odd runs only
  CHECK(shard.out_of_scope == 11);
  CHECK(shard.records.size() == 10);
  CHECK(shard.records.begin()->first == 1);
}

TEST_CASE("two different records of a run: none is kept; an identical repeat is harmless") {
  auto ls = lines(20);
  scenarios::RunRecord other = record(5);
  other.impacts[1].t += 1e-9;
  ls.push_back(scenarios::journal_line(other));
  ls.push_back(scenarios::journal_line(other));  // and a third record of run 5
  ls.push_back(ls[1 + 6]);                      // the very same record of run 6 again
  const std::string path = write("twice", ls);
  const auto index = scenarios::index_journal(path, {20, 0, 1});
  CHECK(index.records.count(5) == 0);
  CHECK(index.records.count(6) == 1);
  CHECK(index.records.size() == 19);
  CHECK(index.conflicting == std::vector<std::uint64_t>{5});
  CHECK(index.conflicting_records == 3);
  CHECK(index.repeated == 1);
  CHECK(index.dropped() == 3);
  CHECK(index.summary().find("3 of 1 run with differing records (run 5; none kept)") != std::string::npos);

  SECTION("compaction keeps the header and the accepted records, and sets the others aside") {
    const std::string rejected = temp("twice.rejected");
    std::filesystem::remove(rejected);
    scenarios::compact_journal(path, index, rejected);
    const auto again = scenarios::index_journal(path, {20, 0, 1});
    CHECK(again.records.size() == 19);
    CHECK(again.dropped() == 0);
    CHECK(again.repeated == 0);
    CHECK_NOTHROW(scenarios::check_journal_header(path, "0123456789abcdef"));
    std::ifstream in(rejected);
    std::string l;
    int n = 0;
    while (std::getline(in, l)) ++n;
    CHECK(n == 4);  // run 5 three times, the repeat of run 6
    // Run 5 flown again: its one record is now taken.
    {
      scenarios::JournalWriter w(path);
      w.append(record(5));
      w.flush();
    }
    CHECK(scenarios::index_journal(path, {20, 0, 1}).records.size() == 20);
  }
}

TEST_CASE("a torn last line is not a dropped record; a journal changed between index and read is found") {
  auto ls = lines(20);
  ls.back().resize(ls.back().size() / 2);
  const std::string path = write("torn", ls);
  const auto index = scenarios::index_journal(path, {20, 0, 1});
  CHECK(index.torn_tail);
  CHECK(index.dropped() == 0);
  CHECK(index.records.size() == 19);

  const std::string changed = write("changed", lines(20));
  const auto before = scenarios::index_journal(changed, {20, 0, 1});
  auto ls2 = lines(20);
  ls2[1 + 4] = flip_digit_after(ls2[1 + 4], "\t104\t");  // the first digit after run 4's step count: its dispersed count
  write("changed", ls2);
  CHECK_THROWS_WITH(scenarios::for_each_record(changed, before.records, [](const scenarios::RunRecord&) {}),
                    Catch::Contains("changed while it was being read (run 4)"));
}

TEST_CASE("headers: the campaign's key, another campaign, the format without checks") {
  const std::string path = write("header", lines(2));
  CHECK_NOTHROW(scenarios::check_journal_header(path, "0123456789abcdef"));
  CHECK_THROWS_WITH(scenarios::check_journal_header(path, "fedcba9876543210"), Catch::Contains("belongs to another campaign"));
  const std::string old = write("old", {"H\t0123456789abcdef\n"});
  CHECK_THROWS_WITH(scenarios::check_journal_header(old, "0123456789abcdef"), Catch::Contains("older footprint, without a check per record"));
  const std::string before_fts = write("fpj2", {"FPJ2\t0123456789abcdef\n"});
  CHECK_THROWS_WITH(scenarios::check_journal_header(before_fts, "0123456789abcdef"), Catch::Contains("without the FTS rule of each run"));
}

TEST_CASE("a repeat of a record that then conflicts counts with the conflict, whatever the order") {
  auto ls = lines(4);
  scenarios::RunRecord other = record(2);
  other.wall_time += 1.0;
  ls.push_back(ls[1 + 2]);                      // A again
  ls.push_back(scenarios::journal_line(other));  // then B
  const auto index = scenarios::index_journal(write("aab", ls), {4, 0, 1});
  CHECK(index.repeated == 0);
  CHECK(index.conflicting_records == 3);
  CHECK(index.records.count(2) == 0);
  auto only_repeats = lines(4);
  only_repeats.push_back(only_repeats[1 + 3]);
  const auto r = scenarios::index_journal(write("repeat", only_repeats), {4, 0, 1});
  CHECK(r.summary() == "1 identical repeated record removed");
}

TEST_CASE("a line longer than any record is a dropped record, and the records after it are read") {
  auto ls = lines(6);
  ls.insert(ls.begin() + 3, std::string(65u << 20, 'x') + "\n");  // after runs 0 and 1
  const std::string path = write("long", ls);
  const auto index = scenarios::index_journal(path, {6, 0, 1});
  CHECK(index.failed_check == 1);
  CHECK_FALSE(index.torn_tail);
  CHECK(index.records.size() == 6);
  const std::string rejected = temp("long.rejected");
  std::filesystem::remove(rejected);
  scenarios::compact_journal(path, index, rejected);
  CHECK(scenarios::index_journal(path, {6, 0, 1}).records.size() == 6);
  CHECK(std::filesystem::file_size(path) < 1u << 20);
  CHECK(std::filesystem::file_size(rejected) == (64u << 20) + 1);  // kept aside, cut
}
