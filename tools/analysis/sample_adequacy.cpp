#include "analysis/sample_adequacy.hpp"

#include <cmath>
#include <stdexcept>

namespace fp::analysis {

namespace {
void check(double p) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("sample adequacy: p must be in (0, 1)");
}
}  // namespace

// log1p and expm1 keep the precision for p and C close to 1.
double containment_confidence(double p, long runs) {
  check(p);
  if (runs < 0) throw std::invalid_argument("sample adequacy: negative run count");
  return -std::expm1(static_cast<double>(runs) * std::log1p(p - 1));
}

long runs_for_containment(double p, double confidence) {
  check(p);
  if (!(confidence >= 0 && confidence < 1)) throw std::invalid_argument("sample adequacy: C must be in [0, 1)");
  const double n = std::log1p(-confidence) / std::log1p(p - 1);
  // Rounding can leave an exact integer just above itself: accept it if it already suffices.
  const long below = static_cast<long>(std::floor(n));
  return containment_confidence(p, below) >= confidence ? below : below + 1;
}

}  // namespace fp::analysis
