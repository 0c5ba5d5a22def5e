#pragma once
/// \file
/// First crossing of a time-tagged ground trace (e.g. the IIP trace) with a polyline on the
/// ground (a destruct line or impact limit line, DESIGN.md sect. 5). Both are joined by WGS84
/// geodesics. Two segments are intersected on the ellipsoid with the gnomonic iteration of
/// C. F. F. Karney, "Algorithms for geodesics", J. Geodesy 87, 43-55 (2013), sect. 8: in the
/// ellipsoidal gnomonic projection (GeographicLib::Gnomonic) geodesics through the centre are
/// straight, so projecting about the current estimate, intersecting the straight chords and
/// recentring converges to the true intersection (to 1 um here). Segments must be shorter than
/// about 10 000 km (the projection covers less than a hemisphere).
#include <cstddef>
#include <optional>
#include <vector>

#include "analysis/geo.hpp"

namespace fp::analysis {

struct TracePoint {
  double time = 0;  ///< s
  GeoPoint point;
};

struct LineCrossing {
  double time = 0;             ///< s, interpolated linearly in distance along the trace segment
  GeoPoint point;              ///< where the trace meets the line
  std::size_t trace_segment = 0;  ///< between trace[k] and trace[k + 1]
  std::size_t line_segment = 0;   ///< between line[m] and line[m + 1]
};

/// The earliest crossing of `trace` (in its order, times non-decreasing) with `line`, or none.
/// Touching a vertex counts as a crossing.
std::optional<LineCrossing> first_crossing(const std::vector<TracePoint>& trace,
                                           const std::vector<GeoPoint>& line);

}  // namespace fp::analysis
