#include "output/analysis_tables.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "output/analysis_columns.hpp"
#include "output/h5_arrays.hpp"
#include "output/h5_helpers.hpp"

namespace fp::output {
namespace {

using columns::kDeg;
using columns::deg_lon;
using columns::col;
using columns::scol;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
using assessment::Assessment;

void vec(H5::Group& g, const std::string& name, const std::vector<double>& v, const std::string& units,
         const std::string& description) {
  write_array(g, name, v, {v.size()}, units, description);
}

H5::Group group(H5::H5File& f, const std::string& name, const Assessment& a) {
  H5::Group g = f.createGroup(name);
  write_attribute(g, "campaign_name", a.campaign_name);
  return g;
}

void write_impacts(H5::H5File& f, const Assessment& a) {
  using R = assessment::ImpactRecord;
  const auto& im = a.impacts;
  H5::Group g = group(f, "/impacts", a);
  vec(g, "run", col(im, [](const R& r) { return double(r.run); }), "1", "run id");
  vec(g, "class", col(im, [](const R& r) { return double(r.cls); }), "1", "index into /classes");
  write_strings(g, "class_name", scol(im, [&](const R& r) { return a.classes[r.cls].name; }), "body class");
  vec(g, "mode", col(im, [](const R& r) { return double(r.mode); }), "1", "index into /modes");
  write_strings(g, "mode_name", scol(im, [&](const R& r) { return a.modes[r.mode].name; }), "failure mode of the run");
  vec(g, "window", col(im, [](const R& r) { return double(r.window); }), "1",
      "index into /windows; -1: a failure time outside the bins");
  vec(g, "failure_time", col(im, [](const R& r) { return r.failure_time; }), "s", "failure onset of the run (inf: none)");
  vec(g, "time", col(im, [](const R& r) { return r.time; }), "s", "impact time after liftoff");
  vec(g, "latitude", col(im, [](const R& r) { return r.point.latitude * kDeg; }), "deg", "geodetic latitude");
  vec(g, "longitude", col(im, [](const R& r) { return deg_lon(r.point.longitude); }), "deg", "longitude");
  vec(g, "weight", col(im, [](const R& r) { return r.weight; }), "1", "per-flight weight: probability_scale / N");
  vec(g, "kinetic_energy", col(im, [](const R& r) { return r.kinetic_energy; }), "J", "at impact, Earth-relative");
  vec(g, "mass", col(im, [](const R& r) { return r.mass; }), "kg", "mass of the body");
  vec(g, "casualty_area", col(im, [](const R& r) { return r.casualty_area; }), "m^2", "A_c");
  vec(g, "counted", col(im, [](const R& r) { return r.counted ? 1.0 : 0.0; }), "1",
      "1 if kinetic_energy >= the energy cut (casualty-capable)");
  vec(g, "downrange", col(im, [](const R& r) { return r.downrange; }), "m", "along the nominal ground track");
  vec(g, "crossrange", col(im, [](const R& r) { return r.crossrange; }), "m", "from the track, positive to the right");
}

void write_grids(H5::H5File& f, const Assessment& a) {
  H5::Group g = group(f, "/grids", a);
  const auto& grid = a.grid;
  write_attribute(g, "south", grid.south * kDeg);
  write_attribute(g, "west", deg_lon(grid.west));
  write_attribute(g, "north", grid.north() * kDeg);
  write_attribute(g, "east", deg_lon(grid.west + grid.cols * grid.cell_size));
  write_attribute(g, "cell_size", grid.cell_size * kDeg);
  write_attribute(g, "rows", static_cast<double>(grid.rows));
  write_attribute(g, "cols", static_cast<double>(grid.cols));
  std::vector<double> lat, lon;
  for (int r = 0; r <= grid.rows; ++r) lat.push_back((grid.south + r * grid.cell_size) * kDeg);
  for (int c = 0; c <= grid.cols; ++c) lon.push_back((grid.west + c * grid.cell_size) * kDeg);
  vec(g, "latitude_edges", lat, "deg", "cell row r spans [edges[r], edges[r + 1])");
  vec(g, "longitude_edges", lon, "deg", "cell column c spans [edges[c], edges[c + 1]) (may run past 180)");
  write_strings(g, "class", scol(a.classes, [](const auto& c) { return c.name; }), "class of each layer");
  std::vector<double> p, n, se, sm, outside;
  for (std::size_t c = 0; c < a.classes.size(); ++c) {
    p.insert(p.end(), a.raw[c].probability.begin(), a.raw[c].probability.end());
    n.insert(n.end(), a.raw[c].count.begin(), a.raw[c].count.end());
    se.insert(se.end(), a.raw[c].standard_error.begin(), a.raw[c].standard_error.end());
    sm.insert(sm.end(), a.smoothed[c].begin(), a.smoothed[c].end());
    const double out = a.raw[c].total_weight - a.raw[c].sum();  // rounding below 1e-12 of the total is none
    outside.push_back(out > 1e-12 * a.raw[c].total_weight ? out : 0.0);
  }
  const std::vector<hsize_t> dims{a.classes.size(), static_cast<hsize_t>(grid.rows), static_cast<hsize_t>(grid.cols)};
  write_array(g, "probability", p, dims, "1", "sum of the weights of the class's impacts in the cell (expected impacts per flight)");
  write_array(g, "count", n, dims, "1", "raw impacts in the cell");
  write_array(g, "standard_error", se, dims, "1", "standard error of the raw per-cell estimate");
  write_array(g, "smoothed", sm, dims, "1",
              "kernel density integrated per cell, summed over the class's (mode, window) partitions");
  vec(g, "outside_weight", outside, "1", "weight of the class's impacts outside the grid");
}

void write_cells(H5::Group& g, const std::string& prefix, const std::vector<assessment::CellShare>& cells, double total,
                 const std::string& probability_units) {
  using C = assessment::CellShare;
  vec(g, prefix + "latitude", col(cells, [](const C& c) { return c.centre.latitude * kDeg; }), "deg", "cell centre");
  vec(g, prefix + "longitude", col(cells, [](const C& c) { return deg_lon(c.centre.longitude); }), "deg", "cell centre");
  vec(g, prefix + "probability", col(cells, [](const C& c) { return c.probability; }), probability_units,
      probability_units == "1" ? "counted impact weight in the cell" : "sum of w A_c of the counted impacts in the cell");
  vec(g, prefix + "density", col(cells, [](const C& c) { return c.density * 1e6; }), "people/km^2", "population density");
  vec(g, prefix + "casualties", col(cells, [](const C& c) { return c.casualties; }), "1", "expected casualties per flight");
  vec(g, prefix + "share", col(cells, [&](const C& c) { return total > 0 ? c.casualties / total : 0.0; }), "1", "of the total");
}

/// An estimate as four scalars NAME, NAME_standard_error, NAME_lower95, NAME_upper95.
void write_estimate(H5::Group& g, const std::string& name, const analysis::Estimate& e, const std::string& what) {
  write_scalar(g, name, e.value, "1", what);
  write_scalar(g, name + "_standard_error", e.standard_error, "1", "stratified standard error of " + name);
  write_scalar(g, name + "_lower95", e.lower, "1", "95 % interval (normal), lower bound, >= 0");
  write_scalar(g, name + "_upper95", e.upper, "1",
               e.bounded ? "95 % upper bound: the normal interval's plus the zero-count bound of the strata whose runs all gave 0"
                         : "95 % interval (normal), upper bound");
  if (e.bounded)
    write_scalar(g, name + "_zero_bound", e.zero_bound, "1",
                 "ln(1/alpha) max_s P(s) b_s / n_s over the strata whose runs all gave 0 (alpha 0.05, 0.025 beside "
                 "non-zero strata), b_s their stratum's run_bound");
}

/// The layers as used, their coverage of the counted impacts, and the countries' shares.
void write_population_use(H5::Group& g, const assessment::CasualtyResult& c) {
  using L = assessment::LayerUse;
  H5::Group layers = g.createGroup("layers");
  write_attribute(layers, "rule", std::string("the finest layer covering a point (inside its grid, on a cell with data) gives its people"));
  write_strings(layers, "name", scol(c.layers, [](const L& l) { return l.name; }), "layer, finest first");
  write_strings(layers, "file", scol(c.layers, [](const L& l) { return l.file; }), "where it was read from");
  write_strings(layers, "label", scol(c.layers, [](const L& l) { return l.label; }), "what it is");
  vec(layers, "synthetic", col(c.layers, [](const L& l) { return l.synthetic ? 1.0 : 0.0; }), "1", "1: made-up densities");
  vec(layers, "cell_size", col(c.layers, [](const L& l) { return l.cell_size * kDeg; }), "deg", "cell size");
  vec(layers, "south", col(c.layers, [](const L& l) { return l.south * kDeg; }), "deg", "the part read: southern edge");
  vec(layers, "north", col(c.layers, [](const L& l) { return l.north * kDeg; }), "deg", "northern edge");
  vec(layers, "west", col(c.layers, [](const L& l) { return deg_lon(l.west); }), "deg", "western edge");
  vec(layers, "east", col(c.layers, [](const L& l) { return deg_lon(l.east); }), "deg",
      "eastern edge (west == east: the whole circle)");
  vec(layers, "share", col(c.layers, [](const L& l) { return l.share; }), "1",
      "of the casualty-capable impact probability: where this layer is the finest covering");
  vec(layers, "impacts", col(c.layers, [](const L& l) { return double(l.impacts); }), "1", "casualty-capable impacts it covers");
  const assessment::Coverage& cov = c.coverage;
  H5::Group cg = g.createGroup("coverage");
  write_attribute(cg, "land_mask", cov.land_mask);
  write_attribute(cg, "rule", std::string("while any share may fall on land no layer covers, the collective verdict cannot be within"));
  write_scalar(cg, "counted_probability", cov.counted_probability, "1", "casualty-capable impacts' weight per flight");
  write_scalar(cg, "uncovered_land", cov.uncovered_land, "1", "share on land no population layer covers");
  write_scalar(cg, "uncovered_water", cov.uncovered_water, "1", "share on water no layer covers (nobody)");
  write_scalar(cg, "uncovered_unknown", cov.uncovered_unknown, "1", "share outside every layer, without a land mask to tell");
  write_scalar(cg, "uncovered_impacts", double(cov.uncovered_impacts), "1", "casualty-capable impacts outside every layer");
  if (c.countries.empty()) return;
  using C = assessment::CountryShare;
  H5::Group k = g.createGroup("countries");
  write_attribute(k, "source", std::string("the country codes of the population layers (ISO 3166-1 numeric) and their tables"));
  vec(k, "iso_numeric", col(c.countries, [](const C& x) { return double(x.code); }), "1", "ISO 3166-1 numeric; 0: no country (sea)");
  write_strings(k, "alpha_3", scol(c.countries, [](const C& x) { return x.alpha3; }), "ISO 3166-1 alpha-3");
  write_strings(k, "name", scol(c.countries, [](const C& x) { return x.name; }), "country");
  vec(k, "population", col(c.countries, [](const C& x) { return x.population; }), "people", "its table's total");
  vec(k, "impact_probability", col(c.countries, [](const C& x) { return x.impact_probability; }), "1",
      "casualty-capable impacts' weight per flight landing in it");
  vec(k, "impacts", col(c.countries, [](const C& x) { return double(x.impacts); }), "1", "casualty-capable impacts in it");
  vec(k, "ec", col(c.countries, [](const C& x) { return x.ec; }), "1", "raw Ec per flight of its people");
  vec(k, "ec_smoothed", col(c.countries, [](const C& x) { return x.ec_smoothed; }), "1", "smoothed Ec per flight of its people");
}

void write_casualty(H5::H5File& f, const Assessment& a) {
  const auto& c = *a.casualty;
  const auto& s = a.settings;
  H5::Group g = group(f, "/casualty", a);
  const std::string label = c.synthetic ? "synthetic" : "real";
  write_attribute(g, "population_file", c.population_file);
  write_attribute(g, "population", label);
  write_attribute(g, "population_label", c.population_label);
  write_attribute(g, "synthetic", c.synthetic ? 1.0 : 0.0);
  write_attribute(g, "person_area", s.person_area);
  write_attribute(g, "min_kinetic_energy", s.min_kinetic_energy);
  write_attribute(g, "collective_limit", s.collective_limit);
  write_attribute(g, "regulation", std::string("14 CFR 450.101(a)(1)(i): collective Ec <= 1e-4 per launch (public)"));
  write_attribute(g, "method", std::string(
      "Ec = sum_i w_i A_c,i D(x_i) over impacts with kinetic energy >= min_kinetic_energy (raw, per population cell); "
      "smoothed: the kernel density of each (class, mode, window) partition integrated over the population cells. "
      "A_c = (sqrt(A) + sqrt(person_area))^2 unless /classes/casualty_area_override. Population: " + label));
  write_scalar(g, "total", c.total, "1", "Ec, expected casualties per flight (raw Monte Carlo sum)");
  write_scalar(g, "total_smoothed", c.total_smoothed, "1", "Ec from the kernel-smoothed impact densities");
  write_scalar(g, "within_limit", c.verdict == "within" ? 1.0 : 0.0, "1",
               "1 if the 95 % upper bound of the primary Ec is within collective_limit");
  write_estimate(g, "primary", c.primary,
                 "the primary Ec per flight (450.121(c)): the smoothed estimate, its interval the union of those at the "
                 "fitted, halved and doubled bandwidths");
  write_attribute(g, "verdict", c.verdict);
  write_attribute(g, "verdict_of", std::string("primary"));
  write_estimate(g, "estimate", c.estimate, "Ec per flight, raw stratified Monte Carlo estimate, all people in the open "
                                            "(the cross-check of the primary)");
  write_attribute(g, "raw_verdict", c.raw_verdict);
  {
    using B = assessment::CasualtyResult::Bandwidth;
    H5::Group bw = g.createGroup("bandwidth_sensitivity");
    vec(bw, "scale", col(c.bandwidth_sensitivity, [](const B& b) { return b.scale; }), "1", "of the fitted kernel bandwidths");
    vec(bw, "ec", col(c.bandwidth_sensitivity, [](const B& b) { return b.estimate.value; }), "1", "smoothed Ec per flight");
    vec(bw, "lower95", col(c.bandwidth_sensitivity, [](const B& b) { return b.estimate.lower; }), "1", "its 95 % interval, lower");
    vec(bw, "upper95", col(c.bandwidth_sensitivity, [](const B& b) { return b.estimate.upper; }), "1", "its 95 % interval, upper");
  }
  if (c.estimate.zero_bound_stratum >= 0)
    write_attribute(g, "zero_bound_stratum", a.strata[static_cast<std::size_t>(c.estimate.zero_bound_stratum)].label);
  write_estimate(g, "smoothed_estimate", c.smoothed_estimate,
                 "total_smoothed with the stratified standard error of each run's smoothed casualties (kernels held fixed)");
  write_attribute(g, "assumptions", c.assumptions);
  if (c.sheltered) {
    write_estimate(g, "sheltered", c.sheltered_estimate, "Ec per flight with the sheltering model");
    write_attribute(g, "sheltered_verdict", c.sheltered_verdict);
    const auto& sh = *s.sheltering;
    write_attribute(g, "light_roof_energy", sh.light_roof_energy);
    write_attribute(g, "heavy_roof_energy", sh.heavy_roof_energy);
    H5::Group cat = g.createGroup("sheltering");
    write_strings(cat, "name", scol(sh.categories, [](const auto& k) { return k.name; }), "population cell category");
    vec(cat, "min_density", col(sh.categories, [](const auto& k) { return k.min_density * 1e6; }), "people/km^2",
        "cells at or above it (up to the next category)");
    vec(cat, "open", col(sh.categories, [](const auto& k) { return k.open; }), "1", "fraction of people in the open");
    vec(cat, "light", col(sh.categories, [](const auto& k) { return k.light; }), "1", "under a light roof");
    vec(cat, "heavy", col(sh.categories, [](const auto& k) { return k.heavy; }), "1", "under a heavy roof");
  }
  {
    using S = assessment::RiskSource;
    H5::Group src = g.createGroup("sources");
    write_attribute(src, "regulation", std::string("14 CFR 450.115(b)(2): the dominant risk sources by phase, hazard and failure mode"));
    write_strings(src, "kind", scol(c.sources, [](const S& x) { return x.kind; }), "phase, class or mode");
    write_strings(src, "name", scol(c.sources, [](const S& x) { return x.name; }), "the contributor");
    vec(src, "ec", col(c.sources, [](const S& x) { return x.ec.value; }), "1", "its Ec per flight");
    vec(src, "standard_error", col(c.sources, [](const S& x) { return x.ec.standard_error; }), "1", "stratified");
    vec(src, "share", col(c.sources, [](const S& x) { return x.share; }), "1", "of the total Ec");
  }
  write_scalar(g, "counted_impacts", static_cast<double>(c.counted), "1", "impacts at or above the energy cut");
  write_scalar(g, "skipped_impacts", static_cast<double>(c.skipped), "1", "impacts below the energy cut");
  vec(g, "by_mode", c.by_mode, "1", "Ec per /modes row");
  vec(g, "by_mode_smoothed", c.by_mode_smoothed, "1", "smoothed Ec per /modes row");
  vec(g, "by_window", c.by_window, "1", "Ec per /windows row (impacts outside the bins in none)");
  vec(g, "by_window_smoothed", c.by_window_smoothed, "1", "smoothed Ec per /windows row");
  vec(g, "by_class", c.by_class, "1", "Ec per /classes row");
  vec(g, "by_class_smoothed", c.by_class_smoothed, "1", "smoothed Ec per /classes row");
  write_cells(g, "top_", c.top, c.total, "1");
  write_cells(g, "top_smoothed_", c.top_smoothed, c.total_smoothed, "m^2");
  if (a.population && !a.population->empty() && a.population->layers().front().grid.grid().size() <= 4'000'000) {
    const analysis::PopulationGrid& finest = a.population->layers().front().grid;
    const auto& pg = finest.grid();
    std::vector<double> d(pg.size());
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = finest.cell_density(k) * 1e6;
    write_array(g, "population_density", d, {static_cast<hsize_t>(pg.rows), static_cast<hsize_t>(pg.cols)}, "people/km^2",
                "the finest population layer used (" + label + "), row 0 southernmost; no-data cells read as 0");
    H5::DataSet pd = g.openDataSet("population_density");
    write_attribute(pd, "south", pg.south * kDeg);
    write_attribute(pd, "west", deg_lon(pg.west));
    write_attribute(pd, "cell_size", pg.cell_size * kDeg);
  }
  write_population_use(g, c);
}

void write_risk(H5::H5File& f, const Assessment& a) {
  using R = assessment::RiskResult;
  H5::Group g = group(f, "/individual_risk", a);
  write_attribute(g, "limit", a.settings.individual_limit);
  write_attribute(g, "regulation", std::string("14 CFR 450.101(a)(1)(ii): individual probability of casualty <= 1e-6 per launch"));
  write_attribute(g, "method", std::string("sum over (class, mode, window) partitions of sum_i w_i A_c,i K_H(x - x_i), "
                                           "counted impacts only; independent of the population grid"));
  write_strings(g, "name", scol(a.risk, [](const R& r) { return r.name; }), "risk point");
  vec(g, "latitude", col(a.risk, [](const R& r) { return r.point.latitude * kDeg; }), "deg", "geodetic latitude");
  vec(g, "longitude", col(a.risk, [](const R& r) { return deg_lon(r.point.longitude); }), "deg", "longitude");
  vec(g, "risk", col(a.risk, [](const R& r) { return r.risk; }), "1", "probability of casualty per flight of a person there");
  vec(g, "standard_error", col(a.risk, [](const R& r) { return r.estimate.standard_error; }), "1",
      "stratified standard error (kernel held fixed)");
  vec(g, "lower95", col(a.risk, [](const R& r) { return r.estimate.lower; }), "1", "95 % interval, lower bound");
  vec(g, "upper95", col(a.risk, [](const R& r) { return r.estimate.upper; }), "1", "95 % interval, upper bound");
  write_strings(g, "verdict", scol(a.risk, [](const R& r) { return r.verdict; }), "within, exceeds or undecided at 95 %");
  vec(g, "within_limit", col(a.risk, [&](const R& r) { return r.verdict == "within" ? 1.0 : 0.0; }), "1",
      "1 if the 95 % upper bound is within the limit");
}

void write_strata(H5::H5File& f, const Assessment& a) {
  using S = assessment::StratumInfo;
  const auto& st = a.strata;
  H5::Group g = group(f, "/strata", a);
  write_attribute(g, "weighting", a.weighting);
  write_attribute(g, "pf", a.pf);
  write_attribute(g, "pf_source", a.pf_source);
  write_attribute(g, "missing_probability", a.missing_probability);
  write_attribute(g, "conditional_limit", a.settings.conditional_limit);
  write_attribute(g, "regulation", std::string("14 CFR 450.101(c)(2): conditional Ec <= 1e-3 for each foreseeable failure "
                                               "mode and significant period of flight"));
  write_strings(g, "label", scol(st, [](const S& x) { return x.label; }), "nominal, MODE@PHASE, or all runs");
  write_strings(g, "mode_name", scol(st, [](const S& x) { return x.mode_name; }), "failure mode");
  write_strings(g, "phase_name", scol(st, [](const S& x) { return x.phase_name; }), "flight phase");
  vec(g, "nominal", col(st, [](const S& x) { return x.nominal ? 1.0 : 0.0; }), "1", "1 for the nominal-flight stratum");
  vec(g, "start", col(st, [](const S& x) { return x.start; }), "s", "phase start");
  vec(g, "end", col(st, [](const S& x) { return x.end; }), "s", "phase end");
  vec(g, "probability", col(st, [](const S& x) { return x.probability; }), "1", "P(s) per flight");
  vec(g, "runs", col(st, [](const S& x) { return double(x.runs); }), "1", "usable runs n_s");
  vec(g, "errors", col(st, [](const S& x) { return double(x.errors); }), "1", "runs ended in an error (left out)");
  vec(g, "planned", col(st, [](const S& x) { return double(x.planned); }), "1", "runs the campaign allocated");
  vec(g, "weight", col(st, [](const S& x) { return x.weight; }), "1", "P(s) / n_s");
  if (a.casualty) {
    vec(g, "conditional_ec", col(st, [](const S& x) { return x.conditional_ec.value; }), "1",
        "E[casualties | s], primary: the stratum mean of the runs' smoothed (density-based) casualties");
    vec(g, "conditional_ec_standard_error", col(st, [](const S& x) { return x.conditional_ec.standard_error; }), "1",
        "standard error of the stratum mean (the nominal bandwidth)");
    vec(g, "conditional_ec_lower95", col(st, [](const S& x) { return x.conditional_ec.lower; }), "1",
        "95 % lower bound, the lowest over the bandwidths halved, nominal and doubled");
    vec(g, "conditional_ec_upper95", col(st, [](const S& x) { return x.conditional_ec.upper; }), "1",
        "95 % upper bound, the highest over the bandwidths halved, nominal and doubled (all runs 0: the rule of "
        "three, ln 20 run_bound / n_s)");
    vec(g, "run_bound", col(st, [](const S& x) { return x.run_bound; }), "1",
        "the most casualties one run could cause: its counted casualty areas times the highest density within the "
        "kernel's reach of the stratum's impacts");
    vec(g, "ec", col(st, [](const S& x) { return x.ec.value; }), "1", "P(s) E[C | s]: the stratum's share of the primary Ec per flight");
    vec(g, "raw_conditional_ec", col(st, [](const S& x) { return x.raw_conditional_ec.value; }), "1",
        "cross-check: the stratum mean of the runs' raw casualties (population under each impact point)");
    vec(g, "raw_conditional_ec_standard_error", col(st, [](const S& x) { return x.raw_conditional_ec.standard_error; }), "1",
        "standard error of the raw stratum mean");
    vec(g, "raw_conditional_ec_upper95", col(st, [](const S& x) { return x.raw_conditional_ec.upper; }), "1",
        "95 % upper bound of the raw mean (all runs 0: the rule of three, ln 20 run_bound / n_s)");
    vec(g, "raw_ec", col(st, [](const S& x) { return x.raw_ec.value; }), "1", "P(s) times the raw conditional Ec");
    write_strings(g, "raw_verdict", scol(st, [](const S& x) { return x.raw_verdict; }),
                  "the raw conditional Ec vs conditional_limit");
    write_strings(g, "verdict", scol(st, [](const S& x) { return x.verdict; }),
                  "conditional Ec vs conditional_limit (failure strata of a probability model)");
  }
}

void write_lines(H5::H5File& f, const Assessment& a) {
  const auto& lines = a.settings.destruct_lines;
  H5::Group g = group(f, "/destruct_lines", a);
  write_strings(g, "name", scol(lines, [](const auto& l) { return l.name; }), "destruct or impact limit line");
  write_strings(g, "label", scol(lines, [](const auto& l) { return l.label; }), "e.g. illustrative");
  std::vector<double> offset{0}, v;
  for (const auto& l : lines) {
    for (const auto& p : l.points) v.insert(v.end(), {p.latitude * kDeg, deg_lon(p.longitude)});
    offset.push_back(static_cast<double>(v.size() / 2));
  }
  vec(g, "vertex_offset", offset, "1", "line l is rows [offset[l], offset[l + 1]) of vertices");
  write_array(g, "vertices", v, {v.size() / 2, 2}, "deg", "[latitude, longitude], joined by geodesics");
  using C = assessment::CrossingResult;
  const auto& x = a.crossings;
  vec(g, "crossed", col(x, [](const C& c) { return c.crossed ? 1.0 : 0.0; }), "1", "1 if the nominal IIP crosses the line");
  vec(g, "crossing_time", col(x, [](const C& c) { return c.crossed ? c.time : nan; }), "s", "first crossing of the IIP trace");
  vec(g, "crossing_latitude", col(x, [](const C& c) { return c.crossed ? c.point.latitude * kDeg : nan; }), "deg", "where");
  vec(g, "crossing_longitude", col(x, [](const C& c) { return c.crossed ? deg_lon(c.point.longitude) : nan; }), "deg", "where");
}

void write_tracks(H5::H5File& f, const Assessment& a) {
  using T = assessment::TrackSample;
  H5::Group i = group(f, "/iip", a);
  vec(i, "time", col(a.iip, [](const T& t) { return t.time; }), "s", "time of the nominal state");
  vec(i, "latitude", col(a.iip, [](const T& t) { return t.latitude * kDeg; }), "deg", "IIP latitude (NaN: in orbit)");
  vec(i, "longitude", col(a.iip, [](const T& t) { return deg_lon(t.longitude); }), "deg", "IIP longitude (NaN: in orbit)");
  vec(i, "impact_time", col(a.iip, [](const T& t) { return t.impact_time; }), "s", "when a vacuum fall from that state lands");
  H5::Group n = group(f, "/nominal", a);
  vec(n, "time", col(a.nominal, [](const T& t) { return t.time; }), "s", "after liftoff");
  vec(n, "latitude", col(a.nominal, [](const T& t) { return t.latitude * kDeg; }), "deg", "nominal vehicle ground track");
  vec(n, "longitude", col(a.nominal, [](const T& t) { return deg_lon(t.longitude); }), "deg", "nominal vehicle ground track");
  vec(n, "altitude", col(a.nominal, [](const T& t) { return t.altitude; }), "m", "above the ellipsoid");
  const T site = a.nominal.empty() ? T{0, nan, nan, nan, 0} : a.nominal.front();
  write_attribute(n, "site_latitude", site.latitude * kDeg);
  write_attribute(n, "site_longitude", deg_lon(site.longitude));
  write_attribute(n, "site_altitude", site.altitude);
}

}  // namespace

/// The vessel and aircraft hazard areas, one group each.
void write_hazard_areas(H5::H5File& f, const Assessment& a) {
  H5::Group top = group(f, "/hazard_areas", a);
  write_attribute(top, "regulation", std::string("14 CFR 450.133(b)(2): waterborne vessels, where the probability of casualty-capable "
                                                 "debris impacting on or near a vessel exceeds 1e-5; 450.133(d) and "
                                                 "450.101(a)(4): aircraft, 1e-6"));
  write_attribute(top, "method", std::string("the smoothed densities of every (class, mode, window) partition of the counted impacts, "
                                             "weighted w_i (sqrt(A_i) + sqrt(A_size))^2, integrated over the cells of a 0.005 deg grid "
                                             "(coarser beyond 2 million cells) about the partitions whose peak exceeds a tenth of "
                                             "the threshold, divided by the cell area; the cells above the threshold as row runs. "
                                             "Aircraft: the ground-impact density stands for the density of debris crossing "
                                             "the flight levels (pieces falling steeply)"));
  for (const assessment::HazardArea& h : a.hazard_areas) {
    H5::Group g = top.createGroup(h.name);
    using C = assessment::HazardArea::Cell;
    write_attribute(g, "size", h.size);
    write_attribute(g, "threshold", h.threshold);
    write_scalar(g, "area", h.area, "m^2", "the area's extent on the WGS84 ellipsoid");
    write_scalar(g, "peak", h.peak, "1", "the largest probability of a hit per flight in a cell");
    write_scalar(g, "time_start", h.time_start, "s", "earliest impact inside, after liftoff (NaN: none)");
    write_scalar(g, "time_end", h.time_end, "s", "latest impact inside (the area's active window ends)");
    write_scalar(g, "impacts", double(h.impacts), "1", "casualty-capable impacts inside");
    vec(g, "south", col(h.rectangles, [](const C& c) { return c.south * kDeg; }), "deg", "rectangle (run of cells): south edge");
    vec(g, "north", col(h.rectangles, [](const C& c) { return c.north * kDeg; }), "deg", "north edge");
    vec(g, "west", col(h.rectangles, [](const C& c) { return deg_lon(c.west); }), "deg", "west edge");
    vec(g, "east", col(h.rectangles, [](const C& c) { return deg_lon(c.east); }), "deg", "east edge");
  }
}

/// Which flight termination rule ended the runs of each mode.
void write_fts(H5::H5File& f, const Assessment& a) {
  using U = assessment::FtsUse;
  H5::Group g = group(f, "/fts", a);
  write_attribute(g, "description", std::string("per failure mode and flight termination rule (rate, destruct_line NAME, gate NAME, "
                                                "none): the runs that violated it first, their probability per flight, "
                                                "the mode's share and their Ec"));
  write_strings(g, "mode", scol(a.fts, [](const U& u) { return u.mode; }), "failure mode");
  write_strings(g, "rule", scol(a.fts, [](const U& u) { return u.rule; }), "the rule violated; none: no termination");
  vec(g, "runs", col(a.fts, [](const U& u) { return double(u.runs); }), "1", "runs");
  vec(g, "probability", col(a.fts, [](const U& u) { return u.probability; }), "1", "their weights' sum, per flight");
  vec(g, "share", col(a.fts, [](const U& u) { return u.share; }), "1", "of the mode's probability");
  vec(g, "mean_delay", col(a.fts, [](const U& u) { return u.mean_delay; }), "s",
      "probability-weighted mean time from the failure's onset to the rule's violation (NaN: none)");
  vec(g, "ec", col(a.fts, [](const U& u) { return u.ec; }), "1", "those runs' raw Ec per flight (0 without a population)");
  vec(g, "ec_smoothed", col(a.fts, [](const U& u) { return u.ec_smoothed; }), "1", "their smoothed Ec per flight");
}

/// The FTS command link per stratum and per mode, and the runs whose command was lost.
void write_command_link_rows(H5::Group g, const std::vector<assessment::CommandLinkUse>& rows) {
  using U = assessment::CommandLinkUse;
  write_strings(g, "label", scol(rows, [](const U& u) { return u.label; }), "stratum label (MODE@PHASE) or failure mode");
  write_strings(g, "mode", scol(rows, [](const U& u) { return u.mode_name; }), "failure mode");
  write_strings(g, "phase", scol(rows, [](const U& u) { return u.phase_name; }), "flight phase; all: the mode's phases together");
  vec(g, "runs", col(rows, [](const U& u) { return double(u.runs); }), "1", "usable runs");
  vec(g, "probability", col(rows, [](const U& u) { return u.probability; }), "1", "their weights' sum, per flight");
  vec(g, "closed_share", col(rows, [](const U& u) { return u.closed_share; }), "1",
      "weighted share of runs whose command margin never fell below closes_at_db until the destruct or the flight's end");
  vec(g, "worst_case_share", col(rows, [](const U& u) { return u.worst_case_share; }), "1",
      "the same at the worst-case threshold");
  vec(g, "nominal_share", col(rows, [](const U& u) { return u.nominal_share; }), "1", "the same at the nominal threshold");
  vec(g, "commanded", col(rows, [](const U& u) { return double(u.commanded); }), "1", "runs whose destruct command fell due");
  vec(g, "received_share", col(rows, [](const U& u) { return u.received_share; }), "1",
      "of those (weighted), the share with the margin at the command >= closes_at_db (NaN: none commanded)");
  vec(g, "lost", col(rows, [](const U& u) { return double(u.lost); }), "1",
      "runs whose command was lost (the link in the loop: they flew on unterminated)");
  vec(g, "lost_probability", col(rows, [](const U& u) { return u.lost_probability; }), "1", "their probability per flight");
  vec(g, "lost_ec", col(rows, [](const U& u) { return u.lost_ec; }), "1", "their raw Ec per flight (0 without a population)");
  vec(g, "lost_ec_smoothed", col(rows, [](const U& u) { return u.lost_ec_smoothed; }), "1", "their smoothed Ec per flight");
  vec(g, "out_of_view_share", col(rows, [](const U& u) { return u.out_of_view_share; }), "1",
      "weighted share of runs out of every command transmitter's view at some sample");
  vec(g, "worst_run", col(rows, [](const U& u) { return double(u.worst_run); }), "1",
      "the run with the least margin while a command transmitter saw it (the deepest dropout of the antennas, "
      "attitude and plume)");
  vec(g, "worst_margin", col(rows, [](const U& u) { return u.worst_margin; }), "dB", "that margin (NaN: no run in view)");
}

void write_command_link(H5::H5File& f, const Assessment& a) {
  const assessment::CommandLinkResult& r = *a.command_link;
  H5::Group g = group(f, "/command_link", a);
  write_attribute(g, "description",
                  std::string("the FTS command link along the campaign's runs (the best command link's margin from "
                              "liftoff until the destruct or the end of the vehicle's flight), per stratum and per mode"));
  write_attribute(g, "in_the_loop", r.in_the_loop ? 1.0 : 0.0);
  write_attribute(g, "nominal_margin_db", r.nominal_margin_db);
  write_attribute(g, "worst_case_margin_db", r.worst_case_margin_db);
  write_attribute(g, "closes_at_db", r.closes_at_db);
  write_attribute(g, "lost", double(r.lost));
  write_attribute(g, "lost_probability", r.lost_probability);
  write_attribute(g, "lost_ec", r.lost_ec);
  write_attribute(g, "lost_ec_smoothed", r.lost_ec_smoothed);
  write_attribute(g, "lost_ec_share", r.lost_ec_share);
  write_command_link_rows(g.createGroup("strata"), r.strata);
  write_command_link_rows(g.createGroup("modes"), r.modes);
}

void write_analysis_tables(H5::H5File& f, const Assessment& a) {
  H5::Group c = group(f, "/classes", a);
  write_strings(c, "name", scol(a.classes, [](const auto& x) { return x.name; }), "body class");
  write_strings(c, "body", scol(a.classes, [](const auto& x) { return x.body; }), "vehicle, element or fragment");
  vec(c, "impacts", col(a.classes, [](const auto& x) { return double(x.impacts); }), "1", "impacts of the class");
  vec(c, "runs", col(a.classes, [](const auto& x) { return double(x.runs); }), "1", "runs with an impact of the class");
  vec(c, "casualty_area_override", col(a.classes, [](const auto& x) { return x.casualty_area_override; }), "m^2",
      "configured A_c; NaN: (sqrt(A) + sqrt(person_area))^2 of each impact's area A");
  H5::Group m = group(f, "/modes", a);
  vec(m, "index", col(a.modes, [](const auto& x) { return double(x.index); }), "1", "index in the campaign spec");
  write_strings(m, "name", scol(a.modes, [](const auto& x) { return x.name; }), "failure mode name");
  write_strings(m, "kind", scol(a.modes, [](const auto& x) { return x.kind; }), "failure kind");
  vec(m, "runs", col(a.modes, [](const auto& x) { return double(x.runs); }), "1", "runs of the mode");
  vec(m, "impacts", col(a.modes, [](const auto& x) { return double(x.impacts); }), "1", "impacts of its runs");
  H5::Group w = group(f, "/windows", a);
  vec(w, "start", col(a.windows, [](const auto& x) { return x.start; }), "s", "failure-time window start (inf: untimed)");
  vec(w, "end", col(a.windows, [](const auto& x) { return x.end; }), "s", "window end (inf: untimed)");
  write_strings(w, "label", scol(a.windows, [](const auto& x) { return x.label; }), "window label");
  write_impacts(f, a);
  write_grids(f, a);
  write_strata(f, a);
  if (a.casualty) write_casualty(f, a);
  if (!a.settings.risk_points.empty()) write_risk(f, a);
  if (!a.settings.destruct_lines.empty()) write_lines(f, a);
  write_tracks(f, a);
  if (!a.fts.empty()) write_fts(f, a);
  if (a.command_link) write_command_link(f, a);
  if (!a.hazard_areas.empty()) write_hazard_areas(f, a);
}

}  // namespace fp::output
