#pragma once
/// Reads a campaign results file (campaign_file.hpp, campaign_histories.hpp) into the plain
/// values an assessment works on, degrees converted to radians.
#include <H5Cpp.h>

#include <string>

#include "assessment/campaign_results.hpp"

namespace fp::output {

/// Root attributes, /spec, /runs, /impacts and, when recorded, /nominal/vehicle (time,
/// latitude, longitude, altitude) and /nominal/iip. Throws std::runtime_error naming `path` if
/// it is not a campaign results file.
assessment::CampaignResults read_campaign_results(const std::string& path);

/// What a reader needs of a results file: the columns it reads (`read`), or every column
/// `footprint run` writes (`complete`: merge and replay, which copy or re-fly whole runs).
enum class ResultsNeed { read, complete };

/// Checks what a reader relies on, reading shapes, not data: the root attributes, /spec, the
/// needed columns of /runs and /impacts present, and every column present with one row per
/// run or impact. Throws std::runtime_error (or H5::Exception) saying what is wrong.
void check_results_file(const H5::H5File& f, ResultsNeed need);

}  // namespace fp::output
