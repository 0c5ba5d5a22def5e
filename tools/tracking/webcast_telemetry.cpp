#include "tracking/webcast_telemetry.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "tracking/text_file.hpp"

namespace fp::tracking {
namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::vector<double> numbers(const nlohmann::json& doc, const std::string& key, const std::string& name) {
  if (!doc.contains(key)) throw TrackError(name + ": no \"" + key + "\" array (expected {\"time\": [s], \"velocity\": [m/s], \"altitude\": [km]})");
  const nlohmann::json& a = doc.at(key);
  if (!a.is_array()) throw TrackError(name + ": \"" + key + "\" is not an array of numbers");
  std::vector<double> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // nlohmann reads NaN and infinity as null (JSON has neither); a string or object is no number.
    if (!a[i].is_number())
      throw TrackError(name + ": " + key + "[" + std::to_string(i) + "] is " + (a[i].is_null() ? "null (or NaN)" : a[i].dump()) +
                       ", not a number");
    const double v = a[i].get<double>();
    if (!std::isfinite(v)) throw TrackError(name + ": " + key + "[" + std::to_string(i) + "] is not finite");
    out.push_back(v);
  }
  return out;
}

/// Over any 10 s the altitude cannot change by more than the distance flown (plus the display's
/// quantisation: 0.1 km at each end, 1 km/h over the span).
void check_units(const SpeedAltitudeTrack& t, const std::string& name) {
  constexpr double window = 10.0, altitude_step = 100.0, speed_step = 1.0 / 3.6;
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    while (j + 1 < t.time.size() && t.time[j] - t.time[i] < window) ++j;
    if (j <= i) break;
    // Not across a gap: its end points bound nothing between them.
    bool gap = false;
    for (const Gap& g : t.gaps) gap = gap || (g.start >= t.time[i] && g.end <= t.time[j]);
    if (gap) continue;
    double flown = 0;
    for (std::size_t k = i; k < j; ++k) flown += 0.5 * (t.speed[k] + t.speed[k + 1]) * (t.time[k + 1] - t.time[k]);
    const double climb = std::abs(t.altitude[j] - t.altitude[i]);
    const double bound = 1.02 * flown + 2 * altitude_step + speed_step * (t.time[j] - t.time[i]);
    if (climb > bound)
      throw TrackError(name + ": the altitude changes by " + number(climb / 1e3) + " km from t = " + number(t.time[i]) + " to " +
                       number(t.time[j]) + " s, but the speed covers only " + number(flown / 1e3) +
                       " km: the units cannot be right (the format wants altitude in km and velocity in m/s; an altitude in "
                       "metres or a speed in km/s gives this)");
    if (j + 1 >= t.time.size()) break;
  }
}

}  // namespace

SpeedAltitudeTrack parse_webcast_telemetry(const std::string& json, const std::string& name, const WebcastOptions& options) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json);
  } catch (const nlohmann::json::parse_error& e) {
    throw TrackError(name + ": not valid JSON at byte " + std::to_string(e.byte) + " (" + e.what() + ")");
  }
  if (!doc.is_object()) throw TrackError(name + ": expected a JSON object {\"time\": [...], \"velocity\": [...], \"altitude\": [...]}");
  SpeedAltitudeTrack t;
  t.time = numbers(doc, "time", name);
  t.speed = numbers(doc, "velocity", name);
  std::vector<double> km = numbers(doc, "altitude", name);
  if (t.speed.size() != t.time.size() || km.size() != t.time.size())
    throw TrackError(name + ": time, velocity and altitude have " + std::to_string(t.time.size()) + ", " + std::to_string(t.speed.size()) +
                     " and " + std::to_string(km.size()) + " entries; a sample needs all three");
  if (t.time.size() < 2) throw TrackError(name + ": " + std::to_string(t.time.size()) + " samples; at least 2 are needed");
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    if (i > 0 && t.time[i] == t.time[i - 1])
      throw TrackError(name + ": time[" + std::to_string(i) + "] = " + number(t.time[i]) + " s repeats time[" + std::to_string(i - 1) +
                       "] (a duplicate sample)");
    if (i > 0 && t.time[i] < t.time[i - 1])
      throw TrackError(name + ": time[" + std::to_string(i) + "] = " + number(t.time[i]) + " s comes before time[" + std::to_string(i - 1) +
                       "] = " + number(t.time[i - 1]) + " s (times must increase)");
    if (t.speed[i] < 0) throw TrackError(name + ": velocity[" + std::to_string(i) + "] = " + number(t.speed[i]) + " m/s is negative (a speed)");
    if (km[i] < -1.0) throw TrackError(name + ": altitude[" + std::to_string(i) + "] = " + number(km[i]) + " km is below -1 km");
    t.altitude.push_back(km[i] * 1e3);
    if (i > 0 && t.time[i] - t.time[i - 1] > options.max_gap) t.gaps.push_back({t.time[i - 1], t.time[i]});
  }
  check_units(t, name);
  return t;
}

SpeedAltitudeTrack read_webcast_telemetry(const std::string& path, const WebcastOptions& options) {
  return parse_webcast_telemetry(read_text_file(path), path, options);
}

}  // namespace fp::tracking
