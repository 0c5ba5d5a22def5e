#include "analysis/footprint.hpp"

namespace fp::analysis {

Footprint analyse_footprint(const std::vector<GeoPoint>& impacts,
                            const std::vector<double>& weights, const FootprintOptions& options) {
  const GeoPoint mip = mean_impact_point(impacts, weights);
  const TangentPlane plane(mip);
  const auto x = plane.to_plane(impacts);
  Footprint f{mip, plane, weighted_moments(x, weights), {}, {}};
  for (double k : options.sigma_levels) f.ellipses.push_back(sigma_ellipse(f.moments.covariance, k));
  if (!options.fractions.empty()) {
    const KernelDensity kde(x, weights, options.kde);
    for (double p : options.fractions) f.contours.push_back(containment_region(kde, p));
  }
  return f;
}

}  // namespace fp::analysis
