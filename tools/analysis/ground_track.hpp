#pragma once
/// \file
/// Downrange and crossrange of impacts relative to a nominal ground track: a polyline of
/// geodetic vertices joined by WGS84 geodesics.
#include <cstddef>
#include <vector>

#include <GeographicLib/GeodesicLine.hpp>

#include "analysis/geo.hpp"

namespace fp::analysis {

/// Where a point lies relative to a track.
struct TrackPosition {
  double downrange = 0;   ///< m along the track from its first vertex to the foot point
  double crossrange = 0;  ///< m, geodesic distance foot -> point; positive right of the track
  GeoPoint foot;          ///< nearest point of the track
  std::size_t segment = 0;  ///< index of the segment holding the foot
};

/// A nominal ground track: at least two distinct vertices joined by geodesics, prepared once.
class GroundTrack {
 public:
  /// Throws std::invalid_argument for fewer than two distinct vertices.
  explicit GroundTrack(const std::vector<GeoPoint>& vertices);
  double length() const { return length_; }  ///< m

  /// The nearest point of the track to p along geodesics. The foot on a segment is where the
  /// geodesic to p meets the track at a right angle, found by iterating the spherical
  /// along-track step atan2(sin(d/R) cos(alpha), cos(d/R)) on the ellipsoid (d the distance to
  /// p, alpha the angle between the track and the direction to p) until it is below 1 um. The
  /// first segment extends backwards and the last forwards, so points before the start have
  /// negative downrange and points past the end more than the track length. Segments that the
  /// triangle inequality (d_a + d_b - L) / 2 puts beyond the best so far are skipped, with the
  /// chords to the segment's ends for d_a and d_b (a chord is never longer than a surface path,
  /// so the bound still holds; a chord costs a few ns where a geodesic costs a microsecond, and
  /// a track has hundreds of vertices); the segment with the least bound is tried first, so that
  /// the bound prunes from the start. Between equally near feet, the first segment's.
  TrackPosition position(const GeoPoint& p) const;

 private:
  struct Segment {
    GeographicLib::GeodesicLine line;
    double length;  // m
    double start;   // m, downrange of its first vertex
    std::size_t index;  // segment index in the original vertex list
  };
  std::vector<Segment> segments_;
  std::vector<GeoPoint> ends_;  // first vertex of each segment, then the last vertex
  std::vector<Eigen::Vector3d> end_points_;  // their ECEF points on the ellipsoid (m)
  double length_ = 0;
};

/// GroundTrack(track).position(p).
TrackPosition track_position(const std::vector<GeoPoint>& track, const GeoPoint& p);

/// Extremes of downrange and signed crossrange (m) of a group of points.
struct TrackExtent {
  double min_downrange = 0, max_downrange = 0;
  double min_crossrange = 0, max_crossrange = 0;  ///< most left (negative), most right
};
TrackExtent track_extent(const GroundTrack& track, const std::vector<GeoPoint>& points);

}  // namespace fp::analysis
