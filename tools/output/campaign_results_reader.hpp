#pragma once
/// Reads a campaign results file (campaign_file.hpp, campaign_histories.hpp) into the plain
/// values an assessment works on, degrees converted to radians.
#include <string>

#include "assessment/campaign_results.hpp"

namespace fp::output {

/// Root attributes, /spec, /runs, /impacts and, when recorded, /nominal/vehicle (time,
/// latitude, longitude, altitude) and /nominal/iip. Throws std::runtime_error naming `path` if
/// it is not a campaign results file.
assessment::CampaignResults read_campaign_results(const std::string& path);

}  // namespace fp::output
