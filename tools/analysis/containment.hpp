#pragma once
/// \file
/// Empirical containment regions that do not assume normality: the highest-density region
/// (HDR) of the kernel density estimate holding a fraction p of the weighted impacts
/// (R. J. Hyndman, "Computing and graphing highest density regions", The American Statistician
/// 50(2), 120-126, 1996). The density threshold f_p is the weighted (1 - p) quantile of the
/// leave-one-out densities at the samples, so the region {f >= f_p} holds p of the samples and,
/// for new points from the same distribution, p up to sampling error. Its boundary comes from
/// marching squares on the KDE grid (saddles resolved by the cell-centre mean) and may have
/// several rings and holes (even-odd rule). Limits: the bandwidth is that of the KDE (normal
/// reference, so the region is larger than the true HDR for curved or multimodal data while
/// still holding p; a ridge much narrower than the bandwidth gives a thin band near its crest
/// whose shape, not its content, is noisy); for p near 1 the threshold rests on the N (1 - p) outermost samples, so
/// p = 0.99 needs thousands of samples and p = 0.999 tens of thousands; the region lives in one
/// tangent plane (fine to a few hundred km, see TangentPlane).
#include <vector>

#include "analysis/geo.hpp"
#include "analysis/kernel_density.hpp"

namespace fp::analysis {

/// A region of the tangent plane holding a stated fraction of the weighted samples.
struct ContainmentRegion {
  double fraction = 0;           ///< stated fraction p
  double density_threshold = 0;  ///< f_p, weight per m^2
  std::vector<Ring> rings;       ///< boundary (plane, m); outer rings counter-clockwise, holes clockwise
  /// Inside by the even-odd rule over all rings.
  bool contains(const PlanePoint& x) const { return inside_rings(rings, x); }
  /// Area (m^2): the sum of signed ring areas.
  double area() const;
};

/// f_p: the density threshold whose super-level set holds the fraction p in (0, 1] of the
/// samples' weight (by their leave-one-out densities).
double density_threshold(const KernelDensity& kde, double fraction);

/// Boundary rings of {density >= threshold} by marching squares on the KDE grid.
std::vector<Ring> level_rings(const KernelDensity& kde, double threshold);

/// The containment region for fraction p: density_threshold then level_rings.
ContainmentRegion containment_region(const KernelDensity& kde, double fraction);

}  // namespace fp::analysis
