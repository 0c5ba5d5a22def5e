#include "config/yaml_reader.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace fp::config {

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  std::ostringstream s;
  s.precision(10);
  const bool has_lo = lo > -1e308, has_hi = hi < 1e308;
  if (has_lo && has_hi)
    s << "a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  else if (has_lo)
    s << "a number " << (lo_open ? "> " : ">= ") << lo;
  else if (has_hi)
    s << "a number " << (hi_open ? "< " : "<= ") << hi;
  else
    s << "a finite number";
  return s.str();
}

Location location(const YAML::Node& n, const std::string& file) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

Location MapReader::where(const YAML::Node& n, const std::string& path) const {
  if (overridden_)
    for (const std::string& o : *overridden_)
      if (path == o || path.rfind(o + ".", 0) == 0 || path.rfind(o + "[", 0) == 0) return {"--set", 0, 0};
  return location(n, file_);
}

MapReader MapReader::reader(YAML::Node node, const std::string& path) const {
  return MapReader(std::move(node), path, file_, overridden_);
}

namespace {

/// The scalar's number: a plain decimal (the YAML 1.2 core schema's float, [-+]?(.d+|d+(.d*)?)
/// ([eE][-+]?d+)?) by from_chars, correctly rounded as yaml-cpp's stream conversion is, so the
/// same double; anything else (.inf, .nan, an error) through yaml-cpp. A dispersed run reads its
/// mission anew, and the stream conversion was a fifth of that.
double fast_number(const YAML::Node& n) {
  const std::string& text = n.Scalar();
  const char* first = text.data();
  const char* last = first + text.size();
  const bool plus = first != last && *first == '+';
  if (plus) ++first;
  const char* digits = !plus && first != last && *first == '-' ? first + 1 : first;
  if (digits != last && (std::isdigit(static_cast<unsigned char>(*digits)) || *digits == '.')) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
    // (A subnormal goes to yaml-cpp too: its stream conversion may refuse one.)
    if (ec == std::errc() && end == last && (v == 0.0 || std::abs(v) >= std::numeric_limits<double>::min())) return v;
  }
  return n.as<double>();
}

}  // namespace

double MapReader::number_at(const YAML::Node& n, const std::string& path, Range r) const {
  if (!n.IsScalar())
    throw ConfigError(where(n, path), path, "expected " + r.describe() + ", got a " +
                                                   (n.IsMap() ? "map" : n.IsSequence() ? "list" : "null"));
  double v;
  try {
    v = fast_number(n);
  } catch (const YAML::Exception&) {
    throw ConfigError(where(n, path), path,
                      "expected " + r.describe() + ", got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v))
    throw ConfigError(where(n, path), path, "expected " + r.describe() + ", got " + n.Scalar());
  if (!r.contains(v))
    throw ConfigError(where(n, path), path, "expected " + r.describe() + ", got " + n.Scalar());
  return v;
}

MapReader::MapReader(YAML::Node node, std::string path, std::string file,
                     std::shared_ptr<const std::set<std::string>> overridden)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)), overridden_(std::move(overridden)) {
  if (!node_.IsMap())
    throw ConfigError(where(node_, path_), path_,
                      std::string("expected a map of keys, got ") +
                          (node_.IsSequence() ? "a list" : node_.IsScalar() ? "'" + node_.Scalar() + "'" : "nothing"));
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw ConfigError(location(kv.first, file_), path_, "keys must be plain words");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second)
      throw ConfigError(where(kv.first, path_of(k)), path_of(k), "duplicate key");
  }
}

bool MapReader::has(const std::string& key) const {
  const YAML::Node& self = node_;
  return static_cast<bool>(self[key]);
}

bool MapReader::is_map(const std::string& key) const {
  const YAML::Node& self = node_;
  const YAML::Node n = self[key];
  return n && n.IsMap();
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

Location MapReader::location_of(const std::string& key) const {
  const YAML::Node& self = node_;
  if (const YAML::Node n = self[key]) return where(n, path_of(key));
  return where(node_, path_of(key));
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(location_of(key), path_of(key), message);
}

void MapReader::fail_here(const std::string& message) const {
  throw ConfigError(where(node_, path_), path_, message);
}

YAML::Node MapReader::child(const std::string& key) {
  used_.insert(key);
  const YAML::Node& self = node_;
  const YAML::Node n = self[key];
  if (!n) throw ConfigError(where(node_, path_), path_of(key), "required key is missing");
  return n;
}

double MapReader::number(const std::string& key, Range r) {
  return number_at(child(key), path_of(key), r);
}

double MapReader::number_or(const std::string& key, double fallback, Range r) {
  return has(key) ? number(key, r) : (used_.insert(key), fallback);
}

long MapReader::integer(const std::string& key, long lo, long hi) {
  const YAML::Node n = child(key);
  long v;
  try {
    v = n.as<long>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(n, path_of(key)), path_of(key),
                      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got '" + (n.IsScalar() ? n.Scalar() : std::string("non-scalar")) + "'");
  }
  if (v < lo || v > hi)
    throw ConfigError(where(n, path_of(key)), path_of(key),
                      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + n.Scalar());
  return v;
}

long MapReader::integer_or(const std::string& key, long fallback, long lo, long hi) {
  return has(key) ? integer(key, lo, hi) : (used_.insert(key), fallback);
}

bool MapReader::boolean_or(const std::string& key, bool fallback) {
  if (!has(key)) return used_.insert(key), fallback;
  const YAML::Node n = child(key);
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(n, path_of(key)), path_of(key),
                      "expected true or false, got '" + (n.IsScalar() ? n.Scalar() : std::string("non-scalar")) + "'");
  }
}

std::string MapReader::string(const std::string& key) {
  const YAML::Node n = child(key);
  if (!n.IsScalar())
    throw ConfigError(where(n, path_of(key)), path_of(key), "expected a text value");
  return n.Scalar();
}

std::string MapReader::string_or(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : (used_.insert(key), fallback);
}

std::string MapReader::choice(const std::string& key, std::initializer_list<const char*> allowed,
                              const std::string& fallback) {
  std::string list;
  for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  if (!has(key) && !fallback.empty()) return used_.insert(key), fallback;
  const std::string v = string(key);
  for (const char* a : allowed)
    if (v == a) return v;
  fail(key, "expected one of " + list + ", got '" + v + "'");
}

MapReader MapReader::map(const std::string& key) { return MapReader(child(key), path_of(key), file_, overridden_); }

std::optional<MapReader> MapReader::optional_map(const std::string& key) {
  if (!has(key)) return used_.insert(key), std::nullopt;
  return map(key);
}

std::vector<double> MapReader::numbers(const std::string& key, int length, Range r) {
  const YAML::Node n = child(key);
  const std::string what = length > 0 ? "a list of " + std::to_string(length) + " numbers"
                                      : std::string("a non-empty list of numbers");
  if (!n.IsSequence() || (length > 0 && static_cast<int>(n.size()) != length) || n.size() == 0)
    throw ConfigError(where(n, path_of(key)), path_of(key), "expected " + what);
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i)
    v.push_back(number_at(n[i], path_of(key) + "[" + std::to_string(i) + "]", r));
  return v;
}

void MapReader::sequence(const std::string& key,
                         const std::function<void(YAML::Node, const std::string&)>& item) {
  const YAML::Node n = child(key);
  if (!n.IsSequence()) throw ConfigError(where(n, path_of(key)), path_of(key), "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) item(n[i], path_of(key) + "[" + std::to_string(i) + "]");
}

void MapReader::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (used_.count(k)) continue;
    std::string known;
    for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
    throw ConfigError(where(kv.first, path_of(k)), path_of(k),
                      "unknown key (expected one of: " + known + ")");
  }
}

}  // namespace fp::config
