#include "config/dispersion_config.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <mutex>
#include <numbers>
#include <set>

#include "config/config_error.hpp"
#include "config/launch_config.hpp"
#include "config/overrides.hpp"
#include "config/sections.hpp"

namespace fp::config {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string exact(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// Every motor of the base mission that has no propellant_mass in the file gets its nominal one
/// (the default is what the nominal burn needs): a dispersed Isp or thrust then changes the
/// burn, not what the tank was loaded with.
std::vector<std::string> resolved_propellants(const YAML::Node& root, const vehicle::LaunchSpec& mission) {
  std::vector<std::string> out;
  const YAML::Node elements = root["vehicle"]["elements"];
  if (!elements || !elements.IsSequence()) return out;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const YAML::Node el = elements[i];
    if (!el.IsMap() || !el["motor"] || !el["motor"].IsMap() || el["motor"]["propellant_mass"]) continue;
    const std::string name = el["name"].as<std::string>("");
    const bool ring = el["count"] && el["count"].as<int>(1) > 1;
    const std::string first = ring ? name + "_1" : name;
    for (const auto& mo : mission.vehicle.motors)
      if (mo.element >= 0 && mission.vehicle.elements[static_cast<std::size_t>(mo.element)].name == first)
        out.push_back("vehicle.elements[" + std::to_string(i) + "].motor.propellant_mass=" + exact(mo.propellant_mass));
  }
  return out;
}

/// Re-reads the base mission with some keys set: the same validation as the file's own values.
/// The text is scanned into a tree once per tree, not once per run: a rebuild (on any of the
/// campaign's worker threads) takes a tree from the pool, writes the values into its scalars in
/// place, reads the mission from it and gives it back. Every rebuild writes every dispersed
/// key, so what a tree held before does not show in a result. (In place: yaml-cpp keeps every
/// node a tree ever had, so replacing the nodes, as an override does, would grow it each run.)
class Rebuilder {
 public:
  Rebuilder(std::string text, std::string file, std::string dir, std::vector<std::string> fixed)
      : shared_(std::make_shared<Shared>()) {
    shared_->text = std::move(text);
    shared_->file = std::move(file);
    shared_->dir = std::move(dir);
    shared_->fixed = std::move(fixed);
  }
  ParseOptions& options() { return shared_->options; }
  const std::vector<std::string>& fixed() const { return shared_->fixed; }

  vehicle::LaunchSpec operator()(const std::vector<std::pair<std::string, double>>& values) const {
    std::unique_ptr<Tree> tree = take(values);
    for (std::size_t i = 0; i < values.size(); ++i) tree->scalars[i] = exact(values[i].second);
    vehicle::LaunchSpec spec;
    try {
      spec = parse_launch_tree(tree->root, shared_->file, shared_->dir, tree->paths, shared_->options);
    } catch (...) {
      give_back(std::move(tree));
      throw;
    }
    give_back(std::move(tree));
    return spec;
  }

 private:
  struct Tree {
    YAML::Node root;
    std::vector<std::string> keys, paths;  ///< as asked for; canonical
    std::vector<YAML::Node> scalars;       ///< the nodes of the keys, in the tree
  };
  struct Shared {
    std::string text, file, dir;
    std::vector<std::string> fixed;
    ParseOptions options;
    std::mutex mutex;
    std::vector<std::unique_ptr<Tree>> pool;
  };

  /// A pooled tree for these keys, or a new one.
  std::unique_ptr<Tree> take(const std::vector<std::pair<std::string, double>>& values) const {
    std::vector<std::string> keys;
    for (const auto& kv : values) keys.push_back(kv.first);
    {
      const std::lock_guard<std::mutex> lock(shared_->mutex);
      auto& pool = shared_->pool;
      for (auto it = pool.begin(); it != pool.end(); ++it)
        if ((*it)->keys == keys) {
          std::unique_ptr<Tree> t = std::move(*it);
          pool.erase(it);
          return t;
        }
    }
    auto t = std::make_unique<Tree>();
    t->root = load_document(shared_->text, shared_->file);
    apply_overrides(t->root, shared_->fixed);
    for (const auto& [key, v] : values) {
      t->paths.push_back(apply_overrides(t->root, {key + "=" + exact(v)}).front());
      const auto found = find_key_path(t->root, t->paths.back());
      if (!found || !found->first.IsScalar()) throw ConfigError({"--set", 0, 0}, key, "not a number in the mission");
      t->scalars.push_back(found->first);
    }
    t->keys = std::move(keys);
    return t;
  }
  void give_back(std::unique_ptr<Tree> tree) const {
    const std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->pool.push_back(std::move(tree));
  }
  std::shared_ptr<Shared> shared_;  // std::function copies its target
};

std::optional<dispersions::Distribution> optional_distribution(MapReader& m, const std::string& key, double scale) {
  if (!m.has(key)) return std::nullopt;
  return read_distribution(m.map(key), scale);
}

scenarios::KeyDispersion read_key(MapReader d, const YAML::Node& root) {
  const std::string key = d.string("key");
  const int modes = d.has("relative") + d.has("absolute") + d.has("value");
  if (modes != 1) d.fail_here("give one of relative: {...}, absolute: {...} or value: {...} (the distribution)");
  const std::string word = d.has("relative") ? "relative" : d.has("absolute") ? "absolute" : "value";
  const dispersions::Mode mode = word == "relative"   ? dispersions::Mode::relative
                                 : word == "absolute" ? dispersions::Mode::absolute
                                                      : dispersions::Mode::value;
  scenarios::KeyDispersion k{{key, read_distribution(d.map(word), 1.0), mode}, 0.0};
  std::string why;
  if (const auto found = find_key_path(root, key, &why)) {
    if (!found->first.IsScalar()) d.fail("key", "'" + key + "' is not a number in the base mission");
    try {
      k.nominal = found->first.as<double>();
    } catch (const YAML::Exception&) {
      d.fail("key", "'" + key + "' is '" + found->first.Scalar() + "' in the base mission, not a number");
    }
    k.dispersion.key_path = found->second;
  } else {
    if (mode != dispersions::Mode::value)
      d.fail("key", why + "; a key the base mission does not set can only be dispersed with value: {...}");
    YAML::Node copy = YAML::Clone(root);
    try {
      k.dispersion.key_path = apply_overrides(copy, {key + "=0"}).front();
    } catch (const ConfigError& e) {
      d.fail("key", e.message());
    }
  }
  d.finish();
  return k;
}

void read_thrust(MapReader t, const vehicle::LaunchSpec& mission, std::vector<scenarios::ThrustDispersion>& out) {
  const std::string motor = t.string("motor");
  scenarios::ThrustDispersion td;
  td.scale = optional_distribution(t, "scale", 1.0);
  td.stretch = optional_distribution(t, "stretch", 1.0);
  if (auto n = t.optional_map("noise")) {
    td.noise.sigma = n->number("sigma", Range::non_negative());
    td.noise.tau = n->number("correlation_time", Range::positive());
    // Every grid point is a corner of the thrust curve (an event): a few seconds apart by default.
    td.noise.dt = n->number_or("step", std::clamp(td.noise.tau / 2, 0.5, 5.0), Range{0.05, 1e4});
    n->finish();
  }
  if (!td.scale && !td.stretch && !(td.noise.sigma > 0)) t.fail_here("give scale, stretch and/or noise");
  bool any = false;
  for (std::size_t i = 0; i < mission.vehicle.motors.size(); ++i) {
    const std::string& name = mission.vehicle.motors[i].spec.name;
    const bool copy = name.size() > motor.size() + 1 && name.rfind(motor + "_", 0) == 0 &&
                      name.find_first_not_of("0123456789", motor.size() + 1) == std::string::npos;
    if (name != motor && !copy) continue;
    for (const auto& o : out)
      if (o.motor == name) t.fail("motor", "motor '" + name + "' is dispersed twice");
    scenarios::ThrustDispersion each = td;
    each.motor = name;
    each.motor_index = static_cast<int>(i);
    out.push_back(each);
    any = true;
  }
  if (!any) {
    std::string known;
    for (const auto& mo : mission.vehicle.motors) known += (known.empty() ? "" : ", ") + mo.spec.name;
    t.fail("motor", "no motor '" + motor + "' in the vehicle (motors: " + known + ")");
  }
  t.finish();
}

scenarios::WindDispersion read_wind(MapReader w) {
  scenarios::WindDispersion wd;
  wd.scale = optional_distribution(w, "scale", 1.0);
  wd.rotation = optional_distribution(w, "rotation_deg", kDeg);
  if (auto n = w.optional_map("noise")) {
    wd.sigma = n->number("sigma", Range::non_negative());
    wd.correlation_length = n->number_or("correlation_length", wd.correlation_length, Range::positive());
    wd.step = n->number_or("step", wd.step, Range{10.0, 1e5});
    wd.top = n->number_or("top", wd.top, Range{0.0, 2e5, true, false});
    if (wd.top / wd.step > 2000) n->fail("step", "more than 2000 rows below top");
    n->finish();
  }
  if (!wd.scale && !wd.rotation && !(wd.sigma > 0)) w.fail_here("give scale, rotation_deg and/or noise");
  w.finish();
  return wd;
}

}  // namespace

dispersions::Distribution read_distribution(MapReader m, double scale) {
  try {
    if (m.has("uniform")) {
      const auto v = m.numbers("uniform", 2);
      m.finish();
      return dispersions::Uniform(v[0] * scale, v[1] * scale);
    }
    if (m.has("normal")) {
      const auto v = m.numbers("normal", 2);
      m.finish();
      return dispersions::Normal(v[0] * scale, v[1] * scale);
    }
    if (m.has("truncated_normal")) {
      const auto v = m.numbers("truncated_normal", 4);
      m.finish();
      return dispersions::TruncatedNormal(v[0] * scale, v[1] * scale, v[2] * scale, v[3] * scale);
    }
    if (m.has("triangular")) {
      const auto v = m.numbers("triangular", 3);
      m.finish();
      return dispersions::Triangular(v[0] * scale, v[1] * scale, v[2] * scale);
    }
    if (m.has("lognormal")) {
      const auto v = m.numbers("lognormal", 2);
      m.finish();
      return dispersions::Lognormal::from_median_factor(v[0] * scale, v[1]);
    }
  } catch (const std::invalid_argument& e) {
    m.fail_here(e.what());
  }
  m.fail_here("expected a distribution: {uniform: [a, b]}, {normal: [mean, sigma]}, "
              "{truncated_normal: [mean, sigma, lo, hi]}, {triangular: [a, mode, b]} or {lognormal: [median, factor]}");
}

/// campaign.correlations: [{values: [NAME, ...], matrix: [[1, r], [r, 1]]}], NAME a dispersed
/// key path (as written in dispersions) or a recorded thrust/wind value (thrust.MOTOR.scale).
void read_correlations(MapReader& c, const YAML::Node& root, scenarios::DispersionSet& set) {
  const std::vector<std::string> columns = set.columns();
  std::set<std::size_t> used;
  c.sequence("correlations", [&](YAML::Node n, const std::string& path) {
    MapReader g = c.reader(n, path);
    std::vector<std::size_t> index;
    g.sequence("values", [&](YAML::Node v, const std::string& vpath) {
      if (!v.IsScalar()) throw ConfigError(g.where(v, vpath), vpath, "expected the name of a dispersed value");
      std::string name = v.Scalar();
      if (const auto found = find_key_path(root, name)) name = found->second;  // list items by index
      const auto it = std::find(columns.begin(), columns.end(), name);
      if (it == columns.end()) throw ConfigError(g.where(v, vpath), vpath, "'" + name + "' is no dispersed value of this campaign");
      const auto k = static_cast<std::size_t>(it - columns.begin());
      if (!used.insert(k).second) throw ConfigError(g.where(v, vpath), vpath, "'" + name + "' is in two correlation groups");
      index.push_back(k);
    });
    std::vector<std::vector<double>> matrix;
    g.sequence("matrix", [&](YAML::Node row, const std::string& rpath) {
      if (!row.IsSequence()) throw ConfigError(g.where(row, rpath), rpath, "expected a row [r1, r2, ...]");
      std::vector<double> r;
      for (std::size_t j = 0; j < row.size(); ++j) r.push_back(g.number_at(row[j], rpath + "[" + std::to_string(j) + "]", Range::closed(-1, 1)));
      matrix.push_back(std::move(r));
    });
    try {
      set.correlations.push_back(scenarios::correlation_group(std::move(index), matrix));
    } catch (const std::invalid_argument& e) {
      g.fail("matrix", e.what());
    }
    g.finish();
  });
}

scenarios::DispersionSet read_dispersions(MapReader& c, const Document& doc, const vehicle::LaunchSpec& mission,
                                          std::uint64_t seed) {
  scenarios::DispersionSet set;
  YAML::Node root = YAML::Load(doc.text);
  Rebuilder rebuild{doc.text, doc.file, doc.directory, resolved_propellants(root, mission)};
  rebuild.options().gravity = mission.mission.environment.gravity.coefficients;
  rebuild.options().gravity_file = mission.mission.environment.gravity.file;
  rebuild.options().dispersed = true;
  apply_overrides(root, rebuild.fixed());
  if (c.has("dispersions")) {
    std::set<std::string> seen;
    c.sequence("dispersions", [&](YAML::Node n, const std::string& path) {
      MapReader d = c.reader(n, path);
      set.keys.push_back(read_key(d, root));
      if (!seen.insert(set.keys.back().dispersion.key_path).second)
        throw ConfigError(c.where(n, path), path, "'" + set.keys.back().dispersion.key_path + "' is dispersed twice");
    });
    set.rebuild = rebuild;
    // Every key at its nominal value (or run 0's draw where the file has none) must validate.
    std::vector<std::pair<std::string, double>> values;
    for (const auto& k : set.keys)
      values.emplace_back(k.dispersion.key_path, k.dispersion.mode == dispersions::Mode::value
                                                     ? dispersions::apply(k.dispersion, 0.0, seed, 0).value
                                                     : k.nominal);
    try {
      set.rebuild(values);
    } catch (const ConfigError& e) {
      c.fail("dispersions", "the base mission does not accept " + e.key_path() + ": " + e.message());
    }
  }
  if (c.has("thrust"))
    c.sequence("thrust", [&](YAML::Node n, const std::string& path) { read_thrust(c.reader(n, path), mission, set.thrust); });
  if (auto w = c.optional_map("wind")) set.wind = read_wind(std::move(*w));
  if (c.has("correlations")) read_correlations(c, root, set);
  return set;
}

}  // namespace fp::config
