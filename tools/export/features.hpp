#pragma once
/// Internal to fp_export: the assessment as a list of map features, rendered by the KML and
/// GeoJSON writers (exports.hpp lists the layers).
#include <string>
#include <variant>
#include <vector>

#include "assessment/assessment.hpp"
#include "export/exports.hpp"

namespace fp::exports::detail {

using Ring = std::vector<analysis::GeoPoint>;  ///< open: the writers close it

constexpr int kTimeBins = 8;  ///< failure-time colour bins of the impacts (KML styles)

struct Property {
  std::string key;
  std::variant<std::string, double> value;  ///< a non-finite number is written as null / ""
};

struct Feature {
  enum class Kind { point, lines, polygons };
  std::string layer, name;
  std::string style;  ///< KML style id
  Kind kind = Kind::point;
  analysis::GeoPoint point;                   ///< point
  std::vector<Ring> lines;                    ///< lines: each a polyline
  std::vector<std::vector<Ring>> polygons;    ///< polygons: outer ring (CCW) then holes (CW)
  std::vector<Property> properties;
};

/// The features of every layer, in layer order.
std::vector<Feature> features(const assessment::Assessment& a, const ExportOptions& options = {});
/// options.selection, or select_impacts(a, options.points) when it is unset.
ImpactSelection selection_for(const assessment::Assessment& a, const ExportOptions& options);

/// The earliest and latest finite failure time of the impacts (s; lo > hi when none).
struct TimeRange {
  double lo = 0, hi = 0;
};
TimeRange failure_time_range(const assessment::Assessment& a);
/// Failure-time colour bin: 0..bins-1 from range.lo to range.hi, `bins` for none.
int time_bin(const TimeRange& range, double failure_time, int bins);

}  // namespace fp::exports::detail
