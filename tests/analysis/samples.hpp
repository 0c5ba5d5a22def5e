#pragma once
// Test samples: Box-Muller normals from std::mt19937_64 (G. E. P. Box and M. E. Muller, Ann.
// Math. Statist. 29, 610-611, 1958) and plane -> geodetic through GeographicLib's azimuthal
// equidistant projection called directly, so that a fault in fp::analysis::TangentPlane cannot
// cancel between the generation and the analysis of the samples.
#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <GeographicLib/AzimuthalEquidistant.hpp>

#include "analysis/geo.hpp"

namespace fp::analysis::test {

constexpr double deg = std::numbers::pi / 180.0;

inline std::pair<double, double> box_muller(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;          // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  return {r * std::cos(2 * std::numbers::pi * u2), r * std::sin(2 * std::numbers::pi * u2)};
}

/// n draws of a zero-mean bivariate normal in (east, north), m: standard deviations
/// sigma_major along `azimuth` (rad from north, clockwise) and sigma_minor across it.
inline std::vector<Eigen::Vector2d> normal_plane(std::mt19937_64& rng, std::size_t n, double sigma_major,
                                                 double sigma_minor, double azimuth) {
  const Eigen::Vector2d u(std::sin(azimuth), std::cos(azimuth)), v(-u.y(), u.x());
  std::vector<Eigen::Vector2d> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [z1, z2] = box_muller(rng);
    out.push_back(sigma_major * z1 * u + sigma_minor * z2 * v);
  }
  return out;
}

inline GeoPoint from_plane(const GeoPoint& origin, const Eigen::Vector2d& x) {
  const GeographicLib::AzimuthalEquidistant ae;
  double lat, lon, azi, rk;
  ae.Reverse(origin.latitude / deg, origin.longitude / deg, x.x(), x.y(), lat, lon, azi, rk);
  return {lat * deg, lon * deg};
}

inline std::vector<GeoPoint> from_plane(const GeoPoint& origin, const std::vector<Eigen::Vector2d>& x) {
  std::vector<GeoPoint> out;
  out.reserve(x.size());
  for (const auto& p : x) out.push_back(from_plane(origin, p));
  return out;
}

}  // namespace fp::analysis::test
