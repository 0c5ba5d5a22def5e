#include "tracking/tracking_csv.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "tracking/text_file.hpp"

namespace fp::tracking {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) out.push_back(trim(c));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

StateTrack parse_tracking_csv(const std::string& text, const std::string& name, const CsvOptions& options) {
  StateTrack t;
  std::optional<TrackFrame> frame;
  std::map<std::string, std::size_t> column;
  std::size_t width = 0;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& what) -> void { throw TrackError(name + ":" + std::to_string(number) + ": " + what); };
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string l = trim(line);
    if (l.empty()) continue;
    if (l[0] == '#') {
      const std::string body = trim(l.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string::npos) continue;  // a remark
      const std::string key = trim(body.substr(0, colon)), value = trim(body.substr(colon + 1));
      if (key == "frame") {
        if (value == "ecef") frame = TrackFrame::ecef;
        else if (value == "eci") frame = TrackFrame::eci;
        else fail("frame '" + value + "' is not ecef or eci");
      } else if (key == "epoch") {
        try {
          t.epoch = time::parse_utc(value);
        } catch (const std::exception& e) {
          fail("epoch '" + value + "': " + e.what());
        }
      }
      continue;
    }
    if (!header) {
      header = true;
      const std::vector<std::string> names = cells(l);
      static const std::array<const char*, 11> known = {"time", "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz"};
      for (std::size_t i = 0; i < names.size(); ++i) {
        bool ok = false;
        for (const char* k : known) ok = ok || names[i] == k;
        if (!ok) fail("unknown column '" + names[i] + "' (known: time, x, y, z, vx, vy, vz, qw, qx, qy, qz)");
        if (!column.emplace(names[i], i).second) fail("column '" + names[i] + "' twice");
      }
      for (const char* k : {"time", "x", "y", "z"})
        if (!column.count(k)) fail(std::string("the header has no '") + k + "' column");
      const std::size_t v = column.count("vx") + column.count("vy") + column.count("vz");
      const std::size_t q = column.count("qw") + column.count("qx") + column.count("qy") + column.count("qz");
      if (v != 0 && v != 3) fail("give all of vx, vy, vz or none");
      if (q != 0 && q != 4) fail("give all of qw, qx, qy, qz or none");
      width = names.size();
      if (!frame) fail("no '# frame: ecef' or '# frame: eci' line before the header");
      if (*frame == TrackFrame::eci && !t.epoch) fail("an ECI table needs '# epoch: <UTC>' before the header");
      continue;
    }
    const std::vector<std::string> row = cells(l);
    if (row.size() != width) fail(std::to_string(row.size()) + " cells, the header has " + std::to_string(width));
    auto value = [&](const char* key) {
      const std::string& c = row[column.at(key)];
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size() || !std::isfinite(v))
        fail(std::string("column ") + key + ": '" + c + "' is not a finite number");
      return v;
    };
    const double time = value("time");
    if (!t.time.empty() && time == t.time.back()) fail("time " + row[column.at("time")] + " s repeats the previous row's");
    if (!t.time.empty() && time < t.time.back()) fail("time " + row[column.at("time")] + " s comes before the previous row's");
    if (!t.time.empty() && time - t.time.back() > options.max_gap) t.gaps.push_back({t.time.back(), time});
    t.time.push_back(time);
    const Eigen::Vector3d r(value("x"), value("y"), value("z"));
    if (r.norm() < 6.0e6 || r.norm() > 1e9)
      fail("the position is " + std::to_string(r.norm()) + " m from the Earth's centre: positions are in m (6.4e6 at the surface)");
    t.position.push_back(r);
    if (column.count("vx")) t.velocity.emplace_back(value("vx"), value("vy"), value("vz"));
    if (column.count("qw")) {
      Eigen::Quaterniond q(value("qw"), value("qx"), value("qy"), value("qz"));
      if (std::abs(q.norm() - 1.0) > 1e-3) fail("the quaternion's norm is " + std::to_string(q.norm()) + ", not 1");
      t.attitude.push_back(q.normalized());
    }
  }
  if (!header) throw TrackError(name + ": no header line (time,x,y,z[,vx,vy,vz][,qw,qx,qy,qz])");
  if (t.time.size() < 2) throw TrackError(name + ": " + std::to_string(t.time.size()) + " rows; at least 2 are needed");
  t.frame = *frame;
  // Velocities against the positions' differences, over the whole table (not across gaps).
  if (!t.velocity.empty()) {
    double moved = 0, integrated = 0;
    for (std::size_t i = 1; i < t.time.size(); ++i) {
      const double dt = t.time[i] - t.time[i - 1];
      if (dt > options.max_gap) continue;
      moved += (t.position[i] - t.position[i - 1]).norm();
      integrated += 0.5 * (t.velocity[i] + t.velocity[i - 1]).norm() * dt;
    }
    if (moved > 1.0 && (integrated > 2 * moved || integrated < 0.5 * moved))
      throw TrackError(name + ": the velocities cover " + std::to_string(integrated) + " m where the positions move " +
                       std::to_string(moved) + " m: the units cannot be right (positions in m, velocities in m/s)");
  }
  return t;
}

StateTrack read_tracking_csv(const std::string& path, const CsvOptions& options) {
  return parse_tracking_csv(read_text_file(path), path, options);
}

}  // namespace fp::tracking
