// ICGEM .gfc reader. Reference: F. Barthelmes, C. Förste, "The ICGEM-format", GFZ Potsdam
// (2011; format 2.0 adds gfct/trnd/acos/asin for time-variable models).
#include <string>
#include <string_view>

#include "gravity/coefficient_file.hpp"
#include "gravity/detail/text_parse.hpp"

namespace fp::gravity::detail {

namespace {
struct Header {
  double gm = 0.0;
  double radius = 0.0;
  int max_degree = -1;
  int max_degree_line = 0;
  bool have_gm = false;
  bool have_radius = false;
};

// Reads the header up to end_of_head; returns false if the text ends first.
bool read_header(LineCursor& lines, const std::string& path, Header& h) {
  std::string_view line;
  while (lines.next(line)) {
    const int at = lines.line_number();
    std::size_t pos = 0;
    const std::string keyword = lower(next_token(line, pos));
    const std::string_view value = next_token(line, pos);
    if (keyword == "end_of_head") return true;
    if (keyword == "earth_gravity_constant") {
      if (!parse_double(value, h.gm) || !(h.gm > 0.0)) {
        throw CoefficientFileError(path, at, "expected a positive earth_gravity_constant (m^3/s^2)");
      }
      h.have_gm = true;
    } else if (keyword == "radius") {
      if (!parse_double(value, h.radius) || !(h.radius > 0.0)) {
        throw CoefficientFileError(path, at, "expected a positive radius (m)");
      }
      h.have_radius = true;
    } else if (keyword == "max_degree") {
      if (!parse_int(value, h.max_degree) || h.max_degree < 0 || h.max_degree > kMaxFileDegree) {
        throw CoefficientFileError(path, at, "expected an integer max_degree in [0, " + std::to_string(kMaxFileDegree) + "]");
      }
      h.max_degree_line = at;
    } else if (keyword == "norm") {
      if (lower(value) != "fully_normalized") {
        throw CoefficientFileError(path, at, "expected norm fully_normalized, got '" +
                                                 std::string(value) + "' (not supported)");
      }
    } else if (keyword == "product_type") {
      if (lower(value) != "gravity_field") {
        throw CoefficientFileError(path, at, "expected product_type gravity_field, got '" +
                                                 std::string(value) + "'");
      }
    }
    // tide_system, errors, modelname, key, ... : information only.
  }
  return false;
}
}  // namespace

Coefficients parse_icgem_gfc(const std::string& path, std::string_view text, int max_degree) {
  LineCursor lines(text);
  Header h;
  if (!read_header(lines, path, h)) {
    throw CoefficientFileError(path, lines.line_number(), "expected an end_of_head line (none found)");
  }
  const int head_end = lines.line_number();
  if (!h.have_gm) throw CoefficientFileError(path, head_end, "expected earth_gravity_constant in the header");
  if (!h.have_radius) throw CoefficientFileError(path, head_end, "expected radius in the header");
  if (h.max_degree < 0) throw CoefficientFileError(path, head_end, "expected max_degree in the header");
  if (max_degree > h.max_degree) {
    throw CoefficientFileError(path, h.max_degree_line,
                               "expected a requested degree <= the file max_degree " +
                                   std::to_string(h.max_degree) + ", got " + std::to_string(max_degree));
  }
  const int degree = max_degree < 0 ? h.max_degree : max_degree;
  Coefficients k = Coefficients::zeros(degree, degree, h.gm, h.radius);
  std::string seen(k.c.size(), 0);
  int order_found = 0;

  std::string_view line;
  while (lines.next(line)) {
    const int at = lines.line_number();
    std::size_t pos = 0;
    const std::string_view key = next_token(line, pos);
    if (key.empty()) continue;
    if (key == "trnd" || key == "dot" || key == "acos" || key == "asin") continue;  // time-variable part
    if (key != "gfc" && key != "gfct") {
      throw CoefficientFileError(path, at, "expected a gfc or gfct data line, got '" + std::string(key) + "'");
    }
    int n = -1;
    int m = -1;
    double c = 0.0;
    double s = 0.0;
    if (!parse_int(next_token(line, pos), n) || n < 0) {
      throw CoefficientFileError(path, at, "expected the degree n (second field)");
    }
    if (!parse_int(next_token(line, pos), m) || m < 0 || m > n) {
      throw CoefficientFileError(path, at, "expected the order m, 0 <= m <= n (third field)");
    }
    if (!parse_double(next_token(line, pos), c)) {
      throw CoefficientFileError(path, at, "expected a number C_nm (fourth field)");
    }
    if (!parse_double(next_token(line, pos), s)) {
      throw CoefficientFileError(path, at, "expected a number S_nm (fifth field)");
    }
    if (n > h.max_degree) {
      throw CoefficientFileError(path, at, "expected degree <= max_degree " + std::to_string(h.max_degree) +
                                               ", got " + std::to_string(n));
    }
    if (n > degree) continue;  // truncated away
    store_coefficient(k, seen, n, m, c, s, path, at);
    if (m > order_found) order_found = m;
  }
  k.order = order_found;
  return k;
}

}  // namespace fp::gravity::detail
