#pragma once
/// \file
/// Geodetic points on WGS84, the local tangent plane of the footprint analysis and the mean
/// impact point. Angles in rad, distances in m; geodesics by GeographicLib (C. F. F. Karney,
/// "Algorithms for geodesics", J. Geodesy 87, 43-55, 2013).
#include <vector>

#include <Eigen/Core>
#include <GeographicLib/AzimuthalEquidistant.hpp>

namespace fp::analysis {

/// A point on the WGS84 ellipsoid: geodetic latitude and longitude (rad).
struct GeoPoint {
  double latitude = 0;
  double longitude = 0;
};

/// East and north coordinates (m) in a TangentPlane.
using PlanePoint = Eigen::Vector2d;

/// A closed ring of plane points (the last vertex joins the first; it is not repeated).
using Ring = std::vector<PlanePoint>;

/// Length of the shortest WGS84 geodesic from a to b (m).
double geodesic_distance(const GeoPoint& a, const GeoPoint& b);

/// The local tangent plane about an origin, realised as the ellipsoidal azimuthal equidistant
/// projection (GeographicLib::AzimuthalEquidistant; Karney 2013, sect. 8). Chosen over
/// LocalCartesian because range and azimuth from the origin are exact geodesic values at any
/// range (what a footprint quotes: distance and bearing from the mean impact point), the map
/// stays on the surface (LocalCartesian's points sink below the plane as s^2/2R) and it inverts
/// exactly out to nearly the antipode. Other distances carry a scale error of about
/// (s/R)^2/6 in the azimuthal direction: 4e-5 at s = 100 km, 1e-3 at 500 km.
class TangentPlane {
 public:
  explicit TangentPlane(const GeoPoint& origin);
  const GeoPoint& origin() const { return origin_; }
  /// (east, north) in m of p.
  PlanePoint to_plane(const GeoPoint& p) const;
  std::vector<PlanePoint> to_plane(const std::vector<GeoPoint>& points) const;
  /// The geodetic point at (east, north) = x (m).
  GeoPoint to_geodetic(const PlanePoint& x) const;
  std::vector<GeoPoint> to_geodetic(const Ring& ring) const;

 private:
  GeoPoint origin_;
  GeographicLib::AzimuthalEquidistant projection_;
};

/// Weighted mean impact point: the point about which the weighted mean of the tangent-plane
/// coordinates of `points` vanishes. Starts from the normalised geocentric mean, then projects
/// about the guess, averages and unprojects until the step is below `tolerance` (m).
/// `weights` empty means equal weights. Throws std::invalid_argument on empty input, a size
/// mismatch, negative or non-finite weights, or a zero total weight.
GeoPoint mean_impact_point(const std::vector<GeoPoint>& points,
                           const std::vector<double>& weights = {}, double tolerance = 1e-4);

/// Even-odd rule over all rings (holes are rings inside rings): is x inside?
bool inside_rings(const std::vector<Ring>& rings, const PlanePoint& x);

/// Signed area (m^2) of a ring: positive counter-clockwise (east to north).
double ring_area(const Ring& ring);

namespace detail {
/// `weights`, or n ones if it is empty; validated as for mean_impact_point.
std::vector<double> weights_or_ones(std::size_t n, const std::vector<double>& weights);
}  // namespace detail

}  // namespace fp::analysis
