#include "analysis/geo.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>

namespace fp::analysis {

namespace {
constexpr double deg = std::numbers::pi / 180.0;
}  // namespace

double geodesic_distance(const GeoPoint& a, const GeoPoint& b) {
  double s12 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(a.latitude / deg, a.longitude / deg, b.latitude / deg,
                                           b.longitude / deg, s12);
  return s12;
}

TangentPlane::TangentPlane(const GeoPoint& origin)
    : origin_(origin), projection_(GeographicLib::Geodesic::WGS84()) {}

PlanePoint TangentPlane::to_plane(const GeoPoint& p) const {
  double x = 0, y = 0, azi = 0, rk = 0;
  projection_.Forward(origin_.latitude / deg, origin_.longitude / deg, p.latitude / deg,
                      p.longitude / deg, x, y, azi, rk);
  return {x, y};
}

std::vector<PlanePoint> TangentPlane::to_plane(const std::vector<GeoPoint>& points) const {
  std::vector<PlanePoint> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(to_plane(p));
  return out;
}

GeoPoint TangentPlane::to_geodetic(const PlanePoint& x) const {
  double lat = 0, lon = 0, azi = 0, rk = 0;
  projection_.Reverse(origin_.latitude / deg, origin_.longitude / deg, x.x(), x.y(), lat, lon,
                      azi, rk);
  return {lat * deg, lon * deg};
}

std::vector<GeoPoint> TangentPlane::to_geodetic(const Ring& ring) const {
  std::vector<GeoPoint> out;
  out.reserve(ring.size());
  for (const auto& x : ring) out.push_back(to_geodetic(x));
  return out;
}

namespace detail {
std::vector<double> weights_or_ones(std::size_t n, const std::vector<double>& weights) {
  if (n == 0) throw std::invalid_argument("analysis: no points");
  if (weights.empty()) return std::vector<double>(n, 1.0);
  if (weights.size() != n) throw std::invalid_argument("analysis: weights and points differ in size");
  double total = 0;
  for (double w : weights) {
    if (!(w >= 0 && std::isfinite(w))) throw std::invalid_argument("analysis: negative or non-finite weight");
    total += w;
  }
  if (!(total > 0)) throw std::invalid_argument("analysis: total weight is zero");
  return weights;
}
}  // namespace detail

GeoPoint mean_impact_point(const std::vector<GeoPoint>& points, const std::vector<double>& weights,
                           double tolerance) {
  const auto w = detail::weights_or_ones(points.size(), weights);
  // Geocentric mean as the first guess: robust for any spread, exact for a single point.
  const auto& ecef = GeographicLib::Geocentric::WGS84();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    double x, y, z;
    ecef.Forward(points[i].latitude / deg, points[i].longitude / deg, 0.0, x, y, z);
    sum += w[i] * Eigen::Vector3d(x, y, z);
  }
  double lat, lon, h;
  ecef.Reverse(sum.x(), sum.y(), sum.z(), lat, lon, h);
  GeoPoint guess{lat * deg, lon * deg};
  // The fixed point converges linearly with a ratio of order (spread/R)^2.
  for (int iteration = 0; iteration < 50; ++iteration) {
    const TangentPlane plane(guess);
    PlanePoint mean = PlanePoint::Zero();
    double total = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      mean += w[i] * plane.to_plane(points[i]);
      total += w[i];
    }
    mean /= total;
    guess = plane.to_geodetic(mean);
    if (mean.norm() < tolerance) break;
  }
  return guess;
}

bool inside_rings(const std::vector<Ring>& rings, const PlanePoint& x) {
  // Ray casting towards +east; each edge is half-open in north so a vertex counts once.
  bool inside = false;
  for (const auto& ring : rings) {
    const std::size_t n = ring.size();
    if (n < 3) continue;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const PlanePoint& a = ring[i];
      const PlanePoint& b = ring[j];
      if ((a.y() > x.y()) != (b.y() > x.y())) {
        const double cross_east = a.x() + (x.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        if (x.x() < cross_east) inside = !inside;
      }
    }
  }
  return inside;
}

double ring_area(const Ring& ring) {
  double twice = 0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    twice += ring[j].x() * ring[i].y() - ring[i].x() * ring[j].y();
  return 0.5 * twice;
}

}  // namespace fp::analysis
