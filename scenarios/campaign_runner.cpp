#include "scenarios/campaign_runner.hpp"

#include <tbb/parallel_pipeline.h>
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
  std::size_t issued = 0, unflushed = 0;
  const auto flush = [&] {
    journal.flush();
    s.progress.done += unflushed;
    unflushed = 0;
    s.progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (report) report(s.progress);
  };
  // An ordered pipeline, at most `batch` runs in flight: the runs fly in parallel and the
  // journal takes them in run order as each is ready, so no worker waits for the slowest run of
  // a batch or for the journal's write (they did, ~4 % of two threads, when the runs flew in
  // batches with a barrier). The journal is flushed every `batch` runs.
  tbb::task_arena arena(static_cast<int>(threads));
  arena.execute([&] {
    tbb::parallel_pipeline(
        batch,
        tbb::make_filter<void, std::uint64_t>(tbb::filter_mode::serial_in_order,
                                              [&](tbb::flow_control& fc) -> std::uint64_t {
                                                if (issued == pending.size()) {
                                                  fc.stop();
                                                  return 0;
                                                }
                                                if (stop.load()) {  // the runs in flight finish and are kept
                                                  s.interrupted = true;
                                                  fc.stop();
                                                  return 0;
                                                }
                                                return pending[issued++];
                                              }) &
            tbb::make_filter<std::uint64_t, RunRecord>(
                tbb::filter_mode::parallel, [&](std::uint64_t run) { return fly_run(ctx, run); }) &
            tbb::make_filter<RunRecord, void>(tbb::filter_mode::serial_in_order, [&](const RunRecord& rec) {
              journal.append(rec);
              ++s.progress.by_end[rec.end];
              s.steps += rec.steps;
              s.rhs_evaluations += rec.rhs_evaluations;
              for (std::size_t k = 0; k < s.cost.size(); ++k) s.cost[k] += rec.cost[k];
              if (++unflushed == batch) flush();
            }));
  });
  if (unflushed > 0) flush();
  return s;
}

}  // namespace fp::scenarios
