#include "earth/ellipsoid.hpp"

#include <GeographicLib/Geocentric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fp::earth {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
const GeographicLib::Geocentric& geo(const std::shared_ptr<const void>& p) {
  return *static_cast<const GeographicLib::Geocentric*>(p.get());
}
}  // namespace

Ellipsoid::Ellipsoid(double a, double f)
    : a_(a), f_(f), e2_(f * (2.0 - f)), e2m_(1.0 - e2_), e4_(e2_ * e2_) {
  if (!(a > 0.0) || !std::isfinite(a)) throw std::invalid_argument("Earth radius must be > 0");
  if (!(f >= 0.0 && f < 0.1)) throw std::invalid_argument("flattening must be in [0, 0.1)");
  geocentric_ = std::make_shared<const GeographicLib::Geocentric>(a, f);
}

Geodetic Ellipsoid::to_geodetic(const Eigen::Vector3d& r) const {
  double lat, lon, h;
  geo(geocentric_).Reverse(r.x(), r.y(), r.z(), lat, lon, h);
  return {lat * kDeg, lon * kDeg, h};
}

GeodeticPoint Ellipsoid::locate(const Eigen::Vector3d& r) const {
  // Vermeille (2011, J. Geod. 85:105) with the variable names of Karney's GeographicLib
  // (Geocentric::IntReverse), whose arrangement keeps every step free of cancellation; the
  // only transcendental call is one cube root.
  GeodeticPoint g;
  const double rho2 = r.x() * r.x() + r.y() * r.y();
  const double rho = std::sqrt(rho2);
  if (rho > 0.0) {
    g.sin_lon = r.y() / rho;
    g.cos_lon = r.x() / rho;
  }
  // Within 100 km of the centre (inside the evolute of the meridian ellipse, 43 km across for
  // WGS84, and around it) the closed form needs the trigonometric branch: the library does it.
  if (rho2 + r.z() * r.z() < 1e10) {
    const Geodetic a = to_geodetic(r);
    g.sin_lat = std::sin(a.latitude);
    g.cos_lat = std::cos(a.latitude);
    g.altitude = a.altitude;
    return g;
  }
  const double p = rho2 / (a_ * a_);
  const double q = e2m_ * r.z() * r.z() / (a_ * a_);
  const double s = (p + q - e4_) / 6.0;
  const double big_s = e4_ * p * q / 4.0;
  const double s2 = s * s, s3 = s * s2;
  // Outside the evolute the discriminant is >= 0 and this is the real root of the cubic.
  const double disc = big_s * (2.0 * s3 + big_s);
  double t3 = big_s + s3;
  t3 += t3 < 0.0 ? -std::sqrt(disc) : std::sqrt(disc);
  const double t = std::cbrt(t3);
  const double u = s + t + (t != 0.0 ? s2 / t : 0.0);
  const double v = std::sqrt(u * u + e4_ * q);
  const double uv = u < 0.0 ? e4_ * q / (v - u) : u + v;
  const double w = std::max(0.0, e2_ * (uv - q) / (2.0 * v));
  const double k = uv / (std::sqrt(uv + w * w) + w);
  const double k2 = k + e2_;
  const double d = k * rho / k2;
  const double zk = r.z() / k, rk = rho / k2;
  const double hyp = std::sqrt(zk * zk + rk * rk);
  g.sin_lat = zk / hyp;
  g.cos_lat = rk / hyp;
  g.altitude = (1.0 - e2m_ / k) * std::sqrt(d * d + r.z() * r.z());
  return g;
}

double GeodeticPoint::latitude() const { return std::atan2(sin_lat, cos_lat); }
double GeodeticPoint::longitude() const { return std::atan2(sin_lon, cos_lon); }

Eigen::Matrix3d GeodeticPoint::ned_from_ecef() const {
  Eigen::Matrix3d c;
  c << -sin_lat * cos_lon, -sin_lat * sin_lon, cos_lat,  //
      -sin_lon, cos_lon, 0.0,                            //
      -cos_lat * cos_lon, -cos_lat * sin_lon, -sin_lat;
  return c;
}

Eigen::Vector3d Ellipsoid::to_ecef(const Geodetic& g) const {
  double x, y, z;
  geo(geocentric_).Forward(g.latitude / kDeg, g.longitude / kDeg, g.altitude, x, y, z);
  return {x, y, z};
}

Eigen::Matrix3d Ellipsoid::ned_from_ecef(double lat, double lon) {
  return GeodeticPoint{std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon), 0.0}.ned_from_ecef();
}

Geodetic thesis_geodetic(const Eigen::Vector3d& r, double a, double e2) {
  Geodetic g;
  g.longitude = std::atan2(r.y(), r.x());  // thesis Eq. 3-118
  const double p = std::hypot(r.x(), r.y());
  double h = 0.0, n = a, lat = 0.0;  // thesis step 2: h = 0, N = a
  for (int i = 0; i < 200; ++i) {
    const double s = r.z() / (n * (1.0 - e2) + h);                 // thesis Eq. 3-119
    const double next = std::atan((r.z() + e2 * n * s) / p);       // thesis Eq. 3-120
    n = a / std::sqrt(1.0 - e2 * std::sin(next) * std::sin(next));  // thesis Eq. 3-121
    const double h_next = p / std::cos(next) - n;                   // thesis Eq. 3-122
    const bool done = i > 0 && std::abs(next - lat) < 1e-15 && std::abs(h_next - h) < 1e-9;
    lat = next;
    h = h_next;
    if (done) break;
  }
  g.latitude = lat;
  g.altitude = h;
  return g;
}

}  // namespace fp::earth
