#pragma once
/// \file
/// The steps of assess(), one concept per source file; internal to fp_assessment.
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "assessment/assessment.hpp"

namespace fp::assessment::detail {

/// The run weights and the estimator's strata (weights.cpp); before classify fills the modes.
void weigh_runs(const CampaignResults& results, Assessment& a);
/// classes, modes, windows and the weighted impacts (classify.cpp).
void classify(const CampaignResults& results, Assessment& a);
/// Downrange and crossrange of every impact vs the nominal ground track (classify.cpp).
void locate_on_track(Assessment& a);

/// Label of a window: "[t0, t1) s", the last bin closed, or "untimed" (classify.cpp).
std::string window_label(double start, double end, bool last);

/// The footprint of the impacts `members` of a (filled-in) group (footprints.cpp).
void analyse_group(const Assessment& a, GroupResult& g, const std::vector<double>& fractions);
/// The groups of every grouping of the settings (footprints.cpp).
void build_groups(Assessment& a);
/// The ship hazard groups: one per class of normal-flight impacts (footprints.cpp).
void build_ship_hazard(Assessment& a);

/// (class, mode, window) -> impact indices: the partition the smoothed grids, the smoothed Ec
/// and the individual risk are summed over, so that each kernel density sees one class in one
/// failure mode and window (grids.cpp).
using PartitionKey = std::tuple<int, int, int>;
std::map<PartitionKey, std::vector<std::size_t>> partitions(const Assessment& a);
/// The impacts' bounding box plus the margin, or the configured bounds (grids.cpp).
GridBounds grid_bounds(const Assessment& a);
/// The probability grid's cells: grid_bounds() in the settings' cell size (grids.cpp); refused
/// above settings.max_grid_cells.
void set_grid(Assessment& a);
/// Raw and smoothed probability grids per class on the grid set_grid() chose (grids.cpp).
void build_grids(Assessment& a);

/// Ec raw and smoothed, per mode, window and class, top cells (risk.cpp).
/// Also the layers' coverage of the counted impacts (split by the land mask where none covers)
/// and the countries' shares.
void build_casualty(Assessment& a, const analysis::PopulationLayers& population,
                    const std::optional<analysis::PopulationGrid>& land_mask);
/// The stratified estimator's samples (P(s), n_s) of the assessment's strata (estimates.cpp).
std::vector<analysis::StratumSample> stratum_samples(const Assessment& a);
/// True when every stratum with probability has usable runs (estimates.cpp).
bool complete(const Assessment& a);
/// Each run's casualties, the per-run values of the stratified estimators (index: /runs row).
struct RunCasualties {
  std::vector<double> open, sheltered, smoothed;  ///< sheltered empty without a sheltering model
  std::map<std::pair<int, std::size_t>, double> per_class;  ///< (class, run row) -> open
  std::map<std::pair<int, std::size_t>, double> per_country;  ///< (ISO code, run row) -> open
  /// The smoothed casualties per run at other bandwidth scales (the smoothing's sensitivity).
  struct Variant {
    double scale = 1;
    std::vector<double> smoothed;
  };
  std::vector<Variant> bandwidth_variants;
};
/// Ec with its interval and verdicts, per stratum (conditional), by phase, class and mode, and
/// the smoothed Ec's interval (estimates.cpp); the strata's run_bound set beforehand.
void estimate_casualties(Assessment& a, CasualtyResult& r, const RunCasualties& runs);
/// Individual risk at the settings' points (risk.cpp).
void build_individual_risk(Assessment& a);
/// First crossing of the IIP trace with each destruct line (risk.cpp).
void build_crossings(Assessment& a);
/// Which FTS rule ended the runs of each mode, and their Ec (fts.cpp; after build_casualty).
void build_fts(Assessment& a);
/// The FTS command link per stratum and mode, and the Ec of the runs whose command was lost
/// (command_link.cpp).
void build_command_link(const CampaignResults& results, Assessment& a);
/// The vessel and aircraft hazard areas of the settings (hazard_areas.cpp; after build_grids).
void build_hazard_areas(Assessment& a);

}  // namespace fp::assessment::detail
