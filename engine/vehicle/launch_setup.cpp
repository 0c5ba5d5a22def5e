#include "vehicle/launch_setup.hpp"

#include <stdexcept>

#include "gravity/model.hpp"
#include "guidance/target.hpp"

namespace fp::vehicle {
namespace {

mission::MissionSpec at_site(const LaunchSpec& spec) {
  mission::MissionSpec ms = spec.mission;
  ms.initial.latitude = spec.site.latitude;  // the launch frame V is the site's NED frame
  ms.initial.longitude = spec.site.longitude;
  return ms;
}

PreparedLaunch finish(const LaunchSpec& spec, const mission::MissionSpec& ms,
                      std::shared_ptr<const dynamics::Environment> env) {
  PreparedLaunch p;
  p.environment = std::move(env);
  VehicleModel vehicle = spec.vehicle;
  p.pad = pad_state(vehicle, *p.environment, spec.attitude, spec.site);
  if (vehicle.upfg.enabled) {
    // The target orbit's plane passes through the pad at liftoff (an instantaneous window).
    PoweredGuidance& g = vehicle.upfg;
    try {
      const Eigen::Vector3d normal =
          guidance::plane_through(p.pad.segment<3>(dynamics::idx::position), g.inclination, g.ascending);
      g.target = guidance::perigee_insertion(g.perigee_altitude, g.apogee_altitude, p.environment->earth.equatorial_radius(),
                                             gravity::gm(p.environment->gravity), normal);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("vehicle.guidance.upfg.target: ") + e.what());
    }
    g.target.freeze_tgo = g.freeze_tgo;
  }
  p.vehicle = std::make_shared<const VehicleModel>(std::move(vehicle));
  p.pad.segment<3>(dynamics::idx::rate) = spec.body_rate;
  p.flight.integrator = ms.integrator;
  p.flight.max_time = ms.max_time;
  p.flight.sample_interval = ms.output.sample_interval;
  p.flight.orbit_perigee_altitude = spec.orbit_perigee_altitude;
  p.altitude_breakpoints = mission::altitude_breakpoints(*p.environment);
  return p;
}

bool same_gravity(const mission::GravitySpec& a, const mission::GravitySpec& b) {
  return a.kind == b.kind && a.file == b.file && a.degree == b.degree && a.order == b.order;
}

bool same_atmosphere(const mission::AtmosphereSpec& a, const mission::AtmosphereSpec& b) {
  return a.kind == b.kind && a.surface_density == b.surface_density && a.scale_height == b.scale_height &&
         a.temperature == b.temperature;  // density_scale lives in the Environment, not the model
}

}  // namespace

PreparedLaunch prepare_launch(const LaunchSpec& spec) {
  const mission::MissionSpec ms = at_site(spec);
  return finish(spec, ms, mission::build_environment(ms));
}

PreparedLaunch prepare_launch(const LaunchSpec& spec, const PreparedLaunch& models, const LaunchSpec& models_spec) {
  const mission::MissionSpec ms = at_site(spec);
  const auto& e = ms.environment;
  const auto& me = models_spec.mission.environment;
  mission::MissionSpec light = ms;  // built without the expensive models, then given the shared ones
  const bool gravity = same_gravity(e.gravity, me.gravity), air = same_atmosphere(e.atmosphere, me.atmosphere);
  if (gravity) light.environment.gravity = mission::GravitySpec{};  // the cheap zonal default
  if (air) light.environment.atmosphere.kind = mission::AtmosphereSpec::Kind::none;
  auto env = std::make_shared<dynamics::Environment>(*mission::build_environment(light));
  if (gravity) env->gravity = models.environment->gravity;
  if (air) env->atmosphere = models.environment->atmosphere;
  return finish(spec, ms, std::move(env));
}

}  // namespace fp::vehicle
