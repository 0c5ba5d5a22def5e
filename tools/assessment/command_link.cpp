#include <cmath>
#include <map>

#include "assessment/steps.hpp"

namespace fp::assessment::detail {
namespace {

/// Sums of one row: weights of the runs meeting each threshold, of the commanded runs and of
/// those that received the command.
struct Sum {
  CommandLinkUse use;
  double weight = 0, closed = 0, worst_case = 0, nominal = 0, commanded = 0, received = 0;
  double out_of_view = 0;
  void add(const RunInfo& run, const CommandLinkResult& r) {
    const double w = run.weight, m = run.link_min_margin;
    ++use.runs;
    use.probability += w;
    weight += w;
    if (m >= r.closes_at_db) closed += w;
    if (m >= r.worst_case_margin_db) worst_case += w;
    if (m >= r.nominal_margin_db) nominal += w;
    if (!std::isnan(run.link_margin_at_command)) {
      ++use.commanded;
      commanded += w;
      if (run.link_margin_at_command >= r.closes_at_db) received += w;
    }
    if (run.fts_command == "lost") {
      ++use.lost;
      use.lost_probability += w;
      use.lost_ec += w * run.casualties;
      use.lost_ec_smoothed += w * run.casualties_smoothed;
    }
    if (run.link_seconds_out_of_view > 0) out_of_view += w;
    const double v = run.link_min_margin_in_view;
    if (!std::isnan(v) && (std::isnan(use.worst_margin) || v < use.worst_margin)) {
      use.worst_margin = v;
      use.worst_run = run.run;
    }
  }
  CommandLinkUse finish() {
    if (weight > 0) {
      use.closed_share = closed / weight;
      use.worst_case_share = worst_case / weight;
      use.nominal_share = nominal / weight;
      use.out_of_view_share = out_of_view / weight;
    }
    use.received_share = commanded > 0 ? received / commanded : NAN;
    return use;
  }
};

}  // namespace

void build_command_link(const CampaignResults& results, Assessment& a) {
  if (!results.link) return;
  CommandLinkResult r;
  r.in_the_loop = results.link_in_the_loop;
  r.nominal_margin_db = results.link_nominal_margin_db;
  r.worst_case_margin_db = results.link_worst_case_margin_db;
  r.closes_at_db = results.link_closes_at_db;
  std::map<int, Sum> by_stratum, by_mode;
  for (const RunInfo& run : a.run_info) {
    if (run.weight <= 0 || run.stratum < 0) continue;  // an error run, left out of every estimate
    by_stratum[run.stratum].add(run, r);
    by_mode[run.mode].add(run, r);
    if (run.fts_command == "lost") {
      ++r.lost;
      r.lost_probability += run.weight;
      r.lost_ec += run.weight * run.casualties;
      r.lost_ec_smoothed += run.weight * run.casualties_smoothed;
    }
  }
  for (auto& [k, s] : by_stratum) {
    const StratumInfo& st = a.strata[static_cast<std::size_t>(k)];
    s.use.label = st.label;
    s.use.mode_name = st.mode_name;
    s.use.phase_name = st.phase_name;
    r.strata.push_back(s.finish());
  }
  for (auto& [k, s] : by_mode) {
    s.use.label = s.use.mode_name = a.modes[static_cast<std::size_t>(k)].name;
    s.use.phase_name = "all";
    r.modes.push_back(s.finish());
  }
  if (a.casualty && a.casualty->total > 0) r.lost_ec_share = r.lost_ec / a.casualty->total;
  a.command_link = std::move(r);
}

}  // namespace fp::assessment::detail
