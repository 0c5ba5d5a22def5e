#pragma once
/// \file
/// Several population grids at once, the finest that covers a point winning: a fine regional
/// grid near the pad (the GeoNames places of Florida at 30 arc-seconds, a census raster) and a
/// coarse global one downrange. A point is covered by a layer when it lies inside the layer's
/// grid on a cell with data; points no layer covers are counted apart (coverage), never read as
/// empty land. A layer may carry a country code per cell (ISO 3166-1 numeric), so that Ec and
/// the impact probability can be told by country.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/geo.hpp"
#include "analysis/lat_lon_grid.hpp"
#include "analysis/population.hpp"

namespace fp::analysis {

/// A country of a layer's country table.
struct Country {
  int code = 0;          ///< ISO 3166-1 numeric (0: none)
  std::string alpha3, name;
  double population = 0;  ///< the table's total (people)
};

/// One population grid and what it is.
struct PopulationLayer {
  std::string name;        ///< short name (the file's stem unless given)
  std::string file;        ///< where it was read from ("" for a grid made in memory)
  std::string label;       ///< what it is, for the outputs (e.g. "approximate: GeoNames places")
  bool synthetic = false;  ///< made-up densities
  PopulationGrid grid;
  /// Per cell of `grid`, the country's ISO 3166-1 numeric code (0: no country); empty: none.
  std::vector<std::uint16_t> country;
};

/// The layers, finest first (equal cell sizes keep the order given).
class PopulationLayers {
 public:
  PopulationLayers() = default;
  /// One unnamed layer (what a single population grid was before layers).
  PopulationLayers(PopulationGrid grid);  // NOLINT(google-explicit-constructor): a grid is one layer
  explicit PopulationLayers(std::vector<PopulationLayer> layers);

  /// Where a point's people come from: the layer, its cell and the density there (per m^2).
  struct Cell {
    int layer = -1;
    std::size_t cell = 0;
    double density = 0;
  };
  /// The finest layer covering p (inside its grid, on a cell with data); none if no layer does.
  std::optional<Cell> find(const GeoPoint& p) const;
  /// People per m^2 at p: of the finest layer covering it, 0 where none does.
  double density(const GeoPoint& p) const;
  /// The country code of p: that of the finest layer with country codes that covers p (0 none).
  int country(const GeoPoint& p) const;
  /// False only if no layer has a cell of positive density within a cell of the box
  /// [south, north] x [west, east] (rad; east >= west, longitudes unwrapped): then density() is 0
  /// everywhere in it. A summed-area table of each layer's occupied cells answers it in O(1).
  bool may_have_people(double south, double west, double north, double east) const;

  /// A key unique over the layers' cells, and back.
  static std::uint64_t key(const Cell& c) { return (static_cast<std::uint64_t>(c.layer) << 40) | c.cell; }
  GeoPoint centre(std::uint64_t key) const;

  const std::vector<PopulationLayer>& layers() const { return layers_; }
  bool empty() const { return layers_.empty(); }
  double finest_cell_size() const;    ///< rad
  double coarsest_cell_size() const;  ///< rad
  /// The countries of every layer's table, by code.
  const std::map<int, Country>& countries() const { return countries_; }
  void set_countries(std::map<int, Country> countries) { countries_ = std::move(countries); }

 private:
  void index_people();
  std::vector<PopulationLayer> layers_;
  std::map<int, Country> countries_;
  /// Per layer, (rows + 1) x (cols + 1) counts of cells with density > 0 south-west of each node.
  std::vector<std::vector<std::uint32_t>> occupied_;
};

/// The people of each country code in a layer with country codes (density x the WGS84 cell
/// area, ellipsoid_cell_area), by code; no-data cells hold none.
std::map<int, double> people_by_country(const PopulationLayer& layer);

/// A country table: CSV with a header line naming at least the columns iso_numeric, alpha_3,
/// name and population (others ignored); codes 1-999 unique, populations finite and >= 0, no
/// quoted fields. FormatError naming the file and line otherwise.
std::map<int, Country> read_country_table(std::istream& in, const std::string& source);
std::map<int, Country> load_country_table(const std::string& path);

/// Refuses a layer whose people per country code differ from its table's totals by more than
/// 1e-5 of the total plus one person (float32 densities), whose cells carry a code the table
/// lacks, or whose table lists people for a country without a cell: FormatError naming the
/// layer's file and the country.
void check_country_totals(const PopulationLayer& layer, const std::map<int, Country>& table, const std::string& table_file);

/// The people two layers give the area where both have data, counted on the finer layer's cells
/// (each cell's area times the finer density, and times the coarser layer's density at its
/// centre): what tells layers whose declared units disagree.
struct OverlapPeople {
  double fine = 0, coarse = 0;  ///< people
  std::size_t cells = 0;        ///< of the finer layer, in the overlap
};
OverlapPeople overlap_people(const PopulationLayer& fine, const PopulationLayer& coarse);
/// Every pair of overlapping layers must agree on the people of their overlap within a factor
/// `factor` (when both count at least `min_people` there): a layer of people per cell declared as
/// people per km^2 (or the reverse) is off by its cell area, 100 for 0.1 deg cells. Throws
/// FormatError naming both files, both counts and what to check.
void check_layer_agreement(const PopulationLayers& layers, double factor = 20, double min_people = 1000);

}  // namespace fp::analysis
