#pragma once
/// The campaign journal: one text line per finished run, appended and flushed as runs complete,
/// numbers printed with 17 significant digits so that reading them back is exact. A campaign
/// killed at any moment leaves complete lines plus at most one torn last line, which reading
/// ignores; `--resume` flies the runs that have no line. The HDF5 results file is written from
/// the journal, in run order, so resumed and uninterrupted campaigns give identical files.
#include <cstdio>
#include <functional>
#include <map>
#include <string>

#include "scenarios/run_flight.hpp"

namespace fp::scenarios {

/// One line (ending in '\n') for a run.
std::string journal_line(const RunRecord& r);
/// Parses a line; false if it is torn or malformed.
bool parse_journal_line(const std::string& line, RunRecord& r);

/// All complete runs of a journal file (empty if it does not exist), by run id.
std::map<std::uint64_t, RunRecord> read_journal(const std::string& path);

/// Where each complete run's line starts (byte offset), by run id; torn or malformed lines are
/// left out. Small (16 bytes a run), so a campaign of any size is written in flat memory.
std::map<std::uint64_t, std::uint64_t> index_journal(const std::string& path);
/// Calls `f` with each indexed record, in run order, parsing one line at a time.
void for_each_record(const std::string& path, const std::map<std::uint64_t, std::uint64_t>& index,
                     const std::function<void(const RunRecord&)>& f);

/// Appends lines; flush() makes them durable (fflush + fsync).
class JournalWriter {
 public:
  /// Opens for append (creates); throws std::runtime_error with the path on failure. A torn
  /// last line left by a kill is cut off first.
  explicit JournalWriter(const std::string& path);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  void append(const RunRecord& r);
  void flush();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace fp::scenarios
