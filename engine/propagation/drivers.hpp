#pragma once
/// Thin drivers over Boost.odeint that give the stepping loop one interface: initialize, one
/// accepted step, the step's end points, and a dense-output state anywhere inside the step.
/// The systems are passed with std::cref (odeint copies systems by value). A system type Sys
/// provides `operator()(const State&, State&, double) const`.
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#pragma GCC diagnostic pop

#include "propagation/settings.hpp"

namespace fp::propagation {

namespace odeint = boost::numeric::odeint;

/// Raised by a driver when the adaptive step cannot be made to pass the error test.
class StepCollapse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Step-size control with the PI controller and Lund's stabilisation (Hairer, Norsett &
/// Wanner, Solving ODEs I, 2nd ed., section IV.2 and their code DOPRI5: beta = 0.04, safety
/// 0.9, factors in [0.2, 10]) in place of odeint's I controller, through odeint's StepAdjuster
/// interface. Where stability rather than accuracy bounds the step (the TVC actuator's 0.1 s
/// lag bounds dopri5 to ~0.33 s, the stability boundary over 10 /s), the I controller grows the
/// step past the boundary and has it rejected; the PI controller holds it nearer (on a lag
/// alone, tests/propagation: 6.3 evaluations a step against 6.9; on the Delta II sweep 3 % of
/// the vehicle's evaluations, most of its rejected steps being the first after a restart,
/// propagate.hpp). After a rejection the next step does not grow.
class PiStepAdjuster {
 public:
  explicit PiStepAdjuster(double max_dt) : max_dt_(max_dt) {}
  double decrease_step(double dt, double error, int error_order) const {
    const double fac11 = std::pow(error, 1.0 / (error_order + 1) - 0.75 * kBeta);
    rejected_ = true;
    return std::min(max_dt_, dt / std::min(kMaxShrink, fac11 / kSafety));
  }
  double increase_step(double dt, double error, int stepper_order) const {
    const double err = std::max(error, 1e-10);
    double fac = std::pow(err, 1.0 / stepper_order - 0.75 * kBeta) / std::pow(err_old_, kBeta);
    fac = std::clamp(fac / kSafety, 1.0 / kMaxGrow, kMaxShrink);
    double next = std::min(max_dt_, dt / fac);
    if (rejected_) next = std::min(next, dt);
    rejected_ = false;
    err_old_ = std::max(error, 1e-4);
    return next;
  }
  bool check_step_size_limit(double dt) const { return dt <= max_dt_; }
  double get_max_dt() const { return max_dt_; }

 private:
  static constexpr double kBeta = 0.04, kSafety = 0.9, kMaxShrink = 5.0, kMaxGrow = 10.0;
  double max_dt_;
  mutable double err_old_ = 1e-4;
  mutable bool rejected_ = false;
};

/// runge_kutta_dopri5 under the PI step-size controller, with its native 4th-order dense
/// output: odeint's controlled FSAL stepper and interpolant, and the two state/derivative
/// buffers of odeint's dense_output_runge_kutta kept here so that a step can be shortened
/// (set_step: to end on an event known in advance) without throwing away the last stage's
/// derivative, which is the next step's first (FSAL). A restart (initialize) evaluates it anew.
template <class State>
class Dopri5Driver {
  using Stepper = odeint::runge_kutta_dopri5<State, double, State, double,
                                             odeint::vector_space_algebra>;
  using Checker = odeint::default_error_checker<double, odeint::vector_space_algebra,
                                                odeint::default_operations>;
  using Controlled = odeint::controlled_runge_kutta<Stepper, Checker, PiStepAdjuster,
                                                    odeint::initially_resizer,
                                                    odeint::explicit_error_stepper_fsal_tag>;

 public:
  explicit Dopri5Driver(const Settings& s)
      : ctrl_(Checker(s.abs_tol, s.rel_tol), PiStepAdjuster(s.max_step), Stepper()) {}

  template <class Sys>
  void initialize(const Sys&, const State& x, double t, double dt) {
    x_[cur_] = x;
    t1_ = t;
    dt_ = dt;
    have_deriv_ = false;
  }
  /// The next step's size, from the current state (its derivative kept).
  void set_step(double dt) { dt_ = dt; }
  template <class Sys>
  void step(const Sys& sys) {
    if (!have_deriv_) {
      sys(x_[cur_], d_[cur_], t1_);
      have_deriv_ = true;
    }
    odeint::failed_step_checker fail_checker;  // odeint's limit of 500 rejections in a row
    const int old = 1 - cur_;
    t0_ = t1_;
    while (ctrl_.try_step(std::cref(sys), x_[cur_], d_[cur_], t1_, x_[old], d_[old], dt_) ==
           odeint::fail)
      fail_checker();
    cur_ = old;
  }
  double t0() const { return t0_; }
  double t1() const { return t1_; }
  double dt() const { return dt_; }
  const State& x1() const { return x_[cur_]; }
  void state_at(double t, State& out) const {
    const int old = 1 - cur_;
    ctrl_.stepper().calc_state(t, out, x_[old], d_[old], t0_, x_[cur_], d_[cur_], t1_);
  }

 private:
  Controlled ctrl_;
  State x_[2], d_[2];
  int cur_ = 0;
  double t0_ = 0.0, t1_ = 0.0, dt_ = 0.0;
  bool have_deriv_ = false;
};

/// Common part of the drivers of steppers without a dense output (rkf78, rk4): the state inside
/// an accepted step is one step of the same method from the step's start, so it is as accurate
/// as the step itself (a Hermite interpolant is not, for the long steps of rkf78). Sys is the
/// system type the driver is used with; its address is kept from initialize().
template <class State, class Sys, class Stepper>
class SubstepDriverBase {
 public:
  double t0() const { return t0_; }
  double t1() const { return t1_; }
  const State& x1() const { return x1_; }
  void state_at(double t, State& out) const {
    if (t == t1_) {
      out = x1_;
      return;
    }
    substep_.do_step(std::cref(*sys_), x0_, d0_, t0_, out, t - t0_);
  }

 protected:
  void start(const Sys& sys, const State& x, double t) {
    sys_ = &sys;
    x0_ = x1_ = x;
    t0_ = t1_ = t;
    sys(x1_, d1_, t1_);
    d0_ = d1_;
  }
  void advanced(const State& x, double t) {
    x0_ = x1_;
    d0_ = d1_;
    t0_ = t1_;
    x1_ = x;
    t1_ = t;
    (*sys_)(x1_, d1_, t1_);
  }
  const Sys* sys_ = nullptr;
  State x0_, d0_, x1_, d1_;
  double t0_ = 0, t1_ = 0;
  mutable Stepper substep_;
};

template <class State>
using Rkf78Stepper =
    odeint::runge_kutta_fehlberg78<State, double, State, double, odeint::vector_space_algebra>;
template <class State>
using Rk4Stepper = odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra>;

/// runge_kutta_fehlberg78 under odeint's step-size controller.
template <class State, class Sys>
class Rkf78Driver : public SubstepDriverBase<State, Sys, Rkf78Stepper<State>> {
  using Controlled = odeint::controlled_runge_kutta<Rkf78Stepper<State>>;

 public:
  explicit Rkf78Driver(const Settings& s)
      : ctrl_(odeint::make_controlled(s.abs_tol, s.rel_tol, s.max_step, Rkf78Stepper<State>())) {}

  void initialize(const Sys& sys, const State& x, double t, double dt) {
    this->start(sys, x, t);
    dt_ = dt;
  }
  void set_step(double dt) { dt_ = dt; }
  void step(const Sys& sys) {
    State x = this->x1_;
    double t = this->t1_;
    for (int tries = 0; tries < 500; ++tries) {
      if (ctrl_.try_step(std::cref(sys), x, this->d1_, t, dt_) == odeint::success) {
        this->advanced(x, t);
        return;
      }
    }
    throw StepCollapse("rkf78: 500 step-size reductions without passing the error test");
  }
  double dt() const { return dt_; }

 private:
  Controlled ctrl_;
  double dt_ = 0.1;
};

/// Classical fourth-order Runge-Kutta with a fixed step.
template <class State, class Sys>
class Rk4Driver : public SubstepDriverBase<State, Sys, Rk4Stepper<State>> {
 public:
  explicit Rk4Driver(const Settings& s) : h_(s.fixed_step) {}

  void initialize(const Sys& sys, const State& x, double t, double) { this->start(sys, x, t); }
  void set_step(double) {}  // the step is fixed
  void step(const Sys& sys) {
    State x;
    stepper_.do_step(std::cref(sys), this->x1_, this->d1_, this->t1_, x, h_);
    this->advanced(x, this->t1_ + h_);
  }
  double dt() const { return h_; }

 private:
  Rk4Stepper<State> stepper_;
  double h_;
};

}  // namespace fp::propagation
