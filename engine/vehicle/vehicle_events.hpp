#pragma once
/// Events of a launch-vehicle flight: ground impact, apogee, the models' breakpoints, the
/// timeline (ignitions, cutoffs, jettisons, thrust-curve corners) and propellant depletion of
/// each motor. Each discontinuity is published by what causes it and restarts the stepper (a
/// kink at a scheduled time lets it go on).
/// A jettison moves the CM of the remaining stack (state reset) and hands the separated
/// element over as a debris body to be flown on its own.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "mission/breakpoints.hpp"
#include "mission/flight_events.hpp"
#include "mission/kepler_iip.hpp"
#include "propagation/propagate.hpp"
#include "vehicle/vehicle_system.hpp"

namespace fp::vehicle {

/// A body that left the vehicle: its state at separation and its mass properties.
struct Separation {
  int element = -1;
  double t = 0.0;
  dynamics::State x;            ///< its own CM, velocity, attitude (= the vehicle's), rate
  mass::MassState mass;         ///< about its own CM, body axes
};

/// One line of the flight timeline.
struct TimelineEntry {
  std::string name;  ///< e.g. "ignition first_stage", "burnout strap_on_1", "jettison fairing"
  double t = 0.0;
  VehicleState x;
};

class VehicleEvents {
 public:
  /// `altitudes` are the kinks of the atmosphere and wind models; with `restart_at_kinks` false
  /// neither they nor the C_D table's Mach knots are events (propagation::Settings).
  VehicleEvents(const VehicleSystem& system, VehicleMode& mode, mission::BreakpointBracket altitudes,
                bool restart_at_kinks);

  int count() const { return kFixed + static_cast<int>(model_->motors.size()); }
  int direction(int i) const;
  double g(int i, double t, const VehicleState& x) const;
  /// The time of the next scheduled event (the stepping loop ends a step on it).
  double next_time() const { return next_ < schedule_.size() ? schedule_[next_].t : kNever; }
  propagation::EventAction action(int i, double t, VehicleState& x);
  /// The last action's restart is at a kink, a model's knot (not a jump: an ignition, a
  /// jettison, the first guided command). Kinks at scheduled times (thrust-curve corners,
  /// guidance cycles blended in C1) do not restart the stepper at all.
  bool restart_at_kink() const { return kink_; }
  void initialize(double t, const VehicleState& x);

  bool impacted() const { return impacted_; }
  bool broken_up() const { return mode_->broken_up; }
  bool in_orbit() const { return in_orbit_; }
  bool terminated() const { return terminated_; }  ///< broken up by the flight termination system
  /// The FTS rule violated ("" if none): "rate", "destruct_line NAME" or "gate NAME"; set at the
  /// violation, the destruct following FtsRules::delay later (if the flight lasts that long).
  const std::string& fts_rule() const { return fts_rule_; }
  double fts_time() const { return fts_time_; }  ///< s: when the rule was violated (NaN if none)
  /// Why the closed-loop guidance ended the flight ("" if it did not): e.g. "guidance did not
  /// converge at t = 116.0 s".
  const std::string& guidance_failure() const { return guidance_failure_; }
  const std::vector<Separation>& separations() const { return separations_; }
  const std::vector<TimelineEntry>& timeline() const { return timeline_; }

  /// Stop at the final burnout when the orbit's perigee is above this altitude (m).
  double orbit_perigee_altitude = 100e3;

  /// The destruct command's uplink (the link in the loop): asked, when the command is due,
  /// whether the vehicle receives it; unset: it always does. Not received, it is sent again
  /// every `command_retry_step` s until `command_retry_window` s after it was due; then the
  /// vehicle flies on unterminated (command_lost()) and no other rule fires.
  std::function<bool(double t, const VehicleState& x)> command_received;
  double command_retry_window = 0.0, command_retry_step = 0.1;
  bool command_lost() const { return command_lost_; }

 private:
  /// Runs the scheduled entries due by t; false if the flight stops there.
  bool run_due(double t, VehicleState& x);
  enum Fixed { impact, apogee, altitude_up, altitude_down, mach_up, mach_down, load, schedule, fts, fts_line, insertion, kFixed };
  enum ScheduledKind {
    corner = 0,  ///< a thrust-curve knot (a restart only)
    ignition = 1,
    cutoff = 2,
    jettison_kind = 3,
    failure_kind = 4,  ///< the failure's onset
    guidance_kind = 5,  ///< a guidance cycle
    guided_cutoff_kind = 6,
    fts_destruct_kind = 7,  ///< the destruct, FtsRules::delay after a rule's violation
    fts_gate_kind = 8,      ///< a gate's time: the IIP must be past it
  };
  struct Scheduled {
    double t;
    int kind;  // ScheduledKind
    int index;
  };
  void schedule_at(double t, int kind, int index);
  void cut_off(std::size_t motor, double t, const VehicleState& x);
  /// The cutoff at the curve's end (or cutoff_time) and the curve's corners of a motor lit at t.
  void schedule_burn(std::size_t motor, double t);
  void jettison(std::size_t element, double t, VehicleState& x);
  bool all_burned_out() const;
  bool last_stage_burning() const;  ///< a motor burns and no ignition is still to come
  const mission::EventAir& air(double t, const VehicleState& x) const {
    return system_->event_air_cache().at(system_->environment(), t, rigid_part(x));
  }
  void apply_failure(double t, VehicleState& x);
  /// A rule violated at t: recorded, and the destruct now (false: the flight stops) or
  /// scheduled `delay` later (true).
  bool fts_violation(const std::string& rule, double t, const VehicleState& x);
  /// The destruct command sent at t: the flight stops if it is received (false), else it is
  /// retried or given up (true).
  bool send_destruct(double t, const VehicleState& x);
  double command_due_ = NAN;  ///< s: when the destruct command was first due
  bool command_lost_ = false;
  /// Whether a rule can still fire: none has, and the system is not safed (burnout).
  bool fts_armed() const;
  /// The IIP the rules see: mission::kepler_impact in two passes (metres from the conic's).
  mission::KeplerImpact rule_iip(double t, const VehicleState& x) const;
  /// The least FtsRules::destruct_lines side of the state's Kepler IIP (+1 rad if it has none).
  double destruct_line_side(double t, const VehicleState& x) const;
  /// Whether the state's IIP is past the gate (or it has none: an orbit).
  bool past_gate(const mission::GroundLine& gate, double t, const VehicleState& x) const;
  std::string fts_rule_;
  double fts_time_ = NAN;
  // Closed-loop guidance (vehicle_guidance.cpp): a cycle (false: the guidance failed, stop),
  // the remaining burns as it models them, the cutoff it commands.
  bool guidance_step(double t, VehicleState& x);
  guidance::Stages guidance_stages(double t, const VehicleState& x) const;
  void guided_cutoff(double t, VehicleState& x);
  std::array<double, kMaxElements> element_dry_mass_{};  ///< kg, tanks empty (the guidance's staging)
  std::string guidance_failure_;
  bool failed_ = false;  ///< a failure mode has set in
  bool over_capacity_noted_ = false;
  bool kink_ = false;  ///< restart_at_kink()
  bool separates(std::size_t element) const;

  const VehicleSystem* system_;
  const VehicleModel* model_;
  VehicleMode* mode_;
  mission::BreakpointBracket altitude_, mach_;
  std::vector<Scheduled> schedule_;  // sorted by time; next_ is the first not done
  std::size_t next_ = 0;
  std::vector<Separation> separations_;
  std::vector<TimelineEntry> timeline_;
  bool impacted_ = false, in_orbit_ = false, terminated_ = false;
  int pending_ignitions_ = 0;  ///< ignitions scheduled and not yet done
};

/// Perigee and apogee altitudes (m above the equatorial radius a) of the osculating two-body
/// orbit of an inertial position and velocity.
struct Orbit {
  double perigee_altitude, apogee_altitude, semi_major_axis, eccentricity, inclination;
};
Orbit osculating_orbit(const Eigen::Vector3d& r_i, const Eigen::Vector3d& v_i, double gm,
                       double equatorial_radius);

}  // namespace fp::vehicle
