// The engine parameters that dispersions act on, against independent values: density_scale
// multiplies the US76 density (and nothing else) in the flight conditions; drag_scale multiplies
// the axial aerodynamic force of the vehicle and leaves the normal force alone; the liftoff body
// rate and the launch-window offset reach the pad state and the epoch.
#include <catch2/catch.hpp>

#include "atmosphere/us76.hpp"
#include "vehicle/vehicle_system.hpp"
#include "vehicle_fixture.hpp"

using namespace fp;

TEST_CASE("density_scale multiplies the model's density only") {
  const auto a = test::load_launch("delta2-ascent.yaml");
  const auto b = test::load_launch("delta2-ascent.yaml", {"environment.atmosphere.density_scale=1.25"});
  const dynamics::State x = vehicle::rigid_part(a.x0);
  dynamics::State up = x;
  up.segment<3>(0) *= (a.env->earth.equatorial_radius() + 20e3) / x.segment<3>(0).norm();  // ~20 km up
  const auto fa = dynamics::flight_conditions(*a.env, 10.0, up);
  const auto fb = dynamics::flight_conditions(*b.env, 10.0, up);
  const atmosphere::Sample us76 = atmosphere::Us76().sample(fa.geodetic.altitude);
  CHECK(fa.density == Approx(us76.density).epsilon(1e-14));
  CHECK(fb.density == Approx(1.25 * us76.density).epsilon(1e-14));
  CHECK(fb.pressure == fa.pressure);
  CHECK(fb.speed_of_sound == fa.speed_of_sound);
}

TEST_CASE("drag_scale multiplies the axial aerodynamic force, not the normal force") {
  const auto a = test::load_launch("delta2-ascent.yaml");
  const auto b = test::load_launch("delta2-ascent.yaml", {"vehicle.drag_scale=1.5"});
  vehicle::VehicleState x = a.x0;
  // 300 m/s Earth-relative along a direction 5 deg off the body axis (in I; the pad is at rest).
  const Eigen::Matrix3d c_ib = (frames::dcm_from_quaternion(x.segment<4>(dynamics::idx::quaternion)) * a.env->c_vi).transpose();
  const Eigen::Vector3d dir_b(std::cos(0.0873), 0.0, std::sin(0.0873));
  x.segment<3>(dynamics::idx::velocity) += c_ib * (300.0 * dir_b);
  vehicle::VehicleMode ma = vehicle::initial_mode(*a.model), mb = vehicle::initial_mode(*b.model);
  const auto da = vehicle::VehicleSystem(a.env, a.model, &ma).diagnose(x, 0.5);
  const auto db = vehicle::VehicleSystem(b.env, b.model, &mb).diagnose(x, 0.5);
  REQUIRE(std::abs(da.aero_force_b.x()) > 1e3);
  REQUIRE(std::abs(da.aero_force_b.z()) > 1e2);
  CHECK(db.aero_force_b.x() == Approx(1.5 * da.aero_force_b.x()).epsilon(1e-12));
  CHECK(db.aero_force_b.z() == Approx(da.aero_force_b.z()).epsilon(1e-12));
}

TEST_CASE("liftoff body rate and launch-window offset reach the pad state and the epoch") {
  const auto a = test::load_launch("delta2-ascent.yaml");
  const auto b = test::load_launch("delta2-ascent.yaml", {"launch.body_rate_dps.q=0.5", "launch.window_offset=600"});
  const vehicle::PreparedLaunch pb = vehicle::prepare_launch(b.spec);
  CHECK(pb.pad[dynamics::idx::rate + 1] == Approx(0.5 * std::numbers::pi / 180).epsilon(1e-15));
  CHECK(pb.pad[dynamics::idx::rate] == 0.0);
  const double dt = ((b.spec.mission.epoch.tt1 - a.spec.mission.epoch.tt1) + (b.spec.mission.epoch.tt2 - a.spec.mission.epoch.tt2)) * 86400;
  CHECK(dt == Approx(600.0).margin(1e-4));
  // The Earth turned 600 s further under the inertial frame: the pad is 600 s of rotation east in I.
  const Eigen::Vector3d ra = a.x0.segment<3>(0), rb = pb.pad.segment<3>(0);
  const double turned = std::atan2(rb.y(), rb.x()) - std::atan2(ra.y(), ra.x());
  CHECK(turned == Approx(600.0 * frames::kEarthRotationRate).epsilon(1e-4));
}
