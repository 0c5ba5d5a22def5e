#pragma once
/// What the thrust reconstruction takes from a launch vehicle: its elements' dry masses and
/// jettison times, its motors' burn windows, vacuum Isp, nozzle exit areas and the propellant
/// each carries, and its aerodynamic bodies. The vehicle file gives a nominal schedule (the
/// burn ends at the curve's end, the cutoff time or depletion at the nominal mass flow, and the
/// stages that light or separate after a burnout follow it); a tracked flight's cutoffs, found
/// as kinks in its speed, may move a burnout and everything that follows it.
#include <string>
#include <vector>

#include "dynamics/flight_conditions.hpp"
#include "vehicle/vehicle_model.hpp"

namespace fp::reconstruction {

struct ScheduledMotor {
  std::string name;
  double ignition = 0.0;  ///< s after liftoff
  double burnout = 0.0;   ///< s
  double isp_vacuum = 0.0;
  double exit_area = 0.0;             ///< m^2
  propulsion::ThrustCurve vacuum_thrust;  ///< N vs s from ignition (the nominal, for the split)
  double propellant = 0.0;            ///< kg at ignition
  int element = -1;                   ///< the element carrying it (-1: the core, never dropped)
  int ignition_after = -1;            ///< as vehicle::Motor
  double ignition_delay = 0.0;
  bool burning(double t) const { return t >= ignition && t < burnout; }
};

struct ScheduledElement {
  std::string name;
  double dry_mass = 0.0;        ///< kg, without propellant
  double jettison = vehicle::kNever;  ///< s after liftoff
  int jettison_after_motor = -1;
  double jettison_delay = 0.0;
};

struct MassSchedule {
  double core_dry_mass = 0.0;  ///< kg of the stack in no element (never dropped)
  std::vector<ScheduledMotor> motors;
  std::vector<ScheduledElement> elements;
  std::vector<vehicle::AeroBody> aero_bodies;
  std::vector<int> aero_body_element;  ///< the element of each aero body (-1: always attached)
  double drag_scale = 1.0;
  aero::CpOption cp;  ///< the vehicle's centre-of-pressure method (the normal force with attitude)

  double liftoff_mass() const;
  /// Motor k's share of the vacuum thrust of all motors burning at t, by their nominal curves
  /// (equal shares where those are all zero; 0 if k is not burning): how a reconstructed total
  /// is split between motors burning together.
  double thrust_share(std::size_t k, double t) const;
  bool attached(int element, double t) const { return element < 0 || t < elements[static_cast<std::size_t>(element)].jettison; }
  /// Sets motor k's burnout to t and moves what follows it (ignitions and jettisons after its
  /// burnout, and theirs in turn).
  void set_burnout(std::size_t k, double t);
  /// Sets motor k's ignition to t, its burnout (and what follows) moved with it.
  void set_ignition(std::size_t k, double t);
};

/// The schedule of a vehicle model (its liftoff mass from the mass model itself).
MassSchedule nominal_schedule(const vehicle::VehicleModel& model);

/// Zero-lift drag (N) of the bodies attached at t, at Mach `mach` and dynamic pressure q (Pa):
/// sum of C_D0 q S_ref (thesis drag model, aero::zero_lift_drag; powered base drag while the
/// body's motor burns), times the vehicle's drag scale.
double zero_lift_drag_force(const MassSchedule& s, double t, double mach, double q);
/// Aerodynamic force (N, body axes) of the bodies attached at t in the flight conditions fc
/// (vehicle::aero_body_wrench at one incidence for all of them; the axial part times the drag
/// scale).
Eigen::Vector3d aero_force_b(const MassSchedule& s, double t, const dynamics::FlightConditions& fc);

}  // namespace fp::reconstruction
