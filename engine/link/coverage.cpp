#include "link/coverage.hpp"

#include <cmath>
#include <numbers>

#include <GeographicLib/Geodesic.hpp>

#include "link/geometry.hpp"

namespace fp::link {

std::vector<CoveragePoint> coverage_ring(const GroundStation& s, double height, const earth::Ellipsoid& shape, int azimuths) {
  constexpr double deg = 180 / std::numbers::pi;
  const earth::Geodetic site = shape.to_geodetic(s.position);
  std::vector<CoveragePoint> out;
  if (!(height > site.altitude)) return out;
  const GeographicLib::Geodesic geodesic(shape.equatorial_radius(), shape.flattening());
  for (int k = 0; k < azimuths; ++k) {
    CoveragePoint c;
    c.azimuth = 2 * std::numbers::pi * k / azimuths;
    const auto at = [&](double distance) {
      double lat = 0, lon = 0;
      geodesic.Direct(site.latitude * deg, site.longitude * deg, c.azimuth * deg, distance, lat, lon);
      return earth::Geodetic{lat / deg, lon / deg, height};
    };
    // Above the mask (positive) close in, below it far out: the elevation falls with distance.
    const auto above_mask = [&](double distance) {
      const Eigen::Vector3d p = shape.to_ecef(at(distance));
      return elevation(s.position, s.up, p) - s.mask_elevation(azimuth(s.position, s.ned_from_ecef, p));
    };
    double lo = 0, hi = 1e5;
    while (above_mask(hi) > 0 && hi < 1.5e7) lo = hi, hi *= 2;
    for (int i = 0; i < 80 && hi - lo > 1e-3; ++i) {
      const double mid = 0.5 * (lo + hi);
      (above_mask(mid) > 0 ? lo : hi) = mid;
    }
    c.distance = 0.5 * (lo + hi);
    c.point = at(c.distance);
    out.push_back(c);
  }
  return out;
}

}  // namespace fp::link
