#pragma once
/// Guidance targets from orbit elements: the cutoff radius, speed and flight-path angle of an
/// insertion at perigee of a (perigee, apogee) orbit, and the orbit plane's normal from an
/// inclination through a given position (the pad at liftoff) or from a launch azimuth.
#include <Eigen/Core>
#include <stdexcept>

#include "guidance/upfg.hpp"

namespace fp::guidance {

/// Insertion at the perigee of the orbit with these altitudes above radius `reference` (m):
/// r = reference + h_p, v = sqrt(mu (2 / r - 1 / a)), flight-path angle 0. Throws
/// std::invalid_argument if the apogee is below the perigee or the perigee not above 0.
Target perigee_insertion(double perigee_altitude, double apogee_altitude, double reference, double mu,
                         const Eigen::Vector3d& normal);

/// Unit normal (along r x v) of the plane of inclination i (rad) through position p (inertial,
/// z the pole), flown northward (ascending) or southward across p. Throws
/// std::invalid_argument if |cos i| > cos(latitude of p): the plane cannot reach the pad.
Eigen::Vector3d plane_through(const Eigen::Vector3d& p, double inclination, bool ascending);

/// Unit normal of the plane through position p containing direction d (e.g. the launch azimuth).
Eigen::Vector3d plane_containing(const Eigen::Vector3d& p, const Eigen::Vector3d& d);

/// Inclination (rad) of the plane with this normal.
double inclination_of(const Eigen::Vector3d& normal);

}  // namespace fp::guidance
