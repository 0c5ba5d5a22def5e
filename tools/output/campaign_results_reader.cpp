#include "output/campaign_results_reader.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"

namespace fp::output {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

/// Rows of a table column (its first dimension), refusing what is not a 1-D or 2-D dataset.
std::size_t rows_of(const H5::Group& g, const std::string& name) {
  if (!g.nameExists(name)) throw std::runtime_error(g.getObjName() + "/" + name + " is missing");
  const H5::DataSpace space = g.openDataSet(name).getSpace();
  const int rank = space.getSimpleExtentNdims();
  if (rank < 1 || rank > 2) throw std::runtime_error(g.getObjName() + "/" + name + " is not a table column");
  hsize_t dims[2] = {0, 0};
  space.getSimpleExtentDims(dims);
  return dims[0];
}

/// Values a row of a column holds as campaign_file.cpp writes it: 3 for the vectors, one per
/// dispersed parameter for dispersed, 1 (a 1-D dataset) for the rest.
std::size_t expected_width(const H5::Group& g, const std::string& name) {
  if (name == "position_g" || name == "rate_impulse" || name == "orbit") return 3;
  if (name == "dispersed") return g.nameExists("dispersed_columns") ? read_strings(g, "dispersed_columns").size() : 0;
  return 1;
}

void check_columns(const H5::Group& g, std::initializer_list<const char*> required) {
  for (const char* name : required)
    if (!g.nameExists(name)) throw std::runtime_error(g.getObjName() + "/" + name + " is missing");
  const std::size_t rows = rows_of(g, "run");
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) {  // the optional columns too (dispersed, journal_check)
    const std::string name = g.getObjnameByIdx(i);
    if (name == "dispersed_columns") continue;
    if (const std::size_t n = rows_of(g, name); n != rows)
      throw std::runtime_error(g.getObjName() + "/" + name + " has " + std::to_string(n) + " rows, " + g.getObjName() +
                               "/run " + std::to_string(rows));
    // Its shape: a merge copies columns as they are, so a malformed one is refused here.
    const H5::DataSpace space = g.openDataSet(name).getSpace();
    hsize_t dims[2] = {0, 1};
    space.getSimpleExtentDims(dims);
    const std::size_t want = expected_width(g, name);
    const bool ok = want == 1 ? space.getSimpleExtentNdims() == 1 : space.getSimpleExtentNdims() == 2 && dims[1] == want;
    if (!ok)
      throw std::runtime_error(g.getObjName() + "/" + name + " has " +
                               (space.getSimpleExtentNdims() == 1 ? std::string("1 value") : std::to_string(dims[1]) + " values") +
                               " a row, expected " + std::to_string(want) + (want == 1 ? " (a 1-D column)" : ""));
  }
}

}  // namespace

void check_results_file(const H5::H5File& f, ResultsNeed need) {
  const bool all = need == ResultsNeed::complete;
  const H5::Group root = f.openGroup("/");
  for (const char* a : {"seed", "runs"}) read_number_attribute(root, a);
  read_string_attribute(root, "campaign_name");
  if (all) {
    for (const char* a : {"shard", "shard_count"}) read_number_attribute(root, a);
    read_string_attribute(root, "software_version");
  }
  const H5::Group spec = f.openGroup("/spec");
  for (const char* a : {"campaign_yaml", "mission_yaml", "mission_path"}) read_string_attribute(spec, a);
  // The columns read_campaign_results reads, then the rest of what campaign_file.cpp writes.
  if (all)
    check_columns(f.openGroup("/runs"), {"mode", "mode_name", "failure_kind", "failure_time", "end", "thrust_fraction",
                                         "hardover_azimuth", "rate_impulse", "status", "reason", "steps",
                                         "rhs_evaluations", "wall_time", "orbit", "stratum", "weight"});
  else
    check_columns(f.openGroup("/runs"), {"mode", "mode_name", "failure_kind", "failure_time", "end"});
  if (all)
    check_columns(f.openGroup("/impacts"), {"body", "body_id", "body_name", "time", "latitude", "longitude", "mass",
                                            "kinetic_energy", "area", "position_g", "speed", "flight_path_angle",
                                            "ballistic_coefficient"});
  else
    check_columns(f.openGroup("/impacts"),
                  {"body", "body_id", "body_name", "time", "latitude", "longitude", "mass", "kinetic_energy", "area"});
  const H5::Group runs = f.openGroup("/runs");
  // Run ids: whole numbers below the campaign's runs, in the file's shard, each once.
  const std::uint64_t planned = whole_number(read_number_attribute(root, "runs"), std::uint64_t{1} << 53, "the attribute runs");
  std::uint64_t shard = 0, shard_count = 1;
  if (root.attrExists("shard_count")) {
    shard_count = whole_number(read_number_attribute(root, "shard_count"), std::uint64_t{1} << 32, "the attribute shard_count");
    shard = whole_number(read_number_attribute(root, "shard"), std::max<std::uint64_t>(shard_count, 1), "the attribute shard");
    if (shard_count == 0) throw std::runtime_error("the attribute shard_count is 0");
  }
  std::size_t n = 0, c = 0;
  const std::vector<double> ids = read_matrix(runs, "run", n, c);
  std::uint64_t previous = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::uint64_t id = whole_number(ids[i], planned, "/runs/run[" + std::to_string(i) + "]");
    if (id % shard_count != shard)
      throw std::runtime_error("/runs/run[" + std::to_string(i) + "] is run " + std::to_string(id) + ", not of shard " +
                               std::to_string(shard) + "/" + std::to_string(shard_count));
    if (i > 0 && id <= previous) throw std::runtime_error("/runs/run is not in increasing run order at row " + std::to_string(i));
    previous = id;
  }
  if (runs.nameExists("dispersed") != runs.nameExists("dispersed_columns"))
    throw std::runtime_error("/runs/dispersed and /runs/dispersed_columns come together");
  if (runs.nameExists("dispersed")) read_rows(runs, "dispersed", rows_of(runs, "run"), read_strings(runs, "dispersed_columns").size());
  const std::set<double> known(ids.begin(), ids.end());
  const std::vector<double> impact_runs = read_matrix(f.openGroup("/impacts"), "run", n, c);
  for (std::size_t i = 0; i < impact_runs.size(); ++i)
    if (!known.count(impact_runs[i]))
      throw std::runtime_error("/impacts/run[" + std::to_string(i) + "] names a run that /runs does not hold");
}

assessment::CampaignResults read_campaign_results(const std::string& path) {
  output::quiet_hdf5();
  assessment::CampaignResults r;
  r.source_file = path;
  try {
    const H5::H5File f(path, H5F_ACC_RDONLY);
    check_results_file(f, ResultsNeed::read);
    const H5::Group root = f.openGroup("/");
    r.campaign_name = read_string_attribute(root, "campaign_name");
    r.software_version = root.attrExists("software_version") ? read_string_attribute(root, "software_version") : "";
    r.seed = whole_number(read_number_attribute(root, "seed"), ~std::uint64_t{0}, "the attribute seed");
    r.runs_planned = whole_number(read_number_attribute(root, "runs"), std::uint64_t{1} << 53, "the attribute runs");
    const H5::Group spec = f.openGroup("/spec");
    r.campaign_yaml = read_string_attribute(spec, "campaign_yaml");
    r.mission_yaml = read_string_attribute(spec, "mission_yaml");

    const H5::Group runs = f.openGroup("/runs");
    std::size_t n = 0, c = 0;
    const std::vector<double> id = read_matrix(runs, "run", n, c);
    const auto mode = read_rows(runs, "mode", n);
    const auto ftime = read_rows(runs, "failure_time", n);
    const auto mode_name = read_string_rows(runs, "mode_name", n);
    const auto kind = read_string_rows(runs, "failure_kind", n);
    const auto end = read_string_rows(runs, "end", n);
    const bool weighted = runs.nameExists("weight") && runs.nameExists("stratum");
    const auto stratum = weighted ? read_rows(runs, "stratum", n) : std::vector<double>(n, -1.0);
    const auto weight = weighted ? read_rows(runs, "weight", n) : std::vector<double>(n, std::nan(""));
    const bool fts = runs.nameExists("fts_rule") && runs.nameExists("fts_time");  // files before the FTS rules: none
    const auto fts_rule = fts ? read_string_rows(runs, "fts_rule", n) : std::vector<std::string>(n);
    const auto fts_time = fts ? read_rows(runs, "fts_time", n) : std::vector<double>(n, std::nan(""));
    for (std::size_t i = 0; i < n; ++i) {
      assessment::RunRow& row = r.runs.emplace_back();
      row.run = static_cast<std::uint64_t>(id[i]);  // checked by check_results_file
      row.mode = static_cast<int>(whole_number(mode[i], 1u << 20, "/runs/mode[" + std::to_string(i) + "]"));
      row.mode_name = mode_name[i];
      row.failure_kind = kind[i];
      row.failure_time = ftime[i];
      row.end = end[i];
      row.stratum = stratum[i] == -1.0 ? -1
                                       : static_cast<int>(whole_number(stratum[i], 1u << 30, "/runs/stratum[" + std::to_string(i) + "]"));
      row.weight = weight[i];
      row.fts_rule = fts_rule[i];
      row.fts_time = fts_time[i];
    }
    r.link = spec.attrExists("link_yaml") && runs.nameExists("link_min_margin");
    if (r.link) {
      const auto lmin = read_rows(runs, "link_min_margin", n), lcmd = read_rows(runs, "link_margin_at_command", n);
      const auto outcome = read_string_rows(runs, "fts_command", n);
      const auto in_view = read_rows(runs, "link_min_margin_in_view", n);
      const auto out_of_view = read_rows(runs, "link_seconds_out_of_view", n);
      for (std::size_t i = 0; i < n; ++i) {
        r.runs[i].link_min_margin = lmin[i];
        r.runs[i].link_margin_at_command = lcmd[i];
        r.runs[i].fts_command = outcome[i];
        r.runs[i].link_min_margin_in_view = in_view[i];
        r.runs[i].link_seconds_out_of_view = out_of_view[i];
      }
      r.link_nominal_margin_db = read_number_attribute(spec, "link_nominal_margin_db");
      r.link_worst_case_margin_db = read_number_attribute(spec, "link_worst_case_margin_db");
      r.link_in_the_loop = read_number_attribute(spec, "link_in_the_loop") != 0;
      r.link_closes_at_db = read_number_attribute(spec, "link_closes_at_db");
    }
    if (root.attrExists("probability_model")) r.probability_model = read_string_attribute(root, "probability_model");
    if (r.probability_model == "stratified") {
      r.pf = read_number_attribute(root, "pf");
      r.pf_source = read_string_attribute(root, "pf_source");
      const H5::Group g = f.openGroup("/strata");
      std::size_t ns = 0;
      const auto label = read_strings(g, "label");
      ns = label.size();
      const auto smode = read_string_rows(g, "mode_name", ns), sphase = read_string_rows(g, "phase_name", ns);
      const auto phase = read_rows(g, "phase", ns), start = read_rows(g, "start", ns), send = read_rows(g, "end", ns);
      const auto prob = read_rows(g, "probability", ns), sruns = read_rows(g, "runs", ns);
      for (std::size_t k = 0; k < ns; ++k) {
        if (!(prob[k] >= 0 && prob[k] <= 1)) throw std::runtime_error("/strata/probability[" + std::to_string(k) + "] is not a probability");
        r.strata.push_back({label[k], smode[k], sphase[k], phase[k] < 0, start[k], send[k], prob[k],
                            whole_number(sruns[k], std::uint64_t{1} << 53, "/strata/runs[" + std::to_string(k) + "]")});
      }
      for (const auto& run : r.runs)
        if (run.stratum < 0 || run.stratum >= static_cast<int>(ns))
          throw std::runtime_error("run " + std::to_string(run.run) + " has stratum " + std::to_string(run.stratum) +
                                   ", /strata has " + std::to_string(ns) + " rows");
    }

    const H5::Group im = f.openGroup("/impacts");
    const std::vector<double> irun = read_matrix(im, "run", n, c);
    const auto body = read_string_rows(im, "body", n);
    const auto body_id = read_rows(im, "body_id", n);
    const auto name = read_string_rows(im, "body_name", n);
    const auto t = read_rows(im, "time", n);
    const auto lat = read_rows(im, "latitude", n);
    const auto lon = read_rows(im, "longitude", n);
    const auto mass = read_rows(im, "mass", n);
    const auto ke = read_rows(im, "kinetic_energy", n);
    const auto area = read_rows(im, "area", n);
    for (std::size_t i = 0; i < n; ++i)
      r.impacts.push_back({static_cast<std::uint64_t>(irun[i]), body[i],  // run ids checked by check_results_file
                           static_cast<int>(whole_number(body_id[i], 1u << 30, "/impacts/body_id[" + std::to_string(i) + "]")), name[i], t[i],
                           lat[i] * kRad, lon[i] * kRad, mass[i], ke[i], area[i]});

    if (f.nameExists("/nominal") && f.nameExists("/nominal/vehicle")) {
      const H5::Group v = f.openGroup("/nominal/vehicle");
      const std::vector<double> vt = read_matrix(v, "time", n, c);
      const auto vlat = read_rows(v, "latitude", n), vlon = read_rows(v, "longitude", n), valt = read_rows(v, "altitude", n);
      for (std::size_t i = 0; i < n; ++i) r.nominal.push_back({vt[i], vlat[i] * kRad, vlon[i] * kRad, valt[i], 0.0});
    }
    if (f.nameExists("/nominal") && f.nameExists("/nominal/iip")) {
      const H5::Group g = f.openGroup("/nominal/iip");
      const std::vector<double> it = read_matrix(g, "time", n, c);
      const auto ilat = read_rows(g, "latitude", n), ilon = read_rows(g, "longitude", n), iti = read_rows(g, "impact_time", n);
      for (std::size_t i = 0; i < n; ++i) r.iip.push_back({it[i], ilat[i] * kRad, ilon[i] * kRad, 0.0, iti[i]});
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + " is not a campaign results file (" + e.getDetailMsg() + ")");
  } catch (const std::exception& e) {  // a check's message, or an allocation a damaged header asked for
    throw std::runtime_error(path + ": " + e.what());
  }
  return r;
}

}  // namespace fp::output
