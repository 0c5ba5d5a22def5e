// GMAT .cof reader (fixed columns; format as read by GMAT's GravityFileUtil::ReadCofFile and
// described in data/gravity/README.md).
#include <string>
#include <string_view>

#include "gravity/coefficient_file.hpp"
#include "gravity/detail/text_parse.hpp"

namespace fp::gravity::detail {

namespace {
// 0-based column ranges [first, first + width).
constexpr std::size_t kKeyFirst = 0, kKeyWidth = 8;
constexpr std::size_t kHeadDegreeFirst = 8, kHeadOrderFirst = 11, kIntWidth = 3;
constexpr std::size_t kRecDegreeFirst = 6, kRecDegreeWidth = 5, kRecOrderFirst = 11;
constexpr std::size_t kFirstRealFirst = 17, kSecondRealFirst = 38, kRealWidth = 21;

std::string two(int n, int m) { return "n = " + std::to_string(n) + ", m = " + std::to_string(m); }
}  // namespace

Coefficients parse_gmat_cof(const std::string& path, std::string_view text, int max_degree) {
  LineCursor lines(text);
  std::string_view line;
  Coefficients k;
  std::string seen;
  int file_degree = -1;
  int file_order = -1;
  int comment_lines_left = 0;
  bool have_header = false;
  bool have_end = false;

  while (lines.next(line)) {
    const int at = lines.line_number();
    if (comment_lines_left > 0) {
      --comment_lines_left;
      continue;
    }
    if (trim(line).empty()) continue;
    const std::string_view key = trim(columns(line, kKeyFirst, kKeyWidth));

    if (key.substr(0, 7) == "COMMENT") {
      int count = 0;
      if (parse_int(trim(line.substr(7)), count) && count > 0) comment_lines_left = count;
      continue;
    }
    if (key == "POTFIELD") {
      if (have_header) throw CoefficientFileError(path, at, "expected a single POTFIELD record");
      double gm = 0.0;
      double radius = 0.0;
      if (!parse_int(columns(line, kHeadDegreeFirst, kIntWidth), file_degree) || file_degree < 0 ||
          file_degree > kMaxFileDegree) {
        throw CoefficientFileError(path, at, "expected the POTFIELD degree in columns 9-11");
      }
      if (!parse_int(columns(line, kHeadOrderFirst, kIntWidth), file_order) || file_order < 0 ||
          file_order > file_degree) {
        throw CoefficientFileError(path, at,
                                   "expected the POTFIELD order (<= degree) in columns 12-14");
      }
      if (!parse_double(columns(line, kFirstRealFirst, kRealWidth), gm) || !(gm > 0.0)) {
        throw CoefficientFileError(path, at, "expected a positive GM (m^3/s^2) in columns 18-38");
      }
      if (!parse_double(columns(line, kSecondRealFirst, kRealWidth), radius) || !(radius > 0.0)) {
        throw CoefficientFileError(path, at,
                                   "expected a positive reference radius (m) in columns 39-59");
      }
      if (max_degree > file_degree) {
        throw CoefficientFileError(path, at, "expected a requested degree <= the file degree " +
                                                 std::to_string(file_degree) + ", got " +
                                                 std::to_string(max_degree));
      }
      const int degree = max_degree < 0 ? file_degree : max_degree;
      k = Coefficients::zeros(degree, file_order < degree ? file_order : degree, gm, radius);
      seen.assign(k.c.size(), 0);
      have_header = true;
      continue;
    }
    if (key == "RECOEF") {
      if (!have_header) throw CoefficientFileError(path, at, "expected POTFIELD before RECOEF");
      int n = -1;
      int m = -1;
      if (!parse_int(columns(line, kRecDegreeFirst, kRecDegreeWidth), n) || n < 0) {
        throw CoefficientFileError(path, at, "expected the degree n in columns 7-11");
      }
      if (!parse_int(columns(line, kRecOrderFirst, kIntWidth), m) || m < 0 || m > n) {
        throw CoefficientFileError(path, at, "expected the order m (0 <= m <= n) in columns 12-14");
      }
      if (n > file_degree || m > file_order) {
        throw CoefficientFileError(path, at, "expected degree <= " + std::to_string(file_degree) +
                                                 " and order <= " + std::to_string(file_order) +
                                                 " (POTFIELD), got " + two(n, m));
      }
      if (n > k.degree || m > k.order) continue;  // truncated away
      double c = 0.0;
      double s = 0.0;
      if (!parse_double(columns(line, kFirstRealFirst, kRealWidth), c)) {
        throw CoefficientFileError(path, at, "expected a number C_nm in columns 18-38 (" + two(n, m) + ")");
      }
      const std::string_view s_field = trim(columns(line, kSecondRealFirst, kRealWidth));
      if (m > 0 || !s_field.empty()) {
        if (!parse_double(s_field, s)) {
          throw CoefficientFileError(path, at,
                                     "expected a number S_nm in columns 39-59 (" + two(n, m) + ")");
        }
      }
      store_coefficient(k, seen, n, m, c, s, path, at);
      continue;
    }
    if (key == "END") {
      have_end = true;
      break;
    }
    if (line.front() == 'C') continue;  // comment line
    throw CoefficientFileError(path, at, "expected a COMMENT, POTFIELD, RECOEF or END record");
  }
  if (!have_header) {
    throw CoefficientFileError(path, lines.line_number(), "expected a POTFIELD record (none found)");
  }
  if (!have_end) {
    throw CoefficientFileError(path, lines.line_number(),
                               "expected an END record (the file looks truncated)");
  }
  return k;
}

}  // namespace fp::gravity::detail
