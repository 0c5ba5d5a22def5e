// Zero-failure sample sizes: DESIGN.md sect. 5 (852 runs for 99.73 % at 90 %) and the
// first-order Wilks number, 59 runs for 95 % at 95 % (S. S. Wilks, Ann. Math. Statist. 12,
// 91-96, 1941), plus an exact case (p = 1/2, C = 3/4: 1 - 1/4 at N = 2).
#include <catch2/catch.hpp>

#include <stdexcept>

#include "analysis/sample_adequacy.hpp"

using namespace fp::analysis;

TEST_CASE("runs for containment: DESIGN.md and Wilks") {
  CHECK(runs_for_containment(0.9973, 0.90) == 852);
  CHECK(containment_confidence(0.9973, 852) >= 0.90);
  CHECK(containment_confidence(0.9973, 851) < 0.90);
  CHECK(runs_for_containment(0.95, 0.95) == 59);
  CHECK(runs_for_containment(0.5, 0.75) == 2);
  CHECK(containment_confidence(0.5, 2) == Approx(0.75));
  CHECK(containment_confidence(0.9, 0) == 0);
  CHECK(runs_for_containment(0.9, 0) == 0);
}

TEST_CASE("sample adequacy rejects p or C outside their ranges") {
  CHECK_THROWS_AS(runs_for_containment(1.0, 0.9), std::invalid_argument);
  CHECK_THROWS_AS(runs_for_containment(0.9, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(containment_confidence(0.0, 10), std::invalid_argument);
  CHECK_THROWS_AS(containment_confidence(0.5, -1), std::invalid_argument);
}
