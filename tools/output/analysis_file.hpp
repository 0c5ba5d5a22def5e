#pragma once
/// \file
/// ANALYSIS.h5, written by `footprint analyze` (assessment::assess). THE LAYOUT CONTRACT: the
/// Python report and `footprint export` read exactly this.
///
/// Conventions. Every numeric dataset is float64 with attributes `units` and `description`;
/// string datasets are 1-D variable-length UTF-8 with `description`. Angles in deg (latitude
/// geodetic WGS84, longitude in [-180, 180]), lengths m, areas m^2, times s after liftoff,
/// probabilities and weights "1" (per flight). Indices are 0-based, stored as float64; -1 means
/// "all" (in /groups) or "none" as stated. Shapes below: N_c classes, N_m modes, N_w windows,
/// N_i impacts, N_g groups, N_s sigma levels, N_f fractions, V ellipse vertices, R rings,
/// rows x cols grid cells. Scalars are 0-D datasets. Polygons are open rings (first vertex not
/// repeated), vertex pairs [latitude, longitude]; outer rings counter-clockwise, holes clockwise.
///
///   /                attributes format = "footprint-analysis", format_version = 1,
///                    software_version, source_file (RESULTS.h5 as given), campaign_name, seed,
///                    runs (planned), runs_in_file (N), impacts (N_i), probability_scale,
///                    run_weight (= probability_scale / N), weight_note (says so),
///                    population ("none" | "synthetic" | "real"), population_file
///   /spec            attributes campaign_yaml, mission_yaml (from RESULTS.h5), analysis_yaml
///                    (the analysis config text, "" when run on defaults), analysis_file
///   /classes         name (N_c str), body (N_c str: vehicle | element | fragment), impacts,
///                    runs (N_c), casualty_area_override (N_c, m^2; NaN: A_c from each impact's
///                    area, (sqrt(A) + sqrt(person_area))^2)
///   /modes           index (N_m, the mode's index in the campaign spec), name, kind (N_m str),
///                    runs, impacts (N_m); the modes present in /runs, by index
///   /windows         start, end (N_w, s; both inf for the last row, "untimed": runs with no
///                    failure time), label (N_w str: "[0, 64) s", ..., "[263, 700] s", "untimed")
///   /impacts         one row per impact, in RESULTS.h5 order: run, class (index into /classes),
///                    class_name (str), mode (index into /modes), mode_name (str), window (index
///                    into /windows; -1: a failure time outside the bins), failure_time (s, inf:
///                    none), time (s, impact), latitude, longitude (deg), weight (1, per flight),
///                    kinetic_energy (J), mass (kg), casualty_area (m^2), counted (1 if
///                    kinetic_energy >= the energy cut, else 0), downrange, crossrange (m, vs
///                    the nominal ground track, crossrange positive to the right; NaN without
///                    a track)
///   /groups          one row per footprint group, attribute adequacy_confidence (C):
///                    grouping (N_g str: "class", "class+mode", "class+window", "mode", ...,
///                    "all"), label (N_g str), class, mode, window (N_g indices, -1: all),
///                    count (impacts), runs (distinct runs), total_weight (1), effective_count
///                    (Kish), mean_latitude, mean_longitude (deg: the mean impact point),
///                    covariance (N_g x 4, m^2: [ee, en, ne, nn] in the tangent plane about
///                    the mean, east/north), min_downrange, max_downrange, min_crossrange,
///                    max_crossrange (m), max_abs_crossrange (m);
///                    sigma_levels (N_s, 1), sigma_containment (N_s, 1: 1 - exp(-k^2/2)),
///                    ellipse_semi_major, ellipse_semi_minor (N_g x N_s, m), ellipse_azimuth
///                    (N_g x N_s, deg, major axis clockwise from north, [0, 180)),
///                    ellipse_observed (N_g x N_s, 1: weighted fraction of the group inside),
///                    ellipse_confidence (N_g x N_s, 1: 1 - containment^runs),
///                    ellipse_polygon (N_g x N_s x V x 2, deg);
///                    fractions (N_f, 1), runs_needed (N_f: runs with none outside that show
///                    each fraction at confidence C, ceil(ln(1 - C) / ln p)),
///                    contour_threshold (N_g x N_f, 1/m^2: KDE density level), contour_area
///                    (N_g x N_f, m^2), contour_confidence (N_g x N_f, 1: 1 - p^runs),
///                    contour_adequate (N_g x N_f, 1 if runs >= runs_needed);
///                    contour_ring_group (R), contour_ring_fraction (R, index into fractions),
///                    contour_ring_parent (R: -1 an outer ring, else the row of the ring it is a
///                    hole of), contour_ring_offset (R + 1: ring r is rows [offset[r],
///                    offset[r + 1]) of contour_vertices), contour_vertices (sum x 2, deg).
///                    Covariance, ellipse and contour values are NaN (and a group has no rings)
///                    below min_impacts_ellipse / min_impacts_contour impacts (attributes).
///   /ship_hazard     the same datasets as /groups, one group per class of normal-flight
///                    debris (runs whose mode kind is none, /modes/kind "nominal"), grouping
///                    "ship_hazard", label "CLASS | normal flight", fractions = [0.97];
///                    attributes fraction, regulation ("14 CFR 450.133"), modes (their names)
///   /grids           impact probability per class on one lat/lon grid; attributes south, west,
///                    north, east, cell_size (deg), rows, cols. latitude_edges (rows + 1),
///                    longitude_edges (cols + 1, deg); class (N_c str, as /classes);
///                    probability (N_c x rows x cols, 1: sum of the weights of the impacts in
///                    the cell = expected impacts per flight; row 0 southernmost), count
///                    (N_c x rows x cols, raw impacts), standard_error (N_c x rows x cols, 1),
///                    smoothed (N_c x rows x cols, 1: kernel density integrated per cell, sum
///                    over the class's (mode, window) partitions), outside_weight (N_c, 1)
///   /casualty        only with a population grid; attributes population_file, population
///                    ("synthetic" | "real"), synthetic (1/0), person_area (m^2),
///                    min_kinetic_energy (J), collective_limit (1e-4), regulation, method.
///                    total, total_smoothed (0-D, casualties per flight), within_limit (0-D,
///                    1/0, raw total), counted_impacts, skipped_impacts (0-D);
///                    by_mode (N_m), by_window (N_w), by_class (N_c) and *_smoothed;
///                    top_latitude, top_longitude (K, deg: cell centres), top_probability (K, 1),
///                    top_density (K, people/km^2), top_casualties (K), top_share (K, 1:
///                    of total); the same as top_smoothed_* (probability there: sum w A_c, m^2);
///                    population_density (rows_p x cols_p, people/km^2, row 0 southernmost,
///                    no-data cells 0; attributes south, west, cell_size deg; omitted above
///                    4e6 cells)
///   /individual_risk only with risk points; attributes limit (1e-6), regulation, population:
///                    name (N_p str), latitude, longitude (N_p, deg), risk (N_p, casualties per
///                    flight for a person there), within_limit (N_p, 1/0)
///   /iip             the nominal IIP trace: time (s), latitude, longitude (deg, NaN: in
///                    orbit), impact_time (s)
///   /destruct_lines  only with destruct lines: name, label (N_l str), vertex_offset (N_l + 1),
///                    vertices (sum x 2, deg: line l is rows [offset[l], offset[l + 1])),
///                    crossed (N_l, 1/0), crossing_time (N_l, s; NaN: not crossed),
///                    crossing_latitude, crossing_longitude (N_l, deg)
///   /nominal         the nominal vehicle ground track: time (s), latitude, longitude (deg),
///                    altitude (m); attributes site_latitude, site_longitude (deg),
///                    site_altitude (m): its first sample, the launch site
///
/// Every top-level group carries the attribute campaign_name.
#include <map>
#include <string>

#include "assessment/assessment.hpp"

namespace fp::output {

/// Writes the layout above; throws std::runtime_error naming `path` on an HDF5 error.
void write_analysis(const std::string& path, const assessment::Assessment& a);

/// Reads back what the exports use: the header and settings' labels, classes, modes, windows,
/// impacts (run, class, mode, window, failure time, time, point, weight, kinetic energy,
/// counted), groups and ship hazard groups (labels, indices, counts, mean, ellipse polygons and
/// sigma levels, contour rings with fractions and parents), risk points, IIP, nominal track,
/// destruct lines (into settings.destruct_lines) and crossings. Grids and casualty tables are
/// not read. Throws std::runtime_error naming `path` if it is not an analysis file.
assessment::Assessment read_analysis(const std::string& path);

/// A stratum of a pilot analysis: its P(s), usable runs and the standard deviation of the
/// casualties per run in it (sqrt(n_s) times the stratum mean's standard error).
struct PilotStratum {
  double probability = 0;
  std::size_t runs = 0;
  double spread = 0;
};
/// The strata of ANALYSIS.h5 by label, for Neyman allocation. Throws std::runtime_error naming
/// `path` if it is no analysis file, has no strata (a campaign without a probability model) or
/// no casualty estimate (an analysis without population).
std::map<std::string, PilotStratum> read_pilot_strata(const std::string& path);

}  // namespace fp::output
