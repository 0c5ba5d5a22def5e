#pragma once
/// Key-path overrides `key.path=value` applied to a YAML tree before validation, so an override
/// (from `--set`, or a campaign's dispersed value) is checked exactly like the file's own
/// values (errors name "--set").
///
/// A key path is dot-separated map keys; a list item is addressed by its index or by the value
/// of its `name` key: `vehicle.elements[3].motor.isp` or `vehicle.elements[first_stage].motor.isp`.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace fp::config {

/// Applies each "a.b[i].c=value" in order; value is YAML (a number, a word, [1, 2, 3], {k: v}).
/// Missing map keys are created; list items must exist. Returns the canonical key paths (list
/// items by index, as the readers name them). Throws ConfigError for a malformed override.
std::vector<std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides);

/// The node at an existing key path and its canonical path, or nullopt (with `why` set) if
/// some part of the path does not exist.
std::optional<std::pair<YAML::Node, std::string>> find_key_path(const YAML::Node& root, const std::string& path,
                                                                std::string* why = nullptr);

}  // namespace fp::config
