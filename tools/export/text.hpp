#pragma once
/// Internal to fp_export: escaping and number formatting shared by the writers.
#include <string>

#include "analysis/geo.hpp"

namespace fp::exports::detail {

std::string xml_escape(const std::string& s);
/// A JSON string literal, quotes included.
std::string json_string(const std::string& s);
/// A JSON number, or null when not finite.
std::string json_number(double v);
/// A CSV field, quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s);
/// %.*g with `digits` significant digits; "" when not finite.
std::string number(double v, int digits = 10);
/// Longitude (deg) in [-180, 180] and latitude (deg) of p, `decimals` after the point.
std::string lon_lat(const analysis::GeoPoint& p, const char* separator, int decimals = 7);

}  // namespace fp::exports::detail
