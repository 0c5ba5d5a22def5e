#pragma once
/// Everything a launch needs, built once from its spec: the environment (launch frame at the
/// site), the vehicle model, the state on the pad, the flight settings and the altitude
/// breakpoints. Shared read-only by every run of a campaign.
#include <memory>

#include "vehicle/launch_spec.hpp"
#include "vehicle/vehicle_flight.hpp"

namespace fp::vehicle {

struct PreparedLaunch {
  std::shared_ptr<const dynamics::Environment> environment;
  std::shared_ptr<const VehicleModel> vehicle;
  VehicleState pad;
  VehicleFlightSettings flight;
  mission::BreakpointBracket altitude_breakpoints;
};

PreparedLaunch prepare_launch(const LaunchSpec& spec);

/// The same, taking the gravity and atmosphere models from `models` (built once: the US76 table
/// takes milliseconds) where the spec asks for the same ones, as the runs of a campaign do.
PreparedLaunch prepare_launch(const LaunchSpec& spec, const PreparedLaunch& models, const LaunchSpec& models_spec);

}  // namespace fp::vehicle
