#include <cmath>
#include <ostream>
#include <string>

#include "export/exports.hpp"
#include "export/features.hpp"
#include "export/text.hpp"

namespace fp::exports {
namespace {

using detail::Feature;
using detail::xml_escape;

// Failure-time ramp (viridis, earliest to latest) in KML's aabbggrr, then grey for none.
constexpr const char* kTimeColour[detail::kTimeBins + 1] = {"ff540144", "ff7e3246", "ff8d5c36", "ff8e7f27",
                                                            "ff87a11f", "ff6dc14a", "ff39daa0", "ff25e7fd", "ff999999"};
constexpr const char* kShapes[] = {"placemark_circle", "triangle", "square", "star", "donut",
                                   "polygon", "target", "open-diamond", "cross-hairs", "placemark_square"};

std::string coordinates(const detail::Ring& points, bool close) {
  std::string s;
  for (const auto& p : points) s += detail::lon_lat(p, ",") + ",0 ";
  if (close && !points.empty()) s += detail::lon_lat(points.front(), ",") + ",0";
  return s;
}

void line_style(std::ostream& o, const std::string& id, const char* colour, double width, bool fill = false,
                const char* fill_colour = "00000000") {
  o << "<Style id=\"" << id << "\"><LineStyle><color>" << colour << "</color><width>" << width
    << "</width></LineStyle><PolyStyle><color>" << fill_colour << "</color><fill>" << (fill ? 1 : 0)
    << "</fill><outline>1</outline></PolyStyle></Style>\n";
}

void icon_style(std::ostream& o, const std::string& id, const char* colour, const char* shape, double scale) {
  o << "<Style id=\"" << id << "\"><IconStyle><color>" << colour << "</color><scale>" << scale
    << "</scale><Icon><href>http://maps.google.com/mapfiles/kml/shapes/" << shape
    << ".png</href></Icon></IconStyle><LabelStyle><scale>0</scale></LabelStyle></Style>\n";
}

void geometry(std::ostream& o, const Feature& f) {
  switch (f.kind) {
    case Feature::Kind::point:
      o << "<Point><coordinates>" << detail::lon_lat(f.point, ",") << ",0</coordinates></Point>";
      break;
    case Feature::Kind::lines:
      if (f.lines.size() > 1) o << "<MultiGeometry>";
      for (const auto& l : f.lines)
        o << "<LineString><tessellate>1</tessellate><coordinates>" << coordinates(l, false) << "</coordinates></LineString>";
      if (f.lines.size() > 1) o << "</MultiGeometry>";
      break;
    case Feature::Kind::polygons:
      if (f.polygons.size() > 1) o << "<MultiGeometry>";
      for (const auto& p : f.polygons) {
        o << "<Polygon><tessellate>1</tessellate><outerBoundaryIs><LinearRing><coordinates>" << coordinates(p.front(), true)
          << "</coordinates></LinearRing></outerBoundaryIs>";
        for (std::size_t h = 1; h < p.size(); ++h)
          o << "<innerBoundaryIs><LinearRing><coordinates>" << coordinates(p[h], true)
            << "</coordinates></LinearRing></innerBoundaryIs>";
        o << "</Polygon>";
      }
      if (f.polygons.size() > 1) o << "</MultiGeometry>";
      break;
  }
}

void placemark(std::ostream& o, const Feature& f) {
  o << "<Placemark><name>" << xml_escape(f.name) << "</name><styleUrl>#" << f.style << "</styleUrl><ExtendedData>";
  for (const auto& p : f.properties) {
    const std::string v = std::holds_alternative<std::string>(p.value) ? std::get<std::string>(p.value)
                                                                       : detail::number(std::get<double>(p.value));
    o << "<Data name=\"" << xml_escape(p.key) << "\"><value>" << xml_escape(v) << "</value></Data>";
  }
  o << "</ExtendedData>";
  geometry(o, f);
  o << "</Placemark>\n";
}

}  // namespace

void write_kml(std::ostream& o, const assessment::Assessment& a, const ExportOptions& given) {
  ExportOptions options = given;
  options.selection = detail::selection_for(a, given);  // once, for the description and the layer
  const std::string population = a.settings.population_kind() == "synthetic" ? "SYNTHETIC" : a.settings.population_kind();
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>"
    << xml_escape("Footprint: " + a.campaign_name) << "</name>\n<description>"
    << xml_escape("Campaign " + a.campaign_name + " (seed " + std::to_string(a.seed) + ", " + std::to_string(a.runs) +
                  " runs, from " + a.source_file + "). Impact icons: shape by class, colour by failure time (dark: early, "
                  "yellow: late, grey: none); " + impact_note(*options.selection) +
                  ". Weights per flight (probability_scale / N). Population grid: " + population + ".")
    << "</description>\n";
  for (std::size_t c = 0; c < a.classes.size(); ++c)
    for (int b = 0; b <= detail::kTimeBins; ++b)
      icon_style(o, "impact" + std::to_string(c) + "_" + std::to_string(b), kTimeColour[b],
                 kShapes[c % (sizeof kShapes / sizeof *kShapes)], 0.5);
  line_style(o, "ellipse0", "ff00ffff", 1.5);
  line_style(o, "ellipse1", "ff00aaff", 1.5);
  line_style(o, "ellipse2", "ff0000ff", 1.5);
  line_style(o, "contours", "ffff00ff", 2);
  line_style(o, "ship_hazard", "ff0000ff", 3, true, "400000ff");
  line_style(o, "hazard", "ff0080ff", 1.5, true, "400080ff");
  line_style(o, "iip", "ffffff00", 2);
  line_style(o, "track", "ffffffff", 2);
  line_style(o, "destruct", "ff0000ff", 3);
  icon_style(o, "crossing", "ff0000ff", "cross-hairs", 1.0);
  icon_style(o, "site", "ff00ff00", "star", 1.2);
  icon_style(o, "risk", "ffff8000", "homegardenbusiness", 1.0);
  icon_style(o, "station", "ff00ffff", "target", 1.1);
  line_style(o, "coverage", "ff00d7ff", 1.5);
  icon_style(o, "relay", "ffff00ff", "star", 1.0);
  const std::vector<Feature> fs = detail::features(a, options);
  std::string layer;
  for (const Feature& f : fs) {
    if (f.layer != layer) {
      if (!layer.empty()) o << "</Folder>\n";
      layer = f.layer;
      o << "<Folder><name>" << xml_escape(layer) << "</name>\n";
    }
    placemark(o, f);
  }
  if (!layer.empty()) o << "</Folder>\n";
  o << "</Document>\n</kml>\n";
}

}  // namespace fp::exports
