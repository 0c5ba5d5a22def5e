#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "assessment/steps.hpp"

namespace fp::assessment::detail {
namespace {

/// Outcomes of a run that flew to its end; anything else is a numerical or model error.
bool usable(const std::string& end) {
  return end == "impact" || end == "orbit" || end == "breakup" || end == "terminated" || end == "end";
}

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

}  // namespace

void weigh_runs(const CampaignResults& r, Assessment& a) {
  const Settings& s = a.settings;
  const bool stratified = r.probability_model == "stratified" && s.weighting == Settings::Weighting::recorded;
  a.run_info.resize(r.runs.size());
  if (!stratified) {
    a.weighting = "sampling_share";
    a.run_weight = s.probability_scale / static_cast<double>(r.runs.size());
    StratumInfo all;
    all.label = "all runs";
    all.mode_name = all.phase_name = "all";
    all.probability = s.probability_scale;
    all.runs = all.planned = r.runs.size();
    all.weight = a.run_weight;
    a.strata.push_back(all);
    for (std::size_t i = 0; i < r.runs.size(); ++i) {
      a.run_info[i] = RunInfo{};
      a.run_info[i].run = r.runs[i].run;
      a.run_info[i].stratum = 0;
      a.run_info[i].weight = a.run_weight;
    }
    if (r.probability_model.empty())
      a.notes.push_back("the results file has no run weights (it predates the probability model): every run weighs "
                        "probability_scale / N, the campaign's sampling mix read as per-flight probabilities");
    else if (r.probability_model == "stratified")
      a.notes.push_back("weights: sampling_share was asked for: every run weighs probability_scale / N, ignoring the "
                        "campaign's probability model");
    else
      a.notes.push_back("the campaign has no probability model: every run weighs probability_scale / N, its failure "
                        "modes' weights read as per-flight probabilities");
    return;
  }
  if (s.probability_scale != 1.0)
    throw std::invalid_argument("analysis.probability_scale applies to sampling-share weights; this campaign has a "
                                "probability model (set weights: sampling_share to use it)");
  a.weighting = "stratified";
  a.pf = r.pf;
  a.pf_source = r.pf_source;
  for (const StratumRow& row : r.strata) {
    StratumInfo st;
    st.label = row.label;
    st.mode_name = row.mode_name;
    st.phase_name = row.phase_name;
    st.nominal = row.nominal;
    st.start = row.start;
    st.end = row.end;
    st.probability = row.probability;
    st.planned = row.runs;
    a.strata.push_back(st);
  }
  for (const RunRow& run : r.runs) {
    StratumInfo& st = a.strata.at(static_cast<std::size_t>(run.stratum));
    usable(run.end) ? ++st.runs : ++st.errors;
  }
  std::size_t errors = 0, renormalised = 0;
  for (StratumInfo& st : a.strata) {
    st.weight = st.runs ? st.probability / static_cast<double>(st.runs) : 0.0;
    errors += st.errors;
    if (st.runs != st.planned) ++renormalised;
    if (st.probability > 0 && st.runs == 0) a.missing_probability += st.probability;
  }
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const RunRow& run = r.runs[i];
    const bool ok = usable(run.end);
    const StratumInfo& st = a.strata[static_cast<std::size_t>(run.stratum)];
    a.run_info[i] = RunInfo{};
    a.run_info[i].run = run.run;
    a.run_info[i].stratum = ok ? run.stratum : -1;
    a.run_info[i].weight = ok ? st.weight : 0.0;
  }
  a.notes.push_back("stratified weights: each run weighs P(s) / n_s of its stratum (Pf = " + fmt("%.4g", r.pf) + ", " +
                    r.pf_source + ")");
  if (errors > 0)
    a.notes.push_back(std::to_string(errors) + " runs ended in an error: they are left out and their strata's other runs "
                      "carry the stratum's probability (assumes the errors are unrelated to the outcome)");
  if (renormalised > 0)
    a.notes.push_back(std::to_string(renormalised) + " strata have fewer usable runs in this file than the campaign allocated "
                      "(a shard, an unfinished campaign or error runs): their weights are P(s) / runs present");
  if (a.missing_probability > 0)
    a.notes.push_back("WARNING: strata of total probability " + fmt("%.4g", a.missing_probability) +
                      " per flight have no usable run in this file: the estimates leave them out (a lower bound) and no "
                      "verdict can be 'within'");
}

}  // namespace fp::assessment::detail
