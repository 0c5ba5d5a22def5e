// Event location edge cases, run over every stepper (STYLE.md point 12): a root exactly on a
// step boundary, two events in one step, a state reset with restart (bouncing ball), and the
// failure statuses. The reference is the closed-form motion under constant gravity.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "propagation/propagate.hpp"

using namespace fp::propagation;
using State2 = Eigen::Matrix<double, 2, 1>;  // height (m), vertical speed (m/s)

namespace {

constexpr double kG = 9.80665;

struct Fall {
  double nan_after = 1e300;
  void operator()(const State2& x, State2& d, double t) const {
    d[0] = x[1];
    d[1] = t > nan_after ? std::nan("") : -kG;
  }
};

/// Crossings of given heights (falling), and optionally of given times (rising g = t - t_k).
struct Levels {
  std::vector<double> heights, times;
  bool bounce = false;
  double restitution = 0.5;
  int count() const { return static_cast<int>(heights.size() + times.size()); }
  double g(int i, double t, const State2& x) const {
    return i < static_cast<int>(heights.size()) ? x[0] - heights[i] : t - times[i - heights.size()];
  }
  int direction(int i) const { return i < static_cast<int>(heights.size()) ? -1 : +1; }
  EventAction action(int i, double, State2& x) const {
    if (i == 0 && bounce) {
      x[1] = -restitution * x[1];
      x[0] = heights[0];
      return EventAction::restart;
    }
    return i == 0 ? EventAction::stop : EventAction::proceed;
  }
};

struct Log {
  std::vector<std::pair<int, double>> events;
  std::vector<double> step_ends;
  template <class D>
  void on_step(const D&, double, double t1) {
    step_ends.push_back(t1);
  }
  void on_event(int i, double t, const State2&) { events.emplace_back(i, t); }
};

Settings settings_for(Method m) {
  Settings s;
  s.method = m;
  s.abs_tol = 1e-10;
  s.rel_tol = 1e-10;
  s.fixed_step = 0.125;  // exact in binary, so step ends can be hit exactly
  s.max_step = 0.5;
  s.initial_step = 0.01;
  return s;
}

const Method kMethods[] = {Method::dopri5, Method::rkf78, Method::rk4};

}  // namespace

TEST_CASE("impact of a falling mass is located to 1e-9 s by every stepper") {
  for (Method m : kMethods) {
    INFO(to_string(m));
    const double h0 = 100.0;
    Levels ev{{0.0}, {}};
    Log log;
    const auto out = propagate(Fall{}, ev, log, State2(h0, 0.0), 0.0, 100.0, settings_for(m));
    REQUIRE(out.status == Status::completed);
    CHECK(out.final_event == 0);
    CHECK(out.t == Approx(std::sqrt(2 * h0 / kG)).margin(1e-9));
    CHECK(std::abs(out.x[0]) < 1e-8);
  }
}

TEST_CASE("two events in one step are both found, in time order") {
  for (Method m : kMethods) {
    INFO(to_string(m));
    // Heights 0 and 1 mm: both crossings fall in the last step.
    Levels ev{{0.0, 1e-3}, {}};
    Log log;
    const auto out = propagate(Fall{}, ev, log, State2(50.0, 0.0), 0.0, 100.0, settings_for(m));
    REQUIRE(out.status == Status::completed);
    REQUIRE(log.events.size() == 2);
    CHECK(log.events[0].first == 1);
    CHECK(log.events[1].first == 0);
    CHECK(log.events[0].second == Approx(std::sqrt(2 * (50.0 - 1e-3) / kG)).margin(1e-9));
    CHECK(log.events[1].second == Approx(std::sqrt(2 * 50.0 / kG)).margin(1e-9));
  }
}

TEST_CASE("a root exactly on a step boundary is found once") {
  for (Method m : kMethods) {
    INFO(to_string(m));
    // First run: record the step ends. Second run: a proceed-event at one of them; the steps are
    // identical (the event changes nothing), so its root sits exactly on a step boundary.
    Levels first{{0.0}, {}};
    Log log1;
    propagate(Fall{}, first, log1, State2(100.0, 0.0), 0.0, 100.0, settings_for(m));
    REQUIRE(log1.step_ends.size() > 4);
    const double tk = log1.step_ends[3];
    Levels second{{0.0}, {tk}};
    Log log2;
    propagate(Fall{}, second, log2, State2(100.0, 0.0), 0.0, 100.0, settings_for(m));
    int found = 0;
    for (const auto& [i, t] : log2.events)
      if (i == 1) {
        ++found;
        CHECK(t == tk);
      }
    CHECK(found == 1);
  }
}

TEST_CASE("a reset event restarts the stepper: bouncing ball") {
  for (Method m : kMethods) {
    INFO(to_string(m));
    Levels ev{{0.0}, {}};
    ev.bounce = true;
    Log log;
    const double h0 = 20.0, e = ev.restitution;
    const auto out = propagate(Fall{}, ev, log, State2(h0, 0.0), 0.0, 6.0, settings_for(m));
    REQUIRE(out.status == Status::completed);
    // Bounce k at t_k = t_1 (1 + 2e + ... + 2e^(k-1)), t_1 = sqrt(2 h0 / g).
    const double t1 = std::sqrt(2 * h0 / kG);
    double expect = t1, gap = 2 * e * t1;
    REQUIRE(log.events.size() >= 4);
    for (std::size_t k = 0; k < 4; ++k) {
      CHECK(log.events[k].second == Approx(expect).margin(1e-8));
      expect += gap;
      gap *= e;
    }
  }
}

TEST_CASE("numerical failures end with a status, never an exception") {
  for (Method m : kMethods) {
    INFO(to_string(m));
    Levels ev{{0.0}, {}};
    Log log;
    Fall bad;
    bad.nan_after = 1.0;
    const auto nan = propagate(bad, ev, log, State2(1000.0, 0.0), 0.0, 100.0, settings_for(m));
    CHECK((nan.status == Status::nan_state || nan.status == Status::step_collapse));
    CHECK_FALSE(nan.reason.empty());
    Settings few = settings_for(m);
    few.max_steps = 3;
    const auto lim = propagate(Fall{}, ev, log, State2(1000.0, 0.0), 0.0, 100.0, few);
    CHECK(lim.status == Status::step_limit);
    const auto init = propagate(Fall{}, ev, log, State2(std::nan(""), 0.0), 0.0, 100.0, settings_for(m));
    CHECK(init.status == Status::nan_state);
  }
}

TEST_CASE("the end time stops the run exactly") {
  for (Method m : kMethods) {
    INFO(to_string(m));
    Levels ev{{-1e9}, {}};
    Log log;
    const auto out = propagate(Fall{}, ev, log, State2(0.0, 0.0), 0.0, 3.3, settings_for(m));
    REQUIRE(out.status == Status::completed);
    CHECK(out.final_event == -1);
    CHECK(out.t == 3.3);
    CHECK(out.x[0] == Approx(-0.5 * kG * 3.3 * 3.3).epsilon(1e-10));
  }
}

namespace {
/// A stiff first-order lag tracking a slow command, as the TVC actuator (time constant tau)
/// follows the autopilot: y' = (cos t - y) / tau. Closed form for y(0) = 1.
struct Lag {
  double tau = 0.1;
  void operator()(const State2& x, State2& d, double t) const {
    d[0] = (std::cos(t) - x[0]) / tau;
    d[1] = 0.0;
  }
  double exact(double t) const {
    const double k = 1.0 / tau, c = k * k / (1.0 + k * k);
    return c * (std::cos(t) + std::sin(t) / k) + (1.0 - c) * std::exp(-k * t);
  }
};
/// The campaign's vehicle tolerances, where the lag's stability bounds the step.
Settings lag_settings() {
  Settings s;
  s.rel_tol = 1e-7;
  s.abs_tol = 1e-4;
  s.max_step = 5.0;
  return s;
}
}  // namespace

TEST_CASE("dopri5 where stability bounds the step: few rejected steps, and the closed form") {
  // The explicit stepper's step is bound near 3.3 tau; odeint's I controller grew it past the
  // bound and had a third of the steps rejected (8.4 RHS a step on the Delta II sweep); the PI
  // controller holds it below (6 RHS an accepted step, FSAL, when none is rejected).
  const Lag lag;
  const Settings s = lag_settings();
  Levels none;
  NullObserver obs;
  const auto out = propagate(lag, none, obs, State2(1.0, 0.0), 0.0, 200.0, s);
  REQUIRE(out.status == Status::completed);
  CHECK(std::abs(out.x[0] - lag.exact(200.0)) < s.abs_tol);  // a damped lag: the local error bound
  const double per_step = static_cast<double>(out.rhs_evaluations) / static_cast<double>(out.steps);
  // The same problem under odeint's own dense-output dopri5 (its I controller), step by step.
  std::int64_t rhs = 0, steps = 0;
  auto counted = [&](const State2& x, State2& d, double t) { ++rhs; lag(x, d, t); };
  auto dense = odeint::make_dense_output(s.abs_tol, s.rel_tol, s.max_step,
                                         odeint::runge_kutta_dopri5<State2, double, State2, double,
                                                                    odeint::vector_space_algebra>());
  dense.initialize(State2(1.0, 0.0), 0.0, s.initial_step);
  while (dense.current_time() < 200.0) {
    dense.do_step(std::ref(counted));
    ++steps;
  }
  const double i_per_step = static_cast<double>(rhs) / static_cast<double>(steps);
  INFO("PI: " << out.steps << " steps, " << per_step << " RHS a step; I: " << steps << " steps, " << i_per_step);
  CHECK(per_step < 6.6);
  CHECK(out.rhs_evaluations < rhs);
}

namespace {
/// Times known in advance (a schedule, as the guidance cycles are): the stepping loop ends a
/// step on each; the event itself changes nothing (proceed), or restarts the stepper as at a
/// kink (the right-hand side continuous there, as at a model's knot) or at a jump.
struct Schedule {
  double period = 0.37;
  bool restart = false, kink = true;
  int next = 1;
  int count() const { return 1; }
  double g(int, double t, const State2&) const { return t - next * period; }
  int direction(int) const { return +1; }
  EventAction action(int, double, State2&) {
    ++next;
    return restart ? EventAction::restart : EventAction::proceed;
  }
  double next_time() const { return next * period; }
  bool restart_at_kink() const { return kink; }
};
struct StepEnds {
  std::vector<double> ends;
  template <class D>
  void on_step(const D& d, double, double) {
    ends.push_back(d.t1());
  }
  void on_event(int, double, const State2&) {}
};
}  // namespace

TEST_CASE("dopri5 shortens a step to end on a scheduled time without re-evaluating its first stage") {
  // Every evaluation point (t, y) is logged: with the first stage kept (FSAL) none repeats;
  // re-initialising the stepper to shorten a step evaluated its start once more each time.
  struct LoggedLag {
    Lag lag;
    std::vector<std::pair<double, double>>* points;
    void operator()(const State2& x, State2& d, double t) const {
      points->emplace_back(t, x[0]);
      lag(x, d, t);
    }
  };
  std::vector<std::pair<double, double>> points;
  const LoggedLag sys{Lag{}, &points};
  Settings s;
  s.rel_tol = 1e-9;
  s.abs_tol = 1e-9;
  s.max_step = 5.0;
  Schedule schedule;
  StepEnds obs;
  const auto out = propagate(sys, schedule, obs, State2(1.0, 0.0), 0.0, 20.0, s);
  REQUIRE(out.status == Status::completed);
  CHECK(std::abs(out.x[0] - sys.lag.exact(20.0)) < 1e-8);
  // Steps end just past each scheduled time (by half the event tolerance), never further.
  int on_schedule = 0;
  for (double t : obs.ends) {
    const double k = std::round(t / schedule.period), past = t - k * schedule.period;
    if (past >= 0.0 && past <= s.event_time_tolerance) ++on_schedule;
  }
  CHECK(on_schedule >= 50);  // 54 scheduled times in 20 s
  std::sort(points.begin(), points.end());
  CHECK(std::adjacent_find(points.begin(), points.end()) == points.end());
  CHECK(out.rhs_evaluations == static_cast<std::int64_t>(points.size()));
}

namespace {
/// Every accepted step, its start and size.
struct Steps {
  std::vector<std::pair<double, double>> steps;
  template <class D>
  void on_step(const D& d, double, double) {
    if (steps.empty() || steps.back().first != d.t0()) steps.emplace_back(d.t0(), d.t1() - d.t0());
  }
  void on_event(int, double, const State2&) {}
};
}  // namespace

TEST_CASE("the steps before a scheduled time are evened out to end on it, without a sliver") {
  // The lag's step is bound near 0.33 s; a period of 1.37 s is 4.2 such steps, so full steps
  // and the remainder would leave a step of ~0.07 s before every entry.
  const Lag lag;
  Schedule schedule{1.37, true};
  Steps obs;
  const Settings s = lag_settings();
  const auto out = propagate(lag, schedule, obs, State2(1.0, 0.0), 0.0, 60.0, s);
  REQUIRE(out.status == Status::completed);
  CHECK(std::abs(out.x[0] - lag.exact(60.0)) < s.abs_tol);
  std::vector<double> sizes;
  for (const auto& [t0, h] : obs.steps)
    if (t0 > 2.0 && t0 + h < 59.0) sizes.push_back(h);
  REQUIRE(sizes.size() > 100);
  std::vector<double> sorted = sizes;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const auto slivers = std::count_if(sizes.begin(), sizes.end(), [&](double h) { return h < 0.45 * median; });
  INFO(sizes.size() << " steps, median " << median << " s, shortest " << sorted.front() << " s");
  CHECK(slivers == 0);
  CHECK(schedule.next > 40);  // every entry was seen
}

TEST_CASE("after a kink the stepper goes on with its step; after a jump with half of it") {
  const Lag lag;
  const Settings s = lag_settings();
  auto first_after_restart = [&](bool kink, std::int64_t& rhs) {
    Schedule schedule{1.37, true, kink};
    Steps obs;
    const auto out = propagate(lag, schedule, obs, State2(1.0, 0.0), 0.0, 60.0, s);
    REQUIRE(out.status == Status::completed);
    CHECK(std::abs(out.x[0] - lag.exact(60.0)) < s.abs_tol);
    rhs = out.rhs_evaluations;
    // The first step after each entry against the median step (the lag's stability bound).
    std::vector<double> sizes;
    for (const auto& st : obs.steps) sizes.push_back(st.second);
    std::sort(sizes.begin(), sizes.end());
    const double median = sizes[sizes.size() / 2];
    double sum = 0;
    int n = 0;
    for (const auto& [t0, h] : obs.steps) {
      const double m = std::round(t0 / schedule.period);
      if (m < 2 || std::abs(t0 - m * schedule.period) > 1e-6) continue;
      sum += h / median;
      ++n;
    }
    REQUIRE(n > 30);
    return sum / n;
  };
  std::int64_t rhs_kink = 0, rhs_jump = 0;
  const double kink = first_after_restart(true, rhs_kink), jump = first_after_restart(false, rhs_jump);
  INFO("first step after an entry over the median step: kink " << kink << ", jump " << jump
                                                                    << "; RHS " << rhs_kink << " and " << rhs_jump);
  // Half the proposal after the last (shortened) step before the entry: ~0.8 of the median.
  CHECK(kink > 0.9);
  CHECK(jump < 0.85);
  CHECK(rhs_kink < rhs_jump);
}
