#include "export/features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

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

std::vector<Feature> features(const assessment::Assessment& a, const RangeLayers& range) {
  std::vector<Feature> out;
  const TimeRange times = failure_time_range(a);
  for (std::size_t i = 0; i < a.impacts.size(); ++i) {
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
                    {"mass_kg", im.mass}};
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
  if (range.links) range_features(*range.links, range.heights, out);
  return out;
}

}  // namespace fp::exports::detail
