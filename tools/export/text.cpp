#include "export/text.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fp::exports::detail {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        // Control characters other than tab and line breaks are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') o += ' ';
        else o += c;
    }
  }
  return o;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\r': o += "\\r"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned char>(c));
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

std::string number(double v, int digits) {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string json_number(double v) { return std::isfinite(v) ? number(v, 12) : "null"; }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string lon_lat(const analysis::GeoPoint& p, const char* separator, int decimals) {
  constexpr double deg = 180.0 / std::numbers::pi;
  double lon = std::remainder(p.longitude, 2 * std::numbers::pi) * deg;
  if (lon < -180) lon = -180;
  if (lon > 180) lon = 180;
  char b[64];
  std::snprintf(b, sizeof b, "%.*f%s%.*f", decimals, lon, separator, decimals, p.latitude * deg);
  return b;
}

}  // namespace fp::exports::detail
