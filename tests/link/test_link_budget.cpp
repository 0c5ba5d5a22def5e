// The link budget (engine/link): free-space path loss against its closed form; a budget worked by
// hand for one geometry; elevation and Earth blockage between a station and a geostationary
// satellite against the spherical closed form; an isotropic antenna's margin independent of the
// attitude; a spin about the body X axis sweeping phi at the spin rate; antenna combining, the
// plume table and the station's azimuth mask; the margin alone (the observer's hot path) against the sample.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "link/free_space.hpp"
#include "link/geometry.hpp"
#include "frames/earth_rotation.hpp"
#include "link/link_budget.hpp"
#include "link/relay.hpp"

using namespace fp;
using namespace fp::link;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

/// C_BG of a passive rotation by angle a about body X after c0.
Eigen::Matrix3d spun(const Eigen::Matrix3d& c0, double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a);
  return r * c0;
}

LinkBudget uhf() {
  LinkBudget b;
  b.frequency_hz = 425e6;
  b.eirp_dbw = 30;
  b.losses_db = 3;
  b.threshold_dbm = -107;
  return b;
}

}  // namespace

TEST_CASE("free-space path loss: 32.45 + 20 log10 f[MHz] + 20 log10 d[km]", "[link]") {
  CHECK(free_space_path_loss_db(425e6, 100e3) == Approx(125.0).margin(0.05));
  CHECK(free_space_path_loss_db(425e6, 1000e3) == Approx(145.0).margin(0.05));
  CHECK(free_space_path_loss_db(2250e6, 36000e3) == Approx(32.45 + 20 * std::log10(2250.0) + 20 * std::log10(36000.0)).margin(0.005));
}

TEST_CASE("a link budget worked by hand", "[link]") {
  // Station on the equator at 0 E on the ellipsoid, the vehicle 100 km straight above it, nose
  // up (body X along the local vertical): the station lies along body -X, theta = 180 deg. With
  // an antenna of -5 dBi there: 30 dBW + 30 - 5 - 125.018 (32.45 + 52.568 + 40) - 3 + 107 = 33.98.
  const earth::Ellipsoid wgs84 = earth::Ellipsoid::wgs84();
  const GroundStation cape = GroundStation::at("s", {0, 0, 0}, wgs84, 2 * kDeg);
  const Eigen::Vector3d vehicle = wgs84.to_ecef({0, 0, 100e3});
  Eigen::Matrix3d c_bg;  // body X = ECEF X (up here), body Y = ECEF Y, body Z = ECEF Z
  c_bg.setIdentity();
  const AntennaPattern aft(std::vector<double>{0, std::numbers::pi}, std::vector<double>{0}, std::vector<double>{0, -5});
  const LinkSample s = evaluate(uhf(), cape.position, &cape, {&aft}, vehicle, c_bg, false, wgs84);
  CHECK(s.visible);
  CHECK(s.range_m == Approx(100e3).epsilon(1e-12));
  CHECK(s.elevation == Approx(std::numbers::pi / 2).margin(1e-9));
  CHECK(s.theta == Approx(std::numbers::pi).margin(1e-9));
  CHECK(s.gain_dbi == Approx(-5).margin(1e-9));
  CHECK(s.margin_db == Approx(30 + 30 - 5 - (32.45 + 20 * std::log10(425.0) + 40) - 3 + 107).margin(0.01));
  CHECK(s.margin_db == Approx(s.gain_dbi + 30 + 30 - s.path_loss_db - 3 + 107).margin(1e-12));
  // The plume: 8 dB looking straight aft (0 deg from -X) while the motor burns.
  LinkBudget b = uhf();
  b.plume = {{0, 30 * kDeg}, {8, 0}};
  CHECK(evaluate(b, cape.position, &cape, {&aft}, vehicle, c_bg, true, wgs84).margin_db == Approx(s.margin_db - 8).margin(1e-9));
  CHECK(evaluate(b, cape.position, &cape, {&aft}, vehicle, c_bg, false, wgs84).margin_db == Approx(s.margin_db).margin(1e-9));
  CHECK(b.plume.at(15 * kDeg) == Approx(4));
  // Two antennas: the best one, or their powers summed (two equal ones: +3.01 dB).
  b = uhf();
  const AntennaPattern iso = AntennaPattern::isotropic();
  CHECK(evaluate(b, cape.position, &cape, {&aft, &iso}, vehicle, c_bg, false, wgs84).gain_dbi == Approx(0).margin(1e-12));
  b.combining = Combining::power_sum;
  CHECK(evaluate(b, cape.position, &cape, {&iso, &iso}, vehicle, c_bg, false, wgs84).gain_dbi == Approx(10 * std::log10(2.0)));
}

TEST_CASE("a telemetry link by G/T and C/N0, worked by hand", "[link]") {
  // The vehicle 38 000 km from a relay straight above it, isotropic: 10 dBW, L_fs at 2250 MHz
  // 32.45 + 67.04 + 91.60 = 191.09 dB, 4 dB of losses, G/T 9.5 dB/K, -10 log10 k = 228.60:
  // C/N0 = 53.01 dB-Hz, 8.01 dB over a required 45 dB-Hz.
  const earth::Ellipsoid wgs84 = earth::Ellipsoid::wgs84();
  const Eigen::Vector3d vehicle(7000e3, 0, 0), relay(7000e3 + 38000e3, 0, 0);
  LinkBudget b;
  b.frequency_hz = 2250e6;
  b.eirp_dbw = 10;
  b.losses_db = 4;
  b.by_cn0 = true;
  b.g_over_t_dbk = 9.5;
  b.required_cn0_dbhz = 45;
  const LinkSample s = evaluate(b, relay, nullptr, {}, vehicle, Eigen::Matrix3d::Identity(), false, wgs84);
  CHECK(s.visible);
  CHECK(std::isnan(s.elevation));
  CHECK(s.margin_db == Approx(10 - (32.45 + 20 * std::log10(2250.0) + 20 * std::log10(38000.0)) - 4 + 9.5 + 228.6 - 45).margin(0.01));
}

TEST_CASE("elevation and Earth blockage of a geostationary satellite against the closed form", "[link]") {
  // On a sphere of radius R, from a station at (0, 0) on it, a satellite in the equatorial plane
  // at radius r and longitude d is at elevation atan2(cos d - R / r, sin d), below the horizon
  // past d = acos(R / r) = 81.3 deg.
  const double R = 6378137, r = 42164e3;
  const earth::Ellipsoid sphere = earth::Ellipsoid::sphere(R);
  const GroundStation st = GroundStation::at("eq", {0, 0, 0}, sphere);
  for (double d = 1; d < 180; d += 2.5) {
    const Eigen::Vector3d sat(r * std::cos(d * kDeg), r * std::sin(d * kDeg), 0);
    const double expected = std::atan2(std::cos(d * kDeg) - R / r, std::sin(d * kDeg));
    CHECK(elevation(st.position, st.up, sat) == Approx(expected).margin(1e-12));
    if (std::abs(d - std::acos(R / r) / kDeg) > 0.05) CHECK(earth_blocks(st.position, sat, sphere) == (expected < 0));
  }
  // A grazing height raises the blockage: a ray 50 km above the limb clears 0 but not 100 km.
  const Eigen::Vector3d a(R + 50e3, -3000e3, 0), b(R + 50e3, 3000e3, 0);
  CHECK_FALSE(earth_blocks(a, b, sphere));
  CHECK_FALSE(earth_blocks(a, b, sphere, 40e3));
  CHECK(earth_blocks(a, b, sphere, 100e3));
  // On WGS84, straight up along the geodetic normal is 90 deg.
  const earth::Ellipsoid wgs84 = earth::Ellipsoid::wgs84();
  const GroundStation cape = GroundStation::at("cape", {28.48 * kDeg, -80.57 * kDeg, 10}, wgs84);
  CHECK(elevation(cape.position, cape.up, wgs84.to_ecef({28.48 * kDeg, -80.57 * kDeg, 500e3})) == Approx(std::numbers::pi / 2).margin(1e-9));
}

TEST_CASE("an isotropic antenna's margin does not depend on the attitude; a spin about X sweeps phi", "[link]") {
  const earth::Ellipsoid wgs84 = earth::Ellipsoid::wgs84();
  const GroundStation cape = GroundStation::at("cape", {28.48 * kDeg, -80.57 * kDeg, 10}, wgs84);
  const Eigen::Vector3d vehicle = wgs84.to_ecef({29.0 * kDeg, -79.0 * kDeg, 120e3});
  const AntennaPattern iso = AntennaPattern::isotropic();
  std::mt19937_64 g(5);
  std::normal_distribution<double> n(0, 1);
  const double m0 = evaluate(uhf(), cape.position, &cape, {&iso}, vehicle, Eigen::Matrix3d::Identity(), false, wgs84).margin_db;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3d c = Eigen::Quaterniond(n(g), n(g), n(g), n(g)).normalized().toRotationMatrix();
    CHECK(evaluate(uhf(), cape.position, &cape, {&iso}, vehicle, c, false, wgs84).margin_db == Approx(m0).margin(1e-12));
  }
  // Spinning at 2 rad/s about body X: theta stays, phi falls at 2 rad/s (a vector fixed in G
  // turns the other way in the body).
  const Eigen::Matrix3d c0 = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized().toRotationMatrix();
  const double w = 2, dt = 1e-3;
  const LinkSample a = evaluate(uhf(), cape.position, &cape, {&iso}, vehicle, spun(c0, 0), false, wgs84);
  for (int k = 1; k <= 50; ++k) {
    const LinkSample b = evaluate(uhf(), cape.position, &cape, {&iso}, vehicle, spun(c0, w * k * dt), false, wgs84);
    CHECK(b.theta == Approx(a.theta).margin(1e-12));
    CHECK(std::remainder(a.phi - b.phi, 2 * std::numbers::pi) == Approx(w * k * dt).margin(1e-9));
  }
}

TEST_CASE("a station's horizon: minimum elevation and an azimuth mask", "[link]") {
  GroundStation s;
  s.min_elevation = 2 * kDeg;
  CHECK(s.mask_elevation(1.0) == Approx(2 * kDeg));
  s.mask = {{90 * kDeg, 10 * kDeg}, {180 * kDeg, 0}, {270 * kDeg, 4 * kDeg}};
  CHECK(s.mask_elevation(135 * kDeg) == Approx(5 * kDeg));
  CHECK(s.mask_elevation(200 * kDeg) == Approx(2 * kDeg));  // 0.89 deg from the mask, 2 from the minimum
  // Across north: from 270 deg (4) to 90 deg (10) over 180 deg.
  CHECK(s.mask_elevation(0) == Approx(7 * kDeg));
  CHECK(s.mask_elevation(360 * kDeg) == Approx(7 * kDeg));
  CHECK(s.mask_elevation(45 * kDeg) == Approx(8.5 * kDeg));
  // Below the mask: not visible, no margin.
  const earth::Ellipsoid wgs84 = earth::Ellipsoid::wgs84();
  GroundStation st = GroundStation::at("s", {0, 0, 0}, wgs84, 20 * kDeg);
  const Eigen::Vector3d low = wgs84.to_ecef({0, 5 * kDeg, 100e3});  // about 7.6 deg up
  const LinkSample x = evaluate(uhf(), st.position, &st, {}, low, Eigen::Matrix3d::Identity(), false, wgs84);
  CHECK_FALSE(x.visible);
  CHECK(std::isinf(x.margin_db));
  st.min_elevation = 0;
  CHECK(evaluate(uhf(), st.position, &st, {}, low, Eigen::Matrix3d::Identity(), false, wgs84).visible);
}

TEST_CASE("a relay on a geosynchronous orbit: fixed at i = 0, the figure eight at i > 0", "[link]") {
  CHECK(geosynchronous_radius() == Approx(42164.17e3).margin(1.0));
  const Relay tdrs{"tdrs", -41 * kDeg, 0, 0, 0};
  const Eigen::Vector3d p0 = tdrs.position(0);
  CHECK((tdrs.position(5000) - p0).norm() < 1e-6);
  CHECK(std::atan2(p0.y(), p0.x()) == Approx(-41 * kDeg));
  CHECK(p0.z() == 0);
  // At 5 deg: 5 deg north a quarter period after the node, back over the mean longitude; at
  // u = 45 deg west of it by atan(cos i) - 45 deg = 0.109 deg; periodic in a sidereal day.
  const double i = 5 * kDeg, day = 2 * std::numbers::pi / frames::kEarthRotationRate;
  const Relay drift{"tdrs", -41 * kDeg, i, 0, 0};
  const Eigen::Vector3d q = drift.position(day / 4);
  CHECK(std::asin(q.z() / q.norm()) == Approx(i).margin(1e-12));
  CHECK(std::atan2(q.y(), q.x()) == Approx(-41 * kDeg).margin(1e-12));
  const Eigen::Vector3d h = drift.position(day / 8);
  CHECK(std::atan2(h.y(), h.x()) - (-41 * kDeg) == Approx(std::atan(std::cos(i)) - std::numbers::pi / 4).margin(1e-12));
  CHECK((drift.position(0.3 * day + day) - drift.position(0.3 * day)).norm() < 1e-3);
}

TEST_CASE("the margin alone is the sample's margin, in view and out of it", "[link]") {
  // A directional pattern and the plume, the vehicle anywhere from below the horizon to far
  // above it, any attitude: margin_db() gives evaluate()'s margin_db bit for bit (-inf out of view).
  const earth::Ellipsoid wgs84 = earth::Ellipsoid::wgs84();
  const GroundStation cape = GroundStation::at("cape", {28.48 * kDeg, -80.57 * kDeg, 10}, wgs84, 2 * kDeg);
  const AntennaPattern forward({0, 90 * kDeg, std::numbers::pi}, {0, std::numbers::pi}, {5, 5, -3, -3, -20, -20});
  LinkBudget b = uhf();
  b.plume.angle = {0, 0.3};
  b.plume.attenuation_db = {20, 0};
  std::mt19937_64 g(11);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  int seen = 0, hidden = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d v = wgs84.to_ecef({(20 + 15 * u(g)) * kDeg, (-90 + 40 * u(g)) * kDeg, 2e6 * u(g)});
    const Eigen::Matrix3d c = Eigen::Quaterniond(n(g), n(g), n(g), n(g)).normalized().toRotationMatrix();
    const bool plume = k % 2 == 0;
    const LinkSample s = evaluate(b, cape.position, &cape, {&forward}, v, c, plume, wgs84);
    const double m = margin_db(b, cape.position, &cape, {&forward}, v, c, plume, wgs84);
    CHECK((m == s.margin_db));
    (s.visible ? seen : hidden) += 1;
  }
  CHECK(seen > 50);
  CHECK(hidden > 50);
}
