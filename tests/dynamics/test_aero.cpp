// Aerodynamic force kernels against hand results: drag along minus the air-relative velocity
// (thesis Eq. 2-36 with errata 3), the air co-rotating with the Earth, wind, the C_D table.
#include <catch2/catch.hpp>

#include "../support/mission_fixture.hpp"
#include "dynamics/ballistic_body.hpp"

using namespace fp;

TEST_CASE("C_D table interpolates linearly and holds its ends") {
  const dynamics::DragCoefficient cd({0.0, 1.0, 2.0}, {0.3, 0.5, 0.4});
  CHECK(cd(0.5) == Approx(0.4));
  CHECK(cd(1.5) == Approx(0.45));
  CHECK(cd(5.0) == Approx(0.4));
  CHECK_THROWS_AS(dynamics::DragCoefficient({0.0, 0.0}, {0.1, 0.2}), std::invalid_argument);
  CHECK_THROWS_AS(dynamics::DragCoefficient({0.0}, {-0.1}), std::invalid_argument);
}

namespace {
/// A drag sphere in US76 over the rotating WGS84 Earth, off Cape Canaveral.
mission::MissionSpec cape_sphere(double altitude, double speed) {
  mission::MissionSpec s = test::vacuum_sphere_spec();
  s.environment.shape = mission::EnvironmentSpec::Shape::wgs84;
  s.environment.rotation = true;
  s.environment.atmosphere.kind = mission::AtmosphereSpec::Kind::us76;
  s.initial.latitude = 28.5 * test::kDeg;
  s.initial.longitude = -80 * test::kDeg;
  s.initial.altitude = altitude;
  s.initial.speed = speed;
  s.body.cd = {1.0};
  s.body.reference_area = 2.0;
  return s;
}
}  // namespace

TEST_CASE("a body at rest over a rotating Earth feels the wind, not its inertial speed") {
  mission::MissionSpec s = cape_sphere(1000.0, 0.0);
  s.environment.wind = {{0.0, 10.0, 0.0}, {1e5, 10.0, 0.0}};  // 10 m/s from the west
  const mission::Simulation sim = test::simulation(s);
  const dynamics::FlightConditions fc = sim.system.conditions(0.0, sim.x0);
  CHECK(fc.airspeed == Approx(10.0).epsilon(1e-9));  // inertial speed ~408 m/s is irrelevant
  const dynamics::Wrench w = dynamics::aerodynamic_wrench(sim.system.body(), fc);
  // Drag = q S C_D = 0.5 rho 10^2 * 2, pushing east (with the wind).
  CHECK(w.force_i.norm() == Approx(0.5 * fc.density * 100.0 * 2.0).epsilon(1e-9));
  const Eigen::Matrix3d c_ng = earth::Ellipsoid::ned_from_ecef(s.initial.latitude, s.initial.longitude);
  const Eigen::Vector3d f_ned = c_ng * (fc.c_gi * w.force_i);
  CHECK(f_ned.y() > 0.999 * w.force_i.norm());
  CHECK(fc.density == Approx(1.1117).epsilon(1e-3));  // US76 at 1 km (NOAA-S/T 76-1562)
}

TEST_CASE("lift is normal to the air velocity, towards the nose side; CP offset makes a torque") {
  dynamics::BallisticBody b;
  b.reference_area = 1.0;
  b.drag = dynamics::DragCoefficient(0.5);
  b.lift_slope = 2.0;
  b.cp_offset = -0.3;  // CP aft of the CM: statically stable
  dynamics::FlightConditions fc;
  fc.c_bi = Eigen::Matrix3d::Identity();
  const double a = 0.2;  // angle of attack, air coming from below the nose
  fc.v_air_b = 100.0 * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
  fc.airspeed = 100.0;
  fc.dynamic_pressure = 0.5 * 1.2 * 1e4;
  const dynamics::Wrench w = dynamics::aerodynamic_wrench(b, fc);
  const Eigen::Vector3d v_hat = fc.v_air_b / 100.0;
  const double drag = -w.force_i.dot(v_hat);
  CHECK(drag == Approx(fc.dynamic_pressure * 0.5));
  const Eigen::Vector3d lift = w.force_i + drag * v_hat;
  CHECK(lift.norm() == Approx(fc.dynamic_pressure * 2.0 * std::sin(a) * std::cos(a)));
  CHECK(lift.z() < 0.0);  // up in body axes when the air comes from below
  // With the CP aft of the CM the pitching moment is restoring: nose down for alpha > 0.
  CHECK(w.torque_b.y() < 0.0);
}

TEST_CASE("the event air of a step's end is the system's last evaluation, and anew elsewhere") {
  const mission::Simulation sim = test::simulation(cape_sphere(20000.0, 900.0));
  dynamics::State x = sim.x0, dxdt;
  sim.system(x, dxdt, 3.0);
  const dynamics::EventAirCache& cache = sim.system.event_air_cache();
  const dynamics::EventAir fresh = mission::event_air(*sim.environment, 3.0, x);
  const dynamics::EventAir& stored = cache.at(*sim.environment, 3.0, x);
  CHECK(stored.altitude == fresh.altitude);  // the same computation: bit for bit
  CHECK(stored.mach == fresh.mach);
  CHECK(stored.q_alpha == fresh.q_alpha);
  CHECK(stored.vertical_speed == fresh.vertical_speed);
  CHECK(stored.altitude == Approx(20000.0).margin(1e-6));
  CHECK(stored.mach == sim.system.conditions(3.0, x).mach);
  // A point the system did not evaluate (a root search's) is formed anew, not read stale.
  x[2] += 100.0;
  const dynamics::EventAir moved = mission::event_air(*sim.environment, 3.0, x);
  CHECK(cache.at(*sim.environment, 3.0, x).altitude == moved.altitude);
  CHECK(moved.altitude != fresh.altitude);
  CHECK(cache.at(*sim.environment, 3.5, x).altitude == mission::event_air(*sim.environment, 3.5, x).altitude);
}
