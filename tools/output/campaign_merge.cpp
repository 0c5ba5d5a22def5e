#include "output/campaign_merge.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <set>
#include <stdexcept>
#include <tuple>

#include "output/campaign_file.hpp"
#include "output/campaign_results_reader.hpp"
#include "output/h5_arrays.hpp"
#include "output/h5_errors.hpp"
#include "output/h5_helpers.hpp"
#include "output/journal_agreement.hpp"

namespace fp::output {
namespace {

struct Shard {
  std::string path;
  std::unique_ptr<H5::H5File> file;
  std::vector<double> runs, impact_runs;
};

/// Row order of a table gathered from every shard: (shard, row) sorted by run id, stable.
using Order = std::vector<std::pair<std::size_t, std::size_t>>;

Order order_by_run(const std::vector<Shard>& shards, bool impacts) {
  Order o;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const auto& ids = impacts ? shards[s].impact_runs : shards[s].runs;
    for (std::size_t r = 0; r < ids.size(); ++r) o.emplace_back(s, r);
  }
  std::stable_sort(o.begin(), o.end(), [&](const auto& a, const auto& b) {
    const auto& ia = impacts ? shards[a.first].impact_runs : shards[a.first].runs;
    const auto& ib = impacts ? shards[b.first].impact_runs : shards[b.first].runs;
    return ia[a.second] < ib[b.second];
  });
  return o;
}

std::vector<std::string> members(const H5::Group& g) {
  std::vector<std::string> out;
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.push_back(g.getObjnameByIdx(i));
  return out;
}

void copy_table(std::vector<Shard>& shards, const std::string& group, const Order& order, H5::Group& out) {
  const H5::Group first = shards[0].file->openGroup(group);
  for (const std::string& name : members(first)) {
    const H5::DataSet d = first.openDataSet(name);
    const std::string description = read_string_attribute(d, "description");
    if (d.getTypeClass() == H5T_STRING) {
      std::vector<std::vector<std::string>> parts;
      for (auto& s : shards) parts.push_back(read_strings(s.file->openGroup(group), name));
      std::vector<std::string> merged;
      if (name == "dispersed_columns") {
        merged = parts[0];  // a header, not a row per run
      } else {
        for (const auto& [s, r] : order) merged.push_back(parts[s].at(r));
      }
      write_strings(out, name, merged, description);
    } else {
      std::vector<std::vector<double>> parts;
      std::size_t rows = 0, cols = 1;
      for (auto& s : shards) {
        std::size_t sr = 0, sc = 1;
        parts.push_back(read_matrix(s.file->openGroup(group), name, sr, sc));
        if (&s != &shards[0] && sc != cols) throw std::runtime_error(s.path + ": " + group + "/" + name + " has other columns");
        cols = sc;
      }
      std::vector<double> merged;
      for (const auto& [s, r] : order) {
        merged.insert(merged.end(), parts[s].begin() + static_cast<long>(r * cols),
                      parts[s].begin() + static_cast<long>((r + 1) * cols));
        ++rows;
      }
      write_matrix(out, name, merged, rows, cols, read_string_attribute(d, "units"), description);
    }
  }
}

void copy_object(const H5::Group& from, const std::string& name, H5::Group& to) {
  if (H5Ocopy(from.getId(), name.c_str(), to.getId(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    throw std::runtime_error("cannot copy " + name);
}

}  // namespace

MergeSummary merge_campaigns(const std::string& out, const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::runtime_error("merge: no shard files given");
  output::quiet_hdf5();
  std::vector<Shard> shards;
  try {
    for (const auto& p : paths) {
      Shard s;
      s.path = p;
      s.file = std::make_unique<H5::H5File>(p, H5F_ACC_RDONLY);
      std::size_t r = 0, c = 0;
      s.runs = read_matrix(s.file->openGroup("/runs"), "run", r, c);
      s.impact_runs = read_matrix(s.file->openGroup("/impacts"), "run", r, c);
      check_results_file(*s.file, ResultsNeed::complete);
      shards.push_back(std::move(s));
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error("merge: " + paths[shards.size()] + " is not a campaign results file (" + e.getDetailMsg() + ")");
  } catch (const std::exception& e) {  // a check's message, or an allocation a damaged header asked for
    throw std::runtime_error("merge: " + paths[shards.size()] + ": " + e.what());
  }
  // The same columns in every shard.
  for (const char* group : {"/runs", "/impacts"}) {
    const std::vector<std::string> first = members(shards[0].file->openGroup(group));
    for (std::size_t i = 1; i < shards.size(); ++i) {
      const std::vector<std::string> these = members(shards[i].file->openGroup(group));
      for (const auto& [a, b, who] : {std::tuple{&first, &these, i}, std::tuple{&these, &first, std::size_t{0}}})
        for (const std::string& name : *a)
          if (std::find(b->begin(), b->end(), name) == b->end())
            throw std::runtime_error("merge: " + paths[who] + " lacks " + group + "/" + name + ", which " +
                                     paths[who == 0 ? i : 0] + " has");
    }
  }
  // Same campaign: the same specification text, base mission, seed and size.
  const H5::Group spec0 = shards[0].file->openGroup("/spec");
  const H5::Group root0 = shards[0].file->openGroup("/");
  for (std::size_t i = 1; i < shards.size(); ++i) {
    const H5::Group spec = shards[i].file->openGroup("/spec");
    const H5::Group root = shards[i].file->openGroup("/");
    for (const char* a : {"campaign_yaml", "mission_yaml"})
      if (read_string_attribute(spec, a) != read_string_attribute(spec0, a))
        throw std::runtime_error("merge: " + paths[i] + " comes from another campaign than " + paths[0] + " (its " + a +
                                 " differs)");
    for (const char* a : {"seed", "runs"})
      if (read_number_attribute(root, a) != read_number_attribute(root0, a))
        throw std::runtime_error("merge: " + paths[i] + " has another " + a + " than " + paths[0]);
  }
  std::map<double, std::size_t> owner;
  for (std::size_t i = 0; i < shards.size(); ++i)
    for (double id : shards[i].runs)
      if (const auto [it, fresh] = owner.emplace(id, i); !fresh)
        throw std::runtime_error("merge: run " + std::to_string(static_cast<long long>(id)) + " is in both " +
                                 paths[it->second] + " and " + paths[i]);
  // Every shard of one split, each once: without one, the merged campaign would lack its runs.
  const double count = read_number_attribute(root0, "shard_count");
  std::set<double> present;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const H5::Group root = shards[i].file->openGroup("/");
    if (read_number_attribute(root, "shard_count") != count)
      throw std::runtime_error("merge: " + paths[i] + " is a shard of a split in " +
                               std::to_string(static_cast<long long>(read_number_attribute(root, "shard_count"))) + ", " +
                               paths[0] + " of one in " + std::to_string(static_cast<long long>(count)));
    present.insert(read_number_attribute(root, "shard"));
  }
  if (count > 1 && present.size() != static_cast<std::size_t>(count)) {
    std::string missing;
    for (long long k = 0; k < static_cast<long long>(count) && missing.size() < 200; ++k)
      if (!present.count(static_cast<double>(k))) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    throw std::runtime_error("merge: the campaign was split in " + std::to_string(static_cast<long long>(count)) +
                             " shards; shard " + missing + " missing (each shard once: footprint run --shard k/" +
                             std::to_string(static_cast<long long>(count)) + ")");
  }
  MergeSummary summary;
  for (const auto& s : shards) {
    JournalAgreement a;
    try {
      a = confirm_journal(s.path, *s.file);
    } catch (const H5::Exception& e) {
      throw std::runtime_error("merge: " + s.path + " is not a campaign results file (" + e.getDetailMsg() + ")");
    }
    if (!a.journal_found) summary.notes.push_back(s.path + ": no journal beside it, not compared");
    else if (!a.checks_recorded) summary.notes.push_back(s.path + ": written without per-run checks, not compared with its journal");
    else ++summary.journals_confirmed;
    if (a.journal_only > 0)
      summary.notes.push_back(s.path + ": its journal holds " + std::to_string(a.journal_only) +
                              " runs more than the file (a resume not finished: footprint run --resume writes them)");
  }
  try {
    H5::H5File f(out, H5F_ACC_TRUNC);
    H5::Group root = f.openGroup("/");
    for (const char* a : {"software_version", "campaign_name"}) write_attribute(root, a, read_string_attribute(root0, a));
    for (const char* a : {"seed", "runs"}) write_attribute(root, a, read_number_attribute(root0, a));
    write_attribute(root, "shard", 0.0);
    write_attribute(root, "shard_count", 1.0);
    write_attribute(root, "runs_done", static_cast<double>(owner.size()));
    // The probability model is a function of the campaign text and run count, the same in every shard.
    for (const char* a : {"probability_model", "pf_source"})
      if (root0.attrExists(a)) write_attribute(root, a, read_string_attribute(root0, a));
    if (root0.attrExists("pf")) write_attribute(root, "pf", read_number_attribute(root0, "pf"));
    if (shards[0].file->nameExists("strata")) copy_object(shards[0].file->openGroup("/"), "strata", root);
    H5::Group spec = f.createGroup("/spec");
    for (const char* a : {"campaign_yaml", "mission_yaml", "mission_path"})
      write_attribute(spec, a, read_string_attribute(spec0, a));
    const Order runs = order_by_run(shards, false), impacts = order_by_run(shards, true);
    H5::Group rg = f.createGroup("/runs");
    copy_table(shards, "/runs", runs, rg);
    H5::Group ig = f.createGroup("/impacts");
    copy_table(shards, "/impacts", impacts, ig);
    for (const char* group : {"nominal", "histories"}) {
      bool made = false;
      for (auto& s : shards) {
        if (!s.file->nameExists(group)) continue;
        if (std::string(group) == "nominal") {
          if (!made) copy_object(s.file->openGroup("/"), group, root);
          made = true;
          continue;
        }
        if (!made) f.createGroup(std::string("/") + group);
        made = true;
        H5::Group to = f.openGroup(std::string("/") + group);
        const H5::Group from = s.file->openGroup(group);
        for (const std::string& name : members(from))
          if (!to.nameExists(name)) copy_object(from, name, to);
      }
    }
    summary.runs = runs.size();
    summary.impacts = impacts.size();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(out + ": cannot write the merged file (" + e.getDetailMsg() + ")");
  }
  // The insertion statistics of the whole campaign, from the merged runs.
  try {
    scenarios::InsertionStats stats;
    {
      const H5::H5File f(out, H5F_ACC_RDONLY);
      const H5::Group g = f.openGroup("/runs");
      if (g.nameExists("orbit")) {
        const std::vector<std::string> kind = read_strings(g, "failure_kind");
        std::size_t rows = 0, cols = 0;
        const std::vector<double> orbit = read_matrix(g, "orbit", rows, cols);
        for (std::size_t i = 0; i < kind.size() && cols == 3 && i < rows; ++i)
          if (kind[i] == vehicle::to_string(vehicle::Failure::Kind::none))
            stats.add_nominal({orbit[3 * i], orbit[3 * i + 1], orbit[3 * i + 2] * std::numbers::pi / 180});
      }
    }
    stats.finish();
    if (stats.nominal > 0) write_insertion(out, stats);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(out + ": cannot add the insertion statistics (" + e.getDetailMsg() + ")");
  }
  return summary;
}

}  // namespace fp::output
