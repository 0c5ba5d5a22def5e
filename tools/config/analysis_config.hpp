#pragma once
/// Analysis configs (an `analysis` section) for `footprint analyze`: failure-time windows,
/// groupings, containment fractions and sigma levels, the probability grid, the population grid
/// and its synthetic/real label, casualty areas, the energy cut, the per-flight probability
/// scale, destruct lines, individual-risk points and the ship hazard contour. Every key is
/// optional (README.md, "Analysis and exports", lists them with their defaults); unknown and
/// duplicate keys and values out of range are errors with file, line and key path.
#include <string>

#include "assessment/settings.hpp"

namespace fp::config {

/// The settings of the analysis config at `path` (relative paths in it resolve against its
/// directory); ConfigError on any problem.
assessment::Settings load_analysis_config(const std::string& path);

/// The same from YAML text: `file` names it in messages, relative paths resolve against `dir`.
assessment::Settings parse_analysis_config(const std::string& text, const std::string& file, const std::string& dir);

}  // namespace fp::config
