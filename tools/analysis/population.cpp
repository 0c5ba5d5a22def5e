#include "analysis/population.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cctype>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string_view>

namespace fp::analysis {

namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double per_km2_to_per_m2 = 1e-6;
constexpr std::size_t max_cells = 2'000'000'000;  // 8 GB of floats: beyond that, refuse

std::string compose(const std::string& file, int line, const std::string& message) {
  return (file.empty() ? std::string("<input>") : file) + (line > 0 ? ":" + std::to_string(line) : "") +
         ": " + message;
}

std::optional<double> number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::vector<std::string_view> split(std::string_view s, char separator) {
  std::vector<std::string_view> out;
  const auto blank = [&](char c) { return separator == ' ' ? std::isspace(static_cast<unsigned char>(c)) != 0 : c == separator; };
  std::size_t i = 0;
  while (i <= s.size()) {
    if (separator == ' ') {
      while (i < s.size() && blank(s[i])) ++i;
      if (i == s.size()) break;
    }
    std::size_t j = i;
    while (j < s.size() && !blank(s[j])) ++j;
    std::string_view field = s.substr(i, j - i);
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.front()))) field.remove_prefix(1);
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.back()))) field.remove_suffix(1);
    out.push_back(field);
    i = j + 1;
  }
  return out;
}

/// Drops a UTF-8 byte-order mark from the first line (spreadsheet exports write one).
void drop_bom(std::string& text, int line) {
  if (line == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::ifstream open(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open the file");
  return in;
}

}  // namespace

FormatError::FormatError(std::string file, int line, std::string message)
    : std::runtime_error(compose(file, line, message)), file_(std::move(file)), line_(line),
      message_(std::move(message)) {}

PopulationGrid::PopulationGrid(LatLonGrid grid, std::vector<float> people_per_km2)
    : grid_(grid), people_per_km2_(std::move(people_per_km2)) {
  if (people_per_km2_.size() != grid_.size()) throw std::invalid_argument("PopulationGrid: size mismatch");
}

double PopulationGrid::cell_density(std::size_t index) const {
  const float d = people_per_km2_[index];
  return std::isnan(d) ? 0.0 : d * per_km2_to_per_m2;
}

double PopulationGrid::density(const GeoPoint& p) const {
  const auto k = grid_.index(p);
  return k ? cell_density(*k) : 0.0;
}

PopulationGrid read_esri_ascii(std::istream& in, const std::string& source) {
  const auto fail = [&](int line, const std::string& message) { throw FormatError(source, line, message); };
  std::map<std::string, std::pair<double, int>> header;  // key -> (value, line)
  std::string text;
  int line = 0;
  bool data = false;
  while (!data && std::getline(in, text)) {
    drop_bom(text, ++line);
    const auto tokens = split(text, ' ');
    if (tokens.empty()) continue;
    if (number(tokens[0])) { data = true; break; }
    const std::string key = lower(tokens[0]);
    static const std::vector<std::string> known{"ncols", "nrows", "xllcorner", "xllcenter", "yllcorner",
                                                "yllcenter", "cellsize", "nodata_value"};
    if (std::find(known.begin(), known.end(), key) == known.end())
      fail(line, "unknown header key '" + std::string(tokens[0]) +
                     "' (expected ncols, nrows, xllcorner|xllcenter, yllcorner|yllcenter, cellsize, NODATA_value)");
    if (tokens.size() != 2) fail(line, "header key '" + key + "' needs exactly one value");
    const auto v = number(tokens[1]);
    if (!v) fail(line, "value '" + std::string(tokens[1]) + "' of '" + key + "' is not a number");
    if (!header.emplace(key, std::pair{*v, line}).second) fail(line, "header key '" + key + "' repeated");
  }
  if (header.empty() && !data) fail(line, "empty file: expected an ESRI ASCII grid header");
  const auto require = [&](const std::string& a, const std::string& b) -> std::pair<double, int> {
    const bool has_a = header.count(a) > 0, has_b = !b.empty() && header.count(b) > 0;
    if (has_a && has_b) fail(header[b].second, "both '" + a + "' and '" + b + "' given");
    if (!has_a && !has_b) fail(line, "missing header key '" + a + (b.empty() ? "" : "' or '" + b) + "'");
    return has_a ? header[a] : header[b];
  };
  const auto count = [&](const std::string& key) {
    const auto [v, at] = require(key, "");
    if (!(v >= 1 && v <= 1e7 && v == std::floor(v))) fail(at, "'" + key + "' must be a positive integer");
    return static_cast<int>(v);
  };
  const int ncols = count("ncols"), nrows = count("nrows");
  const auto [cell, cell_line] = require("cellsize", "");
  if (!(cell > 0 && cell <= 180)) fail(cell_line, "'cellsize' must be in (0, 180] degrees");
  const auto [x, x_line] = require("xllcorner", "xllcenter");
  const auto [y, y_line] = require("yllcorner", "yllcenter");
  const double west = header.count("xllcenter") ? x - 0.5 * cell : x;
  const double south = header.count("yllcenter") ? y - 0.5 * cell : y;
  constexpr double slack = 1e-6;  // deg
  if (south < -90 - slack || south + nrows * cell > 90 + slack)
    fail(y_line, "grid extends beyond the poles (geographic coordinates in degrees expected)");
  if (ncols * cell > 360 + slack) fail(x_line, "grid wider than 360 degrees");
  const double nodata = header.count("nodata_value") ? header["nodata_value"].first : -9999.0;
  const std::size_t cells = static_cast<std::size_t>(nrows) * static_cast<std::size_t>(ncols);
  if (cells > max_cells) fail(line, "grid of " + std::to_string(cells) + " cells is too large");
  // Values in file order, grown as they are read (a header cannot make us allocate what the
  // file does not hold); rows flipped to south-first at the end.
  std::vector<float> values;
  values.reserve(std::min<std::size_t>(cells, std::size_t{1} << 24));
  while (data) {
    for (const auto token : split(text, ' ')) {
      const auto v = number(token);
      if (!v) fail(line, "value '" + std::string(token) + "' is not a number");
      if (values.size() == cells) fail(line, "more than nrows x ncols = " + std::to_string(cells) + " values");
      if (*v == nodata || std::abs(*v - nodata) <= 1e-6 * std::abs(nodata)) {
        values.push_back(std::numeric_limits<float>::quiet_NaN());
        continue;
      }
      if (!(*v >= 0 && *v <= std::numeric_limits<float>::max()))
        fail(line, "population density " + std::string(token) + " is negative or out of range");
      values.push_back(static_cast<float>(*v));
    }
    data = static_cast<bool>(std::getline(in, text));
    if (data) ++line;
  }
  if (values.size() != cells)
    fail(line, "expected nrows x ncols = " + std::to_string(cells) + " values, found " + std::to_string(values.size()));
  for (int r = 0; r < nrows / 2; ++r)
    std::swap_ranges(values.begin() + static_cast<std::ptrdiff_t>(r) * ncols,
                     values.begin() + static_cast<std::ptrdiff_t>(r + 1) * ncols,
                     values.begin() + static_cast<std::ptrdiff_t>(nrows - 1 - r) * ncols);
  return PopulationGrid(LatLonGrid{south * deg, west * deg, cell * deg, nrows, ncols}, std::move(values));
}

PopulationGrid load_esri_ascii(const std::string& path) {
  auto in = open(path);
  return read_esri_ascii(in, path);
}

PopulationGrid read_population_csv(std::istream& in, const std::string& source, double cell_size) {
  const auto fail = [&](int line, const std::string& message) { throw FormatError(source, line, message); };
  struct Row {
    double lat, lon, density;
    int line;
  };
  std::vector<Row> rows;
  std::string text;
  int line = 0;
  bool first = true;
  while (std::getline(in, text)) {
    drop_bom(text, ++line);
    const auto fields = split(text, ',');
    if (fields.size() == 1 && fields[0].empty()) continue;
    if (!fields.empty() && !fields[0].empty() && fields[0].front() == '#') continue;
    const bool header = first && !fields.empty() && !number(fields[0]);
    first = false;
    if (header) continue;
    if (fields.size() != 3)
      fail(line, "expected 3 comma-separated fields (lat_deg, lon_deg, people_per_km2), found " +
                     std::to_string(fields.size()));
    double v[3];
    for (int k = 0; k < 3; ++k) {
      const auto x = number(fields[k]);
      if (!x) fail(line, "field " + std::to_string(k + 1) + " '" + std::string(fields[k]) + "' is not a number");
      v[k] = *x;
    }
    if (std::abs(v[0]) > 90) fail(line, "latitude " + std::string(fields[0]) + " outside [-90, 90]");
    if (!(v[2] >= 0 && v[2] <= std::numeric_limits<float>::max()))
      fail(line, "population density " + std::string(fields[2]) + " is negative or out of range");
    rows.push_back({v[0], v[1] - 360.0 * std::floor((v[1] + 180.0) / 360.0), v[2], line});
  }
  if (rows.empty()) fail(line, "no data lines");
  double cell = cell_size / deg;
  if (cell_size == 0) {
    cell = std::numeric_limits<double>::infinity();
    for (const auto member : {&Row::lat, &Row::lon}) {
      std::vector<double> c;
      for (const auto& r : rows) c.push_back(r.*member);
      std::sort(c.begin(), c.end());
      for (std::size_t k = 1; k < c.size(); ++k)
        if (c[k] - c[k - 1] > 1e-9) cell = std::min(cell, c[k] - c[k - 1]);
    }
    if (!std::isfinite(cell)) fail(0, "cannot infer the cell size from a single cell: pass cell_size");
  }
  if (!(cell > 0)) fail(0, "cell size must be positive");
  double lat0 = 90, lon0 = 180;
  for (const auto& r : rows) lat0 = std::min(lat0, r.lat), lon0 = std::min(lon0, r.lon);
  std::vector<std::pair<long, long>> at(rows.size());
  long nrows = 0, ncols = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double fr = (rows[k].lat - lat0) / cell, fc = (rows[k].lon - lon0) / cell;
    at[k] = {std::lround(fr), std::lround(fc)};
    if (std::abs(fr - at[k].first) > 1e-6 || std::abs(fc - at[k].second) > 1e-6)
      fail(rows[k].line, "cell centre is not on the grid of cell size " + std::to_string(cell) + " deg");
    nrows = std::max(nrows, at[k].first + 1);
    ncols = std::max(ncols, at[k].second + 1);
  }
  if (static_cast<double>(nrows) * static_cast<double>(ncols) > 1e8)  // 0.8 GB with the bookkeeping
    fail(0, "grid of " + std::to_string(nrows) + " x " + std::to_string(ncols) + " cells is too large");
  LatLonGrid grid{(lat0 - 0.5 * cell) * deg, (lon0 - 0.5 * cell) * deg, cell * deg,
                  static_cast<int>(nrows), static_cast<int>(ncols)};
  std::vector<float> values(grid.size(), std::numeric_limits<float>::quiet_NaN());
  std::vector<int> first_line(grid.size(), 0);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t index = static_cast<std::size_t>(at[k].first) * ncols + at[k].second;
    if (first_line[index] != 0)
      fail(rows[k].line, "cell listed twice (first at line " + std::to_string(first_line[index]) + ")");
    first_line[index] = rows[k].line;
    values[index] = static_cast<float>(rows[k].density);
  }
  return PopulationGrid(grid, std::move(values));
}

PopulationGrid load_population_csv(const std::string& path, double cell_size) {
  auto in = open(path);
  return read_population_csv(in, path, cell_size);
}

}  // namespace fp::analysis
