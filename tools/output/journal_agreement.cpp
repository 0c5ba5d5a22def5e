#include "output/journal_agreement.hpp"

#include <filesystem>
#include <stdexcept>

#include "output/h5_helpers.hpp"
#include "scenarios/journal.hpp"

namespace fp::output {

JournalAgreement confirm_journal(const std::string& results_path, const H5::H5File& f, std::optional<std::uint64_t> run) {
  JournalAgreement a;
  const std::string journal = results_path + ".journal";
  a.journal_found = std::filesystem::is_regular_file(journal);
  const H5::Group runs = f.openGroup("/runs");
  a.checks_recorded = runs.nameExists("journal_check");
  if (!a.journal_found || !a.checks_recorded) return a;
  std::size_t n = 0, c = 0, nc = 0;
  const std::vector<double> ids = read_matrix(runs, "run", n, c);
  const std::vector<double> checks = read_matrix(runs, "journal_check", nc, c);
  if (nc != n) throw std::runtime_error(results_path + ": /runs/journal_check has " + std::to_string(nc) + " rows, /runs/run " + std::to_string(n));
  const H5::Group root = f.openGroup("/");
  // The callers have run check_results_file: these attributes and the run ids are valid.
  scenarios::JournalScope scope;
  scope.runs = static_cast<std::uint64_t>(read_number_attribute(root, "runs"));
  scope.shard = static_cast<std::uint64_t>(read_number_attribute(root, "shard"));
  scope.shard_count = static_cast<std::uint64_t>(read_number_attribute(root, "shard_count"));
  const scenarios::JournalIndex index = scenarios::index_journal(journal, scope);
  std::uint64_t matched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::uint64_t>(ids[i]);
    if (run && id != *run) continue;
    const auto it = index.records.find(id);
    if (it == index.records.end())
      throw std::runtime_error(results_path + ": run " + std::to_string(id) + " has no valid record in " + journal +
                               (index.summary().empty() ? "" : " (" + index.summary() + ")"));
    if (static_cast<double>(it->second.check) != checks[i])
      throw std::runtime_error(results_path + " and " + journal + " disagree on run " + std::to_string(id) +
                               ": one of them was changed after the results were written");
    ++matched;
  }
  a.compared = matched;
  if (!run) a.journal_only = index.records.size() > matched ? index.records.size() - matched : 0;
  return a;
}

}  // namespace fp::output
