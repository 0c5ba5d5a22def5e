#pragma once
/// \file
/// How many Monte Carlo runs show a containment probability (DESIGN.md sect. 5). If a region
/// held less than p of the impacts, N runs would all land inside with probability below p^N;
/// so N runs with none outside demonstrate containment p at confidence C = 1 - p^N, and
/// N = ln(1 - C) / ln(p) runs are needed (the zero-failure binomial test; 852 runs for
/// p = 99.73 % at C = 90 %).
namespace fp::analysis {

/// C = 1 - p^N for 0 < p < 1 and N >= 0 runs with none outside.
double containment_confidence(double p, long runs);

/// Smallest N with 1 - p^N >= C, i.e. ceil(ln(1 - C) / ln p), for 0 < p < 1 and 0 <= C < 1.
/// Throws std::invalid_argument outside those ranges.
long runs_for_containment(double p, double confidence);

}  // namespace fp::analysis
