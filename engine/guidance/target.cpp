#include "guidance/target.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

namespace fp::guidance {

Target perigee_insertion(double perigee_altitude, double apogee_altitude, double reference, double mu,
                         const Eigen::Vector3d& normal) {
  if (!(perigee_altitude > 0)) throw std::invalid_argument("the target perigee must lie above the reference surface");
  if (!(apogee_altitude >= perigee_altitude))
    throw std::invalid_argument("the target apogee (" + std::to_string(apogee_altitude) + " m) is below its perigee (" +
                                std::to_string(perigee_altitude) + " m)");
  Target t;
  t.radius = reference + perigee_altitude;
  const double a = reference + 0.5 * (perigee_altitude + apogee_altitude);
  t.speed = std::sqrt(mu * (2.0 / t.radius - 1.0 / a));  // vis-viva
  t.flight_path_angle = 0.0;
  t.normal = normal.normalized();
  return t;
}

Eigen::Vector3d plane_through(const Eigen::Vector3d& p, double inclination, bool ascending) {
  const Eigen::Vector3d up = p.normalized(), pole = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d east = pole.cross(up).normalized();
  const Eigen::Vector3d north = up.cross(east);
  // n = alpha east + beta north (n is perpendicular to up); n . pole = beta cos(latitude).
  const double cos_lat = north.dot(pole);
  const double beta = std::cos(inclination) / cos_lat;
  if (!(std::abs(beta) <= 1.0))
    throw std::invalid_argument("an orbit of inclination " + std::to_string(inclination * 180 / 3.14159265358979323846) +
                                " deg cannot pass over the pad at latitude " +
                                std::to_string(std::asin(up.z()) * 180 / 3.14159265358979323846) + " deg");
  // The motion n x up = -alpha north + beta east: northward (ascending) needs alpha < 0.
  const double alpha = (ascending ? -1.0 : 1.0) * std::sqrt(1.0 - beta * beta);
  return (alpha * east + beta * north).normalized();
}

Eigen::Vector3d plane_containing(const Eigen::Vector3d& p, const Eigen::Vector3d& d) { return p.cross(d).normalized(); }

double inclination_of(const Eigen::Vector3d& normal) { return std::acos(std::clamp(normal.normalized().z(), -1.0, 1.0)); }

}  // namespace fp::guidance
