#include "scenarios/journal.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fp::scenarios {
namespace {

std::string clean(std::string s) {
  for (char& c : s)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return s.empty() ? "-" : s;
}

void put(std::ostringstream& o, double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  o << '\t' << b;
}

}  // namespace

std::string journal_line(const RunRecord& r) {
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
  o << '\t' << r.dispersed.size();
  for (double v : r.dispersed) put(o, v);
  o << '\t' << r.impacts.size();
  for (const Impact& im : r.impacts) {
    o << "\tI\t" << static_cast<int>(im.body) << '\t' << im.body_id << '\t' << clean(im.body_name);
    for (double v : {im.t, im.latitude, im.longitude, im.r_g.x(), im.r_g.y(), im.r_g.z(), im.speed,
                     im.flight_path_angle, im.mass, im.kinetic_energy, im.ballistic_coefficient, im.area})
      put(o, v);
  }
  o << "\tE\n";
  return o.str();
}

bool parse_journal_line(const std::string& line, RunRecord& r) {
  if (line.size() < 4 || line.compare(line.size() - 3, 3, "\tE\n") != 0) return false;
  std::istringstream in(line.substr(0, line.size() - 1));
  std::string tok;
  auto next = [&]() -> std::string& {
    if (!std::getline(in, tok, '\t')) throw std::runtime_error("torn");
    return tok;
  };
  auto num = [&]() { return std::stod(next()); };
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

std::map<std::uint64_t, std::uint64_t> index_journal(const std::string& path) {
  std::map<std::uint64_t, std::uint64_t> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::string line;
  std::uint64_t offset = 0;
  while (std::getline(in, line)) {
    const std::uint64_t start = offset;
    offset += line.size() + 1;
    if (in.eof()) break;  // no newline: a torn last line
    line += '\n';
    RunRecord r;
    if (parse_journal_line(line, r)) out[r.run] = start;
  }
  return out;
}

void for_each_record(const std::string& path, const std::map<std::uint64_t, std::uint64_t>& index,
                     const std::function<void(const RunRecord&)>& f) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the journal");
  std::string line;
  for (const auto& [id, offset] : index) {
    in.seekg(static_cast<std::streamoff>(offset));
    RunRecord r;
    if (!std::getline(in, line) || !parse_journal_line(line + '\n', r) || r.run != id)
      throw std::runtime_error(path + ": the journal changed while it was being read (run " + std::to_string(id) + ")");
    f(r);
  }
}

std::map<std::uint64_t, RunRecord> read_journal(const std::string& path) {
  std::map<std::uint64_t, RunRecord> out;
  const auto index = index_journal(path);  // empty if the journal does not exist
  if (!index.empty()) for_each_record(path, index, [&](const RunRecord& r) { out[r.run] = r; });
  return out;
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
    flush();
    std::fclose(file_);
  }
}

void JournalWriter::append(const RunRecord& r) {
  const std::string line = journal_line(r);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size())
    throw std::runtime_error(path_ + ": cannot write the journal");
}

void JournalWriter::flush() {
  std::fflush(file_);
  ::fsync(fileno(file_));
}

}  // namespace fp::scenarios
