#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/safe_output.hpp"
#include "cli/campaign_setup.hpp"
#include "cli/commands.hpp"
#include "cli/history_flights.hpp"
#include "cli/options.hpp"
#include "cli/sequential_sampling.hpp"
#include "config/analysis_config.hpp"
#include "config/campaign_config.hpp"
#include "output/campaign_file.hpp"
#include "output/h5_errors.hpp"
#include "scenarios/campaign_runner.hpp"
#include "scenarios/journal_lock.hpp"

namespace po = boost::program_options;

namespace fp::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_interrupt(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}

/// FNV-1a of the campaign's identity: its spec text, the base mission text, runs and seed.
std::string campaign_key(const std::string& spec, const std::string& mission, std::uint64_t runs, std::uint64_t seed,
                         std::uint64_t shard, std::uint64_t shard_count) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  };
  mix(spec);
  mix(mission);
  mix(std::to_string(runs) + "/" + std::to_string(seed) + "/" + std::to_string(shard) + "/" + std::to_string(shard_count));
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

/// The probability model, its phases (cumulative failure probability) and strata, per mode.
void print_probability_model(const scenarios::CampaignContext& ctx) {
  if (ctx.strata.empty()) {
    std::printf("no probability model: the failure modes' weights are read as per-flight probabilities "
                "(every run weighs 1 / runs)\n");
    return;
  }
  const auto& model = ctx.strata.model();
  std::printf("probability of failure Pf = %.4g per flight (%s)\n", model.pf, model.pf_source.c_str());
  std::printf("  %-22s %8s %8s %11s %11s %11s\n", "phase", "start s", "end s", "P(phase)", "cumulative", "rate 1/s");
  for (std::size_t k = 0; k < model.phases.size(); ++k) {
    const auto& p = ctx.strata.phases()[k];
    std::printf("  %-22s %8.1f %8.1f %11.4g %11.4g %11.4g\n", model.phases[k].name.c_str(), model.phases[k].start,
                model.phases[k].end, p.probability, p.cumulative, p.hazard_rate);
  }
  std::vector<double> by_mode(ctx.failures.modes.size(), 0.0);
  std::printf("  %-36s %11s %7s %11s\n", "stratum", "P(s)", "runs", "weight");
  for (const auto& s : ctx.strata.strata()) {
    std::printf("  %-36s %11.4g %7llu %11.4g\n", s.label.c_str(), s.probability, static_cast<unsigned long long>(s.runs),
                s.weight());
    if (s.phase >= 0) by_mode[static_cast<std::size_t>(s.mode)] += s.probability;
  }
  std::printf("  per mode:");
  for (std::size_t m = 0; m < by_mode.size(); ++m)
    if (by_mode[m] > 0) std::printf(" %s %.3g", ctx.failures.modes[m].name.c_str(), by_mode[m]);
  std::printf("\n");
}

/// The text of a file, for the journal's key (an analysis config that changes changes the rounds).
std::string file_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream t;
  t << f.rdbuf();
  return t.str();
}

/// Writes a results file of the journal's runs below `limit` under the header's plan.
void write_results(const std::string& path, const std::string& journal_path, const scenarios::JournalScope& scope,
                   const output::CampaignHeader& h, std::uint64_t limit, scenarios::InsertionStats* insertion,
                   const std::function<void(const std::string&)>& before_commit = {}) {
  const scenarios::JournalIndex journal_index = scenarios::index_journal(journal_path, scope);
  if (journal_index.dropped() > 0)
    throw std::runtime_error(journal_path + " was damaged while the campaign ran (" + journal_index.summary() +
                             "); no results file was written: continue with --resume to fly those runs again");
  std::map<std::uint64_t, scenarios::JournalIndex::Entry> index;
  for (const auto& [id, entry] : journal_index.records)
    if (id < limit) index.emplace(id, entry);
  output::write_campaign(path, h, index.size(), [&](const std::function<void(const scenarios::RunRecord&)>& f) {
    scenarios::for_each_record(journal_path, index, [&](const scenarios::RunRecord& r) {
      if (insertion) insertion->add(r);
      f(r);
    });
  });
  if (before_commit) before_commit(path);
}

}  // namespace

int run(const std::vector<std::string>& args) {
  std::string campaign, out, shard_text, analysis_config;
  std::vector<std::string> sets;
  long runs = -1, threads = -1, budget = -1, round_runs = -1;
  po::options_description opts(
      "usage: footprint run CAMPAIGN.yaml --out RESULTS.h5 [options]\n"
      "Flies a Monte Carlo campaign of failure scenarios; every finished run is kept in\n"
      "RESULTS.h5.journal, so an interrupted campaign continues with --resume. With --until-decided\n"
      "it flies rounds until the casualty verdicts are decided (the rounds in /sampling).\n\noptions");
  opts.add_options()("help,h", "show this help")("out,o", po::value<std::string>(&out), "HDF5 results file")(
      "runs", po::value<long>(&runs), "number of runs (overrides campaign.runs)")(
      "threads", po::value<long>(&threads), "worker threads (default: campaign.threads, 0 = all cores)")(
      "shard", po::value<std::string>(&shard_text), "k/N: fly the runs whose id % N == k")(
      "resume", "continue an interrupted campaign from its journal")("quiet,q", "no progress display")(
      "until-decided", "fly rounds until the collective Ec and every conditional Ec are decided (or --budget is spent): "
                       "the first round is the campaign's allocation, each next one goes to the strata by Neyman "
                       "allocation from the looks so far; needs --analysis-config")(
      "analysis-config", po::value<std::string>(&analysis_config), "with --until-decided: the analysis config the looks decide by")(
      "budget", po::value<long>(&budget), "with --until-decided: runs at most, all rounds (default 10 x the first round)")(
      "round-runs", po::value<long>(&round_runs), "with --until-decided: runs per further round at most (default: the first round's)")(
      "set", po::value<std::vector<std::string>>(&sets)->composing(), "override a campaign value: key.path=value");
  const auto vm = parse_command(args, opts, {{"campaign", po::value<std::string>(&campaign)}});
  if (!vm) return 0;
  if (campaign.empty()) throw std::runtime_error("missing CAMPAIGN (see footprint run --help)");
  if (out.empty()) throw std::runtime_error("--out RESULTS.h5 is required");
  const bool resume = vm->count("resume") > 0, quiet = vm->count("quiet") > 0;

  config::Document doc;
  config::CampaignSpec spec = config::load_campaign(campaign, sets, &doc);  // validated before any run
  // Numbers from the command line are held to the bounds of the campaign file's keys.
  if (vm->count("runs")) {
    if (runs < 1 || runs > 100'000'000) throw std::runtime_error("--runs expects 1 to 100000000, got " + std::to_string(runs));
    spec.runs = static_cast<std::uint64_t>(runs);
  }
  if (vm->count("threads")) {
    if (threads < 0 || threads > 1024) throw std::runtime_error("--threads expects 0 (all cores) to 1024, got " + std::to_string(threads));
    spec.threads = static_cast<unsigned>(threads);
  }
  scenarios::RunnerOptions ro;
  ro.runs = spec.runs;
  ro.threads = spec.threads;
  if (!shard_text.empty()) {
    // Exactly digits '/' digits: "0/2x", "0/2/3" and "0/-2" are refused, not read as 0/2.
    const auto slash = shard_text.find('/');
    const auto digits = [](const std::string& t) {
      return !t.empty() && t.size() <= 9 && t.find_first_not_of("0123456789") == std::string::npos;
    };
    const std::string a = slash == std::string::npos ? "" : shard_text.substr(0, slash);
    const std::string b = slash == std::string::npos ? "" : shard_text.substr(slash + 1);
    if (!digits(a) || !digits(b) || std::stoul(b) == 0 || std::stoul(a) >= std::stoul(b))
      throw std::runtime_error("--shard expects k/N with 0 <= k < N, got '" + shard_text + "'");
    const unsigned long k = std::stoul(a), n = std::stoul(b);
    ro.shard = k;
    ro.shard_count = n;
  }
  const bool sequential = vm->count("until-decided") > 0;
  SequentialSettings seq;
  if (sequential) {
    if (!spec.probability)
      throw std::runtime_error(campaign + " has no campaign.probability: --until-decided allocates rounds to the strata of "
                               "a probability model");
    if (!shard_text.empty()) throw std::runtime_error("--until-decided flies its rounds in one process: it takes no --shard");
    if (analysis_config.empty()) throw std::runtime_error("--until-decided needs --analysis-config ANALYSIS.yaml (the limits and population it decides by)");
    if (vm->count("budget") && (budget < 1 || budget > 100'000'000))
      throw std::runtime_error("--budget expects 1 to 100000000 runs, got " + std::to_string(budget));
    if (vm->count("round-runs") && (round_runs < 1 || round_runs > 100'000'000))
      throw std::runtime_error("--round-runs expects 1 to 100000000 runs, got " + std::to_string(round_runs));
    seq.analysis = config::load_analysis_config(analysis_config);
    seq.analysis_config = file_text(analysis_config);
    if (seq.analysis.population.empty())
      throw std::runtime_error(analysis_config + " names no population: --until-decided decides on the casualty expectation");
    seq.budget = vm->count("budget") ? static_cast<std::uint64_t>(budget) : 10 * spec.runs;
    seq.round_runs = vm->count("round-runs") ? static_cast<std::uint64_t>(round_runs) : spec.runs;
    if (seq.budget < spec.runs)
      throw std::runtime_error("--budget " + std::to_string(seq.budget) + " is below the first round's " +
                               std::to_string(spec.runs) + " runs");
    seq.min_runs = spec.sampling.min_runs;
    seq.quiet = quiet;
  } else if (!analysis_config.empty() || vm->count("budget") || vm->count("round-runs")) {
    throw std::runtime_error("--analysis-config, --budget and --round-runs belong to --until-decided");
  }
  check_output(out, {campaign, spec.mission_path, analysis_config, spec.link ? spec.link->path : ""});  // an input or a device is never replaced
  // Built (and refused, e.g. too few runs for its strata) before anything is written.
  scenarios::CampaignContext ctx = campaign_context(spec);
  const std::string journal_path = out + ".journal";
  // One writer per journal, for the whole process: taken before the journal is looked at.
  const scenarios::JournalLock lock(out + ".lock");
  // Sequential rounds depend on the analysis config, the budget and the round size as well.
  // A link section's config is part of the campaign (in the loop it changes the flights).
  const std::string link_text = spec.link ? "\nlink config\n" + spec.link->text : "";
  const std::string identity = link_text + (sequential ? doc.text + "\n--until-decided budget " + std::to_string(seq.budget) + " round " +
                                                std::to_string(seq.round_runs) + " alpha 0.05\n" + seq.analysis_config
                                          : doc.text);
  const std::string key = campaign_key(identity, spec.mission_document.text, spec.runs, spec.seed, ro.shard, ro.shard_count);
  const scenarios::JournalScope scope{sequential ? seq.budget : spec.runs, ro.shard, ro.shard_count};
  std::set<std::uint64_t> done;
  if (std::filesystem::exists(journal_path)) {
    if (!resume)
      throw std::runtime_error(journal_path + " exists: this campaign was started before; continue it with --resume "
                               "or remove the journal to start afresh");
    scenarios::check_journal_header(journal_path, key);
    const scenarios::JournalIndex index = scenarios::index_journal(journal_path, scope);
    // Dropped records are flown again; the journal is rewritten without them first, so that
    // the new records are the only ones of their runs.
    if (index.needs_compaction()) {
      check_output(journal_path + ".rejected", {campaign, spec.mission_path});
      scenarios::compact_journal(journal_path, index, journal_path + ".rejected");
      std::fprintf(stderr, "%s: %s%s (the removed lines are kept in %s.rejected)\n", journal_path.c_str(),
                   index.summary().c_str(), index.dropped() > 0 ? "; their runs are flown again" : "",
                   journal_path.c_str());
    }
    for (const auto& [id, entry] : index.records) done.insert(id);
  } else {
    std::ofstream header(journal_path);
    header << scenarios::journal_header(key);
    if (!header.flush()) throw std::runtime_error(journal_path + ": cannot write the journal");
  }

  if (!quiet) print_probability_model(ctx), std::fflush(stdout);

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  scenarios::RunnerSummary summary;
  output::CampaignHeader h;
  h.name = spec.name;
  h.campaign_yaml = doc.text;
  h.mission_yaml = spec.mission_document.text;
  h.mission_path = spec.mission_path;
  h.seed = spec.seed;
  h.runs = spec.runs;
  h.shard = ro.shard;
  h.shard_count = ro.shard_count;
  h.dispersed_columns = spec.dispersions.columns();
  h.strata = ctx.strata;
  for (const auto& m : spec.failures.modes) h.mode_names.push_back(m.name);
  if (spec.link) {
    h.link_yaml = spec.link->text;
    h.link_path = spec.link->path;
    h.nominal_margin_db = spec.link->system->nominal_margin_db;
    h.worst_case_margin_db = spec.link->system->worst_case_margin_db;
    h.in_the_loop = spec.link->settings.in_the_loop;
    h.closes_at_db = spec.link->settings.closes_at_db;
  }
  {
    scenarios::JournalWriter journal(journal_path);
    auto report = [&](const scenarios::Progress& p) {
      if (quiet) return;
      const double rate = p.elapsed > 0 ? p.done / p.elapsed : 0.0;
      const double eta = rate > 0 ? (p.total - p.done) / rate : 0.0;
      std::fprintf(stderr, "\r%llu/%llu runs, %.1f runs/s, ETA %.0f s |", static_cast<unsigned long long>(p.done),
                   static_cast<unsigned long long>(p.total), rate, eta);
      for (const auto& [end, n] : p.by_end) std::fprintf(stderr, " %s %llu", end.c_str(), static_cast<unsigned long long>(n));
      std::fprintf(stderr, "   ");
    };
    // Flies the runs below `total` the journal lacks; the counts add up over the rounds.
    const auto fly = [&](std::uint64_t total) {
      ro.runs = total;
      const scenarios::RunnerSummary s = scenarios::run_campaign(ctx, ro, done, journal, g_stop, report);
      if (!quiet && s.progress.done > 0) std::fprintf(stderr, "\n");
      for (std::uint64_t id = 0; id < total; ++id)
        if (ro.shard_count == 1 || id % ro.shard_count == ro.shard) done.insert(id);
      summary.progress.done += s.progress.done;
      summary.progress.elapsed += s.progress.elapsed;
      summary.steps += s.steps;
      summary.rhs_evaluations += s.rhs_evaluations;
      for (std::size_t k = 0; k < summary.cost.size(); ++k) {
        summary.cost[k].rhs_evaluations += s.cost[k].rhs_evaluations;
        summary.cost[k].steps += s.cost[k].steps;
        summary.cost[k].seconds += s.cost[k].seconds;
      }
      summary.interrupted = s.interrupted;
      journal.flush();
      return !s.interrupted;
    };
    if (sequential) {
      const auto write_look = [&](const std::string& path, std::uint64_t total) {
        h.strata = ctx.strata;
        h.runs = total;
        write_results(path, journal_path, scope, h, total, nullptr);
      };
      h.sequential = fly_until_decided(ctx.strata, seq, fly, write_look, out + ".look.h5");
      h.strata = ctx.strata;
      h.runs = ctx.strata.total_runs();
    } else {
      fly(spec.runs);
    }
  }
  const auto interrupted = [&] {
    std::printf("interrupted (%s): the runs in flight were finished and kept; continue with --resume\n",
                g_signal.load() == SIGTERM ? "SIGTERM" : "SIGINT");
    return 128 + g_signal.load();  // the shell's convention for a command ended by a signal
  };
  // A sequential campaign stopped mid-round has no results yet: its rounds are not all decided.
  if (summary.interrupted && sequential) return interrupted();
  // The results file is written from the journal in run order, a block at a time; the journal
  // is checked again, record by record, as it is read.
  // Written under a temporary name and renamed when complete: a results file is never half written.
  const std::string partial = out + ".partial";
  std::filesystem::remove(partial);  // a leftover of a failed write (or a link planted there) is not written through
  const std::uint64_t hdf5_failures = output::hdf5_failures();
  scenarios::InsertionStats insertion;
  std::size_t written = 0;
  try {
    // The histories fly while the tables are written (the records of their runs read first).
    const scenarios::JournalIndex journal_index = scenarios::index_journal(journal_path, scope);
    // record.histories.per_stratum: the first runs of each stratum, from its blocks in run order.
    std::set<std::uint64_t> per_stratum;
    if (spec.record.per_stratum > 0) {
      std::vector<std::uint64_t> taken(ctx.strata.strata().size(), 0);
      for (const scenarios::RunBlock& b : ctx.strata.blocks())
        for (std::uint64_t id = b.first_run; id < b.first_run + b.runs && taken[static_cast<std::size_t>(b.stratum)] < spec.record.per_stratum; ++id)
          per_stratum.insert(id), ++taken[static_cast<std::size_t>(b.stratum)];
    }
    std::map<std::uint64_t, scenarios::JournalIndex::Entry> selected_index;
    for (const auto& [id, entry] : journal_index.records)
      if (id < h.runs && (spec.record.selected(id) || per_stratum.count(id))) selected_index.emplace(id, entry);
    std::vector<scenarios::RunRecord> selected;
    scenarios::for_each_record(journal_path, selected_index, [&](const scenarios::RunRecord& r) { selected.push_back(r); });
    HistoryFlights histories(spec.record, ctx, std::move(selected), ro.threads);
    histories.start();
    write_results(partial, journal_path, scope, h, h.runs, &insertion, [&](const std::string& path) {
      insertion.finish();
      output::write_insertion(path, insertion);
      histories.write(path);
    });
    for (const auto& [id, entry] : journal_index.records) written += id < h.runs;
  } catch (const std::exception&) {
    std::remove(partial.c_str());  // the journal holds every run: a --resume writes the file again
    throw;
  }
  commit_file(partial, out, hdf5_failures);
  const double rate = summary.progress.elapsed > 0 ? summary.progress.done / summary.progress.elapsed : 0.0;
  std::printf("%s: %zu runs in the results (%llu flown now in %.1f s, %.1f runs/s, %.0f steps and %.0f RHS evaluations per run)\n",
              out.c_str(), written, static_cast<unsigned long long>(summary.progress.done), summary.progress.elapsed,
              rate, summary.progress.done ? double(summary.steps) / summary.progress.done : 0.0,
              summary.progress.done ? double(summary.rhs_evaluations) / summary.progress.done : 0.0);
  if (summary.progress.done > 0) {
    // Where the work goes: a kind of body's RHS evaluations per run and what one costs (the
    // right-hand side with its steps, events and guidance: the flight's time over its RHS count).
    std::printf("cost per run:");
    const char* names[] = {"vehicle", "elements", "fragments"};
    const double n = static_cast<double>(summary.progress.done);
    for (std::size_t k = 0; k < summary.cost.size(); ++k) {
      const auto& c = summary.cost[k];
      std::printf("%s %s %.0f RHS, %.0f steps, %.2f us/RHS", k ? ";" : "", names[k], c.rhs_evaluations / n, c.steps / n,
                  c.rhs_evaluations > 0 ? 1e6 * c.seconds / static_cast<double>(c.rhs_evaluations) : 0.0);
    }
    std::printf("\n");
  }
  if (insertion.nominal > 0) {
    std::printf("nominal runs: %llu, in orbit %llu (%.2f %%)", static_cast<unsigned long long>(insertion.nominal),
                static_cast<unsigned long long>(insertion.in_orbit), 100.0 * insertion.in_orbit / insertion.nominal);
    if (insertion.in_orbit > 1)
      std::printf("; insertion (mean +- sd): perigee %.2f +- %.2f km, apogee %.2f +- %.2f km, inclination %.4f +- %.4f deg",
                  insertion.mean[0] / 1e3, insertion.sd[0] / 1e3, insertion.mean[1] / 1e3, insertion.sd[1] / 1e3,
                  insertion.mean[2] * 180 / M_PI, insertion.sd[2] * 180 / M_PI);
    std::printf("\n");
  }
  if (summary.interrupted) return interrupted();
  return 0;
}

}  // namespace fp::cli
