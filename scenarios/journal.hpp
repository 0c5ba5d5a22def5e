#pragma once
/// The campaign journal: a header line naming the campaign, then one text line per finished run,
/// appended and flushed as runs complete, numbers printed with 17 significant digits so that
/// reading them back is exact. Every record ends in its CRC-32C (Castagnoli), checked on every
/// read: a record changed by a disk fault or a bad copy is dropped, not believed. A campaign
/// killed at any moment leaves complete lines plus at most one torn last line, which reading
/// ignores; `--resume` flies the runs that have no valid record. The HDF5 results file is written
/// from the journal, in run order, so resumed and uninterrupted campaigns give identical files.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/run_flight.hpp"

namespace fp::scenarios {

/// CRC-32C (Castagnoli, reflected, as in iSCSI and ext4): "123456789" gives 0xe3069283.
std::uint32_t crc32c(std::string_view bytes);

/// One line (ending in '\n') for a run: its fields, "E", and the record's check.
std::string journal_line(const RunRecord& r);
/// The CRC-32C of a run's journal record (the line up to and including "E"), which the results
/// file keeps per run so that a results file and its journal can be compared.
std::uint32_t journal_check(const RunRecord& r);
/// Parses a line; false if it is torn, malformed or fails its check.
bool parse_journal_line(const std::string& line, RunRecord& r);

/// The runs a journal may hold: ids below `runs` that fall in the shard.
struct JournalScope {
  std::uint64_t runs = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t shard = 0, shard_count = 1;
  bool contains(std::uint64_t id) const { return id < runs && id % shard_count == shard; }
};

/// Where each accepted record starts (byte offset) and its check, by run id, with what was
/// dropped and why: a map node a run (about 64 bytes; 64 MB for 10^6 runs), the records stay on disk.
struct JournalIndex {
  struct Entry {
    std::uint64_t offset = 0;
    std::uint32_t check = 0;
  };
  std::map<std::uint64_t, Entry> records;
  std::uint64_t failed_check = 0;        ///< complete lines that are malformed or fail their CRC
  std::uint64_t out_of_scope = 0;        ///< valid records of a run outside [0, runs) or the shard
  std::uint64_t repeated = 0;            ///< identical second copies of a record (one is kept)
  std::vector<std::uint64_t> conflicting;  ///< runs with two different records: none is kept
  std::uint64_t conflicting_records = 0;   ///< the records of those runs
  bool torn_tail = false;                ///< a last line without its newline (a kill mid-write)

  /// Records not taken (the torn tail aside): a resumed campaign re-flies their runs.
  std::uint64_t dropped() const { return failed_check + out_of_scope + conflicting_records; }
  /// Whether the file holds records that are not taken (a torn tail is cut by JournalWriter).
  bool needs_compaction() const { return dropped() > 0 || repeated > 0; }
  /// "5 records dropped: 2 fail their check, ..." (empty when nothing was dropped or repeated).
  std::string summary() const;
};

/// Indexes a journal file (empty if it does not exist). Its header line is skipped.
JournalIndex index_journal(const std::string& path, const JournalScope& scope = {});
/// Calls `f` with each indexed record, in run order, parsing one line at a time; throws if a
/// record no longer reads back with the check it was indexed with.
void for_each_record(const std::string& path, const std::map<std::uint64_t, JournalIndex::Entry>& records,
                     const std::function<void(const RunRecord&)>& f);
/// All accepted runs of a journal file, by run id.
std::map<std::uint64_t, RunRecord> read_journal(const std::string& path, const JournalScope& scope = {});

/// The header line of a campaign's journal: the format and the campaign's key.
std::string journal_header(const std::string& campaign_key);
/// Throws std::runtime_error (naming the file) unless `path` starts with the header of `key`; a
/// journal of an older format, without record checks, is named as such.
void check_journal_header(const std::string& path, const std::string& campaign_key);

/// Rewrites the journal with its header and the accepted records only (to a temporary file,
/// synced, renamed over it), so that dropped and repeated records are not read again; the lines
/// it removes are appended to `rejected_path` for inspection.
void compact_journal(const std::string& path, const JournalIndex& index, const std::string& rejected_path);

/// Appends lines; flush() makes them durable (fflush + fsync).
class JournalWriter {
 public:
  /// Opens for append (creates); throws std::runtime_error with the path on failure. A torn
  /// last line left by a kill is cut off first.
  explicit JournalWriter(const std::string& path);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  /// Throws std::runtime_error naming the journal if the line cannot be written (a full disk).
  void append(const RunRecord& r);
  /// Throws std::runtime_error naming the journal if the data cannot be made durable.
  void flush();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace fp::scenarios
