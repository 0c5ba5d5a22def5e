#pragma once
/// Campaign configs (a `campaign` section): the base launch mission, the run count, the seed,
/// the threads, the failure model and the breakup fragment classes, validated before any run.
#include <optional>
#include <string>
#include <vector>

#include "config/mission_config.hpp"
#include "link/link_system.hpp"
#include "vehicle/command_link.hpp"
#include "scenarios/failure_model.hpp"
#include "scenarios/fragments.hpp"
#include "scenarios/run_dispersions.hpp"
#include "vehicle/launch_spec.hpp"

namespace fp::config {

/// What the results file keeps beyond the runs and impacts tables (section `record`).
struct RecordSpec {
  double sample_interval = 1.0;  ///< s between history samples
  /// Runs whose whole flight is kept: ids below `first`, every `every`-th (0: none), and `runs`.
  std::uint64_t first = 0, every = 0;
  std::vector<std::uint64_t> runs;
  /// And the first `per_stratum` runs of every stratum of the probability model, in run order
  /// (each failure mode in each phase shows its flight, whatever the allocation puts first).
  std::uint64_t per_stratum = 0;
  bool vehicle = true, elements = true, fragments = true;  ///< which bodies of those runs
  bool nominal = true;  ///< the nominal trajectory with its IIP trace
  bool selected(std::uint64_t run) const {
    if (run < first || (every > 0 && run % every == 0)) return true;
    for (auto r : runs)
      if (r == run) return true;
    return false;
  }
};

/// The range's links a campaign evaluates along every run (section `link`).
struct CampaignLink {
  std::string path;  ///< the link config (footprint link's)
  std::string text;  ///< its text, recorded with the results
  std::shared_ptr<const link::LinkSystem> system;
  vehicle::CommandLinkSettings settings;  ///< its `links` unset (the context sets it)
};

struct CampaignSpec {
  std::string name;
  std::string mission_path;       ///< the base mission file
  vehicle::LaunchSpec mission;    ///< parsed and validated
  Document mission_document;      ///< its text
  std::uint64_t runs = 100;
  std::uint64_t seed = 1;
  unsigned threads = 0;           ///< 0: all cores
  /// The integrator of the campaign's flights: the mission's, with the campaign's
  /// `integrator` keys on top (campaigns can afford looser tolerances than a single trajectory).
  propagation::Settings integrator;
  /// The dropped elements' and the fragments' integrators: `integrator` with the keys of
  /// `element_integrator` / `fragment_integrator` on top (README: the convergence study behind
  /// the bundled values).
  propagation::Settings element_integrator, fragment_integrator;
  /// s: when the vehicle's flight ends if nothing lands or reaches orbit; a suborbital coast
  /// needs longer than the nominal's ascent. 0: the mission's max_time.
  double max_time = 0.0;
  scenarios::FailureModel failures;
  /// The probability model (section `probability`); none: the modes' weights are read as
  /// probabilities and sampled as such (the sampling-share weighting of older campaigns).
  std::optional<scenarios::ProbabilityModel> probability;
  scenarios::Sampling sampling;
  std::vector<scenarios::FragmentClass> fragments;
  scenarios::DispersionSet dispersions;
  RecordSpec record;
  std::optional<CampaignLink> link;
};

/// Whether the YAML file at `path` is a campaign (a top-level `campaign` map); false for a file
/// that cannot be read or parsed (its loader then says why).
bool is_campaign_file(const std::string& path);

CampaignSpec load_campaign(const std::string& path, const std::vector<std::string>& overrides = {},
                           Document* document = nullptr);

/// A campaign as recorded in a results file: its text (after --set) and its base mission's text
/// and path (for relative paths inside it, e.g. a gravity file), whatever the files say now.
/// A recorded `link` section's config is read from `link_text` (its path `link_path` resolving
/// the antenna patterns it names).
CampaignSpec recorded_campaign(const std::string& campaign_text, const std::string& label,
                               const std::string& mission_text, const std::string& mission_path,
                               const std::string& link_text = {}, const std::string& link_path = {});

}  // namespace fp::config
