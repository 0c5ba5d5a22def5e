#pragma once
/// The flights a campaign keeps beside its tables: the nominal with its IIP trace and the whole
/// flight of the selected runs, each re-flown from (seed, run). They are independent of one
/// another and of the results tables, so they fly on the campaign's threads, the first batch
/// while the caller writes the tables (the serial part of a campaign's end), and are written
/// in order afterwards, a batch at a time (memory: one batch of whole flights).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "config/campaign_config.hpp"
#include "scenarios/run_flight.hpp"

namespace fp::cli {

class HistoryFlights {
 public:
  /// `selected`: the journal's records of the selected runs, in run order.
  HistoryFlights(const config::RecordSpec& rs, const scenarios::CampaignContext& ctx,
                 std::vector<scenarios::RunRecord> selected, unsigned threads);
  ~HistoryFlights();
  HistoryFlights(const HistoryFlights&) = delete;
  HistoryFlights& operator=(const HistoryFlights&) = delete;

  /// Starts the first batch on the worker threads and returns at once.
  void start();
  /// Waits for the first batch, writes every flight into `out` (an open results file),
  /// flying the remaining batches on all threads. Throws std::runtime_error on an HDF5 error.
  void write(const std::string& out);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace fp::cli
