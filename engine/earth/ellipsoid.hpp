#pragma once
/// Earth shape: the WGS84 ellipsoid or a sphere. ECEF <-> geodetic through
/// GeographicLib::Geocentric (exact to well below 1e-6 m); the local NED frame.
#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>

namespace fp::earth {

constexpr double kWgs84A = 6378137.0;              ///< m
constexpr double kWgs84F = 1.0 / 298.257223563;    ///< flattening
constexpr double kMeanEarthRadius = 6371008.8;     ///< m, IUGG mean radius (sphere default)

/// Geodetic coordinates: latitude and longitude in radians, height above the surface in m.
struct Geodetic {
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;
};

/// A point's geodetic position as the sines and cosines of its latitude and longitude, as the
/// right-hand side uses them (the local vertical, the NED frame): no angle is formed on the hot
/// path. The angles are there when asked for.
struct GeodeticPoint {
  double sin_lat = 0.0, cos_lat = 1.0;
  double sin_lon = 0.0, cos_lon = 1.0;
  double altitude = 0.0;  ///< m above the ellipsoid
  double latitude() const;   ///< rad
  double longitude() const;  ///< rad in (-pi, pi]
  Geodetic angles() const { return {latitude(), longitude(), altitude}; }
  /// C_NG of Ellipsoid::ned_from_ecef at this point.
  Eigen::Matrix3d ned_from_ecef() const;
  /// The geodetic up (outward normal) unit vector in ECEF.
  Eigen::Vector3d up() const { return {cos_lat * cos_lon, cos_lat * sin_lon, sin_lat}; }
};

class Ellipsoid {
 public:
  /// Equatorial radius a (m) and flattening f (0 for a sphere of radius a).
  Ellipsoid(double a, double f);
  static Ellipsoid wgs84() { return Ellipsoid(kWgs84A, kWgs84F); }
  static Ellipsoid sphere(double radius = kMeanEarthRadius) { return Ellipsoid(radius, 0.0); }

  double equatorial_radius() const { return a_; }
  double flattening() const { return f_; }
  double eccentricity_squared() const { return e2_; }

  /// Through GeographicLib::Geocentric::Reverse (the reference conversion).
  Geodetic to_geodetic(const Eigen::Vector3d& ecef) const;
  /// The same point without trigonometric calls, for the right-hand side: from 3 000 km off the
  /// centre outwards (every flight) Fukushima's Halley step (2006) and one Newton step after it,
  /// from 100 to 3 000 km (inside the Earth, where one Halley step is not enough) Vermeille's
  /// closed form (2011, in Karney's arrangement that avoids cancellation), nearer the centre
  /// to_geodetic. Within 1e-8 m + 1e-15 |r| in height (rounding: 4e-8 m at GEO) and 1e-15 rad in
  /// latitude of to_geodetic from 100 km off the centre to beyond the Moon
  /// (tests/earth/test_geodetic_point.cpp).
  GeodeticPoint locate(const Eigen::Vector3d& ecef) const;
  Eigen::Vector3d to_ecef(const Geodetic& g) const;
  /// C_NG: rows are north, east, down unit vectors in ECEF at (lat, lon).
  static Eigen::Matrix3d ned_from_ecef(double latitude, double longitude);

 private:
  double a_, f_;
  double e2_, e2m_, e4_;  // e^2, 1 - e^2, e^4
  double ec_;             // sqrt(1 - e^2) = b / a
  GeodeticPoint closed_form(const Eigen::Vector3d& ecef, double rho2, double rho, GeodeticPoint g) const;
  std::shared_ptr<const void> geocentric_;  // GeographicLib::Geocentric, kept out of this header
};

/// The thesis's fixed-point geodetic iteration (Eqs. 3-118..3-122), kept as an independent
/// cross-check of the library conversion. Iterates until latitude and height settle
/// (1e-15 rad, 1e-9 m). Its height p / cos(lat) - N loses accuracy next to the poles.
Geodetic thesis_geodetic(const Eigen::Vector3d& ecef, double a, double e2);

}  // namespace fp::earth
