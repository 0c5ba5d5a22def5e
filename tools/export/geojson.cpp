#include <ostream>
#include <string>

#include "export/exports.hpp"
#include "export/features.hpp"
#include "export/text.hpp"

namespace fp::exports {
namespace {

using detail::Feature;
using detail::json_string;

std::string position(const analysis::GeoPoint& p) { return "[" + detail::lon_lat(p, ",") + "]"; }

std::string line(const detail::Ring& points, bool close) {
  std::string s = "[";
  for (std::size_t k = 0; k < points.size(); ++k) s += (k ? "," : "") + position(points[k]);
  if (close && !points.empty()) s += "," + position(points.front());
  return s + "]";
}

std::string polygon(const std::vector<detail::Ring>& rings) {
  std::string s = "[";
  for (std::size_t k = 0; k < rings.size(); ++k) s += (k ? "," : "") + line(rings[k], true);
  return s + "]";
}

std::string geometry(const Feature& f) {
  switch (f.kind) {
    case Feature::Kind::point:
      return "{\"type\":\"Point\",\"coordinates\":" + position(f.point) + "}";
    case Feature::Kind::lines: {
      if (f.lines.size() == 1) return "{\"type\":\"LineString\",\"coordinates\":" + line(f.lines.front(), false) + "}";
      std::string s = "{\"type\":\"MultiLineString\",\"coordinates\":[";
      for (std::size_t k = 0; k < f.lines.size(); ++k) s += (k ? "," : "") + line(f.lines[k], false);
      return s + "]}";
    }
    case Feature::Kind::polygons: {
      if (f.polygons.size() == 1) return "{\"type\":\"Polygon\",\"coordinates\":" + polygon(f.polygons.front()) + "}";
      std::string s = "{\"type\":\"MultiPolygon\",\"coordinates\":[";
      for (std::size_t k = 0; k < f.polygons.size(); ++k) s += (k ? "," : "") + polygon(f.polygons[k]);
      return s + "]}";
    }
  }
  return "null";
}

}  // namespace

void write_geojson(std::ostream& o, const assessment::Assessment& a, const ExportOptions& given) {
  ExportOptions options = given;
  options.selection = detail::selection_for(a, given);  // once, for the header and the layer
  const std::string population = a.settings.population_kind();
  o << "{\"type\":\"FeatureCollection\",\"name\":" << json_string("footprint") << ",\"campaign\":"
    << json_string(a.campaign_name) << ",\"source_file\":" << json_string(a.source_file)
    << ",\"runs\":" << a.runs << ",\"run_weight\":" << detail::json_number(a.run_weight)
    << ",\"population\":" << json_string(population)
    << ",\"impacts\":" << json_string(impact_note(*options.selection)) << ",\n\"features\":[\n";
  const std::vector<Feature> fs = detail::features(a, options);
  for (std::size_t k = 0; k < fs.size(); ++k) {
    const Feature& f = fs[k];
    o << (k ? ",\n" : "") << "{\"type\":\"Feature\",\"properties\":{\"layer\":" << json_string(f.layer)
      << ",\"name\":" << json_string(f.name);
    for (const auto& p : f.properties)
      o << "," << json_string(p.key) << ":"
        << (std::holds_alternative<std::string>(p.value) ? json_string(std::get<std::string>(p.value))
                                                         : detail::json_number(std::get<double>(p.value)));
    o << "},\"geometry\":" << geometry(f) << "}";
  }
  o << "\n]}\n";
}

}  // namespace fp::exports
