#include "scenarios/journal.hpp"

#include <unistd.h>

#include <boost/crc.hpp>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <fstream>
#include <set>
#include <utility>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace fp::scenarios {
namespace {

std::string clean(std::string s) {
  for (char& c : s)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return s.empty() ? "-" : s;
}

constexpr const char* kHeaderTag = "FPJ4";  // the format with a CRC-32C per record, the FTS rule and the command link

void put(std::ostringstream& o, double v) {
  // The bytes of printf's "%.17g" (to_chars is specified as printf with that precision), faster.
  char b[32];
  const auto [end, ec] = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 17);
  o << '\t' << std::string_view(b, ec == std::errc() ? static_cast<std::size_t>(end - b) : 0);
}

/// The record without its check: everything up to and including "E".
std::string record_body(const RunRecord& r) {
  std::ostringstream o;
  o << "R\t" << r.run << '\t' << r.mode << '\t' << clean(r.mode_name) << '\t' << static_cast<int>(r.failure.kind) << '\t'
    << static_cast<int>(r.status) << '\t' << clean(r.end) << '\t' << clean(r.reason);
  put(o, r.failure.time);
  put(o, r.failure.thrust_fraction);
  put(o, r.failure.hardover_azimuth);
  for (int i = 0; i < 3; ++i) put(o, r.failure.rate_impulse[i]);
  put(o, r.wall_time);
  o << '\t' << r.steps << '\t' << r.rhs_evaluations;
  for (double v : r.orbit) put(o, v);
  o << '\t' << clean(r.fts_rule);
  put(o, r.fts_time);
  if (const auto& c = r.command_link) {
    o << "\tL\t1";
    for (double v : {c->min_margin_db, c->min_margin_time, c->first_below_nominal, c->first_below_worst,
                     c->seconds_below_nominal, c->seconds_below_worst, c->margin_at_command_db, c->command_time,
                     c->min_in_view_margin_db, c->min_in_view_time, c->seconds_out_of_view})
      put(o, v);
    o << '\t' << static_cast<int>(c->command) << '\t' << c->samples;
  } else {
    o << "\tL\t0";
  }
  o << '\t' << r.dispersed.size();
  for (double v : r.dispersed) put(o, v);
  o << '\t' << r.impacts.size();
  for (const Impact& im : r.impacts) {
    o << "\tI\t" << static_cast<int>(im.body) << '\t' << im.body_id << '\t' << clean(im.body_name);
    for (double v : {im.t, im.latitude, im.longitude, im.r_g.x(), im.r_g.y(), im.r_g.z(), im.speed,
                     im.flight_path_angle, im.mass, im.kinetic_energy, im.ballistic_coefficient, im.area})
      put(o, v);
  }
  o << "\tE";
  return o.str();
}

constexpr std::size_t kCheckTail = 10;  // what follows "E": '\t', 8 hex digits, '\n'

/// The check at the end of a line ("...\tE\t%08x\n"), or false if there is none or it fails.
bool verified(const std::string& line, std::uint32_t& check) {
  if (line.size() < kCheckTail + 3 || line.back() != '\n' || line[line.size() - kCheckTail] != '\t') return false;
  const std::size_t body = line.size() - kCheckTail;
  if (line.compare(body - 2, 2, "\tE") != 0) return false;
  std::uint32_t v = 0;
  for (std::size_t i = body + 1; i < line.size() - 1; ++i) {
    const char c = line[i];
    const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (d < 0) return false;
    v = v << 4 | static_cast<std::uint32_t>(d);
  }
  check = v;
  return crc32c(std::string_view(line).substr(0, body)) == v;
}

}  // namespace

std::uint32_t crc32c(std::string_view bytes) {
  boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

std::string journal_line(const RunRecord& r) {
  std::string body = record_body(r);
  char check[16];
  std::snprintf(check, sizeof check, "\t%08x\n", crc32c(body));
  return body + check;
}

std::uint32_t journal_check(const RunRecord& r) {
  const std::string body = record_body(r);
  return crc32c(body);
}

namespace {

/// parse_journal_line, giving the record's check too.
bool parse_checked(const std::string& line, RunRecord& r, std::uint32_t& check) {
  if (!verified(line, check)) return false;
  std::istringstream in(line.substr(0, line.size() - kCheckTail));
  std::string tok;
  auto next = [&]() -> std::string& {
    if (!std::getline(in, tok, '\t')) throw std::runtime_error("torn");
    return tok;
  };
  auto num = [&]() {  // strtod, not stod: a subnormal value is a value, not an error
    const std::string& t = next();
    char* e = nullptr;
    const double v = std::strtod(t.c_str(), &e);
    if (e == t.c_str() || *e != '\0') throw std::runtime_error("not a number");
    return v;
  };
  try {
    if (next() != "R") return false;
    r = RunRecord{};
    r.run = std::stoull(next());
    r.mode = std::stoi(next());
    r.mode_name = next();
    r.failure.kind = static_cast<vehicle::Failure::Kind>(std::stoi(next()));
    r.status = static_cast<propagation::Status>(std::stoi(next()));
    r.end = next();
    r.reason = next();
    if (r.reason == "-") r.reason.clear();
    r.failure.time = num();
    r.failure.thrust_fraction = num();
    r.failure.hardover_azimuth = num();
    for (int i = 0; i < 3; ++i) r.failure.rate_impulse[i] = num();
    r.wall_time = num();
    r.steps = std::stoll(next());
    r.rhs_evaluations = std::stoll(next());
    for (double& v : r.orbit) v = num();
    r.fts_rule = next();
    if (r.fts_rule == "-") r.fts_rule.clear();
    r.fts_time = num();
    if (next() != "L") return false;
    const std::string has_link = next();
    if (has_link == "1") {
      link::CommandLinkRecord c;
      for (double* v : {&c.min_margin_db, &c.min_margin_time, &c.first_below_nominal, &c.first_below_worst,
                        &c.seconds_below_nominal, &c.seconds_below_worst, &c.margin_at_command_db, &c.command_time,
                        &c.min_in_view_margin_db, &c.min_in_view_time, &c.seconds_out_of_view})
        *v = num();
      const int command = std::stoi(next());
      if (command < 0 || command > 2) return false;
      c.command = static_cast<link::CommandOutcome>(command);
      c.samples = std::stol(next());
      r.command_link = c;
    } else if (has_link != "0") {
      return false;
    }
    const std::size_t nd = std::stoull(next());
    if (nd > 10000) return false;
    for (std::size_t k = 0; k < nd; ++k) r.dispersed.push_back(num());
    const std::size_t n = std::stoull(next());
    for (std::size_t k = 0; k < n; ++k) {
      if (next() != "I") return false;
      Impact im;
      im.body = static_cast<Impact::Body>(std::stoi(next()));
      im.body_id = std::stoi(next());
      im.body_name = next();
      im.t = num();
      im.latitude = num();
      im.longitude = num();
      for (int i = 0; i < 3; ++i) im.r_g[i] = num();
      im.speed = num();
      im.flight_path_angle = num();
      im.mass = num();
      im.kinetic_energy = num();
      im.ballistic_coefficient = num();
      im.area = num();
      r.impacts.push_back(im);
    }
    return next() == "E";
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

bool parse_journal_line(const std::string& line, RunRecord& r) {
  std::uint32_t check = 0;
  return parse_checked(line, r, check);
}

namespace {

constexpr std::size_t kMaxLine = 64u << 20;  // far above any record (a record with 10^5 impacts is ~30 MB)

/// What next_line read: `bytes` from the file (0 at its end), whether the line ended in '\n'
/// (a last line without it is a torn write), and whether it was longer than kMaxLine.
struct LineRead {
  std::uint64_t bytes = 0;
  bool complete = false, overlong = false;
};

/// Reads up to and including the next '\n'. Only the first kMaxLine bytes are kept in `line`: a
/// longer line cannot be a record, and holding it would be unbounded memory.
LineRead next_line(std::istream& in, std::string& line) {
  line.clear();
  LineRead r;
  std::streambuf& buf = *in.rdbuf();  // character by character, without a stream sentry each
  for (int next = buf.sbumpc(); next != std::char_traits<char>::eof(); next = buf.sbumpc()) {
    const char c = static_cast<char>(next);
    ++r.bytes;
    if (c == '\n') {
      r.complete = true;
      if (!r.overlong) line.push_back(c);
      break;
    }
    if (line.size() < kMaxLine) line.push_back(c);
    else r.overlong = true;
  }
  return r;
}

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

bool is_header(const std::string& line) {
  return line.rfind(std::string(kHeaderTag) + "\t", 0) == 0 || line.rfind("FPJ3\t", 0) == 0 || line.rfind("FPJ2\t", 0) == 0 ||
         line.rfind("H\t", 0) == 0;
}

}  // namespace

std::string JournalIndex::summary() const {
  if (dropped() == 0 && repeated == 0) return {};
  std::ostringstream o;
  if (dropped() == 0) {
    o << repeated << " identical repeated " << (repeated == 1 ? "record" : "records") << " removed";
    return o.str();
  }
  o << dropped() << (dropped() == 1 ? " record" : " records") << " dropped";
  const char* sep = ": ";
  auto part = [&](std::uint64_t n, const std::string& what) {
    if (n == 0) return;
    o << sep << n << ' ' << what;
    sep = ", ";
  };
  part(failed_check, failed_check == 1 ? "fails its check (damaged or malformed)" : "fail their check (damaged or malformed)");
  part(out_of_scope, "of a run outside the campaign or its shard");
  if (!conflicting.empty()) {
    o << sep << conflicting_records << " of " << conflicting.size() << (conflicting.size() == 1 ? " run" : " runs")
      << " with differing records (run";
    for (std::size_t i = 0; i < conflicting.size() && i < 8; ++i) o << ' ' << conflicting[i];
    if (conflicting.size() > 8) o << " ...";
    o << "; none kept)";
    sep = ", ";
  }
  if (repeated > 0) o << "; " << repeated << " identical repeated " << (repeated == 1 ? "record" : "records") << " removed";
  return o.str();
}

JournalIndex index_journal(const std::string& path, const JournalScope& scope) {
  JournalIndex out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::string line;
  std::uint64_t offset = 0;
  bool first = true;
  std::map<std::uint64_t, std::uint64_t> conflicts;  // run -> its records
  std::map<std::uint64_t, std::uint64_t> copies;     // run -> identical repeats of its record so far
  for (LineRead lr; (lr = next_line(in, line)).bytes > 0;) {
    const std::uint64_t start = offset;
    offset += lr.bytes;
    if (!lr.complete) {
      out.torn_tail = true;
      break;
    }
    if (std::exchange(first, false) && is_header(line)) continue;
    RunRecord r;
    std::uint32_t check = 0;
    if (lr.overlong || !parse_checked(line, r, check)) {
      ++out.failed_check;
    } else if (!scope.contains(r.run)) {
      ++out.out_of_scope;
    } else if (auto c = conflicts.find(r.run); c != conflicts.end()) {
      ++c->second;
    } else if (auto [it, fresh] = out.records.emplace(r.run, JournalIndex::Entry{start, check}); !fresh) {
      if (it->second.check == check) {
        ++copies[r.run];  // the same bytes (a CRC of the same record): harmless
      } else {
        const auto c = copies.find(r.run);  // its repeats are records of a conflicting run now
        conflicts.emplace(r.run, 2 + (c == copies.end() ? 0 : c->second));
        if (c != copies.end()) copies.erase(c);
        out.records.erase(it);
      }
    }
  }
  for (const auto& [run, n] : copies) out.repeated += n;
  for (const auto& [run, n] : conflicts) {
    out.conflicting.push_back(run);
    out.conflicting_records += n;
  }
  return out;
}

void for_each_record(const std::string& path, const std::map<std::uint64_t, JournalIndex::Entry>& records,
                     const std::function<void(const RunRecord&)>& f) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the journal");
  std::string line;
  for (const auto& [id, entry] : records) {
    in.clear();
    in.seekg(static_cast<std::streamoff>(entry.offset));
    RunRecord r;
    std::uint32_t check = 0;
    const LineRead lr = next_line(in, line);
    if (!lr.complete || lr.overlong || !parse_checked(line, r, check) || check != entry.check || r.run != id)
      throw std::runtime_error(path + ": the journal changed while it was being read (run " + std::to_string(id) + ")");
    f(r);
  }
}

std::map<std::uint64_t, RunRecord> read_journal(const std::string& path, const JournalScope& scope) {
  std::map<std::uint64_t, RunRecord> out;
  const JournalIndex index = index_journal(path, scope);  // empty if the journal does not exist
  for_each_record(path, index.records, [&](const RunRecord& r) { out[r.run] = r; });
  return out;
}

std::string journal_header(const std::string& campaign_key) { return std::string(kHeaderTag) + "\t" + campaign_key + "\n"; }

void check_journal_header(const std::string& path, const std::string& campaign_key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the journal (" + std::strerror(errno) + ")");
  std::string first;
  next_line(in, first);
  if (first == journal_header(campaign_key)) return;
  if (first.rfind("H\t", 0) == 0)
    throw std::runtime_error(path + " was written by an older footprint, without a check per record; it cannot be "
                             "resumed safely: remove it (and the results file beside it) and run the campaign afresh");
  if (first.rfind("FPJ3\t", 0) == 0)
    throw std::runtime_error(path + " was written by an older footprint, without the command link of each run; it cannot "
                             "be resumed: remove it (and the results file beside it) and run the campaign afresh");
  if (first.rfind("FPJ2\t", 0) == 0)
    throw std::runtime_error(path + " was written by an older footprint, without the FTS rule of each run; it cannot be "
                             "resumed: remove it (and the results file beside it) and run the campaign afresh");
  throw std::runtime_error(path + " belongs to another campaign (different spec, mission, runs, seed or shard) or is "
                           "not a footprint journal");
}

void compact_journal(const std::string& path, const JournalIndex& index, const std::string& rejected_path) {
  std::set<std::uint64_t> keep;
  for (const auto& [id, e] : index.records) keep.insert(e.offset);
  const std::string temporary = path + ".compact";
  std::filesystem::remove(temporary);  // a leftover (or a link planted there) is not written through
  const auto fail = [&](const std::string& what, int err) {
    std::filesystem::remove(temporary);
    throw std::runtime_error(path + ": cannot compact the journal (" + what + ": " + std::strerror(err) + "); it is unchanged");
  };
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("reading it", errno);
    File out(std::fopen(temporary.c_str(), "wb"), &std::fclose);
    if (!out) fail(temporary, errno);
    File rejected(std::fopen(rejected_path.c_str(), "ab"), &std::fclose);
    if (!rejected) fail(rejected_path, errno);
    std::string line;
    std::uint64_t offset = 0;
    bool first = true;
    for (LineRead lr; (lr = next_line(in, line)).bytes > 0; first = false) {
      if (!lr.complete) break;  // a torn tail is neither kept nor worth keeping
      std::FILE* to = (first && is_header(line)) || keep.count(offset) ? out.get() : rejected.get();
      offset += lr.bytes;
      if (lr.overlong) line += '\n';  // kept aside cut to kMaxLine
      if (std::fwrite(line.data(), 1, line.size(), to) != line.size()) fail(to == out.get() ? temporary : rejected_path, errno);
    }
    if (std::fflush(out.get()) != 0 || ::fsync(fileno(out.get())) != 0) fail(temporary, errno);
    if (std::fflush(rejected.get()) != 0) fail(rejected_path, errno);
    if (std::fclose(out.release()) != 0) fail(temporary, errno);
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) fail("renaming " + temporary, ec.value());
}

JournalWriter::JournalWriter(const std::string& path) : path_(path) {
  // Cut a torn last line (a kill in the middle of a write) before appending: find the last
  // newline from the end, without reading the whole journal.
  if (std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
    std::uint64_t keep = 0;
    char block[4096];
    for (std::uint64_t end = size; end > 0 && keep == 0;) {
      const std::uint64_t begin = end > sizeof block ? end - sizeof block : 0;
      in.seekg(static_cast<std::streamoff>(begin));
      in.read(block, static_cast<std::streamsize>(end - begin));
      for (std::uint64_t i = end - begin; i-- > 0;)
        if (block[i] == '\n') {
          keep = begin + i + 1;
          break;
        }
      end = begin;
    }
    in.close();
    if (keep != size) std::filesystem::resize_file(path, keep);
  }
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw std::runtime_error(path + ": cannot open the journal (" + std::strerror(errno) + ")");
}

JournalWriter::~JournalWriter() {
  if (file_) {
    try {
      flush();
    } catch (const std::exception&) {  // the error was reported by the flush the caller made
    }
    std::fclose(file_);
  }
}

void JournalWriter::append(const RunRecord& r) {
  const std::string line = journal_line(r);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size())
    throw std::runtime_error(path_ + ": cannot write the journal (" + std::strerror(errno) +
                             "); the runs recorded before are kept, continue with --resume");
}

void JournalWriter::flush() {
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0)
    throw std::runtime_error(path_ + ": cannot write the journal (" + std::strerror(errno) +
                             "); the runs recorded before are kept, continue with --resume");
}

}  // namespace fp::scenarios
