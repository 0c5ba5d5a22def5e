#pragma once
/// \file text_parse.hpp
/// Internal helpers of the coefficient-file readers: whole-file loading, line iteration and
/// number parsing without iostreams (std::from_chars). Not part of the public API.

#include <string>
#include <string_view>

#include "gravity/coefficients.hpp"

namespace fp::gravity::detail {

/// The highest degree a coefficient file may declare: a complete model within the 256 MiB file
/// limit stops near degree 2600 (EGM2008, degree 2190, is ~180 MB), and a header claiming more
/// would only allocate (n + 1)^2 coefficients for records that cannot be there.
constexpr int kMaxFileDegree = 2700;

/// Whole content of `path`. \throws CoefficientFileError (line 0) if it cannot be read.
std::string load_text(const std::string& path);

/// Iterates over the lines of a text, stripping LF / CR-LF ends and counting lines from 1.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  /// Next line into `line`; false at the end of the text.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned (0 before the first).
  int line_number() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

/// `text` without leading and trailing blanks (space, tab, CR).
std::string_view trim(std::string_view text);

/// Columns [first, first + width) of `line` (0-based), clipped to the line; empty if beyond it.
std::string_view columns(std::string_view line, std::size_t first, std::size_t width);

/// First blank-separated token of `text` starting at `pos`; advances `pos` past it. Empty at end.
std::string_view next_token(std::string_view text, std::size_t& pos);

/// Parses a whole (trimmed) field as a finite double: optional sign, E/e/D/d exponent.
bool parse_double(std::string_view field, double& value);

/// Parses a whole (trimmed) field as a decimal int with optional sign.
bool parse_int(std::string_view field, int& value);

/// Lower-case copy of an ASCII string.
std::string lower(std::string_view text);

/// Parsers of already-loaded text (used by read_coefficient_file to avoid a second read).
Coefficients parse_gmat_cof(const std::string& path, std::string_view text, int max_degree);
Coefficients parse_icgem_gfc(const std::string& path, std::string_view text, int max_degree);

/// Stores (n, m, C, S) into `k` after the checks common to both formats: C̄_00 = 1 and zero
/// degree-1 terms; no duplicate (tracked in `seen`, one flag per triangular index).
/// \throws CoefficientFileError at `path`:`line` when a check fails.
void store_coefficient(Coefficients& k, std::string& seen, int n, int m, double c, double s,
                       const std::string& path, int line);

}  // namespace fp::gravity::detail
