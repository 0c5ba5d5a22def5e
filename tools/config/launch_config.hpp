#pragma once
/// Launch configs (a `vehicle` and a `launch` section): YAML -> a validated
/// fp::vehicle::LaunchSpec. All vehicle keys are spelled in launch_config.cpp and
/// vehicle_parts.cpp; README.md lists them.
#include <string>
#include <variant>
#include <vector>

#include "config/mission_config.hpp"
#include "vehicle/launch_spec.hpp"

namespace fp::config {

vehicle::LaunchSpec parse_launch(const std::string& yaml_text, const std::string& file,
                                 const std::string& dir, const std::vector<std::string>& overrides = {},
                                 Document* document = nullptr, const ParseOptions& options = {});

/// Either kind of mission file: a launch if it has a `vehicle` section, else a ballistic body.
using AnySpec = std::variant<mission::MissionSpec, vehicle::LaunchSpec>;
AnySpec load_any(const std::string& path, const std::vector<std::string>& overrides = {},
                 Document* document = nullptr);

}  // namespace fp::config
