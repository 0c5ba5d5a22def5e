// footprint analyze: the range-safety assessment of a campaign's results (assessment::assess),
// written to ANALYSIS.h5 (output/analysis_file.hpp).
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "analysis/population.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "config/analysis_config.hpp"
#include "output/analysis_file.hpp"
#include "output/campaign_results_reader.hpp"

namespace po = boost::program_options;

namespace fp::cli {
namespace {

void print_summary(const assessment::Assessment& a, const std::string& out, double seconds) {
  const auto& s = a.settings;
  std::printf("%s: campaign %s, %llu runs, %zu impacts in %zu classes, %zu modes, %zu windows; run weight %.4g "
              "(probability_scale %.4g / %llu runs)\n",
              a.source_file.c_str(), a.campaign_name.c_str(), static_cast<unsigned long long>(a.runs), a.impacts.size(),
              a.classes.size(), a.modes.size(), a.windows.size(), a.run_weight, s.probability_scale,
              static_cast<unsigned long long>(a.runs));
  std::printf("  %zu footprint groups, %zu ship hazard groups (%.0f %% of normal-flight debris), grid %d x %d cells of %.3g deg\n",
              a.groups.size(), a.ship_hazard.size(), s.ship_hazard_fraction * 100, a.grid.rows, a.grid.cols,
              a.grid.cell_size * 180 / 3.141592653589793);
  if (a.casualty) {
    const auto& c = *a.casualty;
    std::printf("  Ec = %.3g per flight (smoothed %.3g) vs the 14 CFR 450.101 limit %.0e: %s; population %s%s\n", c.total,
                c.total_smoothed, s.collective_limit, c.total <= s.collective_limit ? "within" : "EXCEEDS",
                c.synthetic ? "SYNTHETIC " : "", c.population_file.c_str());
  } else {
    std::printf("  no population grid: no casualty expectation\n");
  }
  for (const auto& r : a.risk)
    std::printf("  individual risk at %s: %.3g per flight (limit %.0e: %s)\n", r.name.c_str(), r.risk, s.individual_limit,
                r.risk <= s.individual_limit ? "within" : "EXCEEDS");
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
  if (out == results) throw std::runtime_error("the output " + out + " is the results file");
  const auto start = std::chrono::steady_clock::now();
  const assessment::Settings settings = config_path.empty() ? assessment::Settings{} : config::load_analysis_config(config_path);
  const assessment::CampaignResults campaign = output::read_campaign_results(results);
  std::optional<analysis::PopulationGrid> population;
  if (settings.population)
    population = settings.population->format == "csv"
                     ? analysis::load_population_csv(settings.population->file, settings.population->csv_cell_size)
                     : analysis::load_esri_ascii(settings.population->file);
  const assessment::Assessment a = assessment::assess(campaign, settings, population);
  output::write_analysis(out, a);
  print_summary(a, out, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

}  // namespace fp::cli
