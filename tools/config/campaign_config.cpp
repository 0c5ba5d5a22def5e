#include "config/campaign_config.hpp"

#include <filesystem>
#include <functional>
#include <numbers>

#include "config/dispersion_config.hpp"
#include "config/launch_config.hpp"
#include "config/link_config.hpp"
#include "config/probability_config.hpp"
#include "config/sections.hpp"

namespace fp::config {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using K = vehicle::Failure::Kind;

scenarios::FailureTime read_time(MapReader m) {
  scenarios::FailureTime t;
  if (m.has("uniform")) {
    const auto v = m.numbers("uniform", 2, Range::non_negative());
    t.kind = scenarios::FailureTime::Kind::uniform;
    t.start = v[0];
    t.end = v[1];
  } else if (m.has("phases") || m.has("rate")) {
    const std::string key = m.has("phases") ? "phases" : "rate";
    t.kind = key == "phases" ? scenarios::FailureTime::Kind::phases : scenarios::FailureTime::Kind::rate;
    m.sequence(key, [&](YAML::Node n, const std::string& path) {
      if (!n.IsSequence() || n.size() != 3)
        throw ConfigError(m.where(n, path), path, "expected [start, end, weight]");
      t.phases.push_back({m.number_at(n[0], path + "[0]", Range::non_negative()),
                          m.number_at(n[1], path + "[1]", Range::non_negative()),
                          m.number_at(n[2], path + "[2]", Range::non_negative())});
    });
  } else {
    m.fail_here("expected uniform: [start, end], phases: [[start, end, weight]...] or rate: [[start, end, rate]...]");
  }
  try {
    t.validate();
  } catch (const std::invalid_argument& e) {
    m.fail_here(e.what());
  }
  m.finish();
  return t;
}

int element_index(const MapReader& m, const std::string& key, const vehicle::VehicleModel& v, const std::string& name) {
  for (std::size_t e = 0; e < v.elements.size(); ++e)
    if (v.elements[e].name == name) return static_cast<int>(e);
  std::string known;
  for (const auto& e : v.elements) known += (known.empty() ? "" : ", ") + e.name;
  m.fail(key, "no element '" + name + "' in the vehicle (elements: " + known + ")");
}

/// A failure mode; under a probability model (`stratified`) its probability and failure time come
/// from campaign.probability, so `weight` and `time` are refused.
scenarios::FailureMode read_mode(const MapReader& parent, YAML::Node n, const std::string& path,
                                 const vehicle::VehicleModel& v, bool stratified) {
  MapReader m = parent.reader(n, path);
  scenarios::FailureMode f;
  f.name = m.string("name");
  const std::string kind = m.choice("kind", {"none", "thrust_termination", "partial_thrust_loss", "tvc_hardover",
                                             "stuck_nozzle", "tumble", "no_separation", "premature_separation", "breakup",
                                             "guidance_freeze", "navigation_error", "malfunction_turn"});
  static const std::pair<const char*, K> kinds[] = {
      {"none", K::none}, {"thrust_termination", K::thrust_termination}, {"partial_thrust_loss", K::partial_thrust_loss},
      {"tvc_hardover", K::tvc_hardover}, {"stuck_nozzle", K::stuck_nozzle}, {"tumble", K::tumble},
      {"no_separation", K::no_separation}, {"premature_separation", K::premature_separation}, {"breakup", K::breakup},
      {"guidance_freeze", K::guidance_freeze}, {"navigation_error", K::navigation_error},
      {"malfunction_turn", K::malfunction_turn}};
  for (const auto& [word, k] : kinds)
    if (kind == word) f.kind = k;
  const bool timed = f.kind != K::none && f.kind != K::no_separation;
  if (stratified) {
    for (const char* key : {"weight", "time"})
      if (m.has(key))
        m.fail(key, std::string("campaign.probability sets the modes' probabilities and failure times: remove '") + key + "'");
  } else {
    f.weight = m.number("weight", Range::non_negative());
    if (timed && !(f.kind == K::breakup && m.has("q_alpha_limit_kpa_deg") && !m.has("time"))) f.time = read_time(m.map("time"));
  }
  if (f.kind == K::partial_thrust_loss && m.has("thrust_fraction"))
    f.thrust_fraction = read_distribution(m.map("thrust_fraction"), 1.0);
  if ((f.kind == K::tumble || f.kind == K::malfunction_turn) && m.has("rate_dps"))
    f.rate_magnitude = read_distribution(m.map("rate_dps"), kDeg);
  else if (f.kind == K::malfunction_turn)  // illustrative: 1-10 deg/s
    f.rate_magnitude = dispersions::Uniform(1 * kDeg, 10 * kDeg);
  if ((f.kind == K::guidance_freeze || f.kind == K::navigation_error) && !v.upfg.enabled)
    m.fail("kind", "a guidance failure needs a vehicle under closed-loop guidance (vehicle.guidance.upfg)");
  if (f.kind == K::navigation_error && m.has("position_bias_m")) f.position_bias = read_distribution(m.map("position_bias_m"), 1.0);
  if (f.kind == K::navigation_error && m.has("velocity_bias_mps")) f.velocity_bias = read_distribution(m.map("velocity_bias_mps"), 1.0);
  if (f.kind == K::no_separation || f.kind == K::premature_separation)
    f.element = element_index(m, "element", v, m.string("element"));
  if (f.kind == K::breakup && m.has("q_alpha_limit_kpa_deg"))
    f.q_alpha_limit = m.number("q_alpha_limit_kpa_deg", Range::positive()) * 1e3 * kDeg;
  if (m.has("motor")) {
    const std::string motor = m.string("motor");
    f.motor = -2;
    for (std::size_t k = 0; k < v.motors.size(); ++k)
      if (v.motors[k].spec.name == motor) f.motor = static_cast<int>(k);
    if (f.motor == -2) m.fail("motor", "no motor '" + motor + "' in the vehicle");
  }
  m.finish();
  return f;
}

}  // namespace

namespace {

/// Reads a link config: its text and its links (from the file it names, or as recorded).
using LinkReader = std::function<std::pair<std::string, link::LinkSystem>(const std::string& path)>;

CampaignLink read_link(MapReader& m, const std::string& dir, const LinkReader& read) {
  CampaignLink c;
  c.path = resolve_path(m.string("config"), dir);
  auto [text, system] = read(c.path);
  bool command_uplink = false;
  for (const auto& l : system.links) command_uplink = command_uplink || (l.command && l.uplink);
  if (!command_uplink) m.fail("config", c.path + " has no command link to the vehicle (role: command, to: vehicle)");
  c.text = std::move(text);
  c.system = std::make_shared<const link::LinkSystem>(std::move(system));
  vehicle::CommandLinkSettings& s = c.settings;
  s.sample_interval = m.number_or("sample_interval", 1.0, Range{1e-3, 1e3});
  s.in_the_loop = m.boolean_or("in_the_loop", false);
  if (s.in_the_loop) {
    s.closes_at_db = m.number_or("closes_at_db", 0.0, Range::closed(-50, 50));
    s.retry_window = m.number_or("retry_window", 0.0, Range::closed(0, 1e5));
    s.retry_step = m.number_or("retry_step", 0.1, Range{1e-3, 1e3});
  } else {
    for (const char* k : {"closes_at_db", "retry_window", "retry_step"})
      if (m.has(k)) m.fail(k, "belongs to the link in the loop (in_the_loop: true)");
  }
  m.finish();
  return c;
}

/// The campaign in `root`; `base_mission` reads its mission and `link_reader` a link section's
/// config (from the files they name, or as recorded).
CampaignSpec read_campaign(MapReader& root, const std::string& path, const std::string& dir,
                           const std::function<AnySpec(const std::string& mission_path, Document*)>& base_mission,
                           const LinkReader& link_reader) {
  MapReader m = root.map("campaign");
  CampaignSpec c;
  c.name = m.string_or("name", std::filesystem::path(path).stem().string());
  c.mission_path = resolve_path(m.string("mission"), dir);
  const AnySpec base = base_mission(c.mission_path, &c.mission_document);
  if (!std::holds_alternative<vehicle::LaunchSpec>(base)) m.fail("mission", "the base mission must be a launch (a vehicle section)");
  c.mission = std::get<vehicle::LaunchSpec>(base);
  c.runs = static_cast<std::uint64_t>(m.integer("runs", 1, 100'000'000));
  c.seed = static_cast<std::uint64_t>(m.integer_or("seed", 1, 0, 4'000'000'000L));
  c.threads = static_cast<unsigned>(m.integer_or("threads", 0, 0, 1024));
  c.integrator = read_integrator(m.optional_map("integrator"), c.mission.mission.integrator);
  c.element_integrator = read_integrator(m.optional_map("element_integrator"), c.integrator);
  c.fragment_integrator = read_integrator(m.optional_map("fragment_integrator"), c.integrator);
  c.max_time = m.number_or("max_time", 0.0, Range{0.0, 1e6});
  const bool stratified = m.has("probability");
  m.sequence("failures", [&](YAML::Node n, const std::string& p) {
    c.failures.modes.push_back(read_mode(m, n, p, c.mission.vehicle, stratified));
  });
  try {
    c.failures.validate(!stratified);
  } catch (const std::invalid_argument& e) {
    m.fail("failures", e.what());
  }
  if (stratified) {
    c.probability = read_probability(m.map("probability"), c.failures);
    c.sampling = read_sampling(m.optional_map("sampling"));
    try {
      scenarios::StrataPlan(*c.probability, c.failures, c.sampling, c.runs);
    } catch (const std::invalid_argument& e) {
      m.fail("sampling", e.what());
    }
  } else if (m.has("sampling")) {
    m.fail("sampling", "sampling allocates runs to the strata of campaign.probability, which this campaign does not have");
  }
  if (m.has("fragments")) {
    m.sequence("fragments", [&](YAML::Node n, const std::string& p) {
      MapReader f = m.reader(n, p);
      scenarios::FragmentClass fc;
      fc.name = f.string("name");
      fc.count = static_cast<int>(f.integer("count", 1, 10000));
      fc.mass_fraction = f.number("mass_fraction", Range{0.0, 1.0, true, false});
      fc.area = f.number("area", Range::positive());
      fc.drag_coefficient = f.number("drag_coefficient", Range::positive());
      fc.delta_v = read_distribution(f.map("delta_v"), 1.0);
      f.finish();
      c.fragments.push_back(fc);
    });
  }
  c.dispersions = read_dispersions(m, c.mission_document, c.mission, c.seed);
  if (auto r = m.optional_map("record")) {
    c.record.sample_interval = r->number_or("sample_interval", 1.0, Range{1e-3, 1e4});
    c.record.nominal = r->boolean_or("nominal", true);
    if (auto h = r->optional_map("histories")) {
      c.record.first = static_cast<std::uint64_t>(h->integer_or("first", 0, 0, 100000));
      c.record.every = static_cast<std::uint64_t>(h->integer_or("every", 0, 0, 100'000'000));
      c.record.per_stratum = static_cast<std::uint64_t>(h->integer_or("per_stratum", 0, 0, 1000));
      if (h->has("runs"))
        for (double id : h->numbers("runs", -1, Range::closed(0, 1e8))) c.record.runs.push_back(static_cast<std::uint64_t>(id));
      if (h->has("bodies")) {
        c.record.vehicle = c.record.elements = c.record.fragments = false;
        h->sequence("bodies", [&](YAML::Node n, const std::string& path) {
          const std::string b = n.IsScalar() ? n.Scalar() : "";
          if (b == "vehicle") c.record.vehicle = true;
          else if (b == "elements") c.record.elements = true;
          else if (b == "fragments") c.record.fragments = true;
          else throw ConfigError(h->where(n, path), path, "expected vehicle, elements or fragments, got '" + b + "'");
        });
      }
      h->finish();
    }
    r->finish();
  }
  if (auto l = m.optional_map("link")) c.link = read_link(*l, dir, link_reader);
  bool breakup = false;
  for (const auto& mode : c.failures.modes) breakup = breakup || mode.kind == K::breakup;
  if (breakup) {
    try {
      scenarios::validate(c.fragments);
    } catch (const std::invalid_argument& e) {
      m.fail("fragments", e.what());
    }
  }
  m.finish();
  root.finish();
  return c;
}

}  // namespace

bool is_campaign_file(const std::string& path) {
  try {
    const YAML::Node root = YAML::Load(read_text(path));
    return root.IsMap() && root["campaign"];
  } catch (const std::exception&) {
    return false;
  }
}

CampaignSpec load_campaign(const std::string& path, const std::vector<std::string>& overrides, Document* document) {
  const std::string dir = directory_of(path);
  MapReader root = open_document(read_text(path), path, dir, overrides, document);
  return read_campaign(
      root, path, dir, [](const std::string& mission, Document* d) { return load_any(mission, {}, d); },
      [](const std::string& link_path) {
        std::string text = read_text(link_path);
        link::LinkSystem system = parse_link_config(text, link_path, directory_of(link_path));
        return std::pair{std::move(text), std::move(system)};
      });
}

CampaignSpec recorded_campaign(const std::string& campaign_text, const std::string& label,
                               const std::string& mission_text, const std::string& mission_path,
                               const std::string& link_text, const std::string& link_path) {
  MapReader root = open_document(campaign_text, label, ".", {}, nullptr);
  return read_campaign(
      root, label, ".",
      [&](const std::string&, Document* d) -> AnySpec {
        vehicle::LaunchSpec spec = parse_launch(mission_text, mission_path, directory_of(mission_path), {}, d);
        return spec;
      },
      [&](const std::string&) {
        if (link_text.empty()) throw std::runtime_error(label + ": the campaign has a link section but no recorded link config");
        return std::pair{link_text, parse_link_config(link_text, link_path, directory_of(link_path))};
      });
}

}  // namespace fp::config
