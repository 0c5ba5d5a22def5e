#pragma once
/// \file
/// The footprint of a group of impacts (one fragment class, one failure window): mean impact
/// point, covariance in the tangent plane about it, k-sigma ellipses and empirical contours.
#include <vector>

#include "analysis/containment.hpp"
#include "analysis/ellipse.hpp"
#include "analysis/geo.hpp"
#include "analysis/kernel_density.hpp"

namespace fp::analysis {

struct FootprintOptions {
  std::vector<double> sigma_levels{1, 2, 3};       ///< k of the k-sigma ellipses
  std::vector<double> fractions{0.5, 0.9, 0.99};   ///< p of the containment contours
  KdeOptions kde;
};

struct Footprint {
  GeoPoint mean_impact_point;
  TangentPlane plane;                       ///< about the mean impact point
  PlaneMoments moments;                     ///< in `plane`; the mean is ~0 by construction
  std::vector<SigmaEllipse> ellipses;       ///< one per sigma level, about moments.mean
  std::vector<ContainmentRegion> contours;  ///< one per fraction, in `plane`
};

/// Footprint of weighted impacts (`weights` empty: equal weights).
Footprint analyse_footprint(const std::vector<GeoPoint>& impacts,
                            const std::vector<double>& weights = {},
                            const FootprintOptions& options = {});

}  // namespace fp::analysis
