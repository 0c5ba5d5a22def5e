// footprint analyze: the range-safety assessment of a campaign's results (assessment::assess),
// written to ANALYSIS.h5 (output/analysis_file.hpp).
#include <boost/program_options.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <vector>

#include "cli/population_input.hpp"
#include "cli/safe_output.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "config/analysis_config.hpp"
#include "output/analysis_file.hpp"
#include "output/campaign_results_reader.hpp"

namespace po = boost::program_options;

namespace fp::cli {
namespace {

void print_estimate(const char* what, const analysis::Estimate& e, double limit, const std::string& verdict,
                    const std::vector<assessment::StratumInfo>& strata) {
  std::printf("  %s = %.3g per flight (95 %%: [%.3g, %.3g], SE %.2g", what, e.value, e.lower, e.upper, e.standard_error);
  if (e.zero_bound > 0 && e.zero_bound_stratum >= 0) {
    // The zero-count bound scales as 1 / n_s of the stratum that sets it.
    const auto& st = strata[static_cast<std::size_t>(e.zero_bound_stratum)];
    std::printf("; zero-count bound %.2g in the upper, set by %s with %zu runs all 0", e.zero_bound, st.label.c_str(), st.runs);
  }
  std::printf(") vs the limit %.0e: %s\n", limit, verdict.c_str());
}

void print_summary(const assessment::Assessment& a, const std::string& out, double seconds) {
  const auto& s = a.settings;
  std::printf("%s: campaign %s, %llu runs, %zu impacts in %zu classes, %zu modes, %zu windows; weights: %s\n",
              a.source_file.c_str(), a.campaign_name.c_str(), static_cast<unsigned long long>(a.runs), a.impacts.size(),
              a.classes.size(), a.modes.size(), a.windows.size(), a.weighting.c_str());
  for (const auto& n : a.notes) std::printf("  note: %s\n", n.c_str());
  std::printf("  %zu footprint groups, %zu ship hazard groups (%.0f %% of normal-flight debris), grid %d x %d cells of %.3g deg\n",
              a.groups.size(), a.ship_hazard.size(), s.ship_hazard_fraction * 100, a.grid.rows, a.grid.cols,
              a.grid.cell_size * 180 / 3.141592653589793);
  if (a.casualty) {
    const auto& c = *a.casualty;
    for (const auto& l : c.layers)
      std::printf("  population layer %s%s (%.3g deg cells): %s%s%s; %.3g %% of the casualty-capable impact probability\n",
                  l.synthetic ? "SYNTHETIC " : "", l.name.c_str(), l.cell_size * 180 / 3.141592653589793, l.file.c_str(),
                  l.label.empty() ? "" : " -- ", l.label.c_str(), 100 * l.share);
    const auto& cov = c.coverage;
    if (cov.uncovered_impacts > 0)
      std::printf("  outside every layer: %.3g %% on land, %.3g %% on water, %.3g %% not told (%zu impacts%s)\n",
                  100 * cov.uncovered_land, 100 * cov.uncovered_water, 100 * cov.uncovered_unknown, cov.uncovered_impacts,
                  cov.land_mask.empty() ? "; no land mask" : "");
    else
      std::printf("  every casualty-capable impact lies in a population layer\n");
    std::size_t shown = 0;
    for (const auto& k : c.countries) {
      if (k.code == 0 || k.ec_smoothed <= 0 || shown == 5) continue;
      std::printf("  %s %s: smoothed Ec %.3g (%.0f %%), impact probability %.3g\n", shown++ ? "      " : "countries:",
                  k.name.c_str(), k.ec_smoothed, c.total_smoothed > 0 ? 100 * k.ec_smoothed / c.total_smoothed : 0.0,
                  k.impact_probability);
    }
    std::printf("  Ec (primary: impact densities over the population, 14 CFR 450.121(c)) = %.3g per flight (95 %%: [%.3g, %.3g] "
                "with the bandwidths halved and doubled", c.primary.value, c.primary.lower, c.primary.upper);
    for (const auto& b : c.bandwidth_sensitivity)
      std::printf("; %gx: %.3g [%.3g, %.3g]", b.scale, b.estimate.value, b.estimate.lower, b.estimate.upper);
    std::printf(") vs the limit %.0e: %s\n", s.collective_limit, c.verdict.c_str());
    print_estimate("cross-check: raw Ec (all in the open)", c.estimate, s.collective_limit, c.raw_verdict, a.strata);
    if (c.sheltered) print_estimate("raw Ec (sheltered)", c.sheltered_estimate, s.collective_limit, c.sheltered_verdict, a.strata);
    std::string kind;
    if (c.sources.empty()) std::printf("  dominant sources: none (no casualty-capable impact on people)\n");
    for (const auto& src : c.sources) {
      if (src.kind == kind) continue;  // the largest of each kind
      kind = src.kind;
      std::printf("  dominant %s: %s, Ec %.3g (%.0f %%)\n", src.kind.c_str(), src.name.c_str(), src.ec.value, 100 * src.share);
    }
    // The conditional Ec of the failure strata: the primary's verdicts, the raw ones beside them.
    std::size_t over = 0, undecided = 0, raw_over = 0, raw_undecided = 0;
    const assessment::StratumInfo* worst = nullptr;
    for (const auto& st : a.strata) {
      if (st.verdict.empty()) continue;
      over += st.verdict == "exceeds";
      undecided += st.verdict.rfind("undecided", 0) == 0;
      raw_over += st.raw_verdict == "exceeds";
      raw_undecided += st.raw_verdict.rfind("undecided", 0) == 0;
      if (!worst || st.conditional_ec.upper > worst->conditional_ec.upper) worst = &st;
    }
    if (worst)
      std::printf("  conditional Ec per stratum vs %.0e (450.101(c)(2)): %zu exceed, %zu undecided of %zu (raw cross-check: "
                  "%zu exceed, %zu undecided); highest upper bound %s %.3g (95 %%: [%.3g, %.3g]; raw %.3g)\n",
                  s.conditional_limit, over, undecided, a.strata.size() - 1, raw_over, raw_undecided, worst->label.c_str(),
                  worst->conditional_ec.value, worst->conditional_ec.lower, worst->conditional_ec.upper,
                  worst->raw_conditional_ec.value);
  } else {
    std::printf("  no population grid: no casualty expectation\n");
  }
  for (const auto& r : a.risk)
    std::printf("  individual risk at %s: %.3g per flight (95 %%: [%.3g, %.3g]) vs %.0e: %s\n", r.name.c_str(), r.risk,
                r.estimate.lower, r.estimate.upper, s.individual_limit, r.verdict.c_str());
  for (const auto& h : a.hazard_areas) {
    if (h.rectangles.empty())
      std::printf("  %s hazard area (a %.0f m^2 %s, P(hit) > %.0e per flight): none\n", h.name.c_str(), h.size, h.name.c_str(),
                  h.threshold);
    else
      std::printf("  %s hazard area (a %.0f m^2 %s, P(hit) > %.0e per flight): %.4g km^2, peak %.3g, active %.0f to %.0f s "
                  "after liftoff\n",
                  h.name.c_str(), h.size, h.name.c_str(), h.threshold, h.area / 1e6, h.peak, h.time_start, h.time_end);
  }
  std::string mode;
  for (const auto& u : a.fts) {
    if (u.rule == "none") continue;
    std::printf("  %s %s: %.0f %% of its probability ended by FTS rule %s (%zu runs", mode.empty() ? "FTS:" : "    ",
                u.mode.c_str(), 100 * u.share, u.rule.c_str(), u.runs);
    if (std::isfinite(u.mean_delay)) std::printf(", %.3g s after the failure on average", u.mean_delay);
    if (a.casualty) std::printf("; their smoothed Ec %.3g", u.ec_smoothed);
    std::printf(")\n");
    mode = u.mode;
  }
  if (const auto& c = a.command_link) {
    std::printf("  FTS command link (%s): %zu destruct commands lost, probability %.3g per flight",
                c->in_the_loop ? "in the loop" : "observed", c->lost, c->lost_probability);
    if (a.casualty) std::printf(", their smoothed Ec %.3g", c->lost_ec_smoothed);
    std::printf("\n");
    for (const auto& u : c->modes) {
      if (u.commanded == 0 && u.lost == 0) continue;
      std::printf("    %s: %zu due, %.0f %% received when due, %zu lost; held >= %.0f dB in %.0f %% of its runs\n",
                  u.mode_name.c_str(), u.commanded, 100 * u.received_share, u.lost, c->closes_at_db, 100 * u.closed_share);
    }
  }
  for (std::size_t l = 0; l < a.crossings.size(); ++l) {
    const auto& line = s.destruct_lines[l];
    if (a.crossings[l].crossed)
      std::printf("  the nominal IIP crosses %s%s at %.2f s\n", line.name.c_str(),
                  line.label.empty() ? "" : (" (" + line.label + ")").c_str(), a.crossings[l].time);
    else
      std::printf("  the nominal IIP does not cross %s\n", line.name.c_str());
  }
  std::printf("  -> %s (%.2f s)\n", out.c_str(), seconds);
}

}  // namespace

int analyze(const std::vector<std::string>& args) {
  std::string results, config_path, out;
  po::options_description opts(
      "usage: footprint analyze RESULTS.h5 [--config ANALYSIS.yaml] --out ANALYSIS.h5\n"
      "Range-safety assessment of a campaign's results: impacts grouped by body class, failure mode and\n"
      "failure-time window; mean impact points, covariances, k-sigma ellipses, empirical containment\n"
      "contours and their sample adequacy; impact probability grids; casualty expectation against the\n"
      "14 CFR 450.101 limits (with a population grid); individual risk; the 97 % ship hazard contours;\n"
      "the nominal IIP trace against destruct lines. Without --config every setting has its default.\n\noptions");
  opts.add_options()("help,h", "show this help")("config,c", po::value<std::string>(&config_path), "analysis config (YAML)")(
      "out,o", po::value<std::string>(&out), "HDF5 output file");
  const auto vm = parse_command(args, opts, {{"results", po::value<std::string>(&results)}});
  if (!vm) return 0;
  if (results.empty()) throw std::runtime_error("expected RESULTS.h5 (see footprint analyze --help)");
  if (out.empty()) throw std::runtime_error("--out ANALYSIS.h5 is required");
  const auto start = std::chrono::steady_clock::now();
  const assessment::Settings settings = config_path.empty() ? assessment::Settings{} : config::load_analysis_config(config_path);
  std::vector<std::string> inputs{results, config_path};
  for (const auto& p : settings.population) inputs.push_back(p.file);
  SafeOutput file(out, inputs);
  const assessment::CampaignResults campaign = output::read_campaign_results(results);
  const std::optional<analysis::PopulationLayers> population = load_population(settings, campaign);
  const std::optional<analysis::PopulationGrid> land = load_land_mask(settings, campaign);
  const assessment::Assessment a = assessment::assess(campaign, settings, population, land);
  output::write_analysis(file.temporary(), a);
  file.commit();
  print_summary(a, out, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

}  // namespace fp::cli
