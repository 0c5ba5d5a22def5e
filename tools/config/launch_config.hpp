#pragma once
/// Launch configs (a `vehicle` and a `launch` section): YAML -> a validated
/// fp::vehicle::LaunchSpec. All vehicle keys are spelled in launch_config.cpp and
/// vehicle_parts.cpp; README.md lists them.
#include <string>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/mission_config.hpp"
#include "vehicle/launch_spec.hpp"

namespace fp::config {

vehicle::LaunchSpec parse_launch(const std::string& yaml_text, const std::string& file,
                                 const std::string& dir, const std::vector<std::string>& overrides = {},
                                 Document* document = nullptr, const ParseOptions& options = {});

/// The same from a tree of load_document whose keys `set_paths` (canonical key paths) the
/// program has set: a campaign's runs re-read their dispersed mission without scanning the text.
vehicle::LaunchSpec parse_launch_tree(YAML::Node root, const std::string& file, const std::string& dir,
                                      const std::vector<std::string>& set_paths, const ParseOptions& options);

/// Either kind of mission file: a launch if it has a `vehicle` section, else a ballistic body.
using AnySpec = std::variant<mission::MissionSpec, vehicle::LaunchSpec>;
AnySpec load_any(const std::string& path, const std::vector<std::string>& overrides = {},
                 Document* document = nullptr);

}  // namespace fp::config
