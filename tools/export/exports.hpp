#pragma once
/// \file
/// Exports of an assessment (read back from ANALYSIS.h5 by output::read_analysis) for GIS
/// tools: KML 2.2 (Google Earth), GeoJSON (RFC 7946, QGIS) and a CSV of the impacts.
/// Layers, in this order, as KML folders and as the GeoJSON property `layer`:
///   impacts         one point per impact (KML: icon shape by class, colour by failure time)
///   ellipses        one polygon per group and sigma level
///   contours        one (multi)polygon per group and containment fraction, holes kept
///   ship_hazard     the 97 % contours of normal-flight debris, one per class
///   iip_trace       the nominal IIP trace (a multi-line where it is interrupted by orbit)
///   ground_track    the nominal vehicle ground track
///   destruct_lines  one line per destruct line, with its label
///   iip_crossings   where the IIP trace first crosses each destruct line
///   launch_site     the first nominal sample
///   risk_points     the individual-risk points with their risk
///   stations        with a link config: its ground stations, with their minimum elevation
///   station_coverage  each station's coverage ring per vehicle height (link/coverage.hpp):
///                   inside it the station sees a vehicle at that height above its mask
///   relays          the relay satellites' sub-satellite points at the epoch
/// Empty layers are left out. Coordinates lon, lat (deg, longitudes in [-180, 180], 7
/// decimals); rings closed; outer rings counter-clockwise, holes clockwise.
#include <iosfwd>

#include "assessment/assessment.hpp"
#include "link/link_system.hpp"

namespace fp::exports {

/// The range's radio sites on the map: a link config's stations and relays, and the vehicle
/// heights (m) of the stations' coverage rings.
struct RangeLayers {
  const link::LinkSystem* links = nullptr;  ///< none: no range layers
  std::vector<double> heights;
};

void write_kml(std::ostream& out, const assessment::Assessment& a, const RangeLayers& range = {});
void write_geojson(std::ostream& out, const assessment::Assessment& a, const RangeLayers& range = {});
/// One row per impact: run, class, mode, window, failure_time_s (empty: none), impact_time_s,
/// weight, latitude_deg, longitude_deg, kinetic_energy_J, mass_kg, casualty_area_m2, counted,
/// downrange_m, crossrange_m (RFC 4180 quoting).
void write_csv(std::ostream& out, const assessment::Assessment& a);

}  // namespace fp::exports
