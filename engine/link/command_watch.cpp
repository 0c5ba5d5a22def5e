#include "link/command_watch.hpp"

#include <stdexcept>

namespace fp::link {

const char* to_string(CommandOutcome c) {
  switch (c) {
    case CommandOutcome::none: return "none";
    case CommandOutcome::received: return "received";
    case CommandOutcome::lost: return "lost";
  }
  return "?";
}

CommandLinkWatch::CommandLinkWatch(const LinkSystem& links, double sample_interval)
    : links_(&links), dt_(sample_interval) {
  if (!(sample_interval > 0)) throw std::invalid_argument("the command link's sample interval must be positive");
  for (std::size_t k = 0; k < links.links.size(); ++k) {
    if (!links.links[k].command) continue;
    command_links_.push_back(k);
    patterns_.push_back(links.patterns(k));
  }
  if (command_links_.empty()) throw std::invalid_argument("the link config has no command link (command: true) to watch");
}

double CommandLinkWatch::margin(double t, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& c_bg, bool plume_on) const {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < command_links_.size(); ++j)
    best = std::max(best, links_->margin_db(command_links_[j], t, r_g, c_bg, plume_on, patterns_[j]));
  return best;
}

void CommandLinkWatch::sample(double t, double m) {
  CommandLinkRecord& r = record_;
  ++r.samples;
  if (r.samples == 1 || m < r.min_margin_db) {
    r.min_margin_db = m;
    r.min_margin_time = t;
  }
  if (std::isinf(m)) {
    r.seconds_out_of_view += dt_;
  } else if (std::isnan(r.min_in_view_margin_db) || m < r.min_in_view_margin_db) {
    r.min_in_view_margin_db = m;
    r.min_in_view_time = t;
  }
  if (m < links_->nominal_margin_db) {
    r.seconds_below_nominal += dt_;
    if (std::isnan(r.first_below_nominal)) r.first_below_nominal = t;
  }
  if (m < links_->worst_case_margin_db) {
    r.seconds_below_worst += dt_;
    if (std::isnan(r.first_below_worst)) r.first_below_worst = t;
  }
}

}  // namespace fp::link
