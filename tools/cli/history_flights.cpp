#include "cli/history_flights.hpp"

#include <H5Cpp.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <thread>

#include "mission/iip.hpp"
#include "output/campaign_histories.hpp"
#include "output/h5_errors.hpp"

namespace fp::cli {

/// One flight to keep: the nominal (no record) or a selected run with its journal record.
struct Job {
  std::optional<scenarios::RunRecord> record;
  scenarios::RunFlight flight;
  scenarios::RunRecord again;  // the re-flown run's record
  output::IipTrace trace;      // the nominal's
};

struct HistoryFlights::State {
  State(const config::RecordSpec& r, const scenarios::CampaignContext& c, unsigned n)
      : rs(r), ctx(&c), threads(n ? n : std::max(1u, std::thread::hardware_concurrency())),
        batch(2 * static_cast<std::size_t>(threads)), arena(static_cast<int>(threads)) {}
  config::RecordSpec rs;
  const scenarios::CampaignContext* ctx;
  unsigned threads;
  std::vector<Job> jobs;
  std::size_t batch;
  tbb::task_arena arena;
  tbb::task_group group;
  bool started = false;

  void fly(Job& job) const {
    if (job.record) {
      job.again = scenarios::fly_run(*ctx, job.record->run, &job.flight, rs.sample_interval);
      return;
    }
    scenarios::CampaignContext nominal = *ctx;
    nominal.dispersions = {};
    scenarios::FailureMode none;
    none.name = "nominal";
    nominal.failures.modes = {none};
    scenarios::fly_run(nominal, 0, &job.flight, rs.sample_interval);
    // The IIP of each sample is a ballistic flight of its own: they fly in parallel too.
    const mission::IipSolver iip(*job.flight.environment, ctx->integrator);
    const auto& h = job.flight.vehicle.history;
    output::IipTrace& tr = job.trace;
    tr.time.assign(h.size(), NAN);
    tr.latitude.assign(h.size(), NAN);
    tr.longitude.assign(h.size(), NAN);
    tr.impact_time.assign(h.size(), NAN);
    tbb::parallel_for(std::size_t{0}, h.size(), [&](std::size_t i) {
      const auto& s = h[i];
      const mission::InstantaneousImpact hit =
          iip(s.t, s.x.segment<3>(dynamics::idx::position), s.x.segment<3>(dynamics::idx::velocity));
      tr.time[i] = s.t;
      if (!hit.lands) return;
      tr.latitude[i] = hit.point.latitude;
      tr.longitude[i] = hit.point.longitude;
      tr.impact_time[i] = hit.time;
    });
  }
  void fly_range(std::size_t first, std::size_t last) {
    tbb::parallel_for(first, last, [&](std::size_t j) { fly(jobs[j]); });
  }
};

HistoryFlights::HistoryFlights(const config::RecordSpec& rs, const scenarios::CampaignContext& ctx,
                               std::vector<scenarios::RunRecord> selected, unsigned threads)
    : s_(std::make_unique<State>(rs, ctx, threads)) {
  if (rs.nominal) s_->jobs.emplace_back();
  for (auto& r : selected) s_->jobs.emplace_back().record = std::move(r);
}

HistoryFlights::~HistoryFlights() {
  if (s_->started) s_->arena.execute([&] { s_->group.wait(); });
}

void HistoryFlights::start() {
  if (s_->jobs.empty()) return;
  s_->started = true;
  const std::size_t n = std::min(s_->batch, s_->jobs.size());
  s_->arena.execute([&] { s_->group.run([this, n] { s_->fly_range(0, n); }); });
}

void HistoryFlights::write(const std::string& out) {
  if (s_->jobs.empty()) return;
  if (!s_->started) start();
  s_->arena.execute([&] { s_->group.wait(); });
  s_->started = false;
  output::quiet_hdf5();
  try {
    H5::H5File f(out, H5F_ACC_RDWR);
    for (std::size_t first = 0; first < s_->jobs.size(); first += s_->batch) {
      const std::size_t last = std::min(first + s_->batch, s_->jobs.size());
      if (first > 0) s_->arena.execute([&] { s_->fly_range(first, last); });
      for (std::size_t j = first; j < last; ++j) {
        Job& job = s_->jobs[j];
        if (!job.record) {
          output::write_nominal(f, job.flight, job.trace);
        } else {
          const bool same = scenarios::same_outcome(job.again, *job.record);
          if (!same)
            std::fprintf(stderr, "warning: run %llu re-flown for its history differs from its record\n",
                         static_cast<unsigned long long>(job.record->run));
          output::write_run_history(f, job.again, job.flight, {s_->rs.vehicle, s_->rs.elements, s_->rs.fragments},
                                    same);
        }
        job = Job{};  // its flight is written: free it
      }
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(out + ": cannot add the histories (" + e.getDetailMsg() + ")");
  }
}

}  // namespace fp::cli
