// The webcast telemetry reader: the bundled SES-9 file read into SI values, checked against the
// figures its README states independently (32 239 samples from T+0 to T+1935 s, MECO at 161 s
// at 2 312 m/s and 64.95 km, the coast gap after SECO-1); every kind of bad input refused with
// a message naming the place: malformed JSON, a missing key, unequal lengths, null (NaN), a
// duplicate or decreasing time, a negative speed, too few samples, an altitude in metres and a
// speed in km/s (the units check).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tracking/webcast_telemetry.hpp"

using namespace fp::tracking;
using Catch::Contains;

namespace {

std::string error_of(const std::string& json) {
  try {
    parse_webcast_telemetry(json, "t.json");
  } catch (const TrackError& e) {
    return e.what();
  }
  return "no error";
}

/// A steady climb at 1 km/s along a 30 deg flight path, sampled at 1 Hz, in the file's units.
std::string climb(double altitude_unit = 1e-3, double speed_unit = 1.0) {
  std::ostringstream t, v, h;
  for (int i = 0; i < 60; ++i) {
    t << (i ? "," : "") << i;
    v << (i ? "," : "") << 1000.0 * speed_unit;
    h << (i ? "," : "") << 500.0 * i * altitude_unit;
  }
  return "{\"time\": [" + t.str() + "], \"velocity\": [" + v.str() + "], \"altitude\": [" + h.str() + "]}";
}

}  // namespace

TEST_CASE("the SES-9 webcast telemetry reads into SI values as its README describes it") {
  const SpeedAltitudeTrack t = read_webcast_telemetry(FOOTPRINT_SOURCE_DIR "/data/telemetry/falcon9-ses9/raw.json");
  REQUIRE(t.time.size() == 32239);
  CHECK(t.time.front() == 0.0);
  CHECK(t.time.back() == Approx(1934.766));
  const auto meco = std::lower_bound(t.time.begin(), t.time.end(), 161.0) - t.time.begin();
  CHECK(t.speed[static_cast<std::size_t>(meco)] == Approx(2312).margin(2.0));          // display steps of 1 km/h
  CHECK(t.altitude[static_cast<std::size_t>(meco)] == Approx(64950).margin(100.0));   // 0.1 km steps
  REQUIRE(t.gaps.size() == 1);  // the webcast's cut after SECO-1
  CHECK(t.gaps[0].start == Approx(704.933));
  CHECK(t.gaps[0].end - t.gaps[0].start == Approx(840.5));
}

TEST_CASE("a synthetic climb reads back exactly; its units are checked against each other") {
  const SpeedAltitudeTrack t = parse_webcast_telemetry(climb(), "climb");
  CHECK(t.time.size() == 60);
  CHECK(t.altitude[10] == Approx(5000.0));
  CHECK(t.speed[10] == 1000.0);
  CHECK(t.gaps.empty());
  CHECK_THAT(error_of(climb(1.0)), Contains("the units cannot be right") && Contains("altitude in metres"));
  CHECK_THAT(error_of(climb(1e-3, 1e-3)), Contains("the units cannot be right"));
}

TEST_CASE("bad webcast telemetry is refused, naming the place") {
  CHECK_THAT(error_of("{\"time\": [0, 1], \"velocity\": [0, 1]"), Contains("not valid JSON at byte"));
  CHECK_THAT(error_of("[1, 2]"), Contains("expected a JSON object"));
  CHECK_THAT(error_of("{\"time\": [0, 1], \"velocity\": [0, 1]}"), Contains("no \"altitude\" array"));
  CHECK_THAT(error_of("{\"time\": [0, 1], \"velocity\": 3, \"altitude\": [0, 0]}"), Contains("\"velocity\" is not an array"));
  CHECK_THAT(error_of("{\"time\": [0, 1, 2], \"velocity\": [0, 1], \"altitude\": [0, 0, 0]}"), Contains("have 3, 2 and 3 entries"));
  CHECK_THAT(error_of("{\"time\": [0, 1], \"velocity\": [0, NaN], \"altitude\": [0, 0]}"), Contains("not valid JSON"));
  CHECK_THAT(error_of("{\"time\": [0, 1], \"velocity\": [0, null], \"altitude\": [0, 0]}"), Contains("velocity[1] is null"));
  CHECK_THAT(error_of("{\"time\": [0, \"1\"], \"velocity\": [0, 1], \"altitude\": [0, 0]}"), Contains("time[1] is \"1\", not a number"));
  CHECK_THAT(error_of("{\"time\": [0, 1, 1], \"velocity\": [0, 1, 2], \"altitude\": [0, 0, 0]}"), Contains("time[2] = 1 s repeats time[1]"));
  CHECK_THAT(error_of("{\"time\": [0, 2, 1], \"velocity\": [0, 1, 2], \"altitude\": [0, 0, 0]}"), Contains("time[2] = 1 s comes before"));
  CHECK_THAT(error_of("{\"time\": [0, 1], \"velocity\": [0, -1], \"altitude\": [0, 0]}"), Contains("velocity[1] = -1 m/s is negative"));
  CHECK_THAT(error_of("{\"time\": [0], \"velocity\": [0], \"altitude\": [0]}"), Contains("1 samples; at least 2"));
  CHECK_THAT(error_of("{\"time\": [0, 1], \"velocity\": [0, 1], \"altitude\": [0, -5]}"), Contains("below -1 km"));
  CHECK_THAT(std::string([] {
               try {
                 read_webcast_telemetry("/nonexistent/raw.json");
               } catch (const TrackError& e) {
                 return std::string(e.what());
               }
               return std::string("no error");
             }()),
             Contains("/nonexistent/raw.json: cannot be read"));
}

TEST_CASE("a span without samples longer than max_gap is a gap, never bridged") {
  const std::string json = "{\"time\": [0, 1, 2, 30, 31], \"velocity\": [0, 10, 20, 20, 20], \"altitude\": [0, 0, 0.01, 0.5, 0.52]}";
  const SpeedAltitudeTrack t = parse_webcast_telemetry(json, "gap");
  REQUIRE(t.gaps.size() == 1);
  CHECK(t.gaps[0].start == 2.0);
  CHECK(t.gaps[0].end == 30.0);
  WebcastOptions wide;
  wide.max_gap = 60;
  CHECK(parse_webcast_telemetry(json, "gap", wide).gaps.empty());
}
