#pragma once
/// \file
/// Where a ground station can see a vehicle: for a vehicle at a given height above the
/// ellipsoid, the locus of sub-vehicle points at which it stands exactly at the station's mask
/// elevation (the larger of its minimum elevation and its azimuth mask), found per azimuth along
/// the WGS84 geodesic from the station (GeographicLib::Geodesic, Karney 2013) by bisection on the
/// distance. Inside the ring the station sees a vehicle at that height (Earth blockage aside,
/// which a non-negative mask already excludes); a map of the range's command coverage.
#include <vector>

#include "earth/ellipsoid.hpp"
#include "link/link_budget.hpp"

namespace fp::link {

struct CoveragePoint {
  double azimuth = 0;            ///< rad from north through east, of the geodesic from the station
  double distance = 0;           ///< m along it to the sub-vehicle point
  earth::Geodetic point;         ///< the sub-vehicle point (altitude: the vehicle's height)
};

/// The ring for a vehicle `height` m above the ellipsoid, at `azimuths` equally spaced azimuths
/// from north. Empty if the station cannot see that height even overhead (height at or below
/// the station's own).
std::vector<CoveragePoint> coverage_ring(const GroundStation& station, double height, const earth::Ellipsoid& shape,
                                         int azimuths = 120);

}  // namespace fp::link
