#include "analysis/destruct_line.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/Gnomonic.hpp>

namespace fp::analysis {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

struct Hit {
  GeoPoint point;
  double along = 0;  // fraction of the trace segment's length
};

/// Intersection of geodesic segments AB and CD, if they cross.
std::optional<Hit> intersect(const GeoPoint& a, const GeoPoint& b, const GeoPoint& c, const GeoPoint& d) {
  const auto& g = GeographicLib::Geodesic::WGS84();
  const GeographicLib::Gnomonic gnomonic(g);
  // First centre: the midpoint of AB.
  double s_ab, azi1, azi2;
  g.Inverse(a.latitude / deg, a.longitude / deg, b.latitude / deg, b.longitude / deg, s_ab, azi1, azi2);
  double lat0, lon0;
  g.Direct(a.latitude / deg, a.longitude / deg, azi1, 0.5 * s_ab, lat0, lon0);
  double t = 0, u = 0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::Vector2d q[4];
    const GeoPoint* p[4] = {&a, &b, &c, &d};
    for (int k = 0; k < 4; ++k) {
      double x, y, azi, rk;
      gnomonic.Forward(lat0, lon0, p[k]->latitude / deg, p[k]->longitude / deg, x, y, azi, rk);
      if (!std::isfinite(x) || !std::isfinite(y)) return std::nullopt;  // beyond the hemisphere
      q[k] = {x, y};
    }
    const Eigen::Vector2d r = q[1] - q[0], s = q[3] - q[2], w = q[2] - q[0];
    const double denominator = r.x() * s.y() - r.y() * s.x();
    if (std::abs(denominator) <= 1e-15 * r.norm() * s.norm()) return std::nullopt;  // parallel
    t = (w.x() * s.y() - w.y() * s.x()) / denominator;
    u = (w.x() * r.y() - w.y() * r.x()) / denominator;
    // Far outside on the first projection: no crossing (the chords are nearly the geodesics).
    constexpr double margin = 0.1;
    if (iteration == 0 && (t < -margin || t > 1 + margin || u < -margin || u > 1 + margin)) return std::nullopt;
    const Eigen::Vector2d x = q[0] + t * r;
    if (x.norm() < 1e-6) break;  // the centre is the intersection: t and u are exact
    double lat, lon, azi, rk;
    gnomonic.Reverse(lat0, lon0, x.x(), x.y(), lat, lon, azi, rk);
    lat0 = lat;
    lon0 = lon;
  }
  if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
  const GeoPoint hit{lat0 * deg, lon0 * deg};
  return Hit{hit, s_ab > 0 ? std::min(geodesic_distance(a, hit) / s_ab, 1.0) : 0.0};
}

}  // namespace

std::optional<LineCrossing> first_crossing(const std::vector<TracePoint>& trace,
                                           const std::vector<GeoPoint>& line) {
  for (std::size_t k = 0; k + 1 < trace.size(); ++k) {
    std::optional<LineCrossing> best;
    double best_along = 2;
    for (std::size_t m = 0; m + 1 < line.size(); ++m) {
      const auto hit = intersect(trace[k].point, trace[k + 1].point, line[m], line[m + 1]);
      if (!hit || hit->along >= best_along) continue;
      best_along = hit->along;
      const double t = trace[k].time + hit->along * (trace[k + 1].time - trace[k].time);
      best = LineCrossing{t, hit->point, k, m};
    }
    if (best) return best;
  }
  return std::nullopt;
}

}  // namespace fp::analysis
