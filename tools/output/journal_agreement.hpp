#pragma once
/// A results file keeps, per run, the CRC-32C of the journal record it was written from
/// (/runs/journal_check). When the journal is still beside the file (RESULTS.h5.journal), merge
/// and replay compare the two, so that a results file changed after it was written, or a
/// journal that is not its own, is found rather than believed.
#include <H5Cpp.h>

#include <cstdint>
#include <optional>
#include <string>

namespace fp::output {

struct JournalAgreement {
  bool journal_found = false;    ///< RESULTS.h5.journal exists
  bool checks_recorded = false;  ///< the results file has /runs/journal_check
  std::uint64_t compared = 0;    ///< runs whose checks agree
  std::uint64_t journal_only = 0;  ///< runs in the journal but not in the results (a resume not finished)
};

/// Compares every run of `f` (or only `run`) with its journal record; `f` has passed
/// check_results_file(ResultsNeed::complete). Throws std::runtime_error
/// naming both files on a run whose check differs or that the journal does not hold.
JournalAgreement confirm_journal(const std::string& results_path, const H5::H5File& f,
                                 std::optional<std::uint64_t> run = std::nullopt);

}  // namespace fp::output
