#include "output/campaign_file.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "output/analysis_columns.hpp"
#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"
#include "output/h5_table.hpp"
#include "output/version.hpp"
#include "scenarios/journal.hpp"
#include "vehicle/failure.hpp"

namespace fp::output {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

const char* body_name(scenarios::Impact::Body b) {
  switch (b) {
    case scenarios::Impact::Body::vehicle: return "vehicle";
    case scenarios::Impact::Body::element: return "element";
    case scenarios::Impact::Body::fragment: return "fragment";
  }
  return "?";
}

/// The strata of the probability model and its phases (campaign_file.hpp).
void write_strata(H5::H5File& f, const CampaignHeader& h) {
  const auto& strata = h.strata.strata();
  const auto& model = h.strata.model();
  H5::Group g = f.createGroup("/strata");
  write_attribute(g, "pf", model.pf);
  write_attribute(g, "pf_source", model.pf_source);
  write_attribute(g, "description", std::string("strata s = (failure mode, flight phase) with P(s) per flight; the "
                                                "nominal stratum has 1 - pf; run weight P(s) / runs(s)"));
  const auto col = [&](auto get) { return columns::col(strata, get); };
  const auto vec = [&](H5::Group& grp, const char* name, const std::vector<double>& v, const char* units, const char* what) {
    write_matrix(grp, name, v, v.size(), 1, units, what);
  };
  std::vector<std::string> label, mode_name, phase_name;
  for (const auto& s : strata) {
    label.push_back(s.label);
    mode_name.push_back(h.mode_names.at(static_cast<std::size_t>(s.mode)));
    phase_name.push_back(s.phase < 0 ? "nominal" : model.phases[static_cast<std::size_t>(s.phase)].name);
  }
  write_strings(g, "label", label, "nominal, or MODE@PHASE");
  vec(g, "mode", col([](const auto& s) { return double(s.mode); }), "1", "index of the failure mode in the campaign spec");
  write_strings(g, "mode_name", mode_name, "failure mode");
  vec(g, "phase", col([](const auto& s) { return double(s.phase); }), "1", "row of /strata/phases (-1: nominal flight)");
  write_strings(g, "phase_name", phase_name, "flight phase");
  vec(g, "start", col([](const auto& s) { return s.start; }), "s", "phase start after liftoff");
  vec(g, "end", col([](const auto& s) { return s.end; }), "s", "phase end after liftoff");
  vec(g, "probability", col([](const auto& s) { return s.probability; }), "1", "P(s) per flight");
  vec(g, "hazard_rate", col([](const auto& s) { return s.hazard_rate; }), "1/s",
      "constant conditional failure rate of the phase (failure times are drawn from it)");
  vec(g, "first_run", col([](const auto& s) { return double(s.first_run); }), "1",
      "first run id of the stratum (with sequential rounds: of its first block, /sampling/blocks)");
  vec(g, "runs", col([](const auto& s) { return double(s.runs); }), "1", "runs allocated to the stratum (all rounds)");
  vec(g, "weight", col([](const auto& s) { return s.weight(); }), "1", "P(s) / runs");
  H5::Group p = f.createGroup("/strata/phases");
  std::vector<std::string> names;
  std::vector<double> start, end, prob, cum, rate;
  for (std::size_t k = 0; k < model.phases.size(); ++k) {
    names.push_back(model.phases[k].name);
    start.push_back(model.phases[k].start);
    end.push_back(model.phases[k].end);
    prob.push_back(h.strata.phases()[k].probability);
    cum.push_back(h.strata.phases()[k].cumulative);
    rate.push_back(h.strata.phases()[k].hazard_rate);
  }
  write_strings(p, "name", names, "flight phase");
  vec(p, "start", start, "s", "phase start");
  vec(p, "end", end, "s", "phase end");
  vec(p, "probability", prob, "1", "P(failure in the phase) per flight");
  vec(p, "cumulative", cum, "1", "P(failed by the end of the phase)");
  vec(p, "hazard_rate", rate, "1/s", "constant conditional failure rate in the phase");
}

}  // namespace

/// The rounds, looks and decisions of sequential sampling (campaign_file.hpp).
void write_sampling(H5::H5File& f, const CampaignHeader& h) {
  const SequentialRecord& q = h.sequential;
  H5::Group g = f.createGroup("/sampling");
  write_attribute(g, "description", std::string("sequential sampling until decided: rounds of runs allocated by Neyman "
                                                "allocation from the looks so far; look k decides at alpha 6 / (pi^2 k^2)"));
  write_attribute(g, "alpha", q.alpha);
  write_attribute(g, "budget", static_cast<double>(q.budget));
  write_attribute(g, "round_runs", static_cast<double>(q.round_runs));
  write_attribute(g, "stopped", q.stopped);
  write_attribute(g, "analysis_config", q.analysis_config);
  const auto vec = [&](H5::Group& grp, const char* name, const std::vector<double>& v, const char* units, const char* what) {
    write_matrix(grp, name, v, v.size(), 1, units, what);
  };
  using columns::col;
  using columns::scol;
  const auto& blocks = h.strata.blocks();
  H5::Group b = f.createGroup("/sampling/blocks");
  vec(b, "round", col(blocks, [](const auto& x) { return double(x.round); }), "1", "0: the campaign's allocation; 1..: sequential rounds");
  vec(b, "stratum", col(blocks, [](const auto& x) { return double(x.stratum); }), "1", "row of /strata");
  vec(b, "first_run", col(blocks, [](const auto& x) { return double(x.first_run); }), "1", "first run id of the block");
  vec(b, "runs", col(blocks, [](const auto& x) { return double(x.runs); }), "1", "runs of the block");
  H5::Group l = f.createGroup("/sampling/looks");
  const auto& looks = q.looks;
  vec(l, "look", col(looks, [](const auto& x) { return double(x.look); }), "1", "look number k");
  vec(l, "runs", col(looks, [](const auto& x) { return double(x.runs); }), "1", "runs analysed at the look");
  vec(l, "alpha", col(looks, [](const auto& x) { return x.alpha; }), "1", "two-sided level of the look's intervals");
  vec(l, "ec", col(looks, [](const auto& x) { return x.ec; }), "1", "primary Ec per flight");
  vec(l, "ec_lower", col(looks, [](const auto& x) { return x.ec_lower; }), "1", "its lower bound at the look's level");
  vec(l, "ec_upper", col(looks, [](const auto& x) { return x.ec_upper; }), "1", "its upper bound at the look's level");
  write_strings(l, "ec_decision", scol(looks, [](const auto& x) { return x.ec_decision; }), "open, within or exceeds");
  vec(l, "strata_open", col(looks, [](const auto& x) { return double(x.strata_open); }), "1", "conditional Ec tests still open");
  vec(l, "strata_within", col(looks, [](const auto& x) { return double(x.strata_within); }), "1", "decided within");
  vec(l, "strata_exceeds", col(looks, [](const auto& x) { return double(x.strata_exceeds); }), "1", "decided exceeding");
  H5::Group t = f.createGroup("/sampling/tests");
  const auto& tests = q.tests;
  write_strings(t, "name", scol(tests, [](const auto& x) { return x.name; }), "collective, or a stratum label");
  write_strings(t, "decision", scol(tests, [](const auto& x) { return x.decision; }), "open, within or exceeds");
  vec(t, "decided_at", col(tests, [](const auto& x) { return double(x.decided_at); }), "1", "the deciding look (0: open)");
  vec(t, "lower", col(tests, [](const auto& x) { return x.lower; }), "1", "lower bound at the deciding (or last) look's level");
  vec(t, "upper", col(tests, [](const auto& x) { return x.upper; }), "1", "upper bound at that level");
  vec(t, "limit", col(tests, [](const auto& x) { return x.limit; }), "1", "the limit tested");
}

constexpr std::size_t kRunBlockRows = 1024;
/// The results file's metadata cache: written once, front to back, so it need not grow with the
/// tables (HDF5's default grows to 32 MB with their chunk indices and strings' global heap).
constexpr std::size_t kMetadataCache = 1 << 20;

void write_campaign(const std::string& path, const CampaignHeader& h, std::size_t run_count,
                    const RecordSource& records) {
  output::quiet_hdf5();
  try {
    H5::H5File f(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fixed_metadata_cache(kMetadataCache));
    H5::Group root = f.openGroup("/");
    write_attribute(root, "software_version", std::string(kVersion));
    write_attribute(root, "campaign_name", h.name);
    write_attribute(root, "seed", static_cast<double>(h.seed));
    write_attribute(root, "runs", static_cast<double>(h.runs));
    write_attribute(root, "shard", static_cast<double>(h.shard));
    write_attribute(root, "shard_count", static_cast<double>(h.shard_count));
    write_attribute(root, "runs_done", static_cast<double>(run_count));
    const bool stratified = !h.strata.empty();
    write_attribute(root, "probability_model", std::string(stratified ? "stratified" : "sampling_share"));
    write_attribute(root, "pf", stratified ? h.strata.model().pf : std::nan(""));
    write_attribute(root, "pf_source", stratified ? h.strata.model().pf_source
                                                  : std::string("none: the failure modes' weights are read as probabilities"));
    if (stratified) write_strata(f, h);
    if (stratified && !h.sequential.looks.empty()) write_sampling(f, h);
    H5::Group spec = f.createGroup("/spec");
    write_attribute(spec, "campaign_yaml", h.campaign_yaml);
    write_attribute(spec, "mission_yaml", h.mission_yaml);
    write_attribute(spec, "mission_path", h.mission_path);
    const bool link = !h.link_yaml.empty();
    if (link) {
      write_attribute(spec, "link_yaml", h.link_yaml);
      write_attribute(spec, "link_path", h.link_path);
      write_attribute(spec, "link_nominal_margin_db", h.nominal_margin_db);
      write_attribute(spec, "link_worst_case_margin_db", h.worst_case_margin_db);
      write_attribute(spec, "link_in_the_loop", h.in_the_loop ? 1.0 : 0.0);
      write_attribute(spec, "link_closes_at_db", h.closes_at_db);
    }

    // /runs in blocks of 1 024 rows: its rows are wide (~30 numbers, 5 strings), so an 8 192-row
    // buffer is ~7 MB more at 10 000 runs than at 1 000 (the campaign's peak memory grew by that).
    H5Table runs(f.createGroup("/runs"), kRunBlockRows);
    const std::size_t run = runs.numeric("run", 1, "1", "run id (its random streams derive from (seed, run))");
    const std::size_t mode = runs.numeric("mode", 1, "1", "index of the failure mode in the campaign spec");
    const std::size_t mode_name = runs.text("mode_name", "failure mode name");
    const std::size_t kind = runs.text("failure_kind", "failure kind applied");
    const std::size_t ftime = runs.numeric("failure_time", 1, "s", "failure onset after liftoff (inf: none)");
    const std::size_t frac = runs.numeric("thrust_fraction", 1, "1", "remaining thrust fraction (partial loss)");
    const std::size_t az = runs.numeric("hardover_azimuth", 1, "deg", "direction of a TVC hard-over in the gimbal plane");
    const std::size_t rate = runs.numeric("rate_impulse", 3, "rad/s", "body-rate impulse of a tumble (B)");
    const std::size_t status = runs.text("status", "integration status");
    const std::size_t end = runs.text("end", "end condition: impact, orbit, breakup, terminated (by the flight "
                                             "termination system), end (still flying at max_time), or an error");
    const std::size_t reason = runs.text("reason", "why a failed run failed");
    const std::size_t steps = runs.numeric("steps", 1, "1", "accepted steps, all bodies");
    const std::size_t rhs = runs.numeric("rhs_evaluations", 1, "1", "right-hand-side evaluations, all bodies");
    const std::size_t wall = runs.numeric("wall_time", 1, "s", "wall time of the run (not reproducible)");
    const std::size_t orbit = runs.numeric("orbit", 3, "m, m, deg",
                                           "osculating perigee and apogee altitude (above the equatorial radius) and "
                                           "inclination of a run that ends in orbit; NaN otherwise");
    const std::size_t fts_rule = runs.text("fts_rule", "the flight termination rule the vehicle violated: rate, destruct_line NAME, "
                                                       "gate NAME; empty: none");
    const std::size_t fts_time = runs.numeric("fts_time", 1, "s", "when the FTS rule was violated (the destruct follows the "
                                                                "rules' delay later); NaN: none");
    const std::size_t stratum = runs.numeric("stratum", 1, "1", "row of /strata (-1: no probability model)");
    const std::size_t check = runs.numeric("journal_check", 1, "1",
                                           "CRC-32C of the run's journal record this row was written from");
    const std::size_t weight = runs.numeric(
        "weight", 1, "1", "probability per flight the run stands for: P(stratum) / runs of the stratum (1 / runs without a probability model)");
    // The FTS command link (campaigns with a link section): the best command link's margin.
    std::size_t l_min = 0, l_min_t = 0, l_nom = 0, l_worst = 0, l_s_nom = 0, l_s_worst = 0, l_cmd = 0, l_outcome = 0,
                l_cmd_t = 0, l_view = 0, l_view_t = 0, l_out = 0;
    if (link) {
      l_min = runs.numeric("link_min_margin", 1, "dB",
                           "least margin of the best FTS command link over the vehicle's flight (to impact, orbit, "
                           "breakup or the destruct; -inf: no command transmitter in view at some sample)");
      l_min_t = runs.numeric("link_min_margin_time", 1, "s", "when the least margin was sampled");
      l_nom = runs.numeric("link_first_below_nominal", 1, "s",
                           "first sample with the command margin below the nominal threshold (NaN: never)");
      l_worst = runs.numeric("link_first_below_worst", 1, "s",
                             "first sample with the command margin below the worst-case threshold (NaN: never)");
      l_s_nom = runs.numeric("link_seconds_below_nominal", 1, "s", "time below the nominal threshold (samples x interval)");
      l_s_worst = runs.numeric("link_seconds_below_worst", 1, "s", "time below the worst-case threshold (samples x interval)");
      l_cmd = runs.numeric("link_margin_at_command", 1, "dB",
                           "command margin when the destruct command was first due (NaN: no command was due)");
      l_outcome = runs.text("fts_command", "none (no rule fired, or the flight ended before the command got through), "
                                           "received (the vehicle destroyed), "
                                           "lost (the link did not close within the retry window: the vehicle flew on)");
      l_cmd_t = runs.numeric("fts_command_time", 1, "s", "when the destruct command was received (NaN: it was not)");
      l_view = runs.numeric("link_min_margin_in_view", 1, "dB",
                            "least margin over the samples with a command transmitter in view (the antennas, attitude and "
                            "plume; NaN: never in view)");
      l_view_t = runs.numeric("link_min_margin_in_view_time", 1, "s", "when it was sampled");
      l_out = runs.numeric("link_seconds_out_of_view", 1, "s", "time with no command transmitter in view (samples x interval)");
    }
    const std::size_t k = h.dispersed_columns.size();
    const std::size_t dispersed =
        k == 0 ? 0
               : runs.numeric("dispersed", k, "as named",
                              "the value applied to each dispersed parameter (columns: dispersed_columns; a key path in "
                              "the base mission file's units, thrust.<motor>.scale/.stretch factors, wind.scale, "
                              "wind.rotation in rad)");
    if (k > 0) {
      H5::Group g = f.openGroup("/runs");
      write_strings(g, "dispersed_columns", h.dispersed_columns, "names of the columns of dispersed");
    }

    H5Table impacts(f.createGroup("/impacts"));
    const std::size_t irun = impacts.numeric("run", 1, "1", "run id");
    const std::size_t ibody = impacts.text("body", "vehicle, element (a jettisoned stage) or fragment");
    const std::size_t ibody_id = impacts.numeric("body_id", 1, "1", "0 the vehicle, then elements, then fragments");
    const std::size_t iname = impacts.text("body_name", "vehicle, element or fragment class name");
    const std::size_t it = impacts.numeric("time", 1, "s", "impact time after liftoff");
    const std::size_t ilat = impacts.numeric("latitude", 1, "deg", "geodetic latitude of the impact");
    const std::size_t ilon = impacts.numeric("longitude", 1, "deg", "longitude of the impact");
    const std::size_t ipos = impacts.numeric("position_g", 3, "m", "ECEF position of the impact");
    const std::size_t ispeed = impacts.numeric("speed", 1, "m/s", "Earth-relative impact speed");
    const std::size_t ifpa = impacts.numeric("flight_path_angle", 1, "deg", "Earth-relative flight-path angle at impact");
    const std::size_t imass = impacts.numeric("mass", 1, "kg", "mass of the body");
    const std::size_t ike = impacts.numeric("kinetic_energy", 1, "J", "Earth-relative kinetic energy at impact");
    const std::size_t ibeta = impacts.numeric("ballistic_coefficient", 1, "kg/m^2", "m / (C_D A); 0 for the intact vehicle");
    const std::size_t iarea = impacts.numeric(
        "area", 1, "m^2", "reference area of the body: its fragment class's, its debris reference area, or the vehicle's frontal area");

    records([&](const scenarios::RunRecord& r) {
      if (r.dispersed.size() != k)
        throw std::runtime_error("run " + std::to_string(r.run) + " has " + std::to_string(r.dispersed.size()) +
                                 " dispersed values, the campaign " + std::to_string(k));
      runs.put(run, static_cast<double>(r.run));
      runs.put(mode, r.mode);
      runs.put(mode_name, r.mode_name);
      runs.put(kind, vehicle::to_string(r.failure.kind));
      runs.put(ftime, r.failure.time);
      runs.put(frac, r.failure.thrust_fraction);
      runs.put(az, r.failure.hardover_azimuth * kDeg);
      for (int i = 0; i < 3; ++i) runs.put(rate, r.failure.rate_impulse[i]);
      runs.put(status, propagation::to_string(r.status));
      runs.put(end, r.end);
      runs.put(reason, r.reason);
      runs.put(steps, static_cast<double>(r.steps));
      runs.put(rhs, static_cast<double>(r.rhs_evaluations));
      runs.put(wall, r.wall_time);
      runs.put(orbit, r.orbit[0]);
      runs.put(orbit, r.orbit[1]);
      runs.put(orbit, r.orbit[2] * kDeg);
      runs.put(fts_rule, r.fts_rule);
      runs.put(fts_time, r.fts_time);
      if (link) {
        if (!r.command_link)
          throw std::runtime_error("run " + std::to_string(r.run) + " has no command link record, the campaign a link section");
        const link::CommandLinkRecord& c = *r.command_link;
        runs.put(l_min, c.min_margin_db);
        runs.put(l_min_t, c.min_margin_time);
        runs.put(l_nom, c.first_below_nominal);
        runs.put(l_worst, c.first_below_worst);
        runs.put(l_s_nom, c.seconds_below_nominal);
        runs.put(l_s_worst, c.seconds_below_worst);
        runs.put(l_cmd, c.margin_at_command_db);
        runs.put(l_outcome, std::string(link::to_string(c.command)));
        runs.put(l_cmd_t, c.command_time);
        runs.put(l_view, c.min_in_view_margin_db);
        runs.put(l_view_t, c.min_in_view_time);
        runs.put(l_out, c.seconds_out_of_view);
      }
      // Recomputed from the parsed record, not passed along: equal to the journal's only if the
      // text round trip is exact, which merge and replay then rely on.
      runs.put(check, static_cast<double>(scenarios::journal_check(r)));
      const int st = stratified ? h.strata.stratum_of(r.run) : -1;
      runs.put(stratum, st);
      runs.put(weight, stratified ? h.strata.strata()[static_cast<std::size_t>(st)].weight() : 1.0 / static_cast<double>(h.runs));
      for (double v : r.dispersed) runs.put(dispersed, v);
      runs.end_row();
      for (const auto& im : r.impacts) {
        impacts.put(irun, static_cast<double>(r.run));
        impacts.put(ibody, std::string(body_name(im.body)));
        impacts.put(ibody_id, im.body_id);
        impacts.put(iname, im.body_name);
        impacts.put(it, im.t);
        impacts.put(ilat, im.latitude * kDeg);
        impacts.put(ilon, im.longitude * kDeg);
        for (int i = 0; i < 3; ++i) impacts.put(ipos, im.r_g[i]);
        impacts.put(ispeed, im.speed);
        impacts.put(ifpa, im.flight_path_angle * kDeg);
        impacts.put(imass, im.mass);
        impacts.put(ike, im.kinetic_energy);
        impacts.put(ibeta, im.ballistic_coefficient);
        impacts.put(iarea, im.area);
        impacts.end_row();
      }
    });
    runs.flush();
    impacts.flush();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot write HDF5 file (" + e.getDetailMsg() + ")");
  }
}

void write_campaign(const std::string& path, const CampaignHeader& header,
                    const std::map<std::uint64_t, scenarios::RunRecord>& runs) {
  write_campaign(path, header, runs.size(), [&](const std::function<void(const scenarios::RunRecord&)>& f) {
    for (const auto& [id, r] : runs) f(r);
  });
}

void write_insertion(const std::string& path, const scenarios::InsertionStats& s) {
  output::quiet_hdf5();
  try {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::Group g = f.createGroup("/insertion");
    write_attribute(g, "description", std::string("orbits of the nominal (no-failure) runs: osculating perigee and apogee "
                                                  "altitude above the equatorial radius, inclination"));
    write_attribute(g, "nominal_runs", static_cast<double>(s.nominal));
    write_attribute(g, "in_orbit", static_cast<double>(s.in_orbit));
    write_attribute(g, "in_orbit_fraction", s.nominal ? static_cast<double>(s.in_orbit) / static_cast<double>(s.nominal) : NAN);
    const double scale[3] = {1e-3, 1e-3, kDeg};
    const char* name[3] = {"perigee_km", "apogee_km", "inclination_deg"};
    for (int k = 0; k < 3; ++k) {
      write_attribute(g, std::string(name[k]) + "_mean", s.mean[static_cast<std::size_t>(k)] * scale[k]);
      write_attribute(g, std::string(name[k]) + "_sd", s.sd[static_cast<std::size_t>(k)] * scale[k]);
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot add /insertion (" + e.getDetailMsg() + ")");
  }
}

}  // namespace fp::output
