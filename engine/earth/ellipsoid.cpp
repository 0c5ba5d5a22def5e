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
    : a_(a), f_(f), e2_(f * (2.0 - f)), e2m_(1.0 - e2_), e4_(e2_ * e2_), ec_(std::sqrt(e2m_)) {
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
  GeodeticPoint g;
  const double rho2 = r.x() * r.x() + r.y() * r.y();
  const double rho = std::sqrt(rho2);
  if (rho > 0.0) {
    g.sin_lon = r.y() / rho;
    g.cos_lon = r.x() / rho;
  }
  const double r2 = rho2 + r.z() * r.z();
  // Within 100 km of the centre (inside the evolute of the meridian ellipse, 43 km across for
  // WGS84, and around it) the closed form needs the trigonometric branch: the library does it.
  if (r2 < 1e10) {
    const Geodetic a = to_geodetic(r);
    g.sin_lat = std::sin(a.latitude);
    g.cos_lat = std::cos(a.latitude);
    g.altitude = a.altitude;
    return g;
  }
  // Deep inside the Earth one Halley step from the point's own direction is short of double
  // precision (2e-15 rad at 1 000 km off the centre, 5e-6 rad at 100 km).
  if (r2 < 9e12) return closed_form(r, rho2, rho, g);
  const double az = std::abs(r.z());
  if (rho2 == 0.0) {  // on the axis: a pole
    g.sin_lat = r.z() > 0.0 ? 1.0 : -1.0;
    g.cos_lat = 0.0;
    g.altitude = az - a_ * ec_;
    return g;
  }
  // Fukushima (2006, J. Geod. 79:689), in his variables: (S, C) is proportional to the sine and
  // cosine of the reduced latitude, started at the point's own (S0, C0) = (|z|, b p / a) / a, and
  // the normal condition pn S A - zc C A - e^2 S C = 0 (A^2 = S^2 + C^2) is solved by one step of
  // Halley's method, then one of Newton's, (S, C) -> (zc A^3 + e^2 S^3, pn A^3 - e^2 C^3), which
  // squares its 3e-11 rad error away. The geodetic latitude's tangent is S / (ec C).
  const double inv_a = 1.0 / a_;
  const double s0 = az * inv_a, pn = rho * inv_a, zc = ec_ * s0, c0 = ec_ * pn;
  const double c02 = c0 * c0, s02 = s0 * s0;
  const double a02 = c02 + s02, a0 = std::sqrt(a02), a03 = a02 * a0;
  const double d0 = zc * a03 + e2_ * s02 * s0;
  const double f0 = pn * a03 - e2_ * c02 * c0;
  const double b0 = 1.5 * e4_ * s02 * c02 * pn * (a0 - ec_);  // Halley's correction
  double big_s = d0 * f0 - b0 * s0, big_c = f0 * f0 - b0 * c0;
  const double scale = 1.0 / std::max(big_s, big_c);  // both >= 0; kept near 1 for the cubes
  big_s *= scale;
  big_c *= scale;
  const double a2 = big_s * big_s + big_c * big_c, a1 = std::sqrt(a2), a3 = a2 * a1;
  const double sn = zc * a3 + e2_ * big_s * big_s * big_s;
  const double cn = ec_ * (pn * a3 - e2_ * big_c * big_c * big_c);
  const double hyp = std::sqrt(sn * sn + cn * cn);
  g.sin_lat = std::copysign(sn / hyp, r.z());
  g.cos_lat = cn / hyp;
  // h = p cos(lat) + |z| sin(lat) - a sqrt(1 - e^2 sin^2(lat)).
  g.altitude = (rho * cn + az * sn - a_ * std::sqrt(e2m_ * sn * sn + cn * cn)) / hyp;
  return g;
}

GeodeticPoint Ellipsoid::closed_form(const Eigen::Vector3d& r, double rho2, double rho, GeodeticPoint g) const {
  // Vermeille (2011, J. Geod. 85:105) with the variable names of Karney's GeographicLib
  // (Geocentric::IntReverse), whose arrangement keeps every step free of cancellation; the
  // only transcendental call is one cube root.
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
