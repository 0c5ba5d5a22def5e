#include "scenarios/campaign_runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <thread>
#include <vector>

namespace fp::scenarios {

RunnerSummary run_campaign(const CampaignContext& ctx, const RunnerOptions& options,
                           const std::set<std::uint64_t>& done, JournalWriter& journal,
                           const std::atomic<bool>& stop, const std::function<void(const Progress&)>& report) {
  std::vector<std::uint64_t> pending;
  for (std::uint64_t i = options.shard; i < options.runs; i += options.shard_count)
    if (!done.count(i)) pending.push_back(i);
  const unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t batch = options.batch ? options.batch : 8 * static_cast<std::size_t>(threads);
  RunnerSummary s;
  s.progress.total = pending.size();
  const auto start = std::chrono::steady_clock::now();
  tbb::task_arena arena(static_cast<int>(threads));
  std::vector<RunRecord> records;
  for (std::size_t first = 0; first < pending.size(); first += batch) {
    if (stop.load()) {
      s.interrupted = true;
      break;
    }
    const std::size_t n = std::min(batch, pending.size() - first);
    records.assign(n, RunRecord{});
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t j = r.begin(); j != r.end(); ++j) records[j] = fly_run(ctx, pending[first + j]);
      });
    });
    for (const RunRecord& rec : records) {
      journal.append(rec);
      ++s.progress.by_end[rec.end];
      s.steps += rec.steps;
      s.rhs_evaluations += rec.rhs_evaluations;
      for (std::size_t k = 0; k < s.cost.size(); ++k) s.cost[k] += rec.cost[k];
    }
    journal.flush();
    s.progress.done += n;
    s.progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (report) report(s.progress);
  }
  return s;
}

}  // namespace fp::scenarios
