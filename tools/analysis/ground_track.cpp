#include "analysis/ground_track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>

namespace fp::analysis {

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double mean_radius = 6371008.8;  // m, IUGG R1 of WGS84: scale of the spherical step

struct Foot {
  double s, distance, side;
  GeoPoint foot;
};

/// Nearest point of the segment's geodesic to p for arc length s in [lo, hi].
Foot nearest_on(const GeographicLib::GeodesicLine& line, const GeoPoint& p, double lo, double hi) {
  const auto& g = GeographicLib::Geodesic::WGS84();
  double s = std::clamp(0.0, lo, hi);
  Foot f{};
  for (int iteration = 0; iteration < 60; ++iteration) {
    double lat, lon, azi_line;
    line.Position(s, lat, lon, azi_line);
    double d, azi_to_p, azi2;
    g.Inverse(lat, lon, p.latitude / deg, p.longitude / deg, d, azi_to_p, azi2);
    const double alpha = (azi_to_p - azi_line) * deg;
    f = {s, d, std::sin(alpha), {lat * deg, lon * deg}};
    const double sigma = d / mean_radius;
    const double step = mean_radius * std::atan2(std::sin(sigma) * std::cos(alpha), std::cos(sigma));
    const double s_next = std::clamp(s + step, lo, hi);
    if (std::abs(s_next - s) < 1e-6) break;
    s = s_next;
  }
  return f;
}

/// ECEF point of p on the WGS84 ellipsoid (height 0), m.
Eigen::Vector3d surface_point(const GeoPoint& p) {
  const auto& e = GeographicLib::Geocentric::WGS84();
  double x, y, z;
  e.Forward(p.latitude / deg, p.longitude / deg, 0.0, x, y, z);
  return {x, y, z};
}

}  // namespace

GroundTrack::GroundTrack(const std::vector<GeoPoint>& vertices) {
  const auto& g = GeographicLib::Geodesic::WGS84();
  for (std::size_t k = 0; k + 1 < vertices.size(); ++k) {
    double s12, azi1, azi2;
    const GeoPoint& a = vertices[k];
    const GeoPoint& b = vertices[k + 1];
    g.Inverse(a.latitude / deg, a.longitude / deg, b.latitude / deg, b.longitude / deg, s12, azi1, azi2);
    if (!(s12 > 0)) continue;  // repeated vertex
    segments_.push_back({g.Line(a.latitude / deg, a.longitude / deg, azi1), s12, length_, k});
    ends_.push_back(a);
    length_ += s12;
  }
  if (segments_.empty()) throw std::invalid_argument("GroundTrack: needs two distinct vertices");
  ends_.push_back(vertices[segments_.back().index + 1]);
  for (const GeoPoint& e : ends_) end_points_.push_back(surface_point(e));
}

TrackPosition GroundTrack::position(const GeoPoint& p) const {
  const Eigen::Vector3d at = surface_point(p);
  std::vector<double> to_end(ends_.size());  // chords: lower bounds of the geodesic distances
  for (std::size_t k = 0; k < ends_.size(); ++k) to_end[k] = (end_points_[k] - at).norm();
  const std::size_t n = segments_.size();
  const auto lower_bound = [&](std::size_t k) { return 0.5 * (to_end[k] + to_end[k + 1] - segments_[k].length); };
  TrackPosition best;
  double best_distance = std::numeric_limits<double>::infinity();
  std::size_t best_k = n;
  const double inf = std::numeric_limits<double>::infinity();
  const auto visit = [&](std::size_t k) {
    const Segment& seg = segments_[k];
    const bool first = k == 0, last = k + 1 == n;
    const Foot f = nearest_on(seg.line, p, first ? -inf : 0.0, last ? inf : seg.length);
    // The nearest foot; between equally near ones the first segment's, whatever the visiting order.
    if (f.distance < best_distance || (f.distance == best_distance && k < best_k)) {
      best_distance = f.distance;
      best_k = k;
      best = {seg.start + f.s, f.side >= 0 ? f.distance : -f.distance, f.foot, seg.index};
    }
  };
  // The segment the bound puts nearest first, so that the bound prunes the others from the
  // start; the two end segments (extended without bound) always.
  std::size_t likely = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (lower_bound(k) < lower_bound(likely)) likely = k;
  visit(likely);
  for (std::size_t k = 0; k < n; ++k) {
    if (k == likely) continue;
    const bool end_segment = k == 0 || k + 1 == n;
    if (!end_segment && lower_bound(k) > best_distance) continue;
    visit(k);
  }
  return best;
}

TrackPosition track_position(const std::vector<GeoPoint>& track, const GeoPoint& p) {
  return GroundTrack(track).position(p);
}

TrackExtent track_extent(const GroundTrack& track, const std::vector<GeoPoint>& points) {
  if (points.empty()) throw std::invalid_argument("track_extent: no points");
  TrackExtent e;
  e.min_downrange = e.min_crossrange = std::numeric_limits<double>::infinity();
  e.max_downrange = e.max_crossrange = -std::numeric_limits<double>::infinity();
  for (const auto& p : points) {
    const TrackPosition t = track.position(p);
    e.min_downrange = std::min(e.min_downrange, t.downrange);
    e.max_downrange = std::max(e.max_downrange, t.downrange);
    e.min_crossrange = std::min(e.min_crossrange, t.crossrange);
    e.max_crossrange = std::max(e.max_crossrange, t.crossrange);
  }
  return e;
}

}  // namespace fp::analysis
