// KML, GeoJSON and CSV exports (tools/export/exports.hpp) of the tiny assessment: layers in
// order, text escaped (the vehicle's name holds " & < > ,), rings closed and counter-clockwise,
// lon,lat order, longitudes folded into [-180, 180], nulls for missing numbers. The CLI test
// reads the files back with GDAL.
#include <catch2/catch.hpp>

#include <algorithm>
#include <iterator>
#include <numbers>
#include <regex>
#include <map>
#include <set>
#include <sstream>

#include "../assessment/tiny_campaign.hpp"
#include "export/exports.hpp"
#include "export/features.hpp"
#include "export/text.hpp"

using namespace fp;

TEST_CASE("text escaping and coordinates", "[export]") {
  using namespace exports::detail;
  CHECK(xml_escape("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&apos;");
  CHECK(json_string("a\"b\\c\n\x01") == "\"a\\\"b\\\\c\\n\\u0001\"");
  CHECK(json_number(INFINITY) == "null");
  CHECK(json_number(0.125) == "0.125");
  CHECK(csv_field("plain") == "plain");
  CHECK(csv_field("a,\"b\"") == "\"a,\"\"b\"\"\"");
  const double d = std::numbers::pi / 180;
  CHECK(lon_lat({28.5 * d, 190 * d}, ",") == "-170.0000000,28.5000000");
  CHECK(lon_lat({-10 * d, -80.25 * d}, " ", 2) == "-80.25 -10.00");
}

TEST_CASE("features: layers in order, oriented polygons", "[export]") {
  const auto a = test::tiny_assessment();
  const auto fs = exports::detail::features(a);
  std::vector<std::string> layers;
  for (const auto& f : fs)
    if (layers.empty() || layers.back() != f.layer) layers.push_back(f.layer);
  CHECK(layers == std::vector<std::string>{"impacts", "ellipses", "hazard_areas", "iip_trace", "ground_track",
                                           "destruct_lines", "iip_crossings", "launch_site", "risk_points"});
  for (const auto& f : fs)
    if (f.layer == "hazard_areas")  // rectangles, counter-clockwise
      for (const auto& p : f.polygons) {
        REQUIRE(p[0].size() == 4);
        CHECK(p[0][1].longitude > p[0][0].longitude);
        CHECK(p[0][2].latitude > p[0][1].latitude);
      }
  std::size_t ellipses = 0;
  for (const auto& f : fs)
    if (f.layer == "ellipses") {
      ++ellipses;
      REQUIRE(f.polygons.size() == 1);
      const auto& r = f.polygons[0][0];
      double area = 0;
      for (std::size_t k = 0; k < r.size(); ++k)
        area += r[k].longitude * r[(k + 1) % r.size()].latitude - r[(k + 1) % r.size()].longitude * r[k].latitude;
      CHECK(area > 0);
    }
  CHECK(ellipses == 9);  // 3 sigma levels of the panel's 3 groups (class, class+mode, class+window)
}

TEST_CASE("KML: folders, escaped names, closed rings", "[export]") {
  const auto a = test::tiny_assessment();
  std::ostringstream out;
  exports::write_kml(out, a);
  const std::string kml = out.str();
  CHECK(kml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">", 0) == 0);
  CHECK(kml.find("Rocket &quot;A&amp;B&quot; &lt;1&gt;, 2") != std::string::npos);
  CHECK(kml.find("<1>") == std::string::npos);
  CHECK(kml.find("<Folder><name>impacts</name>") < kml.find("<Folder><name>ellipses</name>"));
  std::size_t placemarks = 0;
  for (auto p = kml.find("<Placemark>"); p != std::string::npos; p = kml.find("<Placemark>", p + 1)) ++placemarks;
  CHECK(placemarks == exports::detail::features(a).size());
  const std::regex ring("<LinearRing><coordinates>([^<]*)</coordinates>");
  std::size_t rings = 0;
  for (auto it = std::sregex_iterator(kml.begin(), kml.end(), ring); it != std::sregex_iterator(); ++it, ++rings) {
    std::istringstream coords((*it)[1].str());
    std::vector<std::string> c{std::istream_iterator<std::string>(coords), std::istream_iterator<std::string>()};
    REQUIRE(c.size() >= 4);
    CHECK(c.front() == c.back());
  }
  std::size_t rectangles = 0;  // the hazard areas' (the defaults: a vessel, an aircraft)
  for (const auto& h : a.hazard_areas) rectangles += h.rectangles.size();
  CHECK(rectangles > 0);
  CHECK(rings == 9 + rectangles);
  CHECK(kml.find("<Point><coordinates>-80.5000000,28.5000000,0</coordinates></Point>") != std::string::npos);  // site
  CHECK(kml.substr(kml.size() - 19) == "</Document>\n</kml>\n");
}

TEST_CASE("GeoJSON: one feature collection, lon,lat, nulls", "[export]") {
  const auto a = test::tiny_assessment();
  std::ostringstream out;
  exports::write_geojson(out, a);
  const std::string j = out.str();
  CHECK(j.rfind("{\"type\":\"FeatureCollection\",\"name\":\"footprint\"", 0) == 0);
  CHECK(j.find("\"class\":\"Rocket \\\"A&B\\\" <1>, 2\"") != std::string::npos);
  CHECK(j.find("\"layer\":\"launch_site\",\"name\":\"launch site\"") != std::string::npos);
  CHECK(j.find("\"coordinates\":[-80.5000000,28.5000000]") != std::string::npos);
  CHECK(j.find("\"failure_time_s\":null") != std::string::npos);  // the nominal run's strap-ons
  CHECK(j.find("NaN") == std::string::npos);
  CHECK(j.find("inf") == std::string::npos);
  std::size_t features = 0;
  for (auto p = j.find("{\"type\":\"Feature\","); p != std::string::npos; p = j.find("{\"type\":\"Feature\",", p + 1)) ++features;
  CHECK(features == exports::detail::features(a).size());
}

TEST_CASE("CSV: a header and one row per impact", "[export]") {
  const auto a = test::tiny_assessment();
  std::ostringstream out;
  exports::write_csv(out, a);
  std::istringstream in(out.str());
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  REQUIRE(lines.size() == 8);
  CHECK(lines[0].rfind("run,class,mode,window,failure_time_s,impact_time_s,weight,latitude_deg,longitude_deg,kinetic_energy_J", 0) == 0);
  CHECK(lines[1].rfind("0,strap_on,nominal,untimed,,100,0.125,28.5200000,-80.0300000,1000000,", 0) == 0);
  CHECK(lines[3].rfind("1,\"Rocket \"\"A&B\"\" <1>, 2\",cutoff,\"[0, 60) s\",10,300,0.125,28.6200000,-79.0300000,", 0) == 0);
}

TEST_CASE("range layers: stations, their coverage rings per height, relays", "[export]") {
  const auto a = test::tiny_assessment();
  link::LinkSystem links;
  links.stations.push_back(link::GroundStation::at("cape", {28.48 * std::numbers::pi / 180, -80.57 * std::numbers::pi / 180, 10},
                                                   links.shape, 2 * std::numbers::pi / 180));
  links.relays.push_back({"tdrs_41w", -41 * std::numbers::pi / 180});
  exports::ExportOptions range;
  range.range = {&links, {100e3, 200e3}};
  const auto fs = exports::detail::features(a, range);
  std::vector<std::string> layers;
  for (const auto& f : fs)
    if (layers.empty() || layers.back() != f.layer) layers.push_back(f.layer);
  REQUIRE(layers.size() >= 3);
  CHECK(std::vector<std::string>(layers.end() - 3, layers.end()) ==
        std::vector<std::string>{"stations", "station_coverage", "relays"});
  double previous = 0;
  for (const auto& f : fs) {
    if (f.layer == "stations") CHECK(f.point.latitude == Approx(28.48 * std::numbers::pi / 180).margin(1e-12));
    if (f.layer == "relays") CHECK(f.point.longitude == Approx(-41 * std::numbers::pi / 180).margin(1e-9));
    if (f.layer != "station_coverage") continue;
    REQUIRE(f.lines.size() == 1);
    const auto& ring = f.lines[0];
    CHECK(ring.front().latitude == ring.back().latitude);  // closed
    // The higher the vehicle, the farther the station sees it: the ring's northernmost point.
    double north = -1;
    for (const auto& p : ring) north = std::max(north, p.latitude);
    CHECK(north > previous);
    previous = north;
  }
  std::ostringstream kml;
  exports::write_kml(kml, a, range);
  CHECK(kml.str().find("<Folder><name>station_coverage</name>") != std::string::npos);
  CHECK(kml.str().find("cape: a vehicle at 100 km") != std::string::npos);
}

TEST_CASE("impact points above the budget: the worst runs whole, a uniform sample of the rest", "[export]") {
  const auto a = test::tiny_assessment();
  REQUIRE(a.casualty);
  const std::size_t n = a.impacts.size();
  REQUIRE(n >= 6);
  // Within the budget: every impact, flagged all.
  const auto all = exports::select_impacts(a, {n, 2});
  CHECK(!all.sampled());
  CHECK(all.impacts.size() == n);
  CHECK(std::all_of(all.kept.begin(), all.kept.end(), [](auto k) { return k == exports::ImpactSelection::Kept::all; }));
  CHECK(exports::select_impacts(a, {0, 2}).impacts.size() == n);  // 0: no budget
  // Above it: the budget exactly, in the assessment's order, the same every time.
  const std::size_t budget = 3 * n / 4;
  const auto s = exports::select_impacts(a, {budget, 2});
  CHECK(s.sampled());
  CHECK(s.impacts.size() == budget);
  CHECK(std::is_sorted(s.impacts.begin(), s.impacts.end()));
  CHECK(exports::select_impacts(a, {budget, 2}).impacts == s.impacts);
  // The worst runs by weighted casualty area are whole; no other run is worse than them.
  CHECK(s.worst_runs >= 1);
  std::map<std::uint64_t, double> area;
  for (const auto& im : a.impacts)
    if (im.counted) area[im.run] += im.weight * im.casualty_area;
  std::set<std::uint64_t> worst;
  for (std::size_t k = 0; k < s.impacts.size(); ++k)
    if (s.kept[k] == exports::ImpactSelection::Kept::worst_run) worst.insert(a.impacts[s.impacts[k]].run);
  CHECK(worst.size() == s.worst_runs);
  double least_worst = INFINITY;
  for (std::uint64_t r : worst) least_worst = std::min(least_worst, area[r]);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t r = a.impacts[i].run;
    const bool in = std::binary_search(s.impacts.begin(), s.impacts.end(), i);
    if (worst.count(r)) CHECK(in);  // whole
    else CHECK(area[r] <= least_worst);
  }
  CHECK(s.sample_fraction > 0);
  CHECK(s.sample_fraction < 1);
  // The outputs carry the selection and say so.
  exports::ExportOptions o;
  o.points = {budget, 2};
  CHECK(exports::detail::features(a, o).size() == exports::detail::features(a).size() - (n - budget));
  std::ostringstream kml, csv;
  exports::write_kml(kml, a, o);
  CHECK(kml.str().find(std::to_string(budget) + " of " + std::to_string(n) + " impacts") != std::string::npos);
  exports::write_csv(csv, a, o);
  const std::string rows = csv.str();
  CHECK(static_cast<std::size_t>(std::count(rows.begin(), rows.end(), '\n')) == budget + 1);
  CHECK(rows.find(",worst_run\n") != std::string::npos);
  CHECK(rows.find(",sample\n") != std::string::npos);
}
