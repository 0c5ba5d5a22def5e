#include "vehicle/aero_body.hpp"

#include "aero/wrench.hpp"

namespace fp::vehicle {

dynamics::Wrench aero_body_wrench(const AeroBody& body, const aero::CpOption& cp,
                                  const dynamics::FlightConditions& fc, const Eigen::Vector3d& cm,
                                  bool powered, double drag_scale) {
  return aero_body_wrench(body, cp, fc, aero::incidence(fc.v_air_b, fc.airspeed), cm, powered, drag_scale);
}

dynamics::Wrench aero_body_wrench(const AeroBody& body, const aero::CpOption& cp,
                                  const dynamics::FlightConditions& fc, const aero::Incidence& incidence,
                                  const Eigen::Vector3d& cm, bool powered, double drag_scale) {
  dynamics::Wrench w;
  if (fc.airspeed <= 0.0 || fc.dynamic_pressure <= 0.0) return w;
  aero::AeroCoefficients c = aero::aero_coefficients(
      body.aero, incidence, fc.mach, fc.dynamic_pressure, powered, cp, -cm.x());
  c.axial *= drag_scale;
  const aero::AeroWrench a = aero::aero_wrench(c, fc.dynamic_pressure, body.aero.geometry().reference_area(),
                                               fc.v_air_b / fc.airspeed, cm, body.axis_offset_yz);
  w.force_i = a.force;
  w.torque_b = a.moment;
  return w;
}

}  // namespace fp::vehicle
