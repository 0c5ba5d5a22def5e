#pragma once
/// The stepping loop (STYLE.md points 6-8): we own the loop, odeint provides steps and dense
/// output. After each accepted step every event function g is checked for a sign change in the
/// wanted direction; roots are located on the dense output with TOMS 748 (never by
/// re-integration) and handled in time order. An event's action may stop the run, let it go on,
/// or change the state/model and restart the stepper (a discontinuity). A numerical failure
/// ends the run with a status and a reason, never an exception or an abort.
///
/// Events concept (duck-typed, no virtual dispatch):
///   int count() const;                               // <= kMaxEvents
///   double g(int i, double t, const State& x) const;
///   int direction(int i) const;                      // -1 falling, +1 rising, 0 either
///   EventAction action(int i, double t, State& x);   // may edit x for a restart
///   void initialize(double t0, const State& x0);      // optional, called once at the start
///   double next_time() const;                         // optional: the next event known in
///                                                     // advance (a schedule); steps end on it
///   bool restart_at_kink() const;                     // optional: the last action's restart
///                                                     // is at a kink, not a jump (below)
/// Observer concept:
///   void on_step(const Interp& dense, double t0, double t1);  // dense.state_at(t, out)
///   void on_event(int i, double t, const State& x);
#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>

#include "propagation/drivers.hpp"

namespace fp::propagation {

enum class EventAction { proceed, stop, restart };
constexpr int kMaxEvents = 32;

template <class State>
struct Outcome {
  Status status = Status::completed;
  std::string reason;          ///< empty when completed normally
  double t = 0.0;              ///< s, final time
  State x;                     ///< final state
  int final_event = -1;        ///< event that stopped the run, -1 for the end time
  std::int64_t steps = 0;      ///< accepted steps
  std::int64_t rhs_evaluations = 0;
};

namespace detail {

/// Counts right-hand-side evaluations.
template <class Sys>
struct Counted {
  const Sys* sys;
  std::int64_t* count;
  template <class State>
  void operator()(const State& x, State& dxdt, double t) const {
    ++*count;
    (*sys)(x, dxdt, t);
  }
};

inline bool crossed(double g0, double g1, int direction) {
  const bool falling = g0 > 0.0 && g1 <= 0.0;
  const bool rising = g0 < 0.0 && g1 >= 0.0;
  return direction < 0 ? falling : direction > 0 ? rising : (falling || rising);
}

struct Candidate {
  int event;  // -1 is the end time
  double t;
};

}  // namespace detail

/// Propagates from (t0, x0) until a terminal event or t_end with the given driver.
template <class Driver, class Sys, class Events, class Observer, class State>
Outcome<State> propagate_with(Driver& drv, const Sys& sys, Events& events, Observer& observer,
                              State x0, double t0, double t_end, const Settings& s) {
  Outcome<State> out;
  detail::Counted<Sys> csys{&sys, &out.rhs_evaluations};
  const int n_events = events.count();
  std::array<double, kMaxEvents> g_prev{}, g_now{};
  State xa = x0, xc = x0;
  auto fail = [&](Status st, std::string why, double t, const State& x) {
    out.status = st;
    out.reason = std::move(why);
    out.t = t;
    out.x = x;
    return out;
  };
  // After a jump in the right-hand side (an ignition, a jettison, a failure's onset) the
  // stepper restarts with half the step it was taking: the jump starts a transient (the TVC
  // actuator's 0.1 s lag) that the full step fails on, once or twice at 6 evaluations each;
  // half the step passes, and the controller grows it again at once. After a kink (a model's
  // knot, a thrust-curve corner, a guidance cycle's C1 command) the solution on the far side
  // is as smooth as before it, and the step it was taking goes on (the vehicle of the bundled
  // sweep, 400 runs: 9 419 RHS a run with the full step after every restart, 9 794 with half).
  auto restart = [&](double t, const State& x, double dt, bool kink) {
    drv.initialize(csys, x, t,
                   std::clamp(kink ? dt : 0.5 * dt, std::min(s.initial_step, s.max_step), s.max_step));
    for (int i = 0; i < n_events; ++i) g_prev[i] = events.g(i, t, x);
  };
  try {
    if (!x0.allFinite()) return fail(Status::nan_state, "initial state is not finite", t0, x0);
    if constexpr (requires { events.initialize(t0, x0); }) events.initialize(t0, x0);
    restart(t0, x0, s.initial_step, false);
    double t_last = t0;
    while (true) {
      if (out.steps >= s.max_steps)
        return fail(Status::step_limit,
                    "no end after " + std::to_string(out.steps) + " steps (integrator.max_steps)",
                    t_last, xa);
      // A step that would pass an event known in advance ends just past it instead (so the
      // crossing is seen despite rounding): no work past it is thrown away at the restart (the
      // guidance cycles, ignitions, jettisons). Within three steps of it the steps are evened
      // out to end there, instead of full steps and a sliver (a 2 s guidance cycle flown in
      // steps of 0.45 s: four of 0.5 s, not four of 0.45 s and one of 0.2 s).
      if constexpr (requires { events.next_time(); }) {
        const double tn = events.next_time(), reach = tn - t_last + 0.5 * s.event_time_tolerance;
        if (tn > t_last && tn < t_end && reach < 3.0 * drv.dt())
          drv.set_step(reach / std::ceil(reach / drv.dt()));
      }
      try {
        drv.step(csys);
      } catch (const StepCollapse& e) {
        return fail(Status::step_collapse, e.what(), t_last, xa);
      } catch (const odeint::step_adjustment_error& e) {
        return fail(Status::step_collapse, e.what(), t_last, xa);
      }
      ++out.steps;
      const double ta = drv.t0();
      if (!drv.x1().allFinite())
        return fail(Status::nan_state,
                    "state became NaN or infinite in the step from t = " + std::to_string(ta) +
                        " s",
                    ta, xa);
      const bool reaches_end = drv.t1() >= t_end;
      if (!reaches_end && drv.dt() < s.min_step)
        return fail(Status::step_collapse,
                    "step size " + std::to_string(drv.dt()) + " s below integrator.min_step at t = " +
                        std::to_string(drv.t1()) + " s",
                    drv.t1(), drv.x1());
      const double tb = reaches_end ? t_end : drv.t1();
      const State& xb = reaches_end ? (drv.state_at(t_end, xc), xc) : drv.x1();

      // Candidate events in [ta, tb], located on the dense output.
      std::array<detail::Candidate, kMaxEvents + 1> cand;
      int n_cand = 0;
      for (int i = 0; i < n_events; ++i) {
        g_now[i] = events.g(i, tb, xb);
        if (!detail::crossed(g_prev[i], g_now[i], events.direction(i))) continue;
        auto g_of_t = [&](double t) {
          State xt;
          drv.state_at(t, xt);
          return events.g(i, t, xt);
        };
        double t_root = tb;
        if (g_now[i] != 0.0) {
          std::uintmax_t iters = 200;
          const double tol = s.event_time_tolerance;
          auto r = boost::math::tools::toms748_solve(
              g_of_t, ta, tb, g_prev[i], g_now[i],
              [tol](double a, double b) { return std::abs(b - a) <= tol; }, iters);
          // The bracket end past the crossing: the event has happened there.
          t_root = r.second;
        }
        cand[n_cand++] = {i, t_root};
      }
      if (reaches_end) cand[n_cand++] = {-1, t_end};
      std::stable_sort(cand.begin(), cand.begin() + n_cand,
                       [](const auto& a, const auto& b) { return a.t < b.t; });

      // The observer sees each piece of the step before the event acts on it, so what it
      // derives from the models (mass, thrust) belongs to the mode of that piece.
      bool restarted = false, proceeded = false;
      double t_seen = ta;
      for (int c = 0; c < n_cand; ++c) {
        const auto [ev, tc] = cand[c];
        drv.state_at(tc, xc);
        observer.on_step(drv, t_seen, tc);
        t_seen = tc;
        if (ev < 0) {
          out.t = tc;
          out.x = xc;
          return out;
        }
        const EventAction act = events.action(ev, tc, xc);
        observer.on_event(ev, tc, xc);
        if (act == EventAction::proceed) {
          proceeded = true;
          continue;
        }
        if (act == EventAction::stop) {
          out.t = tc;
          out.x = xc;
          out.final_event = ev;
          return out;
        }
        bool kink = false;
        if constexpr (requires { events.restart_at_kink(); }) kink = events.restart_at_kink();
        restart(tc, xc, drv.dt(), kink);  // a discontinuity: the stepper starts afresh
        xa = xc;
        t_last = tc;
        restarted = true;
        break;
      }
      if (restarted) continue;
      observer.on_step(drv, t_seen, tb);
      // An action that went on may have changed an event function (a schedule's next entry):
      // the next step's crossings are judged from its value after the action.
      if (proceeded)
        for (int i = 0; i < n_events; ++i) g_now[i] = events.g(i, tb, xb);
      for (int i = 0; i < n_events; ++i) g_prev[i] = g_now[i];
      xa = drv.x1();
      t_last = drv.t1();
      if constexpr (requires(const Sys& y, State& x) { y.renormalize(x); }) {
        State xn = xa;
        if (sys.renormalize(xn)) {
          drv.initialize(csys, xn, t_last, drv.dt());
          xa = xn;
        }
      }
    }
  } catch (const std::exception& e) {
    return fail(Status::integrator_error, e.what(), drv.t1(), xa);
  }
}

/// Propagates with the method chosen in the settings.
template <class Sys, class Events, class Observer, class State>
Outcome<State> propagate(const Sys& sys, Events& events, Observer& observer, const State& x0,
                         double t0, double t_end, const Settings& s) {
  using C = detail::Counted<Sys>;
  switch (s.method) {
    case Method::rkf78: {
      Rkf78Driver<State, C> d(s);
      return propagate_with(d, sys, events, observer, x0, t0, t_end, s);
    }
    case Method::rk4: {
      Rk4Driver<State, C> d(s);
      return propagate_with(d, sys, events, observer, x0, t0, t_end, s);
    }
    case Method::dopri5:
    default: {
      Dopri5Driver<State> d(s);
      return propagate_with(d, sys, events, observer, x0, t0, t_end, s);
    }
  }
}

/// An observer that ignores everything.
struct NullObserver {
  template <class D>
  void on_step(const D&, double, double) {}
  template <class State>
  void on_event(int, double, const State&) {}
};

}  // namespace fp::propagation
