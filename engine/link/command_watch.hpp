#pragma once
/// \file
/// The flight termination system's command link along one flight, as an observer sees it: at
/// every sample the best command link's margin (the vehicle's FTS receivers listen to every
/// command transmitter; the strongest one carries the command), its least value, when it first
/// fell below the nominal and the worst-case thresholds of LinkSystem (417.303(i): 12 and 6 dB)
/// and how long it stayed below each; and what became of the destruct command when a rule fired.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "link/link_system.hpp"

namespace fp::link {

/// What became of the destruct command of a flight.
enum class CommandOutcome {
  none = 0,      ///< no rule fired, or the flight ended first (before the command was due or while it was retried)
  received = 1,  ///< sent when due (or retried within the window) and received: the vehicle destroyed
  lost = 2,      ///< the link did not close when due nor within the retry window: the vehicle flew on
};
const char* to_string(CommandOutcome c);

struct CommandLinkRecord {
  /// dB: the least best-of-command-links margin over the samples (NaN: no sample), and when
  double min_margin_db = std::numeric_limits<double>::quiet_NaN();
  double min_margin_time = std::numeric_limits<double>::quiet_NaN();
  /// s: the first sample below the nominal / worst-case threshold (NaN: never)
  double first_below_nominal = std::numeric_limits<double>::quiet_NaN();
  double first_below_worst = std::numeric_limits<double>::quiet_NaN();
  /// s: samples below each threshold times the sample interval
  double seconds_below_nominal = 0, seconds_below_worst = 0;
  /// dB: the least margin over the samples with a command transmitter in view (NaN: none), and
  /// when: what the antennas, the attitude and the plume leave (a tumble's nulls), the
  /// stations' coverage apart
  double min_in_view_margin_db = std::numeric_limits<double>::quiet_NaN();
  double min_in_view_time = std::numeric_limits<double>::quiet_NaN();
  double seconds_out_of_view = 0;  ///< s: samples with no command transmitter in view
  /// dB: the margin when the destruct command was first due (NaN: it never was)
  double margin_at_command_db = std::numeric_limits<double>::quiet_NaN();
  CommandOutcome command = CommandOutcome::none;
  /// s: when the command got through (NaN: it did not, or none was sent)
  double command_time = std::numeric_limits<double>::quiet_NaN();
  long samples = 0;
};

class CommandLinkWatch {
 public:
  /// `links` must outlive the watch and hold at least one command link (std::invalid_argument).
  CommandLinkWatch(const LinkSystem& links, double sample_interval);
  /// dB: the best command link's margin with the vehicle at r_g (ECEF) with attitude C_BG at t,
  /// a motor burning when `plume_on`; -inf when no command transmitter is in view.
  double margin(double t, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& c_bg, bool plume_on) const;
  /// A sample of the fixed grid (each stands for the sample interval).
  void sample(double t, double margin_db);
  double sample_interval() const { return dt_; }
  CommandLinkRecord& record() { return record_; }
  const CommandLinkRecord& record() const { return record_; }

 private:
  const LinkSystem* links_;
  double dt_;
  std::vector<std::size_t> command_links_;
  std::vector<std::vector<const AntennaPattern*>> patterns_;  ///< per command link, taken once
  CommandLinkRecord record_;
};

}  // namespace fp::link
