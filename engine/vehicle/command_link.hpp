#pragma once
/// The FTS command link of a flight (link/command_watch.hpp) seen from the vehicle's state:
/// the best command margin at a state, and how the flight uses it: observed along the flight,
/// and, with the link in the loop, the destruct command received only if the link closes when it
/// is due or within the retry window (otherwise the vehicle flies on, unterminated).
#include <cmath>

#include "link/command_watch.hpp"
#include "vehicle/vehicle_system.hpp"

namespace fp::vehicle {

struct CommandLinkSettings {
  const link::LinkSystem* links = nullptr;  ///< none: no link evaluated
  double sample_interval = 1.0;             ///< s between the observer's samples
  /// The destruct takes effect only if the command is received: margin >= closes_at_db.
  bool in_the_loop = false;
  double closes_at_db = 0.0;   ///< dB above the receiver's threshold (0: the threshold itself)
  double retry_window = 0.0;   ///< s the range keeps sending after the command was due
  double retry_step = 0.1;     ///< s between attempts within the window
};

/// dB: the best command link's margin in state x at t (the plume attenuating while a motor of
/// `mode` burns).
double command_margin(const link::CommandLinkWatch& watch, const dynamics::Environment& env, const VehicleMode& mode,
                      double t, const VehicleState& x);

}  // namespace fp::vehicle
