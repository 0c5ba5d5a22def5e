#pragma once
/// \file
/// The parts of a campaign results file (tools/output/campaign_file.hpp) an assessment reads,
/// as plain values: SI and radians (output::read_campaign_results converts the file's degrees).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace fp::assessment {

/// One row of /runs.
struct RunRow {
  std::uint64_t run = 0;
  int mode = 0;              ///< index of the failure mode in the campaign spec
  std::string mode_name;
  std::string failure_kind;  ///< none, thrust_termination, ..., breakup
  double failure_time = 0;   ///< s after liftoff; +inf when the run has none
  std::string end;           ///< impact, orbit, breakup, end, or an error
  int stratum = -1;          ///< row of CampaignResults::strata; -1: none recorded
  double weight = 0;         ///< recorded P(s) / n_s; NaN in files older than the weights
  std::string fts_rule;      ///< the FTS rule violated: rate, destruct_line NAME, gate NAME; "" none
  double fts_time = 0;       ///< s; NaN when none
  /// The FTS command link (campaigns with a link section; NaN / "" otherwise): the least margin
  /// of the best command link over the flight and the margin when the destruct command was due
  /// (dB), and what became of that command: none, received, lost.
  double link_min_margin = NAN, link_margin_at_command = NAN;
  double link_min_margin_in_view = NAN;  ///< dB: the least with a command transmitter in view
  double link_seconds_out_of_view = 0;   ///< s with none in view
  std::string fts_command;
};

/// One row of /strata: a (failure mode, flight phase) stratum of the probability model.
struct StratumRow {
  std::string label;       ///< "nominal" or "MODE@PHASE"
  std::string mode_name, phase_name;
  bool nominal = false;    ///< the nominal-flight stratum
  double start = 0, end = 0;   ///< s, the phase
  double probability = 0;      ///< P(s) per flight
  std::uint64_t runs = 0;      ///< runs allocated to it by the campaign
};

/// One row of /impacts.
struct ImpactRow {
  std::uint64_t run = 0;
  std::string body;          ///< vehicle, element or fragment
  int body_id = 0;
  std::string body_name;     ///< vehicle name, element name or fragment class name
  double time = 0;           ///< s after liftoff
  double latitude = 0;       ///< rad, geodetic
  double longitude = 0;      ///< rad
  double mass = 0;           ///< kg
  double kinetic_energy = 0; ///< J, Earth-relative
  double area = 0;           ///< m^2, reference area of the body
};

/// A time-tagged ground point of the nominal flight.
struct TrackSample {
  double time = 0;       ///< s
  double latitude = 0;   ///< rad (NaN for an IIP in orbit)
  double longitude = 0;  ///< rad
  double altitude = 0;   ///< m above the ellipsoid (the vehicle track); IIP: 0
  double impact_time = 0;  ///< s, IIP only: when a vacuum fall from that state would land
};

struct CampaignResults {
  std::string source_file;     ///< path as given
  std::string campaign_name;
  std::string software_version;
  std::string campaign_yaml, mission_yaml;
  std::uint64_t seed = 0;
  std::uint64_t runs_planned = 0;  ///< the campaign's run count (root attribute runs)
  /// "stratified", "sampling_share", or "" (a file older than the probability model).
  std::string probability_model;
  double pf = 0;                   ///< per flight (stratified)
  std::string pf_source;
  std::vector<StratumRow> strata;  ///< empty unless stratified
  std::vector<RunRow> runs;        ///< N = runs.size() is the run count of the weights
  std::vector<ImpactRow> impacts;
  std::vector<TrackSample> nominal;  ///< /nominal/vehicle; empty if not recorded
  std::vector<TrackSample> iip;      ///< /nominal/iip; empty if not recorded
  /// The campaign's link section: its thresholds (dB above the receiver's), whether the destruct
  /// needed the command received (and at what margin).
  bool link = false, link_in_the_loop = false;
  double link_nominal_margin_db = 12, link_worst_case_margin_db = 6, link_closes_at_db = 0;
};

}  // namespace fp::assessment
