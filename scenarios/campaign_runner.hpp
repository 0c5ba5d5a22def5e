#pragma once
/// Runs a campaign on a TBB pool as an ordered pipeline: the runs fly in parallel, at most a
/// batch of them in flight, and one serial stage appends each to the journal in run order as
/// soon as it and those before it are done, flushing every batch. Memory stays flat; the
/// journal's content does not depend on the thread count; a stop request (Ctrl-C) lets the runs
/// in flight finish, journals them and returns.
#include <atomic>
#include <functional>
#include <map>
#include <set>

#include "scenarios/journal.hpp"
#include "scenarios/run_flight.hpp"

namespace fp::scenarios {

struct RunnerOptions {
  std::uint64_t runs = 0;      ///< campaign size (run ids 0 .. runs-1)
  unsigned threads = 0;        ///< 0: all cores
  std::uint64_t shard = 0;     ///< this shard k of shard_count: runs with id % shard_count == k
  std::uint64_t shard_count = 1;
  std::size_t batch = 0;       ///< runs in flight at most, and between journal flushes; 0: 8 per thread
};

struct Progress {
  std::uint64_t done = 0, total = 0;  ///< this invocation's share
  double elapsed = 0.0;               ///< s
  std::map<std::string, std::uint64_t> by_end;  ///< impact, orbit, breakup, errors ...
};

struct RunnerSummary {
  Progress progress;
  bool interrupted = false;
  std::int64_t steps = 0, rhs_evaluations = 0;
  CostAccounts cost{};  ///< per kind of body, over the runs flown
};

/// Flies every run of the shard that `done` does not hold.
RunnerSummary run_campaign(const CampaignContext& ctx, const RunnerOptions& options,
                           const std::set<std::uint64_t>& done, JournalWriter& journal,
                           const std::atomic<bool>& stop,
                           const std::function<void(const Progress&)>& report = {});

}  // namespace fp::scenarios
