#include "control/attitude_command.hpp"

#include <algorithm>
#include <cmath>

namespace fp::control {

frames::EulerAngles AttitudeProgramme::programmed(double t) const {
  frames::EulerAngles e;
  if (time.empty()) return e;
  if (t <= time.front()) return {yaw.front(), pitch.front(), 0.0};
  if (t >= time.back()) return {yaw.back(), pitch.back(), 0.0};
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - time.begin());
  const double f = (t - time[i - 1]) / (time[i] - time[i - 1]);
  e.pitch = pitch[i - 1] + f * (pitch[i] - pitch[i - 1]);
  e.yaw = yaw[i - 1] + f * (yaw[i] - yaw[i - 1]);
  return e;
}

Eigen::Matrix3d commanded_dcm(const AttitudeProgramme& p, double t, const Eigen::Vector3d& v_air_v,
                              double airspeed) {
  if (p.mode == AttitudeProgramme::Mode::gravity_turn && t >= p.turn_start && t < p.turn_end &&
      airspeed > p.turn_min_airspeed) {
    Eigen::Vector3d d = v_air_v / airspeed;  // body X along the air-relative velocity
    const frames::EulerAngles reference = p.programmed(t);
    if (p.turn_in_plane) {
      const double az = reference.yaw;
      const Eigen::Vector3d normal(-std::sin(az), std::cos(az), 0.0);  // horizontal, across the azimuth (NED)
      const Eigen::Vector3d in_plane = d - normal.dot(d) * normal;
      if (in_plane.norm() > 1e-3) d = in_plane.normalized();
    }
    if (p.turn_relief >= 1.0) return dcm_along(d);
    const Eigen::Vector3d programmed = frames::dcm_from_euler(reference).transpose() * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d blend = (1.0 - p.turn_relief) * programmed + p.turn_relief * d;
    return dcm_along(blend.norm() > 1e-6 ? Eigen::Vector3d(blend.normalized()) : programmed);
  }
  return frames::dcm_from_euler(p.programmed(t));
}

Eigen::Vector3d turn_towards(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double angle) {
  Eigen::Vector3d across = to - from.dot(to) * from;  // towards `to`, normal to `from`
  if (across.norm() < 1e-9) across = from.unitOrthogonal();
  across.normalize();
  return std::cos(angle) * from + std::sin(angle) * across;
}

Eigen::Vector3d limit_angle_to(const Eigen::Vector3d& d, const Eigen::Vector3d& u, double max_angle) {
  const double angle = std::acos(std::clamp(d.dot(u), -1.0, 1.0));
  return angle <= max_angle ? d : turn_towards(u, d, max_angle);
}

Eigen::Matrix3d dcm_along(const Eigen::Vector3d& d) {
  // thesis Eq. 2-7 at bank 0 with the yaw and pitch of the direction in V (NED) taken from its
  // components instead of angles: cos(yaw) = x / h, sin(yaw) = y / h (yaw 0 if vertical),
  // sin(pitch) = -z, cos(pitch) = h, h = sqrt(x^2 + y^2) of the unit vector.
  const Eigen::Vector3d u = d.normalized();
  const double h = std::sqrt(u.x() * u.x() + u.y() * u.y());
  const double cps = h > 0.0 ? u.x() / h : 1.0, sps = h > 0.0 ? u.y() / h : 0.0;
  const double sth = -u.z(), cth = h;
  Eigen::Matrix3d c;
  c << cth * cps, cth * sps, -sth,  //
      -sps, cps, 0.0,                //
      sth * cps, sth * sps, cth;
  return c;
}

Eigen::Vector3d attitude_error(const Eigen::Matrix3d& c_bv, const Eigen::Matrix3d& c_cv) {
  const Eigen::Matrix3d c = c_bv * c_cv.transpose();
  return 0.5 * Eigen::Vector3d(c(1, 2) - c(2, 1), c(2, 0) - c(0, 2), c(0, 1) - c(1, 0));
}

}  // namespace fp::control
