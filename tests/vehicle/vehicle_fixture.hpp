#pragma once
// Loads a launch config and flies it (tests only).
#include <string>
#include <vector>

#include "config/launch_config.hpp"
#include "vehicle/launch_setup.hpp"
#include "vehicle/vehicle_flight.hpp"

namespace fp::test {

struct Launch {
  vehicle::LaunchSpec spec;
  std::shared_ptr<const dynamics::Environment> env;
  std::shared_ptr<const vehicle::VehicleModel> model;
  vehicle::VehicleState x0;
};

inline Launch load_launch(const std::string& config, const std::vector<std::string>& sets = {}) {
  Launch l;
  const std::string path = std::string(FOOTPRINT_SOURCE_DIR) + "/configs/" + config;
  l.spec = std::get<vehicle::LaunchSpec>(config::load_any(path, sets));
  const vehicle::PreparedLaunch p = vehicle::prepare_launch(l.spec);
  l.env = p.environment;
  l.model = p.vehicle;
  l.x0 = p.pad;
  return l;
}

/// The Delta II ascent (configs/delta2-ascent.yaml), loaded once.
inline const Launch& delta2_ascent() {
  static const Launch b = load_launch("delta2-ascent.yaml");
  return b;
}

inline vehicle::VehicleRunResult fly(const Launch& l, double max_time, double dt = 1.0, bool debris = true) {
  vehicle::VehicleFlightSettings s;
  s.integrator = l.spec.mission.integrator;
  s.max_time = max_time;
  s.sample_interval = dt;
  s.fly_debris = debris;
  s.orbit_perigee_altitude = l.spec.orbit_perigee_altitude;
  return vehicle::fly_vehicle(l.env, l.model, l.x0, s, mission::altitude_breakpoints(*l.env));
}

/// A one-stage vehicle: a 10 m shell and a liquid tank, one motor at the base, its nozzle
/// `nozzle_y` off the axis.
inline vehicle::VehicleModel one_stage(double thrust, double burn, double isp, double nozzle_y = 0.0) {
  vehicle::VehicleModel v;
  v.name = "one stage";
  mass::Assembly a;
  a.add({"shell", mass::CylindricalShell{0.0, 10.0, 1.0, 0.99, 2700.0}, {}, true});
  const double mp = thrust * burn / (isp * propulsion::kG0);
  mass::LiquidPropellant tank;
  tank.station = 1.0;
  tank.length = 8.0;
  tank.radius = 0.98;
  tank.initial_mass = mp;
  tank.tank = 0;
  a.add({"tank", tank, {}, true});
  v.stack.add({"stage", a, {}, true});
  vehicle::Motor m;
  m.spec.name = "engine";
  m.spec.vacuum_thrust = propulsion::ThrustCurve::constant(thrust, burn);
  m.spec.isp_vacuum = isp;
  m.spec.nozzle_position = Eigen::Vector3d(-10.0, nozzle_y, 0.0);
  m.tank = 0;
  m.element = 0;
  m.propellant_mass = mp;
  v.motors.push_back(m);
  vehicle::Element e;
  e.name = "stage";
  e.components = {0};
  v.elements.push_back(e);
  v.pad_height = 10.0;
  return v;
}

/// A spherical Earth with point-mass gravity `gm` (0: none), no air, no rotation.
inline std::shared_ptr<dynamics::Environment> empty_space(double gm = 0.0) {
  auto env = std::make_shared<dynamics::Environment>();
  env->earth = earth::Ellipsoid::sphere(6371e3);
  env->gravity = gravity::PointMass{gm};
  env->atmosphere = std::monostate{};
  env->rotation = frames::EarthRotation(Eigen::Matrix3d::Identity(), 0.0);
  return env;
}

}  // namespace fp::test
