#pragma once
/// Internal to analysis_file.cpp: the tables of ANALYSIS.h5 other than /groups and /ship_hazard
/// (/classes, /modes, /windows, /impacts, /grids, /casualty, /individual_risk, /iip,
/// /destruct_lines, /nominal), as analysis_file.hpp lays them out.
#include <H5Cpp.h>

#include "assessment/assessment.hpp"

namespace fp::output {
void write_analysis_tables(H5::H5File& f, const assessment::Assessment& a);
}  // namespace fp::output
