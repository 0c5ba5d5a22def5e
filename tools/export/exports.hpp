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
/// Above ImpactPoints::max_points impacts, the impacts layer and the CSV carry a selection
/// (select_impacts): every impact of the runs with the largest weighted casualty area, and a uniform
/// random sample of the others, each feature's property `kept` saying which; the document says
/// how many of how many. The contours, ellipses and hazard areas stand for them all.
/// Empty layers are left out. Coordinates lon, lat (deg, longitudes in [-180, 180], 7
/// decimals); rings closed; outer rings counter-clockwise, holes clockwise.
#include <iosfwd>
#include <optional>

#include "assessment/assessment.hpp"
#include "link/link_system.hpp"

namespace fp::exports {

/// The range's radio sites on the map: a link config's stations and relays, and the vehicle
/// heights (m) of the stations' coverage rings.
struct RangeLayers {
  const link::LinkSystem* links = nullptr;  ///< none: no range layers
  std::vector<double> heights;
};

/// How many impacts the point outputs carry.
struct ImpactPoints {
  std::size_t max_points = 20000;  ///< every impact up to this many; 0: every impact always
  std::size_t worst_runs = 100;    ///< above it, these runs keep all their impacts
};

/// The impacts an export carries, in the assessment's order.
struct ImpactSelection {
  enum class Kept : char { all, worst_run, sample };
  std::vector<std::size_t> impacts;  ///< indices into Assessment::impacts, ascending
  std::vector<Kept> kept;            ///< per selected impact
  std::size_t total = 0;             ///< impacts in the assessment
  std::size_t worst_runs = 0;        ///< runs kept whole
  double sample_fraction = 1;        ///< of the other impacts, the share sampled
  bool sampled() const { return impacts.size() < total; }
};
const char* to_string(ImpactSelection::Kept k);
/// What the outputs say of the impacts: "all N impacts", or how many of how many and how chosen.
std::string impact_note(const ImpactSelection& s);

/// Every impact up to points.max_points; above, every impact of the (up to) points.worst_runs
/// runs with the largest weighted casualty area, the run's weight times its counted impacts'
/// A_c (then weight, then run id; at most half the budget), and of the others a uniform sample
/// of the rest of the budget: those with the least splitmix64 hash of their index (the same
/// selection every time).
ImpactSelection select_impacts(const assessment::Assessment& a, const ImpactPoints& points = {});

struct ExportOptions {
  RangeLayers range;
  ImpactPoints points;
  /// select_impacts(a, points) made once by a caller that writes several files; unset: each
  /// writer makes it.
  std::optional<ImpactSelection> selection;
};

void write_kml(std::ostream& out, const assessment::Assessment& a, const ExportOptions& options = {});
void write_geojson(std::ostream& out, const assessment::Assessment& a, const ExportOptions& options = {});
/// One row per selected impact: run, class, mode, window, failure_time_s (empty: none),
/// impact_time_s, weight, latitude_deg, longitude_deg, kinetic_energy_J, mass_kg,
/// casualty_area_m2, counted, downrange_m, crossrange_m, kept (RFC 4180 quoting).
void write_csv(std::ostream& out, const assessment::Assessment& a, const ExportOptions& options = {});

}  // namespace fp::exports
