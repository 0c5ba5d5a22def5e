// Readers of GMAT .cof and ICGEM .gfc files (engine/gravity/coefficient_file.hpp).
// References: the published EGM96 values (data/gravity/README.md: C̄_20 =
// -4.84165371736e-4) and the records of EGM96.cof / JGM3.cof themselves; synthetic files written
// to a temporary directory at test time for the .gfc format and for the error cases.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "gravity/coefficient_file.hpp"
#include "gravity_test_support.hpp"

namespace fs = std::filesystem;
namespace g = fp::gravity;
namespace t = fp::gravity::test;
using Catch::Matchers::Contains;

namespace {
// Writes `text` to a fresh file in the temporary directory and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "fp_gravity_tests";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// A degree-3 .cof with EGM96's values (CR-LF ends, like the shipped files).
std::string tiny_cof(const std::string& line_2_2 = "RECOEF    2  2    2.43914352398000E-06-1.40016683654000E-06",
                     const std::string& extra = "", bool with_end = true) {
  std::string s =
      "COMMENT   1\r\n"
      "CCCCC tiny test field CCCCC\r\n"
      "POTFIELD  3  3  1 3.98600441500000E+14 6.37813630000000E+06 1.00000000000000E+00\r\n"
      "RECOEF    2  0   -4.84165371736000E-04\r\n"
      "RECOEF    2  1   -1.86987635955000E-10 1.19528012031000E-09\r\n" +
      line_2_2 + "\r\n" +
      "RECOEF    3  0    9.57254173792000e-07\r\n"
      "RECOEF    3  3    7.21072657057000D-07 1.41435626958000E-06\r\n" +
      extra + (with_end ? "END \r\n" : "");
  return s;
}

std::string tiny_gfc(const std::string& norm = "fully_normalized", const std::string& extra = "",
                     bool with_end_of_head = true) {
  return "generating_institute   Footprint tests\n"
         "product_type           gravity_field\n"
         "modelname              tiny\n"
         "earth_gravity_constant 0.3986004415E+15\n"
         "radius                 0.63781363E+07\n"
         "max_degree             3\n"
         "norm                   " + norm + "\n"
         "tide_system            tide_free\n"
         "errors                 formal\n"
         "\n"
         "key   L  M       C                     S                 sigma C    sigma S\n" +
         std::string(with_end_of_head ? "end_of_head =================================\n" : "") +
         "gfc   0  0  1.0D+00                 0.0D+00              0.0  0.0\n"
         "gfc   2  0 -0.484165371736D-03      0.0                  1e-12 0.0\n"
         "gfc   2  2  0.243914352398E-05     -0.140016683654E-05   1e-12 1e-12\n"
         "gfct  3  0  0.957254173792e-06      0.0                  0 0 19860101.0\n"
         "trnd  3  0  1.0e-11                 0.0                  0 0\n"
         "gfc   3  3  0.721072657057E-06      0.141435626958E-05\n" +
         extra;
}
}  // namespace

TEST_CASE("EGM96.cof is read completely and fast", "[gravity][io]") {
  // Reference: README C̄_20 and the file's own records; exact equality (correctly rounded parse).
  const auto start = std::chrono::steady_clock::now();
  const g::Coefficients k = g::read_gmat_cof(t::egm96_path());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds < 0.3);
  CHECK(k.degree == 360);
  CHECK(k.order == 360);
  CHECK(k.gm == 3.986004415e14);
  CHECK(k.radius == 6378136.3);
  CHECK(k.c.size() == 361u * 362u / 2u);
  CHECK(k.C(0, 0) == 1.0);
  CHECK(k.C(1, 0) == 0.0);
  CHECK(k.C(1, 1) == 0.0);
  CHECK(k.C(2, 0) == -4.84165371736e-4);
  CHECK(k.S(2, 0) == 0.0);
  CHECK(k.C(2, 2) == 2.43914352398e-06);
  CHECK(k.S(2, 2) == -1.40016683654e-06);
  CHECK(k.C(360, 357) == -6.28042366728e-12);
  CHECK(k.S(360, 360) == -8.30224945525e-11);
  // The built-in zonal set is EGM96's.
  const g::Coefficients z = g::builtin_zonal();
  for (int n = 2; n <= 6; ++n) CHECK(z.C(n, 0) == k.C(n, 0));
  CHECK(z.gm == k.gm);
  CHECK(z.radius == k.radius);
}

TEST_CASE("JGM3.cof (lower-case exponents) and degree truncation", "[gravity][io]") {
  // Reference: records of JGM3.cof / EGM96.cof.
  const g::Coefficients j = g::read_coefficient_file(t::jgm3_path());
  CHECK(j.degree == 70);
  CHECK(j.order == 70);
  CHECK(j.C(2, 0) == -4.84165374886470e-04);
  CHECK(j.C(2, 2) == 2.43926074865630e-06);
  CHECK(j.S(2, 2) == -1.40026639758800e-06);

  const g::Coefficients full = g::read_gmat_cof(t::egm96_path());
  const g::Coefficients k8 = g::read_gmat_cof(t::egm96_path(), 8);
  CHECK(k8.degree == 8);
  CHECK(k8.order == 8);
  CHECK(k8.c.size() == 45u);
  for (int n = 0; n <= 8; ++n) {
    for (int m = 0; m <= n; ++m) {
      CHECK(k8.C(n, m) == full.C(n, m));
      CHECK(k8.S(n, m) == full.S(n, m));
    }
  }
  const g::Coefficients k0 = g::read_gmat_cof(t::egm96_path(), 0);
  CHECK(k0.degree == 0);
  CHECK(k0.c.size() == 1u);
}

TEST_CASE(".cof errors name the file and line", "[gravity][io]") {
  const std::string missing = (fs::temp_directory_path() / "fp_gravity_no_such_file.cof").string();
  CHECK_THROWS_WITH(g::read_gmat_cof(missing), Contains(missing) && Contains("cannot open"));
  CHECK_THROWS_AS(g::read_coefficient_file(missing), g::CoefficientFileError);

  const std::string good = write_temp("good.cof", tiny_cof());
  const g::Coefficients k = g::read_gmat_cof(good);
  CHECK(k.C(3, 3) == 7.21072657057e-07);  // D exponent
  CHECK(k.C(3, 0) == 9.57254173792e-07);  // lower-case e
  CHECK(k.S(2, 2) == -1.40016683654e-06);  // touching fields

  // Degree above the file degree (POTFIELD at line 3).
  CHECK_THROWS_WITH(g::read_gmat_cof(good, 4), Contains(good + ":3:") && Contains("file degree 3"));
  CHECK_THROWS_WITH(g::read_gmat_cof(t::egm96_path(), 361), Contains(t::egm96_path() + ":7:"));

  const std::string bad = write_temp(
      "bad.cof", tiny_cof("RECOEF    2  2    2.439143X2398000E-06-1.40016683654000E-06"));
  CHECK_THROWS_WITH(g::read_gmat_cof(bad), Contains(bad + ":6:") && Contains("C_nm"));
  try {
    g::read_gmat_cof(bad);
  } catch (const g::CoefficientFileError& e) {
    CHECK(e.path() == bad);
    CHECK(e.line() == 6);
  }
  const std::string bad_s = write_temp("bad_s.cof", tiny_cof("RECOEF    2  2    2.43914352398000E-06"));
  CHECK_THROWS_WITH(g::read_gmat_cof(bad_s), Contains(bad_s + ":6:") && Contains("S_nm"));

  const std::string beyond = write_temp("beyond.cof", tiny_cof(
      "RECOEF    2  2    2.43914352398000E-06-1.40016683654000E-06", "RECOEF    4  0    1.0E-07\r\n"));
  CHECK_THROWS_WITH(g::read_gmat_cof(beyond), Contains(beyond + ":9:") && Contains("degree <= 3"));

  const std::string dup = write_temp("dup.cof", tiny_cof(
      "RECOEF    2  2    2.43914352398000E-06-1.40016683654000E-06", "RECOEF    2  0    1.0E-07\r\n"));
  CHECK_THROWS_WITH(g::read_gmat_cof(dup), Contains(dup + ":9:") && Contains("once"));

  const std::string truncated = write_temp("truncated.cof", tiny_cof(
      "RECOEF    2  2    2.43914352398000E-06-1.40016683654000E-06", "", false));
  CHECK_THROWS_WITH(g::read_gmat_cof(truncated), Contains(truncated + ":8:") && Contains("END"));

  const std::string no_header = write_temp("no_header.cof", "COMMENT   0\r\nRECOEF    2  0   -4.8E-04\r\nEND\r\n");
  CHECK_THROWS_WITH(g::read_gmat_cof(no_header), Contains(no_header + ":2:") && Contains("POTFIELD"));
  const std::string empty = write_temp("empty.cof", "");
  CHECK_THROWS_WITH(g::read_gmat_cof(empty), Contains(empty) && Contains("POTFIELD"));
  CHECK_THROWS_WITH(g::read_coefficient_file(empty), Contains(empty) && Contains("POTFIELD"));
}

TEST_CASE("ICGEM .gfc is read, including D exponents and gfct at its epoch", "[gravity][io]") {
  // Reference: the synthetic file's own values (copied from EGM96's records).
  const std::string path = write_temp("tiny.gfc", tiny_gfc());
  for (const g::Coefficients& k : {g::read_icgem_gfc(path), g::read_coefficient_file(path)}) {
    CHECK(k.degree == 3);
    CHECK(k.order == 3);
    CHECK(k.gm == 3.986004415e14);
    CHECK(k.radius == 6378136.3);
    CHECK(k.C(0, 0) == 1.0);
    CHECK(k.C(2, 0) == -4.84165371736e-4);
    CHECK(k.C(2, 2) == 2.43914352398e-06);
    CHECK(k.S(2, 2) == -1.40016683654e-06);
    CHECK(k.C(3, 0) == 9.57254173792e-07);  // gfct: static value at t0, trnd ignored
    CHECK(k.C(3, 3) == 7.21072657057e-07);
    CHECK(k.C(3, 1) == 0.0);  // absent records are zero
  }
  const g::Coefficients k2 = g::read_icgem_gfc(path, 2);
  CHECK(k2.degree == 2);
  CHECK(k2.c.size() == 6u);
  CHECK(k2.C(2, 2) == 2.43914352398e-06);
}

TEST_CASE(".gfc errors name the file and line", "[gravity][io]") {
  const std::string missing = (fs::temp_directory_path() / "fp_gravity_no_such_file.gfc").string();
  CHECK_THROWS_WITH(g::read_icgem_gfc(missing), Contains(missing) && Contains("cannot open"));

  const std::string path = write_temp("deg.gfc", tiny_gfc());
  CHECK_THROWS_WITH(g::read_icgem_gfc(path, 4), Contains(path + ":6:") && Contains("max_degree 3"));

  const std::string unnorm = write_temp("unnorm.gfc", tiny_gfc("unnormalized"));
  CHECK_THROWS_WITH(g::read_icgem_gfc(unnorm), Contains(unnorm + ":7:") && Contains("fully_normalized"));

  const std::string no_head = write_temp("no_head.gfc", tiny_gfc("fully_normalized", "", false));
  CHECK_THROWS_WITH(g::read_icgem_gfc(no_head), Contains(no_head + ":17:") && Contains("end_of_head"));

  const std::string bad = write_temp("bad.gfc", tiny_gfc("fully_normalized", "gfc   3  1  0.2O3E-05  0.0\n"));
  CHECK_THROWS_WITH(g::read_icgem_gfc(bad), Contains(bad + ":19:") && Contains("C_nm"));

  const std::string beyond = write_temp("beyond.gfc", tiny_gfc("fully_normalized", "gfc   4  0  1e-7  0.0\n"));
  CHECK_THROWS_WITH(g::read_icgem_gfc(beyond), Contains(beyond + ":19:") && Contains("max_degree 3"));

  const std::string dup = write_temp("dup.gfc", tiny_gfc("fully_normalized", "gfct  3  0  1e-7  0.0 0 0 20000101\n"));
  CHECK_THROWS_WITH(g::read_icgem_gfc(dup), Contains(dup + ":19:") && Contains("once"));

  const std::string odd = write_temp("odd.gfc", tiny_gfc("fully_normalized", "xyz   3  1  1e-7  0.0\n"));
  CHECK_THROWS_WITH(g::read_icgem_gfc(odd), Contains(odd + ":19:") && Contains("gfc"));

  // A header claiming a degree no file within the size limit can hold is refused, not allocated.
  std::string huge_text = tiny_gfc();
  huge_text.replace(huge_text.find("max_degree             3"), 24, "max_degree     100000000");
  const std::string huge = write_temp("huge.gfc", huge_text);
  CHECK_THROWS_WITH(g::read_icgem_gfc(huge), Contains(huge + ":6:") && Contains("max_degree in [0, 2700]"));

  const std::string deg1 = write_temp("deg1.gfc", tiny_gfc("fully_normalized", "gfc   1  1  1e-9  0.0\n"));
  CHECK_THROWS_WITH(g::read_icgem_gfc(deg1), Contains(deg1 + ":19:") && Contains("degree-1"));
}
