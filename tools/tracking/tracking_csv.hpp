#pragma once
/// Tracking tables (radar, GPS, or a simulator's output) as CSV: comment lines `# frame: ecef`
/// or `# frame: eci` (required: the frame of the positions, velocities and attitude; ECI is
/// GCRS/J2000) and `# epoch: 2016-03-04T23:35:00Z` (UTC of time 0; required for ECI), then a
/// header naming the columns in any order: `time` (s), `x y z` (m), optionally `vx vy vz`
/// (m/s) and `qw qx qy qz` (the attitude of the body in the frame: the rotation taking body
/// axes to the frame's), then one row per sample. Every value is checked as it is read.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "time/epoch.hpp"
#include "tracking/webcast_telemetry.hpp"

namespace fp::tracking {

enum class TrackFrame { ecef, eci };

struct StateTrack {
  TrackFrame frame = TrackFrame::ecef;
  std::optional<time::Epoch> epoch;           ///< UTC of time 0 (given or not)
  std::vector<double> time;                   ///< s, strictly increasing
  std::vector<Eigen::Vector3d> position;      ///< m
  std::vector<Eigen::Vector3d> velocity;      ///< m/s; empty when the table has none
  std::vector<Eigen::Quaterniond> attitude;   ///< unit; empty when the table has none
  std::vector<Gap> gaps;                      ///< spans longer than max_gap without a row
};

struct CsvOptions {
  double max_gap = 5.0;  ///< s
};

/// Throws TrackError naming the file, line and column for: no frame or an unknown one, ECI
/// without an epoch, a malformed epoch, a header without time/x/y/z or with a column twice, an
/// unknown column, a partial velocity or quaternion group, a row with the wrong number of cells,
/// a cell that is not a finite number, times not strictly increasing, fewer than 2 rows, a
/// quaternion whose norm is not 1 (within 1e-3; it is normalised), and units that cannot be
/// right: a position whose distance from the Earth's centre is below 6 000 km or beyond 10^6 km
/// (km read as m gives 6.4 m), or velocities that disagree with the positions' differences by a
/// factor of more than 2 over the whole table (km/s read as m/s).
StateTrack read_tracking_csv(const std::string& path, const CsvOptions& options = {});
StateTrack parse_tracking_csv(const std::string& text, const std::string& name, const CsvOptions& options = {});

}  // namespace fp::tracking
