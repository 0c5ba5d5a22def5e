#include "vehicle/command_link.hpp"

#include <algorithm>

namespace fp::vehicle {

double command_margin(const link::CommandLinkWatch& watch, const dynamics::Environment& env, const VehicleMode& mode,
                      double t, const VehicleState& x) {
  const Eigen::Matrix3d c_gi = env.rotation.c_gi(t);
  const Eigen::Vector3d r_g = c_gi * x.segment<3>(dynamics::idx::position);
  const Eigen::Matrix3d c_bg = (c_gi * c_ib(env, x)).transpose();
  const bool burning = std::any_of(mode.burning.begin(), mode.burning.end(), [](bool b) { return b; });
  return watch.margin(t, r_g, c_bg, burning);
}

}  // namespace fp::vehicle
