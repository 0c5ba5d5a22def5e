// The closed-form geodetic position of the right-hand side (Ellipsoid::locate) against
// GeographicLib's conversion (Ellipsoid::to_geodetic) from the centre of the Earth to beyond the
// Moon, at the poles and on the equator, and against the exact sphere; its NED frame against
// Ellipsoid::ned_from_ecef of the library's angles.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "earth/ellipsoid.hpp"

using namespace fp::earth;

namespace {

struct Worst {
  double height = 0.0;    // m, beyond the relative floor below
  double latitude = 0.0;  // rad
  double trig = 0.0;      // |sin^2 + cos^2 - 1| of latitude and longitude
  void add(const Ellipsoid& e, const Eigen::Vector3d& r) {
    const Geodetic ref = e.to_geodetic(r);
    const GeodeticPoint g = e.locate(r);
    // Both conversions form the height as a small factor times the distance: a few ulp of the
    // distance (4e-8 m at GEO, 4e-7 m at the Moon) is rounding, in the one or in the other.
    height = std::max(height, std::abs(g.altitude - ref.altitude) - 1e-15 * r.norm());
    latitude = std::max(latitude, std::abs(g.latitude() - ref.latitude));
    trig = std::max({trig, std::abs(g.sin_lat * g.sin_lat + g.cos_lat * g.cos_lat - 1.0),
                     std::abs(g.sin_lon * g.sin_lon + g.cos_lon * g.cos_lon - 1.0)});
    const double r_xy = std::hypot(r.x(), r.y());
    if (r_xy > 1e-3) CHECK(std::abs(g.longitude() - ref.longitude) < 1e-15 * std::max(1.0, 1e7 / r_xy));
  }
};

}  // namespace

TEST_CASE("closed-form geodetic position matches GeographicLib from 100 km off the centre to 4e8 m") {
  const Ellipsoid e = Ellipsoid::wgs84();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), lg(std::log(1e5), std::log(4e8));
  Worst w;
  for (int i = 0; i < 200000; ++i) {
    Eigen::Vector3d d(u(rng), u(rng), u(rng));
    if (d.norm() < 1e-3) continue;
    w.add(e, d.normalized() * std::exp(lg(rng)));
  }
  INFO("worst height error " << w.height << " m, latitude " << w.latitude << " rad");
  CHECK(w.height < 1e-8);
  CHECK(w.latitude < 1e-15);
  CHECK(w.trig < 1e-15);
}

TEST_CASE("closed-form geodetic position near the surface, at the poles and on the equator") {
  const Ellipsoid e = Ellipsoid::wgs84();
  Worst w;
  for (double h : {-20e3, -1.0, 0.0, 1.0, 1e3, 30e3, 120e3, 1e6, 35786e3}) {
    for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 0.25) {
      for (double lon_deg : {-180.0, -97.3, 0.0, 12.5, 90.0, 179.9}) {
        const double lat = lat_deg * std::numbers::pi / 180, lon = lon_deg * std::numbers::pi / 180;
        const Eigen::Vector3d r = e.to_ecef({lat, lon, h});
        w.add(e, r);
        CHECK(std::abs(e.locate(r).altitude - h) < 1e-8 + 1e-15 * r.norm());
      }
    }
    // Within a millimetre of the axis, and on it.
    for (double off : {0.0, 1e-6, 1e-3}) {
      const Eigen::Vector3d r = e.to_ecef({std::numbers::pi / 2, 0.0, h}) + Eigen::Vector3d(off, 0.0, 0.0);
      w.add(e, r);
      w.add(e, Eigen::Vector3d(r.x(), r.y(), -r.z()));
    }
  }
  INFO("worst height error " << w.height << " m, latitude " << w.latitude << " rad");
  CHECK(w.height < 1e-8);
  CHECK(w.latitude < 1e-15);
  const GeodeticPoint pole = e.locate(Eigen::Vector3d(0.0, 0.0, -kWgs84A * (1.0 - kWgs84F)));
  CHECK(pole.sin_lat == -1.0);
  CHECK(std::abs(pole.altitude) < 1e-8);
}

TEST_CASE("closed-form geodetic position inside 100 km of the centre defers to the library") {
  const Ellipsoid e = Ellipsoid::wgs84();
  Worst w;
  for (double r : {0.0, 1.0, 1e3, 21e3, 99e3})
    for (double lat_deg : {-90.0, -45.0, 0.0, 0.001, 30.0, 90.0}) {
      const double lat = lat_deg * std::numbers::pi / 180;
      w.add(e, Eigen::Vector3d(r * std::cos(lat), 0.0, r * std::sin(lat)));
    }
  CHECK(w.height < 1e-8);
  CHECK(w.latitude < 1e-15);
}

TEST_CASE("closed-form geodetic position on a sphere is the geocentric one") {
  const Ellipsoid s = Ellipsoid::sphere(6371e3);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), lg(std::log(1e5), std::log(4e8));
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d r = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * std::exp(lg(rng));
    const GeodeticPoint g = s.locate(r);
    CHECK(std::abs(g.altitude - (r.norm() - 6371e3)) < 1e-8 + 1e-15 * r.norm());
    CHECK(std::abs(g.sin_lat - r.z() / r.norm()) < 1e-15);
  }
}

TEST_CASE("the NED frame from sines and cosines is the one from the angles") {
  const Ellipsoid e = Ellipsoid::wgs84();
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(1.2e6, -6.1e6, 1.1e6), Eigen::Vector3d(-3e6, 2e5, -5.6e6)}) {
    const Geodetic a = e.to_geodetic(r);
    const GeodeticPoint g = e.locate(r);
    CHECK((g.ned_from_ecef() - Ellipsoid::ned_from_ecef(a.latitude, a.longitude)).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((g.up() + g.ned_from_ecef().row(2).transpose()).norm() < 1e-15);
  }
}
