#include "output/campaign_merge.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cstdio>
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
#include "output/table_merge.hpp"

namespace fp::output {
namespace {

/// Inputs open at once in one merge: a block of each one's column and run ids in memory (about
/// 128 KB), HDF5's fixed 0.5 MB of an open file and its metadata cache (below), and a file handle
/// each. More shards are merged in groups into temporary files first.
constexpr std::size_t kFanIn = 64;

/// Opens an input with a metadata cache of 256 KB: HDF5's default starts at 2 MB a file and may
/// grow to 32 MB, and fills with the chunk index and the string columns' global heap (with it and
/// 128 inputs at a time, 100 shards of 10^5 runs peaked at 579 MB; with this and 64, 202 MB). The
/// reads are sequential, a block at a time.
H5::H5File open_input(const std::string& path) {
  return H5::H5File(path, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, output::fixed_metadata_cache(256 * 1024));
}

struct Shard {
  std::string path;
  double shard = 0;
  bool nominal = false, histories = false;
};

std::vector<std::string> members(const H5::Group& g) {
  std::vector<std::string> out;
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.push_back(g.getObjnameByIdx(i));
  return out;
}

void copy_object(const H5::Group& from, const std::string& name, H5::Group& to) {
  if (H5Ocopy(from.getId(), name.c_str(), to.getId(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    throw std::runtime_error("cannot copy " + name);
}

/// Temporary files of a merge in groups, removed when it ends (done or not).
struct Temporaries {
  std::vector<std::string> paths;
  ~Temporaries() {
    for (const auto& p : paths) std::remove(p.c_str());
  }
};

/// Merges /runs and /impacts of `files` (path, label for messages) into `out`'s groups; with more
/// than kFanIn, a level of temporary files beside `stem` first, each of kFanIn of them, and so on.
void merge_tables_of(std::vector<std::pair<std::string, std::string>> inputs, H5::H5File& out, const std::string& stem,
                     Temporaries& temporaries) {
  auto merge_into = [](const std::vector<std::pair<std::string, std::string>>& in, H5::H5File& to) {
    std::vector<H5::H5File> open;
    open.reserve(in.size());
    for (const auto& [path, label] : in) open.push_back(open_input(path));
    for (const char* group : {"/runs", "/impacts"}) {
      std::vector<TableInput> tables;
      for (std::size_t i = 0; i < in.size(); ++i) tables.push_back({in[i].second, open[i].openGroup(group)});
      H5::Group g = to.createGroup(group);
      merge_tables(tables, g, std::string(group) == "/runs", {"dispersed_columns"});
    }
    // The group's files closed, what HDF5 holds on its free lists goes back before the next group
    // (no change in the measured peak, which comes within one group).
    open.clear();
    H5garbage_collect();
  };
  for (std::size_t level = 0; inputs.size() > kFanIn; ++level) {
    std::vector<std::pair<std::string, std::string>> merged;
    for (std::size_t first = 0; first < inputs.size(); first += kFanIn) {
      const std::size_t last = std::min(inputs.size(), first + kFanIn);
      const std::string path = stem + ".merge-" + std::to_string(level) + "-" + std::to_string(first / kFanIn) + ".h5";
      temporaries.paths.push_back(path);
      H5::H5File part(path, H5F_ACC_TRUNC);
      merge_into({inputs.begin() + static_cast<long>(first), inputs.begin() + static_cast<long>(last)}, part);
      merged.emplace_back(path, "shards " + inputs[first].second + " to " + inputs[last - 1].second);
    }
    inputs = std::move(merged);
  }
  merge_into(inputs, out);
}

}  // namespace

MergeSummary merge_campaigns(const std::string& out, const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::runtime_error("merge: no shard files given");
  output::quiet_hdf5();
  // HDF5 keeps freed structures on free lists (by default up to 1-16 MB of each kind); a merge
  // that opens and closes hundreds of files needs few of them again.
  H5set_free_list_limits(1 << 18, 1 << 16, 1 << 18, 1 << 16, 1 << 20, 1 << 18);
  // Each shard checked and compared with the first, one file open at a time.
  std::vector<Shard> shards;
  std::vector<std::string> run_columns, impact_columns;
  std::string campaign_yaml, mission_yaml;
  double seed = 0, runs = 0, count = 0;
  for (const auto& p : paths) {
    Shard s;
    s.path = p;
    try {
      const H5::H5File f(p, H5F_ACC_RDONLY);
      check_results_file(f, ResultsNeed::complete);
      const H5::Group root = f.openGroup("/"), spec = f.openGroup("/spec");
      const std::vector<std::string> rc = members(f.openGroup("/runs")), ic = members(f.openGroup("/impacts"));
      s.shard = read_number_attribute(root, "shard");
      s.nominal = f.nameExists("nominal");
      s.histories = f.nameExists("histories");
      if (shards.empty()) {
        run_columns = rc;
        impact_columns = ic;
        campaign_yaml = read_string_attribute(spec, "campaign_yaml");
        mission_yaml = read_string_attribute(spec, "mission_yaml");
        seed = read_number_attribute(root, "seed");
        runs = read_number_attribute(root, "runs");
        count = read_number_attribute(root, "shard_count");
      } else {
        // The same columns in every shard.
        for (const auto& [mine, first, group] : {std::tuple{&rc, &run_columns, "/runs"}, std::tuple{&ic, &impact_columns, "/impacts"}}) {
          for (const std::string& name : *first)
            if (std::find(mine->begin(), mine->end(), name) == mine->end())
              throw std::runtime_error("merge: " + p + " lacks " + group + "/" + name + ", which " + paths[0] + " has");
          for (const std::string& name : *mine)
            if (std::find(first->begin(), first->end(), name) == first->end())
              throw std::runtime_error("merge: " + paths[0] + " lacks " + group + "/" + name + ", which " + p + " has");
        }
        // Same campaign: the same specification text, base mission, seed and size.
        if (read_string_attribute(spec, "campaign_yaml") != campaign_yaml)
          throw std::runtime_error("merge: " + p + " comes from another campaign than " + paths[0] + " (its campaign_yaml differs)");
        if (read_string_attribute(spec, "mission_yaml") != mission_yaml)
          throw std::runtime_error("merge: " + p + " comes from another campaign than " + paths[0] + " (its mission_yaml differs)");
        if (read_number_attribute(root, "seed") != seed) throw std::runtime_error("merge: " + p + " has another seed than " + paths[0]);
        if (read_number_attribute(root, "runs") != runs) throw std::runtime_error("merge: " + p + " has another runs than " + paths[0]);
        const double c = read_number_attribute(root, "shard_count");
        if (c != count)
          throw std::runtime_error("merge: " + p + " is a shard of a split in " + std::to_string(static_cast<long long>(c)) + ", " +
                                   paths[0] + " of one in " + std::to_string(static_cast<long long>(count)));
      }
    } catch (const H5::Exception& e) {
      throw std::runtime_error("merge: " + p + " is not a campaign results file (" + e.getDetailMsg() + ")");
    } catch (const std::exception& e) {  // a check's message, or an allocation a damaged header asked for
      const std::string what = e.what();
      throw std::runtime_error(what.rfind("merge: ", 0) == 0 ? what : "merge: " + p + ": " + what);
    }
    shards.push_back(s);
  }
  // Every shard of one split, each once: without one, the merged campaign would lack its runs.
  if (count > 1) {
    std::map<double, std::string> present;
    for (const Shard& s : shards)
      if (const auto [it, fresh] = present.emplace(s.shard, s.path); !fresh)
        throw std::runtime_error("merge: shard " + std::to_string(static_cast<long long>(s.shard)) + "/" +
                                 std::to_string(static_cast<long long>(count)) + " is in both " + it->second + " and " + s.path +
                                 " (its runs would be merged twice)");
    if (present.size() != static_cast<std::size_t>(count)) {
      std::string missing;
      for (long long k = 0; k < static_cast<long long>(count) && missing.size() < 200; ++k)
        if (!present.count(static_cast<double>(k))) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
      throw std::runtime_error("merge: the campaign was split in " + std::to_string(static_cast<long long>(count)) +
                               " shards; shard " + missing + " missing (each shard once: footprint run --shard k/" +
                               std::to_string(static_cast<long long>(count)) + ")");
    }
  }
  MergeSummary summary;
  for (const auto& s : shards) {
    JournalAgreement a;
    try {
      const H5::H5File f(s.path, H5F_ACC_RDONLY);
      a = confirm_journal(s.path, f);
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
    Temporaries temporaries;
    H5::H5File f(out, H5F_ACC_TRUNC);
    {
      const H5::H5File first(paths[0], H5F_ACC_RDONLY);
      const H5::Group root0 = first.openGroup("/"), spec0 = first.openGroup("/spec");
      H5::Group root = f.openGroup("/");
      for (const char* a : {"software_version", "campaign_name"}) write_attribute(root, a, read_string_attribute(root0, a));
      for (const char* a : {"seed", "runs"}) write_attribute(root, a, read_number_attribute(root0, a));
      write_attribute(root, "shard", 0.0);
      write_attribute(root, "shard_count", 1.0);
      // The probability model is a function of the campaign text and run count, the same in every shard.
      for (const char* a : {"probability_model", "pf_source"})
        if (root0.attrExists(a)) write_attribute(root, a, read_string_attribute(root0, a));
      if (root0.attrExists("pf")) write_attribute(root, "pf", read_number_attribute(root0, "pf"));
      if (first.nameExists("strata")) copy_object(root0, "strata", root);
      H5::Group spec = f.createGroup("/spec");
      for (const char* a : {"campaign_yaml", "mission_yaml", "mission_path", "link_yaml", "link_path"})
        if (spec0.attrExists(a)) write_attribute(spec, a, read_string_attribute(spec0, a));
      for (const char* a : {"link_nominal_margin_db", "link_worst_case_margin_db", "link_in_the_loop", "link_closes_at_db"})
        if (spec0.attrExists(a)) write_attribute(spec, a, read_number_attribute(spec0, a));
    }
    std::vector<std::pair<std::string, std::string>> files;
    for (const Shard& s : shards) files.emplace_back(s.path, s.path);
    merge_tables_of(files, f, out, temporaries);
    summary.runs = BlockReader(f.openGroup("/runs"), "run").rows();
    summary.impacts = BlockReader(f.openGroup("/impacts"), "run").rows();
    H5::Group root = f.openGroup("/");
    write_attribute(root, "runs_done", static_cast<double>(summary.runs));
    // The nominal of the first shard that has one; every shard's histories.
    bool nominal = false;
    for (const Shard& s : shards) {
      if (!(s.nominal && !nominal) && !s.histories) continue;
      const H5::H5File from(s.path, H5F_ACC_RDONLY);
      if (s.nominal && !nominal) {
        copy_object(from.openGroup("/"), "nominal", root);
        nominal = true;
      }
      if (s.histories) {
        if (!f.nameExists("histories")) f.createGroup("/histories");
        H5::Group to = f.openGroup("/histories");
        const H5::Group g = from.openGroup("histories");
        for (const std::string& name : members(g))
          if (!to.nameExists(name)) copy_object(g, name, to);
      }
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(out + ": cannot write the merged file (" + e.getDetailMsg() + ")");
  }
  // The insertion statistics of the whole campaign, from the merged runs, a block at a time.
  try {
    scenarios::InsertionStats stats;
    {
      const H5::H5File f(out, H5F_ACC_RDONLY);
      const H5::Group g = f.openGroup("/runs");
      if (g.nameExists("orbit")) {
        BlockReader kind(g, "failure_kind"), orbit(g, "orbit");
        const std::string none = vehicle::to_string(vehicle::Failure::Kind::none);
        for (std::size_t i = 0; i < kind.rows() && orbit.cols() == 3 && i < orbit.rows(); ++i)
          if (kind.string(i) == none) {
            const double* o = orbit.numbers(i);
            stats.add_nominal({o[0], o[1], o[2] * std::numbers::pi / 180});
          }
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
