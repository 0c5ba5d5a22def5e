// The tracking CSV reader: a straight climb near the surface read back exactly (ECEF, velocity,
// attitude; ECI with its epoch), and every bad table refused with its line: no or an unknown
// frame, ECI without an epoch, header defects, partial column groups, a short row, a cell that
// is no number or NaN, duplicate and decreasing times, a quaternion that is not unit, positions
// in km, velocities in km/s; gaps kept as breaks.
#include <catch2/catch.hpp>

#include <sstream>

#include "tracking/tracking_csv.hpp"

using namespace fp::tracking;
using Catch::Contains;

namespace {

/// x = (6 400 km, 0, 0) + (0, 1000, 500) m/s * t at 1 Hz, in the file's units.
std::string table(const std::string& head = "# frame: ecef\n", double position_unit = 1.0, double speed_unit = 1.0,
                  bool attitude = true, int rows = 20) {
  std::ostringstream s;
  s << head << "time,x,y,z,vx,vy,vz" << (attitude ? ",qw,qx,qy,qz" : "") << "\n";
  for (int i = 0; i < rows; ++i) {
    s << i << "," << 6.4e6 * position_unit << "," << 1000.0 * i * position_unit << "," << 500.0 * i * position_unit << ","
      << 0 << "," << 1000 * speed_unit << "," << 500 * speed_unit;
    if (attitude) s << ",0.5,0.5,0.5,0.5";
    s << "\n";
  }
  return s.str();
}

std::string error_of(const std::string& text) {
  try {
    parse_tracking_csv(text, "t.csv");
  } catch (const TrackError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a tracking table reads back exactly, in its frame") {
  const StateTrack t = parse_tracking_csv(table(), "t.csv");
  REQUIRE(t.time.size() == 20);
  CHECK(t.frame == TrackFrame::ecef);
  CHECK_FALSE(t.epoch);
  CHECK(t.position[7].y() == 7000.0);
  CHECK(t.velocity[7].z() == 500.0);
  REQUIRE(t.attitude.size() == 20);
  CHECK(t.attitude[3].w() == 0.5);
  CHECK(t.gaps.empty());
  const StateTrack e = parse_tracking_csv(table("# frame: eci\n# epoch: 2016-03-04T23:35:00Z\n", 1, 1, false), "e.csv");
  CHECK(e.frame == TrackFrame::eci);
  REQUIRE(e.epoch);
  CHECK(e.epoch->utc1 + e.epoch->utc2 == Approx(2457452.482638889).epsilon(1e-12));  // JD of 2016-03-04 23:35 UTC
  CHECK(e.attitude.empty());
}

TEST_CASE("bad tracking tables are refused, naming the line") {
  CHECK_THAT(error_of(table("")), Contains("no '# frame: ecef' or '# frame: eci' line"));
  CHECK_THAT(error_of(table("# frame: topo\n")), Contains("t.csv:1: frame 'topo' is not ecef or eci"));
  CHECK_THAT(error_of(table("# frame: eci\n")), Contains("needs '# epoch: <UTC>'"));
  CHECK_THAT(error_of(table("# frame: eci\n# epoch: yesterday\n")), Contains("t.csv:2: epoch 'yesterday'"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y\n"), Contains("no 'z' column"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z,speed\n"), Contains("unknown column 'speed'"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z,x\n"), Contains("column 'x' twice"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z,vx,vy\n"), Contains("all of vx, vy, vz or none"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z,qw\n"), Contains("all of qw, qx, qy, qz or none"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z\n0,6.4e6,0,0\n1,6.4e6,0\n"), Contains("t.csv:4: 3 cells, the header has 4"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z\n0,6.4e6,0,0\n1,6.4e6,abc,0\n"), Contains("column y: 'abc' is not a finite number"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z\n0,6.4e6,0,0\n1,6.4e6,nan,0\n"), Contains("'nan' is not a finite number"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z\n0,6.4e6,0,0\n0,6.4e6,1,0\n"), Contains("t.csv:4: time 0 s repeats"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z\n1,6.4e6,0,0\n0,6.4e6,1,0\n"), Contains("comes before"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z\n0,6.4e6,0,0\n"), Contains("1 rows; at least 2"));
  CHECK_THAT(error_of("# frame: ecef\ntime,x,y,z,qw,qx,qy,qz\n0,6.4e6,0,0,1,1,0,0\n"), Contains("the quaternion's norm is 1.414"));
  CHECK_THAT(error_of(table("# frame: ecef\n", 1e-3, 1e-3)), Contains("positions are in m"));
  CHECK_THAT(error_of(table("# frame: ecef\n", 1, 1e-3)), Contains("the units cannot be right"));
  CHECK_THAT(error_of("# frame: ecef\n"), Contains("no header line"));
}

TEST_CASE("a span without rows longer than max_gap is a gap") {
  const StateTrack t = parse_tracking_csv("# frame: ecef\ntime,x,y,z\n0,6.4e6,0,0\n1,6.4e6,10,0\n30,6.4e6,300,0\n", "g.csv");
  REQUIRE(t.gaps.size() == 1);
  CHECK(t.gaps[0].start == 1.0);
  CHECK(t.gaps[0].end == 30.0);
  CHECK(t.velocity.empty());
}
