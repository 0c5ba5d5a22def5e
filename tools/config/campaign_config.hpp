#pragma once
/// Campaign configs (a `campaign` section): the base launch mission, the run count, the seed,
/// the threads, the failure model and the breakup fragment classes, validated before any run.
#include <string>
#include <vector>

#include "config/mission_config.hpp"
#include "scenarios/failure_model.hpp"
#include "scenarios/fragments.hpp"
#include "scenarios/run_dispersions.hpp"
#include "vehicle/launch_spec.hpp"

namespace fp::config {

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
  scenarios::FailureModel failures;
  std::vector<scenarios::FragmentClass> fragments;
  scenarios::DispersionSet dispersions;
};

CampaignSpec load_campaign(const std::string& path, const std::vector<std::string>& overrides = {},
                           Document* document = nullptr);

/// A campaign as recorded in a results file: its text (after --set) and its base mission's text
/// and path (for relative paths inside it, e.g. a gravity file), whatever the files say now.
CampaignSpec recorded_campaign(const std::string& campaign_text, const std::string& label,
                               const std::string& mission_text, const std::string& mission_path);

}  // namespace fp::config
