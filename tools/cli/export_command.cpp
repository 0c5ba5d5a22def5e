// footprint export: KML, GeoJSON and CSV from an ANALYSIS.h5 (exports.hpp).
#include <boost/program_options.hpp>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>

#include "cli/safe_output.hpp"
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "config/link_config.hpp"
#include "export/exports.hpp"
#include "output/analysis_file.hpp"

namespace po = boost::program_options;

namespace fp::cli {

int export_files(const std::vector<std::string>& args) {
  std::string analysis, kml, geojson, csv, link_config;
  std::vector<double> heights_km;
  bool all_impacts = false;
  std::size_t max_points = exports::ImpactPoints{}.max_points;
  po::options_description opts(
      "usage: footprint export ANALYSIS.h5 [--kml OUT.kml] [--geojson OUT.geojson] [--csv OUT.csv]\n"
      "                        [--link-config LINK.yaml [--coverage-height-km H ...]]\n"
      "Map layers of an analysis (footprint analyze): impact points (KML: shape by class, colour by\n"
      "failure time), ellipses and containment contours as polygons, ship hazard contours, the IIP\n"
      "trace, the nominal ground track, destruct lines and crossings, the launch site, risk points;\n"
      "with a link config the range's stations, their coverage rings (where each sees a vehicle at\n"
      "the given heights above its elevation mask) and the relays. The CSV has a row per impact.\n"
      "Above --max-impact-points impacts the points are a documented selection (property kept).\n\noptions");
  opts.add_options()("help,h", "show this help")("kml", po::value<std::string>(&kml), "KML 2.2 file (Google Earth)")(
      "geojson", po::value<std::string>(&geojson), "GeoJSON file (RFC 7946)")("csv", po::value<std::string>(&csv),
                                                                              "CSV of the impacts")(
      "link-config", po::value<std::string>(&link_config), "a link config (footprint link): its stations and relays")(
      "coverage-height-km", po::value<std::vector<double>>(&heights_km)->multitoken(),
      "vehicle heights of the coverage rings, km (default 100 200)")(
      "max-impact-points", po::value<std::size_t>(&max_points),
      "above this many impacts the points (KML, GeoJSON, CSV) are every impact of the 100 worst runs and a "
      "uniform sample of the others, this many in all (default 20000; 0: every impact)")(
      "all-impacts", po::bool_switch(&all_impacts), "every impact, however many");
  const auto vm = parse_command(args, opts, {{"analysis", po::value<std::string>(&analysis)}});
  if (!vm) return 0;
  if (analysis.empty()) throw std::runtime_error("expected ANALYSIS.h5 (see footprint export --help)");
  if (kml.empty() && geojson.empty() && csv.empty()) throw std::runtime_error("nothing to do: give --kml, --geojson or --csv");
  for (const std::string* path : {&kml, &geojson, &csv})
    if (!path->empty()) check_output(*path, {analysis, link_config});  // before any is written
  if (link_config.empty() && !heights_km.empty()) throw std::runtime_error("--coverage-height-km belongs to --link-config");
  if (heights_km.empty()) heights_km = {100, 200};
  for (double h : heights_km)
    if (!(h > 0 && h <= 100000)) throw std::runtime_error("--coverage-height-km: expected a height in (0, 100000] km");
  std::optional<link::LinkSystem> links;
  if (!link_config.empty()) links = config::load_link_config(link_config);
  exports::ExportOptions options;
  if (links) {
    options.range.links = &*links;
    for (double h : heights_km) options.range.heights.push_back(h * 1e3);
  }
  if (all_impacts) options.points.max_points = 0;
  else options.points.max_points = max_points;
  const assessment::Assessment a = output::read_analysis(analysis);
  const auto write = [&](const std::string& path, const std::function<void(std::ostream&)>& writer) {
    if (path.empty()) return;
    SafeOutput file(path, {analysis, link_config});
    std::ofstream f(file.temporary(), std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    writer(f);
    f.close();
    if (!f) throw std::runtime_error(path + ": write failed");
    file.commit();
    std::printf("%s\n", path.c_str());
  };
  options.selection = exports::select_impacts(a, options.points);  // once for every file
  write(kml, [&](std::ostream& o) { exports::write_kml(o, a, options); });
  write(geojson, [&](std::ostream& o) { exports::write_geojson(o, a, options); });
  write(csv, [&](std::ostream& o) { exports::write_csv(o, a, options); });
  if (options.selection->sampled())
    std::printf("impacts: %s (--all-impacts writes every one)\n", exports::impact_note(*options.selection).c_str());
  return 0;
}

}  // namespace fp::cli
