#pragma once
/// \file
/// A range-safety assessment of a campaign (DESIGN.md sect. 5): the impacts classified by body
/// class, failure mode and failure-time window and weighted per flight; a footprint per group;
/// impact probability grids per class; casualty expectation; individual risk; the 97 % ship
/// hazard contours of normal-flight debris; the IIP trace against destruct lines. Plain values
/// in SI and radians; tools/output/analysis_file.hpp writes them (in degrees) and reads back
/// what the exports need. The statistics are fp_analysis's; this layer only groups and labels.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/casualty.hpp"
#include "analysis/ellipse.hpp"
#include "analysis/geo.hpp"
#include "analysis/lat_lon_grid.hpp"
#include "analysis/population.hpp"
#include "analysis/population_layers.hpp"
#include "analysis/probability_grid.hpp"
#include "analysis/stratified.hpp"
#include "assessment/campaign_results.hpp"
#include "assessment/settings.hpp"

namespace fp::assessment {

struct ClassInfo {
  std::string name;   ///< body_name, numbered copies merged (strap_on_1.. -> strap_on)
  std::string body;   ///< vehicle, element or fragment
  std::size_t impacts = 0, runs = 0;
  double casualty_area_override = 0;  ///< m^2; NaN: from each impact's area
};

struct ModeInfo {
  int index = 0;  ///< in the campaign spec
  std::string name, kind;
  std::size_t runs = 0, impacts = 0;
  /// A mode of kind none (the results file writes it "nominal"): its runs are normal flights.
  bool normal_flight() const { return kind == "none" || kind == "nominal"; }
};

struct WindowInfo {
  double start = 0, end = 0;  ///< s; both +inf for the untimed window
  std::string label;          ///< "[0, 64) s", ..., "untimed"
};

/// One impact, classified and weighted.
struct ImpactRecord {
  std::uint64_t run = 0;
  int cls = 0, mode = 0;  ///< indices into Assessment::classes / modes
  int window = -1;        ///< index into Assessment::windows; -1: a failure time outside the bins
  double failure_time = 0;  ///< s; +inf: none
  double time = 0;          ///< s, impact
  analysis::GeoPoint point;
  std::size_t run_index = 0;   ///< row in Assessment::run_info
  double weight = 0;           ///< per flight: the run's weight
  double kinetic_energy = 0;   ///< J
  double mass = 0;             ///< kg
  double casualty_area = 0;    ///< m^2
  double area = 0;             ///< m^2: the piece's own (reference) area
  bool counted = false;        ///< kinetic_energy >= the energy cut
  double downrange = 0, crossrange = 0;  ///< m vs the nominal ground track; NaN without one
};

/// One run as the estimators see it.
struct RunInfo {
  std::uint64_t run = 0;
  int stratum = -1;     ///< into Assessment::strata; -1: not used (an error run)
  int mode = 0;         ///< into Assessment::modes
  int window = -1;      ///< into Assessment::windows
  double weight = 0;    ///< P(s) / n_s; 0 when not used
  std::string fts_rule;  ///< the FTS rule the run violated ("" none)
  double fts_time = 0;   ///< s after liftoff; NaN none
  double failure_time = 0;  ///< s; +inf none
  double casualties = 0, casualties_smoothed = 0;  ///< the run's own (all in the open), with a population
  double link_min_margin = NAN, link_margin_at_command = NAN;  ///< dB (RunRow)
  double link_min_margin_in_view = NAN, link_seconds_out_of_view = 0;  ///< dB, s (RunRow)
  std::string fts_command;  ///< none, received, lost; "" without a link section
};

/// Which flight termination rule ended the runs of a failure mode: runs, probability per flight,
/// the mode's share, the time from the failure to the rule, and the Ec of those runs.
struct FtsUse {
  std::string mode, rule;  ///< rule: "rate", "destruct_line NAME", "gate NAME", or "none"
  std::size_t runs = 0;
  double probability = 0;  ///< per flight (the runs' weights)
  double share = 0;        ///< of the mode's probability
  double mean_delay = 0;   ///< s from the failure's onset to the rule's violation (NaN: none)
  double ec = 0, ec_smoothed = 0;  ///< those runs' share of Ec per flight (with a population)
};

/// The FTS command link over the runs of one stratum (or one failure mode over all its phases):
/// the weighted shares of runs whose best command link stayed at or above the margin that
/// closes it, the worst-case and the nominal threshold from liftoff until the destruct or the
/// end of the vehicle's flight; of the runs whose destruct command fell due, the share that
/// received it when due; the runs whose command was lost (the link in the loop: the vehicle
/// flew on unterminated) with their probability and Ec; and the run with the least margin.
struct CommandLinkUse {
  std::string label, mode_name, phase_name;  ///< phase_name "all" for a mode's row
  std::size_t runs = 0;
  double probability = 0;  ///< per flight
  double closed_share = 0, worst_case_share = 0, nominal_share = 0;
  std::size_t commanded = 0;   ///< runs whose destruct command fell due
  double received_share = NAN;  ///< of those (weighted), the margin at the command >= closes_at
  std::size_t lost = 0;
  double lost_probability = 0, lost_ec = 0, lost_ec_smoothed = 0;
  double out_of_view_share = 0;  ///< weighted share of runs out of every command transmitter's view at some sample
  /// The run with the least margin while a command transmitter saw it (the deepest dropout of
  /// the antennas, the attitude and the plume), and that margin (dB; NaN: no run in view)
  std::uint64_t worst_run = 0;
  double worst_margin = NAN;
};

struct CommandLinkResult {
  bool in_the_loop = false;
  double nominal_margin_db = 12, worst_case_margin_db = 6, closes_at_db = 0;
  std::vector<CommandLinkUse> strata;  ///< every stratum with runs, in the strata's order
  std::vector<CommandLinkUse> modes;   ///< every failure mode, its phases together
  /// The runs whose destruct command was lost: their number, probability and Ec per flight
  /// (raw and smoothed; 0 without a population) and their share of the total raw Ec.
  std::size_t lost = 0;
  double lost_probability = 0, lost_ec = 0, lost_ec_smoothed = 0, lost_ec_share = NAN;
};

/// A stratum of the estimator: (failure mode, flight phase) of the campaign's probability model,
/// or one stratum of all runs under sampling-share weights.
struct StratumInfo {
  std::string label, mode_name, phase_name;
  bool nominal = false;
  double start = 0, end = 0;   ///< s
  double probability = 0;      ///< P(s) per flight
  std::size_t runs = 0;        ///< n_s: usable runs in the file
  std::size_t errors = 0;      ///< runs that ended in an error (left out, their weight to the others)
  std::size_t planned = 0;     ///< runs the campaign allocated
  double weight = 0;           ///< P(s) / n_s
  /// The most casualties one run of s could cause (counted fragments' casualty areas times the
  /// highest density within reach of the stratum's impacts): what bounds a stratum whose runs
  /// all gave 0.
  double run_bound = 0;
  /// E[C | s], casualties given this failure, on the primary (density-based) estimator: the
  /// stratum mean of the runs' smoothed casualties, its interval widened to cover the same mean
  /// at the halved and doubled bandwidths; standard_error is the nominal bandwidth's.
  analysis::Estimate conditional_ec;
  /// The same mean at each bandwidth scale: the nominal, then CasualtyResult::bandwidth_sensitivity's
  /// (what a decision at another confidence level re-widens).
  std::vector<analysis::Estimate> conditional_by_bandwidth;
  analysis::Estimate ec;              ///< P(s) E[C | s], its share of the per-flight (primary) Ec
  std::string verdict;                ///< conditional_ec vs the 450.101(c)(2) limit ("" for the nominal)
  /// The cross-check: the raw Monte Carlo mean of the runs' casualties (all in the open), the
  /// zero-count bound when every run gave 0, and its verdict.
  analysis::Estimate raw_conditional_ec, raw_ec;
  std::string raw_verdict;
};

/// A contributor to Ec: a flight phase, body class or failure mode.
struct RiskSource {
  std::string kind, name;  ///< kind: phase, class, mode
  analysis::Estimate ec;
  double share = 0;        ///< of the total Ec
};

/// A containment figure: an empirical contour or a k-sigma ellipse, with its adequacy.
struct ContourResult {
  double fraction = 0;           ///< stated containment p
  double density_threshold = 0;  ///< weight per m^2
  double area = 0;               ///< m^2
  double confidence = 0;         ///< 1 - p^runs
  std::vector<std::vector<analysis::GeoPoint>> rings;  ///< open rings (first vertex not repeated)
  std::vector<int> parent;  ///< per ring: -1 an outer ring, else the ring it is a hole of
};

struct EllipseResult {
  analysis::SigmaEllipse ellipse;       ///< semi-axes m, azimuth rad, containment
  std::vector<analysis::GeoPoint> polygon;  ///< counter-clockwise, open
  double observed = 0;    ///< weighted fraction of the group's impacts inside
  double confidence = 0;  ///< 1 - containment^runs
};

struct GroupResult {
  std::string grouping;  ///< Grouping::name()
  std::string label;
  int cls = -1, mode = -1, window = -1;  ///< -1: all
  std::size_t count = 0, runs = 0;
  double total_weight = 0, effective_count = 0;
  analysis::GeoPoint mean;                    ///< mean impact point
  bool has_covariance = false;                ///< count >= min_impacts_ellipse
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  ///< m^2 (east, north) about the mean
  std::vector<EllipseResult> ellipses;        ///< per sigma level (empty without covariance)
  std::vector<ContourResult> contours;        ///< per fraction (empty below min_impacts_contour)
  double min_downrange = 0, max_downrange = 0, min_crossrange = 0, max_crossrange = 0;  ///< m
  std::vector<std::size_t> members;  ///< indices into Assessment::impacts (not written)
};

/// One population cell's share of Ec.
struct CellShare {
  analysis::GeoPoint centre;
  double probability = 0;  ///< counted impact weight in the cell (smoothed: w A_c, m^2)
  double density = 0;      ///< people per m^2
  double casualties = 0;
};

/// A population layer as the assessment used it, and the impacts it covered.
struct LayerUse {
  std::string name, file, label;
  bool synthetic = false;
  double cell_size = 0;                          ///< rad
  double south = 0, north = 0, west = 0, east = 0;  ///< rad: the part read
  double share = 0;          ///< of the counted impacts' probability: where this layer is the finest covering
  std::size_t impacts = 0;   ///< counted impacts it covers
};

/// Where the counted (casualty-capable) impacts fell against the population layers: shares of
/// their probability (weights), summing with the layers' shares to 1.
struct Coverage {
  double counted_probability = 0;  ///< the counted impacts' total weight per flight
  double uncovered_land = 0;       ///< on land (the land mask) that no layer covers
  double uncovered_water = 0;      ///< on water no layer covers: nobody
  double uncovered_unknown = 0;    ///< outside every layer, without a land mask to tell
  std::size_t uncovered_impacts = 0;
  std::string land_mask;           ///< its file, "" without one
  /// Whether a part of the probability may fall on people not in any layer.
  bool incomplete() const { return uncovered_land > 0 || uncovered_unknown > 0; }
};

/// A country's share of where debris lands and of Ec (a layer's country codes).
struct CountryShare {
  int code = 0;               ///< ISO 3166-1 numeric; 0: no country (sea)
  std::string alpha3, name;
  double population = 0;      ///< its table's total
  double impact_probability = 0;  ///< counted impacts' weight per flight landing in it
  std::size_t impacts = 0;
  double ec = 0, ec_smoothed = 0;  ///< per flight
};

struct CasualtyResult {
  std::string population_file;
  bool synthetic = false;
  std::string population_label;          ///< e.g. "approximate: GeoNames places"
  double total = 0, total_smoothed = 0;  ///< Ec per flight
  /// total with its stratified standard error and 95 % interval, the strata whose runs all
  /// gave 0 bounded by the zero-count rule (Estimate::zero_bound)
  analysis::Estimate estimate;
  std::string raw_verdict;               ///< estimate's vs the collective limit: within, exceeds, undecided at 95 %
  /// The primary estimate (14 CFR 450.121(c): impact probability distributions integrated over
  /// the population): the smoothed Ec, its 95 % interval the union of the intervals at the
  /// bandwidths as fitted, halved and doubled (bandwidth_sensitivity).
  analysis::Estimate primary;
  std::string verdict;                   ///< primary's vs the collective limit: within, exceeds, undecided at 95 %
  struct Bandwidth {
    double scale = 1;            ///< of the fitted bandwidths
    analysis::Estimate estimate;  ///< the smoothed Ec at that scale with its own interval
  };
  std::vector<Bandwidth> bandwidth_sensitivity;
  /// total_smoothed with the same estimator over each run's smoothed casualties (the kernel
  /// held fixed): the kernel model's Ec, not bounded, as every run has a smoothed share
  analysis::Estimate smoothed_estimate;
  bool sheltered = false;                ///< a sheltered estimate was computed
  analysis::Estimate sheltered_estimate;  ///< Ec with the sheltering model
  std::string sheltered_verdict;
  std::vector<RiskSource> sources;       ///< by phase, class and mode, largest first within each kind
  std::string assumptions;               ///< the casualty model as applied, for the outputs
  std::vector<double> by_mode, by_mode_smoothed;      ///< per ModeInfo
  std::vector<double> by_window, by_window_smoothed;  ///< per WindowInfo
  std::vector<double> by_class, by_class_smoothed;    ///< per ClassInfo
  std::vector<CellShare> top, top_smoothed;           ///< largest first
  std::size_t counted = 0, skipped = 0;               ///< impacts at/above and below the energy cut
  std::vector<LayerUse> layers;                       ///< finest first
  Coverage coverage;
  std::vector<CountryShare> countries;                ///< with country codes: by Ec, then probability
};

struct RiskResult {
  std::string name;
  analysis::GeoPoint point;
  double risk = 0;  ///< individual probability of casualty per flight
  analysis::Estimate estimate;  ///< risk with its stratified standard error and 95 % interval
  std::string verdict;
};

struct CrossingResult {
  bool crossed = false;
  double time = 0;  ///< s of the nominal state whose IIP meets the line
  analysis::GeoPoint point;
};

/// A vessel or aircraft hazard area: the cells of a fine grid (0.005 deg about the footprints
/// that can reach the threshold) where the probability per flight that casualty-capable debris
/// hits a vessel (aircraft) of the given size exceeds the threshold, as rectangles (runs of such
/// cells along a row), with the impact times of the debris falling in them (the time the area
/// must be active).
struct HazardArea {
  std::string name;
  double size = 0, threshold = 0;  ///< m^2; per flight
  struct Cell {
    double south = 0, north = 0, west = 0, east = 0;  ///< rad
  };
  std::vector<Cell> rectangles;    ///< runs of cells above the threshold, row by row
  double area = 0;                 ///< m^2 on the WGS84 ellipsoid
  double peak = 0;                 ///< the largest probability of a hit in a cell
  double time_start = 0, time_end = 0;  ///< s after liftoff: the impacts inside (NaN: none)
  std::size_t impacts = 0;         ///< counted impacts inside
};

struct Assessment {
  std::string source_file, campaign_name, software_version, campaign_yaml, mission_yaml;
  std::uint64_t seed = 0, runs_planned = 0, runs = 0;  ///< runs: N of the weights
  double run_weight = 0;  ///< probability_scale / N (sampling-share weights); 0 when stratified
  Settings settings;
  /// "stratified" (the campaign's probability model) or "sampling_share".
  std::string weighting;
  std::vector<std::string> notes;  ///< what the analyst must know about the weights
  double pf = 0;                   ///< per flight (stratified)
  std::string pf_source;
  double missing_probability = 0;  ///< P of strata with no usable run (not represented)
  std::vector<RunInfo> run_info;   ///< per /runs row
  std::vector<StratumInfo> strata;

  std::vector<ClassInfo> classes;
  std::vector<ModeInfo> modes;
  std::vector<WindowInfo> windows;
  std::vector<ImpactRecord> impacts;
  std::vector<GroupResult> groups;
  std::vector<GroupResult> ship_hazard;  ///< one per class of normal-flight debris

  analysis::LatLonGrid grid;
  std::vector<analysis::ProbabilityGrid> raw;  ///< per class
  std::vector<std::vector<double>> smoothed;   ///< per class, per cell

  std::optional<CasualtyResult> casualty;                ///< with a population grid
  std::optional<analysis::PopulationLayers> population;  ///< the layers used
  std::vector<RiskResult> risk;

  std::vector<TrackSample> iip, nominal;
  std::vector<CrossingResult> crossings;  ///< per settings.destruct_lines
  std::vector<FtsUse> fts;                ///< per (mode, rule), modes in order, rules by probability
  std::optional<CommandLinkResult> command_link;  ///< campaigns with a link section
  std::vector<HazardArea> hazard_areas;   ///< per settings.hazard_areas
};

/// The whole assessment. Throws std::invalid_argument for results it cannot assess (no runs,
/// a probability grid above settings.max_grid_cells).
Assessment assess(const CampaignResults& results, const Settings& settings,
                  const std::optional<analysis::PopulationLayers>& population = std::nullopt,
                  const std::optional<analysis::PopulationGrid>& land_mask = std::nullopt);

/// The casualty part alone (for the looks of sequential sampling): the impacts classified and
/// weighted, the grid's extent and the casualty expectation with its strata, as assess() finds
/// them (the same numbers), without the footprints, probability grids, hazard areas and risk.
Assessment assess_casualty(const CampaignResults& results, const Settings& settings,
                           const analysis::PopulationLayers& population,
                           const std::optional<analysis::PopulationGrid>& land_mask = std::nullopt);

}  // namespace fp::assessment
