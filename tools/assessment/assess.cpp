#include <stdexcept>

#include "assessment/steps.hpp"

namespace fp::assessment {

namespace {

Assessment begin(const CampaignResults& results, const Settings& settings) {
  if (!(settings.probability_scale > 0)) throw std::invalid_argument("the probability scale must be positive");
  Assessment a;
  a.source_file = results.source_file;
  a.campaign_name = results.campaign_name;
  a.software_version = results.software_version;
  a.campaign_yaml = results.campaign_yaml;
  a.mission_yaml = results.mission_yaml;
  a.seed = results.seed;
  a.runs_planned = results.runs_planned;
  a.runs = results.runs.size();
  a.settings = settings;
  a.iip = results.iip;
  a.nominal = results.nominal;
  detail::classify(results, a);
  return a;
}

}  // namespace

Assessment assess(const CampaignResults& results, const Settings& settings,
                  const std::optional<analysis::PopulationLayers>& population,
                  const std::optional<analysis::PopulationGrid>& land_mask) {
  Assessment a = begin(results, settings);
  detail::locate_on_track(a);
  detail::build_groups(a);
  detail::build_ship_hazard(a);
  detail::set_grid(a);
  detail::build_grids(a);
  detail::build_hazard_areas(a);
  if (population) {
    detail::build_casualty(a, *population, land_mask);
    a.population = population;
  }
  detail::build_individual_risk(a);
  detail::build_crossings(a);
  detail::build_fts(a);
  detail::build_command_link(results, a);
  return a;
}

Assessment assess_casualty(const CampaignResults& results, const Settings& settings,
                           const analysis::PopulationLayers& population,
                           const std::optional<analysis::PopulationGrid>& land_mask) {
  Assessment a = begin(results, settings);
  detail::set_grid(a);
  detail::build_casualty(a, population, land_mask);
  a.population = population;
  return a;
}

}  // namespace fp::assessment
