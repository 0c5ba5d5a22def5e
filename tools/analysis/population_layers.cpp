#include "analysis/population_layers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "analysis/population_raster.hpp"

namespace fp::analysis {

PopulationLayers::PopulationLayers(PopulationGrid grid) {
  PopulationLayer layer{"population", "", "", false, std::move(grid), {}};
  layers_.push_back(std::move(layer));
  index_people();
}

PopulationLayers::PopulationLayers(std::vector<PopulationLayer> layers) : layers_(std::move(layers)) {
  std::stable_sort(layers_.begin(), layers_.end(), [](const PopulationLayer& a, const PopulationLayer& b) {
    return a.grid.grid().cell_size < b.grid.grid().cell_size;
  });
  index_people();
}

void PopulationLayers::index_people() {
  occupied_.clear();
  for (const PopulationLayer& layer : layers_) {
    const LatLonGrid& g = layer.grid.grid();
    const std::size_t w = static_cast<std::size_t>(g.cols) + 1;
    std::vector<std::uint32_t> sat(static_cast<std::size_t>(g.rows + 1) * w, 0);
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.cols; ++c) {
        const std::size_t cell = static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(c);
        const std::uint32_t here = layer.grid.has_data(cell) && layer.grid.cell_density(cell) > 0 ? 1 : 0;
        const std::size_t n = static_cast<std::size_t>(r + 1) * w + static_cast<std::size_t>(c + 1);
        sat[n] = here + sat[n - 1] + sat[n - w] - sat[n - w - 1];
      }
    occupied_.push_back(std::move(sat));
  }
}

bool PopulationLayers::may_have_people(double south, double west, double north, double east) const {
  constexpr double two_pi = 2 * std::numbers::pi;
  if (!(east - west < two_pi - 1e-9)) return true;  // the whole circle (or NaN): no saving worth the care
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const LatLonGrid& g = layers_[k].grid.grid();
    const std::vector<std::uint32_t>& sat = occupied_[k];
    const std::size_t w = static_cast<std::size_t>(g.cols) + 1;
    // Rows and columns one cell wider than the box on every side (the index's slack at cell edges).
    const int r0 = std::max(0, static_cast<int>(std::floor((south - g.south) / g.cell_size)) - 1);
    const int r1 = std::min(g.rows - 1, static_cast<int>(std::floor((north - g.south) / g.cell_size)) + 1);
    if (r0 > r1) continue;
    const auto count = [&](int c0, int c1) -> std::uint32_t {
      c0 = std::max(c0, 0);
      c1 = std::min(c1, g.cols - 1);
      if (c0 > c1) return 0;
      const auto at = [&](int r, int c) { return sat[static_cast<std::size_t>(r) * w + static_cast<std::size_t>(c)]; };
      return at(r1 + 1, c1 + 1) - at(r0, c1 + 1) - at(r1 + 1, c0) + at(r0, c0);
    };
    // The box's longitudes from the grid's west edge, in [0, 2 pi) for its west side; the box
    // and its copy one turn west meet the grid's columns [0, cols).
    double d0 = std::fmod(west - g.west, two_pi);
    if (d0 < 0) d0 += two_pi;
    const double d1 = d0 + (east - west);
    for (double shift : {0.0, two_pi}) {
      const int c0 = static_cast<int>(std::floor((d0 - shift) / g.cell_size)) - 1;
      const int c1 = static_cast<int>(std::floor((d1 - shift) / g.cell_size)) + 1;
      if (count(c0, c1) > 0) return true;
    }
  }
  return false;
}

std::optional<PopulationLayers::Cell> PopulationLayers::find(const GeoPoint& p) const {
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const PopulationGrid& g = layers_[k].grid;
    const auto cell = g.grid().index(p);
    if (!cell || !g.has_data(*cell)) continue;
    return Cell{static_cast<int>(k), *cell, g.cell_density(*cell)};
  }
  return std::nullopt;
}

double PopulationLayers::density(const GeoPoint& p) const {
  const auto c = find(p);
  return c ? c->density : 0.0;
}

int PopulationLayers::country(const GeoPoint& p) const {
  for (const PopulationLayer& layer : layers_) {
    const auto cell = layer.grid.grid().index(p);
    if (!cell || !layer.grid.has_data(*cell)) continue;
    if (!layer.country.empty()) return layer.country[*cell];
  }
  return 0;
}

GeoPoint PopulationLayers::centre(std::uint64_t key) const {
  const LatLonGrid& g = layers_[static_cast<std::size_t>(key >> 40)].grid.grid();
  const std::size_t cell = key & ((std::uint64_t{1} << 40) - 1);
  return g.centre(static_cast<int>(cell / g.cols), static_cast<int>(cell % g.cols));
}

double PopulationLayers::finest_cell_size() const {
  return layers_.empty() ? 0.0 : layers_.front().grid.grid().cell_size;
}

double PopulationLayers::coarsest_cell_size() const {
  return layers_.empty() ? 0.0 : layers_.back().grid.grid().cell_size;
}

std::map<int, double> people_by_country(const PopulationLayer& layer) {
  std::map<int, double> out;
  const LatLonGrid& g = layer.grid.grid();
  for (int row = 0; row < g.rows; ++row) {
    const double s = g.south + row * g.cell_size;
    const double area = ellipsoid_cell_area(s, s + g.cell_size, g.cell_size);
    double* sum = nullptr;
    int last = -1;
    for (int col = 0; col < g.cols; ++col) {
      const std::size_t k = static_cast<std::size_t>(row) * g.cols + col;
      const int code = layer.country.empty() ? 0 : layer.country[k];
      if (code != last) sum = &out[code], last = code;
      *sum += layer.grid.cell_density(k) * area;
    }
  }
  return out;
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

}  // namespace

std::map<int, Country> read_country_table(std::istream& in, const std::string& source) {
  std::string line;
  int n = 0;
  const auto fail = [&](const std::string& message) { throw FormatError(source, n, message); };
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) header = split(line);
  }
  if (header.empty()) throw FormatError(source, 0, "empty: expected a header line iso_numeric,alpha_3,name,population,...");
  const auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) fail(std::string("the header has no column '") + name + "' (iso_numeric, alpha_3, name and population are needed)");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t code_col = column("iso_numeric"), a3_col = column("alpha_3"), name_col = column("name"),
                    pop_col = column("population");
  std::map<int, Country> out;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line.find('"') != std::string::npos) fail("quoted fields are not read: write names without commas or quotes");
    const std::vector<std::string> f = split(line);
    if (f.size() != header.size())
      fail("expected " + std::to_string(header.size()) + " fields as the header, got " + std::to_string(f.size()));
    Country c;
    const std::string& code = f[code_col];
    const auto r = std::from_chars(code.data(), code.data() + code.size(), c.code);
    if (r.ec != std::errc() || r.ptr != code.data() + code.size() || c.code < 1 || c.code > 999)
      fail("iso_numeric '" + code + "' is not an integer 1-999");
    const std::string& pop = f[pop_col];
    char* end = nullptr;
    c.population = std::strtod(pop.c_str(), &end);
    if (pop.empty() || end != pop.c_str() + pop.size() || !std::isfinite(c.population) || c.population < 0)
      fail("population '" + pop + "' is not a finite number >= 0");
    c.alpha3 = f[a3_col];
    c.name = f[name_col];
    if (!out.emplace(c.code, c).second) fail("iso_numeric " + code + " is listed twice");
  }
  if (out.empty()) throw FormatError(source, n, "no country listed");
  return out;
}

std::map<int, Country> load_country_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open the country table");
  return read_country_table(in, path);
}

void check_country_totals(const PopulationLayer& layer, const std::map<int, Country>& table, const std::string& table_file) {
  const std::map<int, double> people = people_by_country(layer);
  const auto fail = [&](const std::string& message) {
    throw FormatError(layer.file, 0, message + " (country table " + table_file + ")");
  };
  for (const auto& [code, p] : people) {
    if (code == 0) {
      if (p > 1) fail(number(p) + " people lie in cells of no country (code 0): the sea holds nobody");
      continue;
    }
    const auto it = table.find(code);
    if (it == table.end()) fail("cells carry the country code " + std::to_string(code) + ", which the table does not list");
    if (std::abs(p - it->second.population) > 1e-5 * it->second.population + 1)
      fail("its cells of " + it->second.name + " (" + std::to_string(code) + ") hold " + number(p) + " people; the table says " +
           number(it->second.population));
  }
  for (const auto& [code, c] : table)
    if (c.population > 1 && !people.count(code))
      fail("the table gives " + c.name + " (" + std::to_string(code) + ") " + number(c.population) + " people, but no cell carries its code");
}

OverlapPeople overlap_people(const PopulationLayer& fine, const PopulationLayer& coarse) {
  OverlapPeople out;
  const LatLonGrid& g = fine.grid.grid();
  const LatLonGrid& h = coarse.grid.grid();
  for (int row = 0; row < g.rows; ++row) {
    const double s = g.south + row * g.cell_size;
    if (s + g.cell_size < h.south || s > h.north()) continue;
    const double area = ellipsoid_cell_area(s, s + g.cell_size, g.cell_size);
    for (int col = 0; col < g.cols; ++col) {
      const std::size_t k = static_cast<std::size_t>(row) * g.cols + col;
      if (!fine.grid.has_data(k)) continue;
      const auto other = h.index(g.centre(row, col));
      if (!other || !coarse.grid.has_data(*other)) continue;
      out.fine += fine.grid.cell_density(k) * area;
      out.coarse += coarse.grid.cell_density(*other) * area;
      ++out.cells;
    }
  }
  return out;
}

void check_layer_agreement(const PopulationLayers& layers, double factor, double min_people) {
  const auto& l = layers.layers();
  for (std::size_t i = 0; i < l.size(); ++i)
    for (std::size_t j = i + 1; j < l.size(); ++j) {  // finest first: i is the finer
      const OverlapPeople p = overlap_people(l[i], l[j]);
      if (p.cells == 0 || std::max(p.fine, p.coarse) < min_people) continue;
      const double ratio = p.fine > p.coarse ? p.fine / std::max(p.coarse, 1e-300) : p.coarse / std::max(p.fine, 1e-300);
      if (ratio <= factor) continue;
      char text[400];
      std::snprintf(text, sizeof text,
                    "population layers '%s' and '%s' disagree where they overlap: %.4g against %.4g people over the "
                    "same %zu cells, a factor %.3g (more than %g): check each layer's `units` (people_per_km2 or "
                    "people_per_cell)",
                    l[i].name.c_str(), l[j].name.c_str(), p.fine, p.coarse, p.cells, ratio, factor);
      throw FormatError(l[i].file + " and " + l[j].file, 0, text);
    }
}

}  // namespace fp::analysis
