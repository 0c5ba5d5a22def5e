#include <Eigen/Dense>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "analysis/footprint.hpp"
#include "analysis/sample_adequacy.hpp"
#include "assessment/steps.hpp"

namespace fp::assessment::detail {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Weighted fraction of `x` inside the k-sigma ellipse of `cov` about `mean`.
double observed_inside(const std::vector<analysis::PlanePoint>& x, const std::vector<double>& w,
                       const analysis::PlanePoint& mean, const Eigen::Matrix2d& cov, double k) {
  if (!(cov.determinant() > 0)) return nan;
  const Eigen::Matrix2d inv = cov.inverse();
  double in = 0, total = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const analysis::PlanePoint d = x[i] - mean;
    total += w[i];
    if (d.dot(inv * d) <= k * k) in += w[i];
  }
  return in / total;
}

/// Per ring: -1 for an outer ring (even nesting depth), else the innermost ring holding it.
std::vector<int> ring_parents(const std::vector<analysis::Ring>& rings) {
  std::vector<int> parent(rings.size(), -1);
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (rings[r].empty()) continue;
    int depth = 0, innermost = -1;
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < rings.size(); ++s) {
      if (s == r || !analysis::inside_rings({rings[s]}, rings[r].front())) continue;
      ++depth;
      const double area = std::abs(analysis::ring_area(rings[s]));
      if (area < smallest) smallest = area, innermost = static_cast<int>(s);
    }
    if (depth % 2 == 1) parent[r] = innermost;
  }
  return parent;
}

std::string group_label(const Assessment& a, int cls, int mode, int window) {
  std::string s;
  const auto add = [&](const std::string& part) { s += (s.empty() ? "" : " | ") + part; };
  if (cls >= 0) add(a.classes[cls].name);
  if (mode >= 0) add(a.modes[mode].name);
  if (window >= 0) add(a.windows[window].label);
  return s.empty() ? "all impacts" : s;
}

}  // namespace

void analyse_group(const Assessment& a, GroupResult& g, const std::vector<double>& fractions) {
  const Settings& s = a.settings;
  std::vector<analysis::GeoPoint> points;
  std::vector<double> weights;
  std::set<std::uint64_t> runs;
  g.min_downrange = g.min_crossrange = std::numeric_limits<double>::infinity();
  g.max_downrange = g.max_crossrange = -std::numeric_limits<double>::infinity();
  for (std::size_t i : g.members) {
    const ImpactRecord& im = a.impacts[i];
    points.push_back(im.point);
    weights.push_back(im.weight);
    runs.insert(im.run);
    g.min_downrange = std::min(g.min_downrange, im.downrange);
    g.max_downrange = std::max(g.max_downrange, im.downrange);
    g.min_crossrange = std::min(g.min_crossrange, im.crossrange);
    g.max_crossrange = std::max(g.max_crossrange, im.crossrange);
  }
  if (std::isnan(a.impacts[g.members.front()].downrange))
    g.min_downrange = g.max_downrange = g.min_crossrange = g.max_crossrange = nan;
  g.count = points.size();
  g.runs = runs.size();
  g.has_covariance = g.count >= s.min_impacts_ellipse;
  const bool contoured = g.count >= s.min_impacts_contour && !fractions.empty();

  analysis::FootprintOptions options;
  options.sigma_levels = g.has_covariance ? s.sigma_levels : std::vector<double>{};
  options.fractions = contoured ? fractions : std::vector<double>{};
  options.kde = s.kde;
  const analysis::Footprint f = analysis::analyse_footprint(points, weights, options);
  g.mean = f.mean_impact_point;
  g.total_weight = f.moments.total_weight;
  g.effective_count = f.moments.effective_count;
  if (g.has_covariance) {
    g.covariance = f.moments.covariance;
    const std::vector<analysis::PlanePoint> x = f.plane.to_plane(points);
    for (const analysis::SigmaEllipse& e : f.ellipses) {
      EllipseResult r;
      r.ellipse = e;
      r.polygon = analysis::ellipse_polygon(f.plane, f.moments.mean, e, s.ellipse_vertices);
      r.observed = observed_inside(x, weights, f.moments.mean, f.moments.covariance, e.k);
      r.confidence = analysis::containment_confidence(e.containment, static_cast<long>(g.runs));
      g.ellipses.push_back(std::move(r));
    }
  }
  for (const analysis::ContainmentRegion& c : f.contours) {
    ContourResult r;
    r.fraction = c.fraction;
    r.density_threshold = c.density_threshold;
    r.area = c.area();
    r.confidence = analysis::containment_confidence(c.fraction, static_cast<long>(g.runs));
    for (const analysis::Ring& ring : c.rings) r.rings.push_back(f.plane.to_geodetic(ring));
    r.parent = ring_parents(c.rings);
    g.contours.push_back(std::move(r));
  }
}

void build_groups(Assessment& a) {
  std::vector<GroupResult> groups;
  for (const Grouping& grouping : a.settings.groupings) {
    std::map<PartitionKey, std::vector<std::size_t>> members;
    for (std::size_t i = 0; i < a.impacts.size(); ++i) {
      const ImpactRecord& im = a.impacts[i];
      if (grouping.by_window && im.window < 0) continue;
      members[{grouping.by_class ? im.cls : -1, grouping.by_mode ? im.mode : -1,
               grouping.by_window ? im.window : -1}].push_back(i);
    }
    for (auto& [key, m] : members) {
      GroupResult g;
      g.grouping = grouping.name();
      std::tie(g.cls, g.mode, g.window) = key;
      g.label = group_label(a, g.cls, g.mode, g.window);
      g.members = std::move(m);
      groups.push_back(std::move(g));
    }
  }
  tbb::parallel_for(std::size_t{0}, groups.size(), [&](std::size_t i) { analyse_group(a, groups[i], a.settings.fractions); });
  a.groups = std::move(groups);
}

void build_ship_hazard(Assessment& a) {
  if (!a.settings.ship_hazard) return;
  std::map<int, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < a.impacts.size(); ++i)
    if (a.modes[a.impacts[i].mode].normal_flight()) members[a.impacts[i].cls].push_back(i);
  for (auto& [cls, m] : members) {
    GroupResult g;
    g.grouping = "ship_hazard";
    g.cls = cls;
    g.label = a.classes[cls].name + " | normal flight";
    g.members = std::move(m);
    a.ship_hazard.push_back(std::move(g));
  }
  tbb::parallel_for(std::size_t{0}, a.ship_hazard.size(),
                    [&](std::size_t i) { analyse_group(a, a.ship_hazard[i], {a.settings.ship_hazard_fraction}); });
}

}  // namespace fp::assessment::detail
