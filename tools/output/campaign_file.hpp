#pragma once
/// The HDF5 results file of a campaign, written from its journal in run order (README.md lists
/// every dataset with its units):
///   /            attributes software_version, campaign_name, seed, runs, shard, shard_count,
///                runs_done
///   /            also probability_model ("stratified": run weights P(s) / n_s of the campaign's
///                probability model; "sampling_share": every run 1 / runs, the modes' weights
///                read as probabilities), pf, pf_source
///   /spec        attributes campaign_yaml, mission_yaml (the base mission), mission_path; with
///                a link section, link_yaml and link_path (its link config), link_nominal_margin_db
///                and link_worst_case_margin_db (its thresholds), link_in_the_loop (1: the destruct
///                needed the command received) and link_closes_at_db (the margin receiving it)
///   /strata      (stratified only) label, mode, mode_name, phase, phase_name, start, end,
///                probability, hazard_rate, first_run, runs, weight; /strata/phases: name,
///                start, end, probability, cumulative, hazard_rate
///   /runs        run, mode, mode_name, failure_kind, failure_time, thrust_fraction,
///                hardover_azimuth, rate_impulse, status, end, reason, steps, rhs_evaluations,
///                wall_time, journal_check (CRC-32C of the journal record), stratum, weight; dispersed (runs x columns) and dispersed_columns if the campaign
///                disperses anything; with a link section the command link's link_min_margin,
///                link_min_margin_time, link_first_below_nominal, link_first_below_worst,
///                link_seconds_below_nominal, link_seconds_below_worst, link_margin_at_command,
///                fts_command, fts_command_time, link_min_margin_in_view,
///                link_min_margin_in_view_time, link_seconds_out_of_view
///   /impacts     run, body, body_id, body_name, time, latitude, longitude, position_g, speed,
///                flight_path_angle, mass, kinetic_energy, ballistic_coefficient, area
///   /sampling    (sequential sampling only) attributes alpha, budget, round_runs, stopped,
///                analysis_config; /sampling/blocks: round, stratum, first_run, runs;
///                /sampling/looks: look, runs, alpha, ec, ec_lower, ec_upper, ec_decision,
///                strata_open, strata_within, strata_exceeds; /sampling/tests: name, decision,
///                decided_at, lower, upper, limit
#include <functional>
#include <map>
#include <string>

#include "scenarios/insertion.hpp"
#include "scenarios/run_flight.hpp"

namespace fp::output {

/// One look of sequential sampling: after `runs` runs, at the two-sided level alpha.
struct LookRecord {
  int look = 0;
  std::uint64_t runs = 0;
  double alpha = 0;
  double ec = 0, ec_lower = 0, ec_upper = 0;  ///< the primary Ec and its interval at alpha
  std::string ec_decision;                    ///< open, within, exceeds
  std::size_t strata_open = 0, strata_within = 0, strata_exceeds = 0;  ///< conditional Ec tests
  double seconds = 0;  ///< the look's analysis time (not reproducible)
};
/// A test's outcome: decided at a look (0: still open) with the interval it was decided on.
struct TestRecord {
  std::string name;  ///< "collective" or a stratum label
  std::string decision;
  int decided_at = 0;
  double lower = 0, upper = 0, limit = 0;
};
/// Sequential sampling's record (empty looks: a campaign of one allocation).
struct SequentialRecord {
  double alpha = 0.05;
  std::uint64_t budget = 0, round_runs = 0;
  std::string analysis_config;  ///< its text
  std::string stopped;          ///< "decided", "budget"
  std::vector<LookRecord> looks;
  std::vector<TestRecord> tests;
};

struct CampaignHeader {
  std::string name, campaign_yaml, mission_yaml, mission_path;
  std::uint64_t seed = 0, runs = 0, shard = 0, shard_count = 1;
  std::vector<std::string> dispersed_columns;  ///< scenarios::DispersionSet::columns()
  scenarios::StrataPlan strata;                ///< empty: sampling-share weights
  std::vector<std::string> mode_names;         ///< of the failure model, for /strata
  SequentialRecord sequential;                 ///< written as /sampling when it has looks
  std::string link_yaml, link_path;  ///< the link section's config (empty: none)
  double nominal_margin_db = 12, worst_case_margin_db = 6;  ///< its thresholds
  bool in_the_loop = false;  ///< the destruct needed the command received ...
  double closes_at_db = 0;   ///< ... at this margin
};

/// Calls its argument with every record to write, in run order.
using RecordSource = std::function<void(const std::function<void(const scenarios::RunRecord&)>&)>;

/// Streams the records into the file (flat memory: a block of rows at a time).
void write_campaign(const std::string& path, const CampaignHeader& header, std::size_t run_count,
                    const RecordSource& records);
/// The same from records in memory.
void write_campaign(const std::string& path, const CampaignHeader& header,
                    const std::map<std::uint64_t, scenarios::RunRecord>& runs);

/// Adds /insertion to a results file: attributes nominal_runs, in_orbit, in_orbit_fraction, and
/// mean and sd (perigee km, apogee km, inclination deg) of the nominal runs that reached orbit.
void write_insertion(const std::string& path, const scenarios::InsertionStats& stats);

}  // namespace fp::output
