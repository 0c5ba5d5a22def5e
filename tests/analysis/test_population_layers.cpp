// Population layers, the finest covering a point winning, against hand-built cases: a fine
// regional grid over a coarse global one (inside the fine grid its cells, on its no-data cells
// and outside it the coarse ones, outside both nobody and no layer); the layers' order in the
// list does not matter; the raw Ec over two layers is the hand sum; the smoothed Ec over two
// layers equals that over one grid built by hand at the fine resolution holding the same people
// (a second formulation of the composite); country tables refused when malformed, and layers
// whose countries' people disagree with their table.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

#include "analysis/casualty.hpp"
#include "analysis/kde_quadrature.hpp"
#include "analysis/population_layers.hpp"
#include "analysis/population_raster.hpp"
#include "samples.hpp"

using namespace fp::analysis;
using test::deg;

namespace {

constexpr float nan_value = std::numeric_limits<float>::quiet_NaN();

/// 10 people/km^2 over 20-40 N, 100-60 W in 1 deg cells.
PopulationLayer coarse() {
  const LatLonGrid g = LatLonGrid::covering(20 * deg, -100 * deg, 40 * deg, -60 * deg, 1 * deg);
  return {"coarse", "coarse.tif", "coarse", false, PopulationGrid(g, std::vector<float>(g.size(), 10.0f)), {}};
}

/// 28-29 N, 81-80 W in 0.1 deg cells: 500 people/km^2 east of 80.5 W, 0 west of it, no data
/// in the north-west cell.
PopulationLayer fine() {
  const LatLonGrid g = LatLonGrid::covering(28 * deg, -81 * deg, 29 * deg, -80 * deg, 0.1 * deg);
  std::vector<float> d(g.size());
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) d[static_cast<std::size_t>(r) * g.cols + c] = c >= 5 ? 500.0f : 0.0f;
  d[static_cast<std::size_t>(g.rows - 1) * g.cols] = nan_value;
  return {"fine", "fine.tif", "fine", false, PopulationGrid(g, d), {}};
}

}  // namespace

TEST_CASE("population layers: the finest layer covering a point gives its density") {
  for (const bool fine_first : {true, false}) {
    const PopulationLayers layers(fine_first ? std::vector<PopulationLayer>{fine(), coarse()}
                                             : std::vector<PopulationLayer>{coarse(), fine()});
    REQUIRE(layers.layers().size() == 2);
    CHECK(layers.layers().front().name == "fine");
    CHECK(layers.finest_cell_size() == Approx(0.1 * deg));
    CHECK(layers.coarsest_cell_size() == Approx(1 * deg));
    // In the fine grid: its cells, the empty west half included (0 is data, not a gap).
    CHECK(layers.density({28.55 * deg, -80.25 * deg}) == Approx(500e-6));
    CHECK(layers.density({28.55 * deg, -80.75 * deg}) == 0);
    CHECK(layers.find({28.55 * deg, -80.75 * deg})->layer == 0);
    // Its no-data cell (north-west corner) falls through to the coarse grid.
    const auto gap = layers.find({28.95 * deg, -80.95 * deg});
    REQUIRE(gap);
    CHECK(gap->layer == 1);
    CHECK(gap->density == Approx(10e-6));
    // Outside the fine grid, inside the coarse one; outside both: no layer.
    CHECK(layers.density({35.5 * deg, -70.5 * deg}) == Approx(10e-6));
    CHECK_FALSE(layers.find({10 * deg, 20 * deg}));
    CHECK(layers.density({10 * deg, 20 * deg}) == 0);
  }
}

TEST_CASE("population layers: raw Ec is the hand sum over the covering layers") {
  const PopulationLayers layers(std::vector<PopulationLayer>{coarse(), fine()});
  const std::vector<Impact> impacts{
      {{28.55 * deg, -80.25 * deg}, 1e-3, 2.0, 1e4},  // fine, 500
      {{28.55 * deg, -80.75 * deg}, 1e-3, 2.0, 1e4},  // fine, 0
      {{28.95 * deg, -80.95 * deg}, 2e-3, 3.0, 1e4},  // fine no-data: coarse, 10
      {{35.50 * deg, -70.50 * deg}, 4e-3, 5.0, 1e4},  // coarse, 10
      {{10.00 * deg, 20.00 * deg}, 8e-3, 7.0, 1e4},   // no layer
  };
  const double expected = 1e-3 * 2 * 500e-6 + 2e-3 * 3 * 10e-6 + 4e-3 * 5 * 10e-6;
  const CasualtyExpectation e = casualty_expectation(impacts, layers);
  CHECK(e.total == Approx(expected).epsilon(1e-12));
  CHECK(e.counted == 5);
  REQUIRE(e.cells.size() == 3);
  CHECK(layers.centre(e.cells.front().cell).latitude == Approx(28.55 * deg));  // the largest share first
  CHECK(layers.centre(e.cells.back().cell).latitude == Approx(28.5 * deg));     // the coarse cell under the gap
}

TEST_CASE("population layers: smoothed Ec over two layers equals one hand-built composite grid") {
  // A cloud across the fine grid's eastern edge (80 W), so that its kernel density spreads over
  // both layers. The composite: the fine grid's densities inside it, the coarse grid's (10)
  // elsewhere and in the fine grid's no-data cell, all at 0.1 deg over 26-31 N, 83-77 W.
  const GeoPoint centre{28.5 * deg, -80.0 * deg};
  std::mt19937_64 rng(3);
  const auto points = test::from_plane(centre, test::normal_plane(rng, 300, 30e3, 15e3, 0.3));
  std::vector<Impact> impacts;
  for (std::size_t i = 0; i < points.size(); ++i) impacts.push_back({points[i], 1e-3, 2.0 + i % 3, 1e3});
  const PopulationLayer f = fine();
  const LatLonGrid g = LatLonGrid::covering(26 * deg, -83 * deg, 31 * deg, -77 * deg, 0.1 * deg);
  std::vector<float> composite(g.size(), 10.0f);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const GeoPoint p = g.centre(r, c);
      if (const auto k = f.grid.grid().index(p); k && f.grid.has_data(*k))
        composite[static_cast<std::size_t>(r) * g.cols + c] = static_cast<float>(f.grid.cell_density(*k) * 1e6);
    }
  const PopulationGrid single(g, composite);
  const PopulationLayers layers(std::vector<PopulationLayer>{coarse(), fine()});
  const auto two = smoothed_casualty_terms(impacts, layers, g);
  const auto one = smoothed_casualty_terms(impacts, single, g);
  REQUIRE(one.expectation.total > 0);
  CHECK(two.expectation.total == Approx(one.expectation.total).epsilon(1e-12));
  for (std::size_t i = 0; i < impacts.size(); i += 37) CHECK(two.casualties[i] == Approx(one.casualties[i]).epsilon(1e-12));
  // Both layers hold part of it: more than the fine grid's people alone give.
  const PopulationLayers only_fine(std::vector<PopulationLayer>{fine()});
  CHECK(smoothed_casualty_terms(impacts, only_fine, g).expectation.total < 0.99 * two.expectation.total);
}

TEST_CASE("country tables: read, and refused when malformed, with the line") {
  std::istringstream ok("iso_numeric,alpha_3,name,population,source\n840,USA,United States,328239523,ne\n\n44,BHS,Bahamas,389482,ne\n");
  const auto t = read_country_table(ok, "c.csv");
  REQUIRE(t.size() == 2);
  CHECK(t.at(840).alpha3 == "USA");
  CHECK(t.at(44).population == 389482);
  const auto refused = [](const std::string& text, const std::string& what) {
    std::istringstream in(text);
    CHECK_THROWS_WITH(read_country_table(in, "c.csv"), Catch::Contains(what));
  };
  refused("", "c.csv: empty");
  refused("code,alpha_3,name,population\n", "c.csv:1: the header has no column 'iso_numeric'");
  refused("iso_numeric,alpha_3,name,population\n840,USA,US,1\n840,USA,US,2\n", "c.csv:3: iso_numeric 840 is listed twice");
  refused("iso_numeric,alpha_3,name,population\n840,USA,US,-5\n", "c.csv:2: population '-5' is not a finite number >= 0");
  refused("iso_numeric,alpha_3,name,population\n840,USA,US,nan\n", "c.csv:2: population 'nan'");
  refused("iso_numeric,alpha_3,name,population\nx,USA,US,1\n", "c.csv:2: iso_numeric 'x' is not an integer 1-999");
  refused("iso_numeric,alpha_3,name,population\n1000,USA,US,1\n", "c.csv:2: iso_numeric '1000'");
  refused("iso_numeric,alpha_3,name,population\n840,USA,US\n", "c.csv:2: expected 4 fields as the header, got 3");
  refused("iso_numeric,alpha_3,name,population\n840,USA,\"United States, of\",1\n", "c.csv:2: quoted fields");
  refused("iso_numeric,alpha_3,name,population\n", "no country listed");
}

TEST_CASE("country totals: a layer's people per country against its table") {
  // Two countries of 2 x 2 one-degree cells each at the equator, 100 and 10 people/km^2.
  const LatLonGrid g = LatLonGrid::covering(-1 * deg, 0, 1 * deg, 4 * deg, 1 * deg);
  std::vector<float> d(g.size());
  std::vector<std::uint16_t> codes(g.size());
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      d[static_cast<std::size_t>(r) * g.cols + c] = c < 2 ? 100.0f : 10.0f;
      codes[static_cast<std::size_t>(r) * g.cols + c] = c < 2 ? 1 : 2;
    }
  PopulationLayer layer{"w", "w.tif", "", false, PopulationGrid(g, d), codes};
  const double cell = ellipsoid_cell_area(0, 1 * deg, 1 * deg) / 1e6;  // km^2, both rows alike
  const std::map<int, double> people = people_by_country(layer);
  CHECK(people.at(1) == Approx(4 * cell * 100).epsilon(1e-9));
  CHECK(people.at(2) == Approx(4 * cell * 10).epsilon(1e-9));
  std::map<int, Country> table{{1, {1, "AAA", "Aland", 4 * cell * 100}}, {2, {2, "BBB", "Bland", 4 * cell * 10}}};
  CHECK_NOTHROW(check_country_totals(layer, table, "t.csv"));
  auto wrong = table;
  wrong[2].population *= 1.01;
  CHECK_THROWS_WITH(check_country_totals(layer, wrong, "t.csv"), Catch::Contains("w.tif: its cells of Bland (2) hold") &&
                                                                     Catch::Contains("(country table t.csv)"));
  auto short_table = table;
  short_table.erase(2);
  CHECK_THROWS_WITH(check_country_totals(layer, short_table, "t.csv"), Catch::Contains("the country code 2, which the table does not list"));
  auto extra = table;
  extra[3] = {3, "CCC", "Cland", 1000};
  CHECK_THROWS_WITH(check_country_totals(layer, extra, "t.csv"), Catch::Contains("Cland (3) 1000 people, but no cell carries its code"));
  layer.country[0] = 0;  // people in a cell of no country
  CHECK_THROWS_WITH(check_country_totals(layer, table, "t.csv"), Catch::Contains("cells of no country (code 0)"));
}

TEST_CASE("overlapping layers that disagree on their people are refused (a units mistake)") {
  // Over the fine layer's 1 deg box: 500 people/km^2 on its 50 eastern cells against the coarse
  // layer's 10 people/km^2 on the 99 cells with data, each cell's own WGS84 area: a factor 25.
  const PopulationLayer f = fine(), c = coarse();
  const OverlapPeople p = overlap_people(f, c);
  double east = 0, all = 0;
  const LatLonGrid& g = f.grid.grid();
  for (int r = 0; r < g.rows; ++r) {
    const double s = g.south + r * g.cell_size;
    const double area_km2 = ellipsoid_cell_area(s, s + g.cell_size, g.cell_size) / 1e6;
    for (int col = 0; col < g.cols; ++col) {
      if (r == g.rows - 1 && col == 0) continue;  // no data
      all += 10 * area_km2;
      if (col >= 5) east += 500 * area_km2;
    }
  }
  CHECK(p.cells == 99);
  CHECK(p.fine == Approx(east).epsilon(1e-5));
  CHECK(p.coarse == Approx(all).epsilon(1e-5));
  const PopulationLayers layers(std::vector<PopulationLayer>{c, f});
  CHECK_THROWS_WITH(check_layer_agreement(layers), Catch::Contains("fine.tif and coarse.tif") &&
                                                       Catch::Contains("a factor 25") && Catch::Contains("units"));
  CHECK_NOTHROW(check_layer_agreement(layers, 30));
  // Too few people to tell: not judged.
  CHECK_NOTHROW(check_layer_agreement(layers, 20, 1e7));
  // Layers that do not overlap: nothing to compare.
  PopulationLayer far = f;
  const LatLonGrid elsewhere = LatLonGrid::covering(-10 * deg, 10 * deg, -9 * deg, 11 * deg, 0.1 * deg);
  far.grid = PopulationGrid(elsewhere, std::vector<float>(elsewhere.size(), 500.0f));
  CHECK(overlap_people(far, c).cells == 0);
}

TEST_CASE("population layers: a box without people is told, and skipping it changes no sub-cell that counts") {
  // Two islands of people in an empty sea (0 people/km^2 around them), the fine grid's western
  // half empty, and a layer across the antimeridian.
  const LatLonGrid g = LatLonGrid::covering(20 * deg, -100 * deg, 40 * deg, -60 * deg, 0.5 * deg);
  std::vector<float> sea(g.size(), 0.0f);
  sea[static_cast<std::size_t>(16) * g.cols + 40] = 50.0f;  // 28-28.5 N, 80-79.5 W
  sea[static_cast<std::size_t>(30) * g.cols + 10] = 5.0f;   // 35-35.5 N, 95-94.5 W
  const PopulationLayers layers(std::vector<PopulationLayer>{{"sea", "", "", false, PopulationGrid(g, sea), {}}, fine()});
  CHECK(layers.may_have_people(28.1 * deg, -79.9 * deg, 28.2 * deg, -79.8 * deg));  // on the island
  CHECK(layers.may_have_people(28.2 * deg, -80.4 * deg, 28.3 * deg, -80.3 * deg));  // the fine grid's east
  CHECK_FALSE(layers.may_have_people(30 * deg, -90 * deg, 33 * deg, -85 * deg));    // open sea
  CHECK_FALSE(layers.may_have_people(50 * deg, -90 * deg, 60 * deg, -85 * deg));    // outside every layer
  CHECK(layers.may_have_people(27 * deg, -82 * deg, 37 * deg, -70 * deg));          // a box holding both
  CHECK(layers.may_have_people(28.1 * deg, (-79.9 + 360) * deg, 28.2 * deg, (-79.8 + 360) * deg));  // a turn east
  const LatLonGrid date = LatLonGrid::covering(-10 * deg, 170 * deg, 10 * deg, -170 * deg, 1 * deg);
  std::vector<float> one(date.size(), 0.0f);
  one[static_cast<std::size_t>(10) * date.cols + 15] = 1.0f;  // 0-1 N, 175-174 W (185-186 E)
  const PopulationLayers across(PopulationGrid(date, one));
  CHECK(across.may_have_people(0.2 * deg, 175.2 * deg - 2 * std::numbers::pi, 0.4 * deg, 175.4 * deg - 2 * std::numbers::pi) ==
        false);  // 184.8 W is 175.2 E, no one there
  CHECK(across.may_have_people(0.2 * deg, -174.8 * deg, 0.4 * deg, -174.6 * deg));
  CHECK(across.may_have_people(0.2 * deg, 185.2 * deg, 0.4 * deg, 185.4 * deg));  // the same place, unwrapped east
  CHECK_FALSE(across.may_have_people(5.2 * deg, -174.8 * deg, 5.4 * deg, -174.6 * deg));  // north of it
  // The quadrature with the skip visits every sub-cell with people that it visits without.
  const GeoPoint centre{29.0 * deg, -81.0 * deg};
  std::mt19937_64 rng(7);
  const auto points = test::from_plane(centre, test::normal_plane(rng, 400, 300e3, 120e3, 0.5));
  const TangentPlane plane(centre);
  const KernelDensity kde(plane.to_plane(points), std::vector<double>(points.size(), 1.0 / points.size()));
  std::size_t visits[2] = {0, 0};
  const auto peopled = [&](bool skip) {
    std::vector<std::tuple<int, int, double, double>> out;
    const auto visit = [&](int i, int j, double fx, double fy, double, std::size_t, const GeoPoint& c) {
      ++visits[skip];
      if (layers.density(c) > 0) out.emplace_back(i, j, fx, fy);
    };
    if (skip)
      for_each_kde_subcell(kde, plane, g, visit, layers.finest_cell_size(),
                           [&](double s, double w, double n, double e) { return layers.may_have_people(s, w, n, e); });
    else
      for_each_kde_subcell(kde, plane, g, visit, layers.finest_cell_size());
    return out;
  };
  const auto all = peopled(false);
  REQUIRE(all.size() > 100);
  CHECK(peopled(true) == all);
  CHECK(visits[1] < visits[0] / 4);  // most of the cloud is over the empty sea
}
