#pragma once
/// Flies a launch vehicle from the pad: the vehicle to impact, orbit or the end time, then every
/// element it dropped as its own 6-DOF ballistic body to impact.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mission/simulation.hpp"
#include "vehicle/command_link.hpp"
#include "vehicle/vehicle_events.hpp"

namespace fp::vehicle {

/// A history sample: the state and what the equations of motion computed from it (in the mode
/// the vehicle had at that instant).
struct VehicleSample {
  double t = 0.0;
  VehicleState x;
  VehicleDiagnostics diagnostics;
};

struct DebrisResult {
  int element = -1;
  std::string name;
  Separation separation;
  mission::RunResult run;  ///< its flight to impact (history kept)
};

struct VehicleRunResult {
  propagation::Status status = propagation::Status::completed;
  std::string reason;
  bool impacted = false, in_orbit = false, broken_up = false;
  bool terminated = false;  ///< the breakup was the flight termination system's
  std::string fts_rule;     ///< the FTS rule violated (VehicleEvents::fts_rule), "" if none
  double fts_time = NAN;    ///< s: when
  std::vector<TimelineEntry> timeline;
  std::vector<VehicleSample> history;
  std::vector<DebrisResult> debris;
  vehicle::VehicleState final_state;  ///< where the vehicle's flight ended
  double final_time = 0.0;
  mass::MassState final_mass;         ///< its mass properties there (in its final mode)
  std::int64_t steps = 0, rhs_evaluations = 0;  ///< the vehicle, then all debris added
  /// The FTS command link along the vehicle's flight (with VehicleFlightSettings::command_link)
  std::optional<link::CommandLinkRecord> command_link;
};

struct VehicleFlightSettings {
  propagation::Settings integrator;
  /// The integrator of the dropped elements' flights (an impact point needs metres, not the
  /// vehicle's millimetres); unset: `integrator`.
  std::optional<propagation::Settings> debris_integrator;
  double max_time = 1000.0;        ///< s
  double sample_interval = 1.0;    ///< s
  bool record_history = true;
  bool fly_debris = true;
  double orbit_perigee_altitude = 100e3;  ///< m: stop at final burnout above this perigee
  CommandLinkSettings command_link;       ///< the FTS command link observed (and in the loop)
};

/// The state on the pad: CM above the site by the pad height, at rest on the rotating Earth,
/// attitude from the launch-frame Euler angles, tanks full, gimbals centred.
VehicleState pad_state(const VehicleModel& model, const dynamics::Environment& env,
                       const frames::EulerAngles& attitude, const earth::Geodetic& site);

VehicleRunResult fly_vehicle(std::shared_ptr<const dynamics::Environment> env,
                             std::shared_ptr<const VehicleModel> model, const VehicleState& x0,
                             const VehicleFlightSettings& settings,
                             const mission::BreakpointBracket& altitude_breakpoints);

}  // namespace fp::vehicle
