#include "config/overrides.hpp"

#include "config/config_error.hpp"

namespace fp::config {
namespace {

/// One step of a key path: a map key, then zero or more list selectors ("3" or "first_stage").
struct Step {
  std::string key;
  std::vector<std::string> selectors;
};

std::vector<Step> split(const std::string& path) {
  std::vector<Step> steps;
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    Step s;
    const auto bracket = part.find('[');
    s.key = part.substr(0, bracket);
    if (s.key.empty()) throw ConfigError({"--set", 0, 0}, path, "empty key in the path");
    for (auto b = bracket; b != std::string::npos; b = part.find('[', b)) {
      const auto close = part.find(']', b);
      if (close == std::string::npos || close == b + 1)
        throw ConfigError({"--set", 0, 0}, path, "expected [index] or [name] after '" + s.key + "'");
      s.selectors.push_back(part.substr(b + 1, close - b - 1));
      b = close + 1;
      if (b < part.size() && part[b] != '[')
        throw ConfigError({"--set", 0, 0}, path, "unexpected '" + part.substr(b) + "' after ']'");
    }
    steps.push_back(std::move(s));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return steps;
}

/// The item of a list chosen by index or by its `name`, or an invalid node; `index` is set.
YAML::Node select(const YAML::Node& list, const std::string& selector, std::size_t& index) {
  const bool numeric = selector.find_first_not_of("0123456789") == std::string::npos;
  if (numeric) {
    index = std::stoul(selector);
    return index < list.size() ? list[index] : YAML::Node(YAML::NodeType::Undefined);
  }
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].IsMap() && list[i]["name"] && list[i]["name"].IsScalar() && list[i]["name"].Scalar() == selector) {
      index = i;
      return list[i];
    }
  return YAML::Node(YAML::NodeType::Undefined);
}

/// Walks `steps` from `root`; with `create`, missing map keys become maps (the last one is left
/// for the caller). Returns the parent of the last key, its canonical path, or throws.
YAML::Node walk(YAML::Node root, const std::vector<Step>& steps, const std::string& path, bool create,
                std::string& canonical) {
  YAML::Node node;
  node.reset(root);
  canonical.clear();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    if (!node.IsMap() && !(create && node.IsNull()))
      throw ConfigError({"--set", 0, 0}, path, "'" + s.key + "' is below a value that is not a map");
    canonical += (canonical.empty() ? "" : ".") + s.key;
    if (k + 1 == steps.size() && s.selectors.empty()) return node;
    // Read through a const node: reading never inserts a key (a missing one is an invalid node,
    // which reset() refuses).
    const YAML::Node child = static_cast<const YAML::Node&>(node)[s.key];
    YAML::Node next;
    if (child) {
      next.reset(child);
    } else {
      if (!create || !s.selectors.empty())
        throw ConfigError({"--set", 0, 0}, path, "no key '" + canonical + "' in the document");
      node[s.key] = YAML::Node(YAML::NodeType::Map);
      next.reset(node[s.key]);
    }
    for (std::size_t j = 0; j < s.selectors.size(); ++j) {
      if (!next.IsSequence()) throw ConfigError({"--set", 0, 0}, path, "'" + canonical + "' is not a list");
      std::size_t index = 0;
      YAML::Node item = select(next, s.selectors[j], index);
      if (!item)
        throw ConfigError({"--set", 0, 0}, path,
                          "'" + canonical + "' has no item [" + s.selectors[j] + "] (" + std::to_string(next.size()) +
                              " items; select by index or by name)");
      canonical += "[" + std::to_string(index) + "]";
      if (k + 1 == steps.size() && j + 1 == s.selectors.size()) {
        // The path ends on a list item: its parent is the list.
        return next;
      }
      next.reset(item);
    }
    node.reset(next);
  }
  return node;
}

}  // namespace

std::vector<std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides) {
  std::vector<std::string> paths;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const std::string path = o.substr(0, eq);
    if (eq == std::string::npos || path.empty()) throw ConfigError({"--set", 0, 0}, o, "expected key.path=value");
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError({"--set", 0, 0}, path, "malformed value: " + e.msg);
    }
    const std::vector<Step> steps = split(path);
    std::string canonical;
    YAML::Node parent = walk(root, steps, path, true, canonical);
    const Step& last = steps.back();
    if (last.selectors.empty()) {
      parent[last.key] = value;
    } else {
      const auto open = canonical.rfind('[');
      parent[std::stoul(canonical.substr(open + 1))] = value;
    }
    paths.push_back(canonical);
  }
  return paths;
}

std::optional<std::pair<YAML::Node, std::string>> find_key_path(const YAML::Node& root, const std::string& path,
                                                                std::string* why) {
  try {
    const std::vector<Step> steps = split(path);
    std::string canonical;
    const YAML::Node parent = walk(root, steps, path, false, canonical);
    const Step& last = steps.back();
    if (last.selectors.empty() && !parent.IsMap()) {
      if (why) *why = "'" + canonical + "' is below a value that is not a map";
      return std::nullopt;
    }
    const YAML::Node node = last.selectors.empty() ? parent[last.key]
                                                   : parent[std::stoul(canonical.substr(canonical.rfind('[') + 1))];
    if (!node) {
      if (why) *why = "no key '" + canonical + "' in the document";
      return std::nullopt;
    }
    return std::make_pair(node, canonical);
  } catch (const ConfigError& e) {
    if (why) *why = e.what();
    return std::nullopt;
  }
}

}  // namespace fp::config
