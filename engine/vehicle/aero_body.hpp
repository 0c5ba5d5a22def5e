#pragma once
/// Aerodynamic force and moment of one axisymmetric body of the vehicle.
#include "dynamics/flight_conditions.hpp"
#include "dynamics/state.hpp"
#include "vehicle/vehicle_model.hpp"

namespace fp::vehicle {

/// Force in body axes (stored in Wrench::force_i, N) and moment about the CM cm (B, m) in
/// Wrench::torque_b (N m): axial and normal force of fp::aero at the body's CP (thesis
/// Eqs. 2-36, 2-41 with the air-relative velocity).
dynamics::Wrench aero_body_wrench(const AeroBody& body, const aero::CpOption& cp,
                                  const dynamics::FlightConditions& fc, const Eigen::Vector3d& cm,
                                  bool powered, double drag_scale = 1.0);
/// The same at the incidence aero::incidence(fc.v_air_b, fc.airspeed), formed once for all the bodies.
dynamics::Wrench aero_body_wrench(const AeroBody& body, const aero::CpOption& cp,
                                  const dynamics::FlightConditions& fc, const aero::Incidence& incidence,
                                  const Eigen::Vector3d& cm, bool powered, double drag_scale);

}  // namespace fp::vehicle
