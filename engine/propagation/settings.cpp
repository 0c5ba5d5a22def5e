#include "propagation/settings.hpp"

namespace fp::propagation {

std::string to_string(Method m) {
  switch (m) {
    case Method::dopri5: return "dopri5";
    case Method::rkf78: return "rkf78";
    case Method::rk4: return "rk4";
  }
  return "?";
}

std::string to_string(Status s) {
  switch (s) {
    case Status::completed: return "completed";
    case Status::nan_state: return "nan_state";
    case Status::step_collapse: return "step_collapse";
    case Status::step_limit: return "step_limit";
    case Status::integrator_error: return "integrator_error";
    case Status::guidance_failure: return "guidance_failure";
  }
  return "?";
}

}  // namespace fp::propagation
