// footprint replay: re-flies one run of a campaign from its results file (the recorded campaign
// and mission texts, seed and run id) and writes its whole flight; checks that it reproduces the
// run's recorded impacts and dispersed values bit for bit.
#include <boost/program_options.hpp>
#include <cstdio>
#include <map>
#include <iostream>
#include <numbers>

#include "cli/safe_output.hpp"
#include "cli/campaign_setup.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "output/campaign_histories.hpp"
#include "output/campaign_results_reader.hpp"
#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"
#include "output/journal_agreement.hpp"
#include "output/vehicle_file.hpp"
#include "vehicle/failure.hpp"

namespace po = boost::program_options;

namespace fp::cli {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Recorded {
  std::string campaign_yaml, mission_yaml, mission_path;
  std::string link_yaml, link_path;  ///< a link section's config (empty: none)
  std::uint64_t runs = 0;  ///< the campaign's run count (after --runs): the strata depend on it
  /// Sequential sampling's blocks (/sampling/blocks): round, stratum and runs of each, in run order.
  std::vector<double> block_round, block_stratum, block_runs;
  std::vector<double> dispersed;
  std::vector<double> impact_time, impact_position;  ///< s; m, 3 per impact
  std::vector<double> impact_body;
  output::JournalAgreement journal;  ///< the run's row against its journal record, if beside the file
};

Recorded read_recorded(const std::string& path, std::uint64_t run) {
  output::quiet_hdf5();
  Recorded r;
  try {
    const H5::H5File f(path, H5F_ACC_RDONLY);
    output::check_results_file(f, output::ResultsNeed::complete);
    r.runs = static_cast<std::uint64_t>(output::read_number_attribute(f.openGroup("/"), "runs"));
    if (f.nameExists("sampling") && f.openGroup("sampling").nameExists("blocks")) {  // H5Lexists needs each link
      const H5::Group b = f.openGroup("/sampling/blocks");
      std::size_t nb = 0, cb = 0;
      r.block_round = output::read_matrix(b, "round", nb, cb);
      r.block_stratum = output::read_rows(b, "stratum", nb);
      r.block_runs = output::read_rows(b, "runs", nb);
    }
    const H5::Group spec = f.openGroup("/spec");
    r.campaign_yaml = output::read_string_attribute(spec, "campaign_yaml");
    r.mission_yaml = output::read_string_attribute(spec, "mission_yaml");
    r.mission_path = output::read_string_attribute(spec, "mission_path");
    if (spec.attrExists("link_yaml")) {
      r.link_yaml = output::read_string_attribute(spec, "link_yaml");
      r.link_path = output::read_string_attribute(spec, "link_path");
    }
    const H5::Group runs = f.openGroup("/runs");
    std::size_t n = 0, c = 0;
    const std::vector<double> ids = output::read_matrix(runs, "run", n, c);
    std::size_t row = n;
    for (std::size_t i = 0; i < n; ++i)
      if (ids[i] == static_cast<double>(run)) row = i;
    if (row == n) throw std::runtime_error("it holds no run " + std::to_string(run) + " (" + std::to_string(n) + " runs)");
    r.journal = output::confirm_journal(path, f, run);
    if (runs.nameExists("dispersed")) {
      c = output::read_strings(runs, "dispersed_columns").size();
      const std::vector<double> d = output::read_rows(runs, "dispersed", n, c);
      r.dispersed.assign(d.begin() + static_cast<long>(row * c), d.begin() + static_cast<long>((row + 1) * c));
    }
    const H5::Group im = f.openGroup("/impacts");
    const std::vector<double> irun = output::read_matrix(im, "run", n, c);
    const std::vector<double> t = output::read_rows(im, "time", n);
    const std::vector<double> body = output::read_rows(im, "body_id", n);
    const std::vector<double> pos = output::read_rows(im, "position_g", n, 3);
    for (std::size_t i = 0; i < n; ++i)
      if (irun[i] == static_cast<double>(run)) {
        r.impact_time.push_back(t[i]);
        r.impact_body.push_back(body[i]);
        r.impact_position.insert(r.impact_position.end(), {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
      }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + " is not a campaign results file (" + e.getDetailMsg() + ")");
  } catch (const std::exception& e) {  // a check's message, or an allocation a damaged header asked for
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(path, 0) == 0 ? what : path + ": " + what);
  }
  return r;
}

/// Empty if the replay reproduces the record exactly, else what differs.
std::string compare(const Recorded& rec, const scenarios::RunRecord& r) {
  if (r.dispersed != rec.dispersed) return "the dispersed values differ";
  if (r.impacts.size() != rec.impact_time.size())
    return std::to_string(r.impacts.size()) + " impacts instead of the recorded " + std::to_string(rec.impact_time.size());
  for (std::size_t i = 0; i < r.impacts.size(); ++i) {
    const auto& im = r.impacts[i];
    if (im.t != rec.impact_time[i] || static_cast<double>(im.body_id) != rec.impact_body[i] ||
        im.r_g.x() != rec.impact_position[3 * i] || im.r_g.y() != rec.impact_position[3 * i + 1] ||
        im.r_g.z() != rec.impact_position[3 * i + 2]) {
      char b[200];
      std::snprintf(b, sizeof b, "impact %zu (body %d) differs: t %.17g vs %.17g", i, im.body_id, im.t, rec.impact_time[i]);
      return b;
    }
  }
  return {};
}

void write_replay(const std::string& out, const scenarios::RunRecord& r, const scenarios::RunFlight& flight,
                  const config::CampaignSpec& spec, const std::string& results, const std::string& verdict) {
  output::quiet_hdf5();
  try {
    H5::H5File f(out, H5F_ACC_TRUNC);
    output::write_flight_header(f, {spec.mission.mission.name, propagation::to_string(r.status), r.reason,
                                    spec.mission_document.text, "", static_cast<double>(r.steps),
                                    static_cast<double>(r.rhs_evaluations)});
    H5::Group root = f.openGroup("/");
    H5::Group g = f.createGroup("/replay");
    output::write_attribute(g, "results_file", results);
    output::write_attribute(g, "run", static_cast<double>(r.run));
    output::write_attribute(g, "mode_name", r.mode_name);
    output::write_attribute(g, "failure_kind", vehicle::to_string(r.failure.kind));
    output::write_attribute(g, "failure_time", r.failure.time);
    output::write_attribute(g, "end", r.end);
    output::write_attribute(g, "reproduced", verdict.empty() ? std::string("exactly") : verdict);
    output::write_attribute(g, "campaign_name", spec.name);
    const auto columns = spec.dispersions.columns();
    if (!columns.empty()) {
      output::write_matrix(g, "dispersed", r.dispersed, r.dispersed.size(), 1, "as named", "applied dispersions");
      output::write_strings(g, "dispersed_columns", columns, "names of the dispersed values");
    }
    output::write_vehicle_flight(root, *flight.environment, flight.vehicle);
    output::write_fragments(root, flight);
    std::vector<double> t, lat, lon, id;
    for (const auto& im : r.impacts) {
      t.push_back(im.t);
      lat.push_back(im.latitude * kDeg);
      lon.push_back(im.longitude * kDeg);
      id.push_back(im.body_id);
    }
    H5::Group ig = f.createGroup("/impacts");
    output::write_matrix(ig, "body_id", id, id.size(), 1, "1", "0 the vehicle, then elements, then fragments");
    output::write_matrix(ig, "time", t, t.size(), 1, "s", "impact time after liftoff");
    output::write_matrix(ig, "latitude", lat, lat.size(), 1, "deg", "geodetic latitude");
    output::write_matrix(ig, "longitude", lon, lon.size(), 1, "deg", "longitude");
  } catch (const H5::Exception& e) {
    throw std::runtime_error(out + ": cannot write HDF5 file (" + e.getDetailMsg() + ")");
  }
}

}  // namespace

int replay(const std::vector<std::string>& args) {
  std::string results, out;
  long run = -1;
  double interval = 0.5;
  po::options_description opts(
      "usage: footprint replay RESULTS.h5 RUN_ID --out RUN.h5 [--sample-interval S]\n"
      "Re-flies one run of a campaign (its recorded campaign, mission, seed and dispersions) and writes\n"
      "its whole flight: the vehicle with its attitude, mass and forces, every dropped element and\n"
      "fragment. Exits 3 if the replay does not reproduce the recorded impacts exactly.\n\noptions");
  opts.add_options()("help,h", "show this help")("out,o", po::value<std::string>(&out), "HDF5 output file")(
      "sample-interval", po::value<double>(&interval), "history sample interval, s (default 0.5)");
  const auto vm = parse_command(args, opts, {{"results", po::value<std::string>(&results)}, {"run", po::value<long>(&run)}});
  if (!vm) return 0;
  if (results.empty() || run < 0) throw std::runtime_error("expected RESULTS.h5 RUN_ID (see footprint replay --help)");
  if (out.empty()) throw std::runtime_error("--out RUN.h5 is required");
  SafeOutput file(out, {results});
  if (!(interval > 0)) throw std::runtime_error("--sample-interval must be > 0");
  const Recorded rec = read_recorded(results, static_cast<std::uint64_t>(run));
  config::CampaignSpec spec =
      config::recorded_campaign(rec.campaign_yaml, results + ":/spec/campaign_yaml", rec.mission_yaml, rec.mission_path,
                                rec.link_yaml, rec.link_path);
  spec.runs = rec.runs;
  // A sequential campaign: its first round was the campaign's allocation, the further rounds
  // are added back block by block.
  std::map<int, std::vector<std::uint64_t>> rounds;
  if (!rec.block_round.empty()) {
    spec.runs = 0;
    for (std::size_t k = 0; k < rec.block_round.size(); ++k)
      if (rec.block_round[k] == 0) spec.runs += static_cast<std::uint64_t>(rec.block_runs[k]);
  }
  scenarios::CampaignContext ctx = campaign_context(spec);
  for (std::size_t k = 0; k < rec.block_round.size(); ++k) {
    const int round = static_cast<int>(rec.block_round[k]), stratum = static_cast<int>(rec.block_stratum[k]);
    if (round == 0) continue;
    if (stratum < 0 || stratum >= static_cast<int>(ctx.strata.strata().size()))
      throw std::runtime_error(results + ": /sampling/blocks names stratum " + std::to_string(stratum) + ", which the campaign has not");
    auto& counts = rounds.try_emplace(round, ctx.strata.strata().size(), 0).first->second;
    counts[static_cast<std::size_t>(stratum)] += static_cast<std::uint64_t>(rec.block_runs[k]);
  }
  for (const auto& [round, counts] : rounds) ctx.strata.add_round(counts);
  if (!rec.block_round.empty() && ctx.strata.total_runs() != rec.runs)
    throw std::runtime_error(results + ": /sampling/blocks add up to " + std::to_string(ctx.strata.total_runs()) +
                             " runs, the file has " + std::to_string(rec.runs));
  scenarios::RunFlight flight;
  const scenarios::RunRecord r = scenarios::fly_run(ctx, static_cast<std::uint64_t>(run), &flight, interval);
  const std::string verdict = compare(rec, r);
  write_replay(file.temporary(), r, flight, spec, results, verdict);
  file.commit();
  std::printf("run %ld (%s", run, r.mode_name.c_str());
  if (std::isfinite(r.failure.time)) std::printf(" at %.2f s", r.failure.time);
  std::printf("): %s, %zu impacts, %lld steps -> %s\n", r.end.c_str(), r.impacts.size(),
              static_cast<long long>(r.steps), out.c_str());
  if (!verdict.empty()) {
    std::fprintf(stderr, "footprint replay: the replay does not reproduce the recorded run: %s\n", verdict.c_str());
    return 3;
  }
  std::printf("reproduced the recorded impacts and dispersions exactly\n");
  if (rec.journal.compared) std::printf("the results file and its journal agree on this run (CRC-32C)\n");
  return 0;
}

}  // namespace fp::cli
