#pragma once
/// Helpers shared by the ANALYSIS.h5 writers: degrees at the edge, and a column of a table of
/// result rows.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace fp::output::columns {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// Longitude in degrees within [-180, 180].
inline double deg_lon(double lon) { return std::remainder(lon, 2 * std::numbers::pi) * kDeg; }

/// f(row) for every row, as a numeric or a text column.
template <class T, class F>
std::vector<double> col(const std::vector<T>& rows, F f) {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const T& r : rows) v.push_back(f(r));
  return v;
}

template <class T, class F>
std::vector<std::string> scol(const std::vector<T>& rows, F f) {
  std::vector<std::string> v;
  v.reserve(rows.size());
  for (const T& r : rows) v.push_back(f(r));
  return v;
}

}  // namespace fp::output::columns
