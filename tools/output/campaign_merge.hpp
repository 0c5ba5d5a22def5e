#pragma once
/// Joins the results files of the shards of one campaign into one file, as if the campaign had
/// run unsharded: /runs rows in run order, /impacts rows grouped by run in run order (each
/// run's rows in their recorded order), /histories and /nominal copied. The shards must come
/// from the same campaign (the same campaign and mission text, seed and run count) and no run
/// may appear twice. A shard whose journal is beside it (SHARD.h5.journal) must agree with it
/// run by run (journal_agreement.hpp).
#include <string>
#include <vector>

namespace fp::output {

struct MergeSummary {
  std::size_t runs = 0, impacts = 0;
  std::size_t journals_confirmed = 0;  ///< shards whose every run agrees with its journal
  std::vector<std::string> notes;      ///< shards without a journal or without checks, unfinished resumes
};

/// Throws std::runtime_error naming the file and what differs.
MergeSummary merge_campaigns(const std::string& out, const std::vector<std::string>& shards);

}  // namespace fp::output
