#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <Eigen/Core>
#include <tbb/parallel_for.h>

#include "analysis/ground_track.hpp"
#include "assessment/steps.hpp"

namespace fp::assessment {

std::string Grouping::name() const {
  std::string s;
  const auto add = [&](bool on, const char* word) {
    if (on) s += (s.empty() ? "" : "+") + std::string(word);
  };
  add(by_class, "class");
  add(by_mode, "mode");
  add(by_window, "window");
  return s.empty() ? "all" : s;
}

namespace detail {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

int body_rank(const std::string& body) { return body == "vehicle" ? 0 : body == "element" ? 1 : 2; }

/// "strap_on_3" -> "strap_on"; "" when the name is not BASE_DIGITS.
std::string numbered_base(const std::string& name) {
  const auto u = name.rfind('_');
  if (u == std::string::npos || u == 0 || u + 1 == name.size()) return "";
  for (std::size_t k = u + 1; k < name.size(); ++k)
    if (name[k] < '0' || name[k] > '9') return "";
  return name.substr(0, u);
}

std::string format_time(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", t);
  return b;
}

}  // namespace

std::string window_label(double start, double end, bool last) {
  if (std::isinf(start)) return "untimed";
  return "[" + format_time(start) + ", " + (std::isinf(end) ? "inf" : format_time(end)) +
         (last && !std::isinf(end) ? "] s" : ") s");
}

void classify(const CampaignResults& r, Assessment& a) {
  const Settings& s = a.settings;
  if (r.runs.empty()) throw std::invalid_argument(r.source_file + ": the results hold no runs");
  weigh_runs(r, a);

  // Failure-time windows, then the untimed one.
  const std::vector<double> edges = s.window_edges.empty() ? std::vector<double>{0.0, inf} : s.window_edges;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
    a.windows.push_back({edges[k], edges[k + 1], window_label(edges[k], edges[k + 1], k + 2 == edges.size())});
  const int untimed = static_cast<int>(a.windows.size());
  a.windows.push_back({inf, inf, "untimed"});
  const auto window_of = [&](double t) {
    if (std::isinf(t)) return untimed;
    if (t < edges.front() || t > edges.back()) return -1;
    const auto it = std::upper_bound(edges.begin(), edges.end(), t);
    return std::min(static_cast<int>(it - edges.begin()) - 1, untimed - 1);
  };

  // Modes present in the runs, by their campaign index.
  std::map<int, ModeInfo> modes;
  std::map<std::uint64_t, std::size_t> run_row;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const RunRow& run = r.runs[i];
    if (!run_row.emplace(run.run, i).second)
      throw std::invalid_argument(r.source_file + ": run " + std::to_string(run.run) + " is listed twice");
    ModeInfo& m = modes[run.mode];
    m.index = run.mode;
    m.name = run.mode_name;
    m.kind = run.failure_kind;
    ++m.runs;
  }
  std::map<int, int> mode_index;
  for (auto& [index, m] : modes) {
    mode_index[index] = static_cast<int>(a.modes.size());
    a.modes.push_back(m);
  }
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    a.run_info[i].mode = mode_index.at(r.runs[i].mode);
    a.run_info[i].window = window_of(r.runs[i].failure_time);
    a.run_info[i].fts_rule = r.runs[i].fts_rule;
    a.run_info[i].fts_time = r.runs[i].fts_time;
    a.run_info[i].failure_time = r.runs[i].failure_time;
    a.run_info[i].link_min_margin = r.runs[i].link_min_margin;
    a.run_info[i].link_margin_at_command = r.runs[i].link_margin_at_command;
    a.run_info[i].link_min_margin_in_view = r.runs[i].link_min_margin_in_view;
    a.run_info[i].link_seconds_out_of_view = r.runs[i].link_seconds_out_of_view;
    a.run_info[i].fts_command = r.runs[i].fts_command;
  }

  // Classes: numbered copies of elements merged when at least two share a base.
  std::map<std::string, std::set<std::string>> copies;
  if (s.merge_numbered_copies)
    for (const ImpactRow& im : r.impacts)
      if (im.body == "element" && !numbered_base(im.body_name).empty()) copies[numbered_base(im.body_name)].insert(im.body_name);
  const auto class_name = [&](const ImpactRow& im) {
    if (im.body != "element") return im.body_name;
    const std::string base = numbered_base(im.body_name);
    const auto it = copies.find(base);
    return it != copies.end() && it->second.size() >= 2 ? base : im.body_name;
  };
  struct Seen {
    int rank, first_id;
    std::string body;
  };
  std::map<std::string, Seen> seen;
  for (const ImpactRow& im : r.impacts) {
    auto [it, fresh] = seen.try_emplace(class_name(im), Seen{body_rank(im.body), im.body_id, im.body});
    if (!fresh) it->second.first_id = std::min(it->second.first_id, im.body_id);
  }
  std::vector<std::pair<std::string, Seen>> order(seen.begin(), seen.end());
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) {
    return std::tie(x.second.rank, x.second.first_id, x.first) < std::tie(y.second.rank, y.second.first_id, y.first);
  });
  std::map<std::string, int> class_index;
  for (const auto& [name, info] : order) {
    class_index[name] = static_cast<int>(a.classes.size());
    const auto o = s.casualty_areas.find(name);
    a.classes.push_back({name, info.body, 0, 0, o != s.casualty_areas.end() ? o->second : nan});
  }

  std::vector<std::set<std::uint64_t>> class_runs(a.classes.size());
  for (const ImpactRow& im : r.impacts) {
    const auto row = run_row.find(im.run);
    if (row == run_row.end())
      throw std::invalid_argument(r.source_file + ": an impact of run " + std::to_string(im.run) + ", which /runs does not hold");
    const RunRow& run = r.runs[row->second];
    if (a.run_info[row->second].stratum < 0) continue;  // an error run: left out of every estimate
    ImpactRecord rec;
    rec.run = im.run;
    rec.cls = class_index.at(class_name(im));
    rec.mode = mode_index.at(run.mode);
    rec.failure_time = run.failure_time;
    rec.window = window_of(run.failure_time);
    rec.time = im.time;
    rec.point = {im.latitude, im.longitude};
    rec.run_index = row->second;
    rec.weight = a.run_info[row->second].weight;
    rec.kinetic_energy = im.kinetic_energy;
    rec.mass = im.mass;
    const double override_area = a.classes[rec.cls].casualty_area_override;
    rec.casualty_area = std::isnan(override_area) ? analysis::casualty_area(im.area, s.person_area) : override_area;
    rec.area = im.area;
    rec.counted = im.kinetic_energy >= s.min_kinetic_energy;
    rec.downrange = rec.crossrange = nan;
    ++a.classes[rec.cls].impacts;
    class_runs[rec.cls].insert(im.run);
    ++a.modes[rec.mode].impacts;
    a.impacts.push_back(rec);
  }
  for (std::size_t c = 0; c < a.classes.size(); ++c) a.classes[c].runs = class_runs[c].size();
}

void locate_on_track(Assessment& a) {
  // Vertices at least 5 km apart (the vertical rise off the pad would give segments of arbitrary
  // azimuth; the chord of a ground track curving on a 3000 km radius sags 1 m over 5 km), the
  // last sample replacing a closer last vertex; their downrange and unit vectors on the sphere.
  std::vector<analysis::GeoPoint> v;
  std::vector<double> s;
  for (const TrackSample& t : a.nominal) {
    if (!std::isfinite(t.latitude) || !std::isfinite(t.longitude)) continue;
    const analysis::GeoPoint p{t.latitude, t.longitude};
    const bool last = &t == &a.nominal.back();
    if (v.empty()) {
      v.push_back(p), s.push_back(0.0);
      continue;
    }
    double step = analysis::geodesic_distance(v.back(), p);
    if (step >= 5e3) {
      s.push_back(s.back() + step), v.push_back(p);
    } else if (last && step > 0 && v.size() >= 2) {
      v.back() = p;
      s.back() = s[s.size() - 2] + analysis::geodesic_distance(v[v.size() - 2], p);
    } else if (last && step > 0) {
      s.push_back(s.back() + step), v.push_back(p);
    }
  }
  if (v.size() < 2) return;
  const auto unit = [](const analysis::GeoPoint& p) {
    return Eigen::Vector3d(std::cos(p.latitude) * std::cos(p.longitude), std::cos(p.latitude) * std::sin(p.longitude),
                           std::sin(p.latitude));
  };
  std::vector<Eigen::Vector3d> u;
  for (const auto& p : v) u.push_back(unit(p));
  // GroundTrack::position is exact but visits every segment; each impact is located on the
  // stretch of track within 1.2 d + 15 km along the track of its nearest vertex (d its distance
  // to that vertex), widened to multiples of 4 vertices so that impacts share stretches. On a
  // straight track the foot lies within d of the nearest vertex (the foot is the nearest point),
  // so the stretch holds it for any track that does not fold back on that scale.
  constexpr double radius = 6371008.8;
  constexpr std::size_t quantum = 4;
  std::vector<std::pair<std::size_t, std::size_t>> key(a.impacts.size());
  for (std::size_t i = 0; i < a.impacts.size(); ++i) {
    const Eigen::Vector3d up = unit(a.impacts[i].point);
    std::size_t nearest = 0;
    double best = -2;
    for (std::size_t k = 0; k < u.size(); ++k)
      if (const double c = u[k].dot(up); c > best) best = c, nearest = k;
    const double span = 1.2 * radius * std::acos(std::clamp(best, -1.0, 1.0)) + 15e3;
    std::size_t k0 = nearest, k1 = nearest;
    while (k0 > 0 && s[k0] > s[nearest] - span) --k0;
    while (k1 + 1 < v.size() && s[k1] < s[nearest] + span) ++k1;
    k0 -= k0 % quantum;
    k1 = std::min(v.size() - 1, (k1 + quantum - 1) / quantum * quantum);
    key[i] = {k0, std::max(k1, k0 + 1)};
  }
  std::map<std::pair<std::size_t, std::size_t>, analysis::GroundTrack> stretches;
  for (const auto& k : key)
    if (!stretches.count(k))
      stretches.emplace(k, analysis::GroundTrack({v.begin() + static_cast<long>(k.first), v.begin() + static_cast<long>(k.second) + 1}));
  tbb::parallel_for(std::size_t{0}, a.impacts.size(), [&](std::size_t i) {
    ImpactRecord& im = a.impacts[i];
    const analysis::TrackPosition tp = stretches.at(key[i]).position(im.point);
    im.downrange = s[key[i].first] + tp.downrange;
    im.crossrange = tp.crossrange;
  });
}

}  // namespace detail
}  // namespace fp::assessment
