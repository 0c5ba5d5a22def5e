#include "frames/earth_rotation.hpp"

#include <erfa.h>

#include <cmath>

namespace fp::frames {

Eigen::Matrix3d r3(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, s, 0, -s, c, 0, 0, 0, 1;
  return m;
}

EarthRotation::EarthRotation(const time::Epoch& epoch, bool rotating, double xp, double yp) {
  double rc2t[3][3];
  eraC2t06a(epoch.tt1, epoch.tt2, epoch.ut1_1, epoch.ut1_2, xp, yp, rc2t);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c_gi0_(i, j) = rc2t[i][j];
  rate_ = rotating ? kEarthRotationRate : 0.0;
  omega_i_ = c_gi0_.transpose() * Eigen::Vector3d(0, 0, rate_);
}

EarthRotation::EarthRotation(const Eigen::Matrix3d& c_gi0, double rate)
    : c_gi0_(c_gi0), rate_(rate), omega_i_(c_gi0.transpose() * Eigen::Vector3d(0, 0, rate)) {}

Eigen::Matrix3d EarthRotation::c_gi(double t) const {
  if (rate_ == 0.0) return c_gi0_;
  // r3(rate t) c_gi0 without the products with r3's zeros and one (the same numbers).
  const double c = std::cos(rate_ * t), s = std::sin(rate_ * t);
  Eigen::Matrix3d m;
  m.row(0) = c * c_gi0_.row(0) + s * c_gi0_.row(1);
  m.row(1) = c * c_gi0_.row(1) - s * c_gi0_.row(0);
  m.row(2) = c_gi0_.row(2);
  return m;
}

Eigen::Vector3d EarthRotation::velocity_to_i(const Eigen::Vector3d& r_g,
                                             const Eigen::Vector3d& v_g, double t) const {
  const Eigen::Matrix3d cig = c_gi(t).transpose();
  const Eigen::Vector3d r_i = cig * r_g;
  return cig * v_g + omega_i_.cross(r_i);
}

double earth_rotation_angle(const time::Epoch& epoch) {
  return eraEra00(epoch.ut1_1, epoch.ut1_2);
}

}  // namespace fp::frames
