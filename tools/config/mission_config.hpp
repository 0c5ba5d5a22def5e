#pragma once
/// Mission configs: YAML text -> a validated fp::mission::MissionSpec. All keys of a mission
/// file are spelled in mission_config.cpp and documented in configs/README.md.
#include <string>
#include <vector>

#include <memory>

#include "mission/mission_spec.hpp"

namespace fp::config {

/// A parsed YAML document and where it came from, with command-line overrides applied.
struct Document {
  std::string file;        ///< path as given
  std::string directory;   ///< for resolving relative paths in the config
  std::string text;        ///< the YAML actually used (after --set), for the output file
  std::vector<std::string> overrides;  ///< the --set arguments, in order
};

/// How a document is read.
struct ParseOptions {
  /// Coefficients already read: a gravity file with the same path and at least this degree is
  /// not read again (the runs of a campaign re-read their dispersed mission).
  std::shared_ptr<const gravity::Coefficients> gravity;
  std::string gravity_file;  ///< the file `gravity` was read from
  /// A dispersed copy of a validated mission: the design plausibility checks of the nominal
  /// (e.g. a tank holding what its burn needs) do not apply; a dispersed run that burns more
  /// than it carries simply depletes. Hard validity checks (positive masses ...) still do.
  bool dispersed = false;
};

/// Reads a mission file, applies `key.path=value` overrides and validates everything.
/// Throws ConfigError (file, line, key path, what was expected) on any problem.
mission::MissionSpec load_mission(const std::string& path,
                                  const std::vector<std::string>& overrides = {},
                                  Document* document = nullptr);

/// The same from YAML text (`file` names it in messages; relative paths resolve against `dir`).
mission::MissionSpec parse_mission(const std::string& yaml_text, const std::string& file,
                                   const std::string& dir,
                                   const std::vector<std::string>& overrides = {},
                                   Document* document = nullptr);

}  // namespace fp::config
