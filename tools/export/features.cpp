#include "export/features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

#include "export/text.hpp"
#include "link/coverage.hpp"

namespace fp::exports::detail {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// Signed area in (unwrapped longitude, latitude), positive counter-clockwise.
double lon_lat_area(const Ring& r) {
  double s = 0;
  const double lon0 = r.front().longitude;
  const auto x = [&](const analysis::GeoPoint& p) { return std::remainder(p.longitude - lon0, 2 * std::numbers::pi); };
  for (std::size_t k = 0; k < r.size(); ++k) {
    const auto& a = r[k];
    const auto& b = r[(k + 1) % r.size()];
    s += x(a) * b.latitude - x(b) * a.latitude;
  }
  return s / 2;
}

Ring oriented(Ring r, bool counter_clockwise) {
  if (r.size() >= 3 && (lon_lat_area(r) > 0) != counter_clockwise) std::reverse(r.begin(), r.end());
  return r;
}

/// Polygons of a contour: each outer ring with the holes whose parent it is.
std::vector<std::vector<Ring>> contour_polygons(const assessment::ContourResult& c) {
  std::vector<std::vector<Ring>> out;
  for (std::size_t r = 0; r < c.rings.size(); ++r) {
    if (c.parent[r] >= 0 || c.rings[r].size() < 3) continue;
    std::vector<Ring> polygon{oriented(c.rings[r], true)};
    for (std::size_t h = 0; h < c.rings.size(); ++h)
      if (c.parent[h] == static_cast<int>(r) && c.rings[h].size() >= 3) polygon.push_back(oriented(c.rings[h], false));
    out.push_back(std::move(polygon));
  }
  return out;
}

std::string percent(double p) {
  char b[32];
  std::snprintf(b, sizeof b, "%g %%", p * 100);
  return b;
}

void group_features(const assessment::Assessment& a, const std::vector<assessment::GroupResult>& groups,
                    const std::string& contour_layer, bool ellipses, std::vector<Feature>& out) {
  const auto common = [&](const assessment::GroupResult& g) {
    return std::vector<Property>{{"group", g.label},
                                 {"grouping", g.grouping},
                                 {"class", g.cls >= 0 ? a.classes[g.cls].name : std::string("all")},
                                 {"mode", g.mode >= 0 ? a.modes[g.mode].name : std::string("all")},
                                 {"window", g.window >= 0 ? a.windows[g.window].label : std::string("all")},
                                 {"count", static_cast<double>(g.count)},
                                 {"runs", static_cast<double>(g.runs)},
                                 {"campaign", a.campaign_name}};
  };
  if (ellipses)
    for (const auto& g : groups)
      for (std::size_t k = 0; k < g.ellipses.size(); ++k) {
        const auto& e = g.ellipses[k];
        if (e.polygon.size() < 3 || !(e.ellipse.semi_major > 0)) continue;
        Feature f{"ellipses", g.label + " " + number(e.ellipse.k, 4) + "-sigma", "ellipse" + std::to_string(std::min<std::size_t>(k, 2)),
                  Feature::Kind::polygons, {}, {}, {{oriented(e.polygon, true)}}, common(g)};
        f.properties.push_back({"sigma", e.ellipse.k});
        f.properties.push_back({"containment", e.ellipse.containment});
        f.properties.push_back({"semi_major_m", e.ellipse.semi_major});
        f.properties.push_back({"semi_minor_m", e.ellipse.semi_minor});
        f.properties.push_back({"azimuth_deg", e.ellipse.azimuth * kDeg});
        out.push_back(std::move(f));
      }
  for (const auto& g : groups)
    for (const auto& c : g.contours) {
      auto polygons = contour_polygons(c);
      if (polygons.empty()) continue;
      Feature f{contour_layer, g.label + " " + percent(c.fraction), contour_layer, Feature::Kind::polygons, {}, {},
                std::move(polygons), common(g)};
      f.properties.push_back({"fraction", c.fraction});
      f.properties.push_back({"area_m2", c.area});
      out.push_back(std::move(f));
    }
}

/// The stations (points), their coverage rings per vehicle height (closed lines) and the relays.
void range_features(const link::LinkSystem& links, const std::vector<double>& heights, std::vector<Feature>& out) {
  for (const link::GroundStation& s : links.stations) {
    const earth::Geodetic g = links.shape.to_geodetic(s.position);
    out.push_back({"stations", s.name, "station", Feature::Kind::point, {g.latitude, g.longitude}, {}, {},
                   {{"height_m", g.altitude}, {"min_elevation_deg", s.min_elevation * kDeg},
                    {"mask_points", static_cast<double>(s.mask.size())}}});
  }
  for (const link::GroundStation& s : links.stations)
    for (double h : heights) {
      const auto ring = link::coverage_ring(s, h, links.shape);
      if (ring.size() < 3) continue;
      Feature f{"station_coverage", s.name + ": a vehicle at " + detail::number(h / 1e3) + " km", "coverage",
                Feature::Kind::lines, {}, {{}}, {}, {{"station", s.name}, {"vehicle_height_km", h / 1e3}}};
      for (const auto& c : ring) f.lines.back().push_back({c.point.latitude, c.point.longitude});
      f.lines.back().push_back(f.lines.back().front());
      out.push_back(std::move(f));
    }
  for (const link::Relay& r : links.relays) {
    const earth::Geodetic g = links.shape.to_geodetic(r.position(0.0));
    out.push_back({"relays", r.name, "relay", Feature::Kind::point, {g.latitude, g.longitude}, {}, {},
                   {{"longitude_deg", r.longitude * kDeg}, {"inclination_deg", r.inclination * kDeg},
                    {"height_km", g.altitude / 1e3}}});
  }
}

}  // namespace

TimeRange failure_time_range(const assessment::Assessment& a) {
  TimeRange r{INFINITY, -INFINITY};
  for (const auto& im : a.impacts)
    if (std::isfinite(im.failure_time)) r.lo = std::min(r.lo, im.failure_time), r.hi = std::max(r.hi, im.failure_time);
  return r;
}

int time_bin(const TimeRange& range, double t, int bins) {
  if (!std::isfinite(t)) return bins;
  if (!(range.hi > range.lo)) return 0;
  return std::clamp(static_cast<int>((t - range.lo) / (range.hi - range.lo) * bins), 0, bins - 1);
}

ImpactSelection selection_for(const assessment::Assessment& a, const ExportOptions& options) {
  return options.selection ? *options.selection : select_impacts(a, options.points);
}

std::vector<Feature> features(const assessment::Assessment& a, const ExportOptions& options) {
  std::vector<Feature> out;
  const TimeRange times = failure_time_range(a);
  const ImpactSelection selection = selection_for(a, options);
  for (std::size_t n = 0; n < selection.impacts.size(); ++n) {
    const std::size_t i = selection.impacts[n];
    const auto& im = a.impacts[i];
    Feature f{"impacts", a.classes[im.cls].name, "impact" + std::to_string(im.cls) + "_" + std::to_string(time_bin(times, im.failure_time, kTimeBins)),
              Feature::Kind::point, im.point, {}, {}, {}};
    f.properties = {{"class", a.classes[im.cls].name},
                    {"body", a.classes[im.cls].body},
                    {"mode", a.modes[im.mode].name},
                    {"window", im.window >= 0 ? a.windows[im.window].label : std::string("outside")},
                    {"run", static_cast<double>(im.run)},
                    {"failure_time_s", im.failure_time},
                    {"impact_time_s", im.time},
                    {"weight", im.weight},
                    {"kinetic_energy_J", im.kinetic_energy},
                    {"mass_kg", im.mass},
                    {"kept", std::string(to_string(selection.kept[n]))}};
    out.push_back(std::move(f));
  }
  group_features(a, a.groups, "contours", true, out);
  group_features(a, a.ship_hazard, "ship_hazard", false, out);
  for (const assessment::HazardArea& h : a.hazard_areas) {
    if (h.rectangles.empty()) continue;
    Feature f{"hazard_areas", h.name + " hazard area", "hazard", Feature::Kind::polygons, {}, {}, {}, {}};
    for (const auto& c : h.rectangles)
      f.polygons.push_back({{{c.south, c.west}, {c.south, c.east}, {c.north, c.east}, {c.north, c.west}}});
    f.properties = {{"kind", h.name},        {"size_m2", h.size},          {"threshold", h.threshold},
                    {"peak", h.peak},        {"area_km2", h.area / 1e6},  {"active_from_s", h.time_start},
                    {"active_to_s", h.time_end}};
    out.push_back(std::move(f));
  }

  Feature iip{"iip_trace", "nominal IIP trace", "iip", Feature::Kind::lines, {}, {{}}, {}, {{"campaign", a.campaign_name}}};
  for (const auto& t : a.iip) {
    if (std::isfinite(t.latitude) && std::isfinite(t.longitude)) iip.lines.back().push_back({t.latitude, t.longitude});
    else if (!iip.lines.back().empty()) iip.lines.emplace_back();
  }
  std::erase_if(iip.lines, [](const Ring& l) { return l.size() < 2; });
  if (!iip.lines.empty()) out.push_back(std::move(iip));
  Feature track{"ground_track", "nominal ground track", "track", Feature::Kind::lines, {}, {{}}, {}, {{"campaign", a.campaign_name}}};
  for (const auto& t : a.nominal)
    if (std::isfinite(t.latitude) && std::isfinite(t.longitude)) track.lines.back().push_back({t.latitude, t.longitude});
  if (track.lines.back().size() >= 2) out.push_back(std::move(track));
  const auto& lines = a.settings.destruct_lines;
  for (std::size_t l = 0; l < lines.size(); ++l)
    out.push_back({"destruct_lines", lines[l].name, "destruct", Feature::Kind::lines, {}, {lines[l].points}, {},
                   {{"label", lines[l].label}, {"crossed", l < a.crossings.size() && a.crossings[l].crossed ? 1.0 : 0.0}}});
  for (std::size_t l = 0; l < lines.size() && l < a.crossings.size(); ++l)
    if (a.crossings[l].crossed)
      out.push_back({"iip_crossings", "IIP crosses " + lines[l].name, "crossing", Feature::Kind::point, a.crossings[l].point,
                     {}, {}, {{"line", lines[l].name}, {"label", lines[l].label}, {"time_s", a.crossings[l].time}}});
  if (!a.nominal.empty() && std::isfinite(a.nominal.front().latitude))
    out.push_back({"launch_site", "launch site", "site", Feature::Kind::point,
                   {a.nominal.front().latitude, a.nominal.front().longitude}, {}, {},
                   {{"altitude_m", a.nominal.front().altitude}, {"campaign", a.campaign_name}}});
  for (const auto& r : a.risk)
    out.push_back({"risk_points", r.name, "risk", Feature::Kind::point, r.point, {}, {},
                   {{"risk_per_flight", r.risk},
                    {"limit", a.settings.individual_limit},
                    {"within_limit", r.risk <= a.settings.individual_limit ? 1.0 : 0.0}}});
  if (options.range.links) range_features(*options.range.links, options.range.heights, out);
  return out;
}


}  // namespace fp::exports::detail

namespace fp::exports {

std::string impact_note(const ImpactSelection& s) {
  if (!s.sampled()) return "all " + std::to_string(s.total) + " impacts";
  const std::string share = detail::number(100 * s.sample_fraction, 3) + " %";
  return std::to_string(s.impacts.size()) + " of " + std::to_string(s.total) + " impacts: " +
         (s.worst_runs > 0 ? "every impact of the " + std::to_string(s.worst_runs) +
                                 " runs with the largest weighted casualty area and a uniform sample of " + share +
                                 " of the others (property kept: worst_run or sample)"
                           : "a uniform sample of " + share + " (property kept: sample)");
}

const char* to_string(ImpactSelection::Kept k) {
  switch (k) {
    case ImpactSelection::Kept::all: return "all";
    case ImpactSelection::Kept::worst_run: return "worst_run";
    case ImpactSelection::Kept::sample: return "sample";
  }
  return "?";
}

ImpactSelection select_impacts(const assessment::Assessment& a, const ImpactPoints& points) {
  ImpactSelection s;
  s.total = a.impacts.size();
  if (points.max_points == 0 || s.total <= points.max_points) {
    s.impacts.resize(s.total);
    for (std::size_t i = 0; i < s.total; ++i) s.impacts[i] = i;
    s.kept.assign(s.total, ImpactSelection::Kept::all);
    return s;
  }
  // The runs, worst first: by their weighted casualty area (the counted impacts' A_c times the
  // run's weight: what an analysis file keeps of every impact), then weight, then run id.
  struct Run {
    std::uint64_t id;
    double score = 0, weight = 0;
    std::size_t impacts = 0;
  };
  std::map<std::uint64_t, Run> by_id;
  for (const auto& im : a.impacts) {
    Run& r = by_id.try_emplace(im.run, Run{im.run}).first->second;
    if (im.counted) r.score += im.weight * im.casualty_area;
    r.weight = im.weight;
    ++r.impacts;
  }
  std::vector<Run> runs;
  for (const auto& [id, r] : by_id) runs.push_back(r);
  std::sort(runs.begin(), runs.end(), [](const Run& x, const Run& y) {
    if (x.score != y.score) return x.score > y.score;
    if (x.weight != y.weight) return x.weight > y.weight;
    return x.id < y.id;
  });
  std::set<std::uint64_t> worst;
  std::size_t kept = 0;
  for (const Run& r : runs) {
    if (worst.size() >= points.worst_runs || !(r.score > 0) || kept + r.impacts > points.max_points / 2) break;  // half the budget at most
    worst.insert(r.id);
    kept += r.impacts;
  }
  s.worst_runs = worst.size();
  // The others: those with the least hash of their index, as many as the budget leaves.
  std::vector<std::pair<std::uint64_t, std::size_t>> rest;
  for (std::size_t i = 0; i < s.total; ++i)
    if (!worst.count(a.impacts[i].run)) {
      std::uint64_t z = i + 0x9e3779b97f4a7c15ull;  // splitmix64
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      rest.emplace_back(z ^ (z >> 31), i);
    }
  const std::size_t take = std::min(rest.size(), points.max_points - kept);
  std::nth_element(rest.begin(), rest.begin() + static_cast<long>(take), rest.end());
  std::vector<char> sampled(s.total, 0);
  for (std::size_t k = 0; k < take; ++k) sampled[rest[k].second] = 1;
  s.sample_fraction = rest.empty() ? 1.0 : static_cast<double>(take) / static_cast<double>(rest.size());
  for (std::size_t i = 0; i < s.total; ++i) {
    if (worst.count(a.impacts[i].run)) s.impacts.push_back(i), s.kept.push_back(ImpactSelection::Kept::worst_run);
    else if (sampled[i]) s.impacts.push_back(i), s.kept.push_back(ImpactSelection::Kept::sample);
  }
  return s;
}

}  // namespace fp::exports
