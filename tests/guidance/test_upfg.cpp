// Unified Powered Flight Guidance (guidance/upfg.hpp) flown in a point-mass closed loop
// (upfg_harness.hpp) against independent references:
//  - the flat-Earth, uniform-gravity, constant-acceleration optimal ascent, whose solution is
//    the linear tangent law tan(theta) = tan(theta_0) - c t (Bryson and Ho 1975, sect. 2.7),
//    solved here in closed form (its velocity and altitude integrals) by Newton's method;
//  - the target conditions themselves, from dispersed initial states and a vehicle whose thrust
//    and exhaust velocity differ from what the guidance assumes;
//  - the convergence of t_go, and the independence of the result from the major cycle.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "guidance/target.hpp"
#include "guidance/upfg.hpp"
#include "upfg_harness.hpp"

using namespace upfg_test;
using fp::guidance::Stage;
using fp::guidance::Target;

namespace {

constexpr double kG0 = 9.80665, kMuEarth = 3.986004418e14, kReq = 6378137.0;

/// The flat-Earth optimum: theta_0, theta_f, c of tan(theta) = tan(theta_0) - c t taking a
/// vehicle with horizontal and vertical speeds (u0, w0) to h above its start with horizontal
/// speed u and no vertical speed, under acceleration a and gravity g.
struct LinearTangent {
  double theta0, thetaf, c, burn_time;
};

struct FlatProblem {
  double a, g, h, u, u0, w0;
};

std::array<double, 3> residual(const std::array<double, 3>& x, const FlatProblem& p) {
  const double a = p.a, g = p.g;
  const double t0 = x[0], tf = x[1], c = x[2];
  const double s0 = 1 / std::cos(t0), sf = 1 / std::cos(tf), ta0 = std::tan(t0), taf = std::tan(tf);
  const double l0 = std::log(s0 + ta0), lf = std::log(sf + taf);
  const double T = (ta0 - taf) / c;
  const double uf = p.u0 + a / c * (l0 - lf);                             // u0 + int a cos(theta) dt
  const double wf = p.w0 + a / c * (s0 - sf) - g * T;                     // w0 + int (a sin(theta) - g) dt
  const double hf = p.w0 * T + a / c * (s0 * T - (s0 * ta0 + l0 - sf * taf - lf) / (2 * c)) - 0.5 * g * T * T;  // int w dt
  return {uf - p.u, wf, hf - p.h};
}

LinearTangent solve_linear_tangent(const FlatProblem& p) {
  std::array<double, 3> x{0.5, -0.3, 0.005};
  for (int it = 0; it < 200; ++it) {
    const auto f = residual(x, p);
    double jac[3][3];
    for (int j = 0; j < 3; ++j) {
      auto xp = x;
      const double d = 1e-7 * std::max(1e-3, std::abs(x[j]));
      xp[j] += d;
      const auto fp = residual(xp, p);
      for (int i = 0; i < 3; ++i) jac[i][j] = (fp[i] - f[i]) / d;
    }
    Eigen::Matrix3d J;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J(i, j) = jac[i][j];
    const Eigen::Vector3d dx = J.colPivHouseholderQr().solve(-Eigen::Vector3d(f[0], f[1], f[2]));
    for (int i = 0; i < 3; ++i) x[i] += 0.5 * dx[i] * (it < 10 ? 1.0 : 2.0);
    if (dx.norm() < 1e-13) break;
  }
  const auto f = residual(x, p);
  REQUIRE(std::abs(f[0]) < 1e-6);
  REQUIRE(std::abs(f[1]) < 1e-6);
  REQUIRE(std::abs(f[2]) < 1e-5);
  return {x[0], x[1], x[2], (std::tan(x[0]) - std::tan(x[1])) / x[2]};
}

/// Upper-stage flight in the Delta II class: stage-2 ignition at 140 km, 5.4 km/s, 8 deg, into a
/// 200 km circular orbit at 28.6 deg.
struct UpperStage {
  double thrust = 43657, isp = 319, mass = 10600, burn = 440;
};

Flight upper_stage_flight(const UpperStage& u, double cycle) {
  Flight f;
  f.cycle = cycle;
  f.truth = {{Stage::Mode::constant_thrust, u.thrust, u.isp * kG0, 0, u.burn, 0}};
  Stage s;
  s.thrust = 43657;
  s.exhaust_velocity = 319 * kG0;
  s.mass = 10600;
  s.burn_time = 440;
  f.model = {s};
  const Eigen::Vector3d normal(0, -std::sin(28.6 * M_PI / 180), std::cos(28.6 * M_PI / 180));
  f.target = fp::guidance::perigee_insertion(200e3, 200e3, kReq, kMuEarth, normal);
  return f;
}

/// The state at ignition: in the target plane, downrange along n x r.
void ignition_state(const Target& t, Eigen::Vector3d& r, Eigen::Vector3d& v, double altitude = 140e3,
                    double speed = 5400, double fpa_deg = 8) {
  const Eigen::Vector3d up = Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d down = t.normal.cross(up).normalized();
  r = (kReq + altitude) * up;
  const double g = fpa_deg * M_PI / 180;
  v = speed * (std::sin(g) * up + std::cos(g) * down);
}

}  // namespace

TEST_CASE("flat Earth, constant acceleration: the linear tangent law and its burn time", "[guidance][upfg]") {
  // A 'flat' Earth: radius 1e10 m, mu = g R^2 (gravity uniform to 1e-5 over the flight).
  // Two upper-stage-like problems: a near-horizontal one (the steering sweeps ~25 deg) and a
  // steep one (~55 deg). UPFG's thrust integrals expand the steering about lambda to second
  // order in the angle phi between them, so the flown law matches the optimum's tightly for
  // the first and to a few degrees for the second (bounds 0.5 and 6 deg), while the burn time,
  // stationary at the optimum, matches both to 0.1 %.
  const double R = 1e10, g = 9.81;
  struct Case {
    FlatProblem p;
    double steering_bound;  // rad
  };
  const Case cases[] = {{{15.0, g, 5e3, 5000.0, 3500.0, 50.0}, 0.5 * M_PI / 180},
                        {{15.0, g, 30e3, 4000.0, 2500.0, 200.0}, 6.0 * M_PI / 180}};
  for (const Case& k : cases) {
    const FlatProblem& p = k.p;
    const LinearTangent opt = solve_linear_tangent(p);
    // The closed form against a direct integration of the flat-Earth equations under its law.
    {
      double u = p.u0, w = p.w0, hh = 0;
      const int n = 200000;
      const double dt = opt.burn_time / n;
      for (int i = 0; i < n; ++i) {
        const double th = std::atan(std::tan(opt.theta0) - opt.c * (i + 0.5) * dt);
        const double w_next = w + (p.a * std::sin(th) - g) * dt;
        hh += 0.5 * (w + w_next) * dt;
        w = w_next;
        u += p.a * std::cos(th) * dt;
      }
      REQUIRE(u == Approx(p.u).epsilon(1e-6));
      REQUIRE(std::abs(w) < 1e-3);
      REQUIRE(hh == Approx(p.h).epsilon(1e-5));
    }
    Flight f;
    f.mu = g * R * R;
    f.cycle = 1.0;
    f.step = 0.02;
    f.truth = {{Stage::Mode::constant_acceleration, 0, 0, p.a, 2000, 0}};
    Stage s;
    s.mode = Stage::Mode::constant_acceleration;
    s.acceleration = p.a;
    s.burn_time = 2000;
    f.model = {s};
    f.target.radius = R + p.h;
    f.target.speed = p.u;
    f.target.flight_path_angle = 0;
    f.target.normal = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d r0(R, 0, 0), v0(p.w0, p.u0, 0);
    const Result x = fly(f, r0, v0, 1.0);
    REQUIRE(x.ok);
    CHECK(x.t_cutoff == Approx(opt.burn_time).epsilon(1e-3));
    // The steering: pitch above the horizontal (x up, y downrange) against the linear tangent law.
    double worst = 0;
    for (const auto& [t, d] : x.steering) {
      const double flown = std::atan2(d.x(), d.y());
      const double law = std::atan(std::tan(opt.theta0) - opt.c * t);
      worst = std::max(worst, std::abs(flown - law));
    }
    std::printf("flat Earth: optimal T %.3f s, pitch %.2f -> %.2f deg; flown T %.3f s, largest steering difference %.3f deg\n",
                opt.burn_time, opt.theta0 * 180 / M_PI, opt.thetaf * 180 / M_PI, x.t_cutoff, worst * 180 / M_PI);
    CHECK(worst < k.steering_bound);
    const Errors e = errors(x, f.target);
    CHECK(std::abs(e.radius) < 10.0);
    CHECK(std::abs(e.speed) < 0.05);
    CHECK(std::abs(e.flight_path_angle) < 1e-4);
  }
}

TEST_CASE("time to go converges at activation and along the burn", "[guidance][upfg]") {
  const Flight f = upper_stage_flight(UpperStage{}, 1.0);
  Eigen::Vector3d r, v;
  ignition_state(f.target, r, v);
  const Result x = fly(f, r, v, 10600);
  REQUIRE(x.ok);
  CHECK(x.first_iterations <= 5);
  // The predicted cutoff time t + t_go settles: after the first 10 cycles it moves < 0.2 s per cycle.
  for (std::size_t k = 11; k < x.tgo_history.size(); ++k) CHECK(std::abs(x.tgo_history[k] - x.tgo_history[k - 1]) < 0.2);
  CHECK(std::abs(x.tgo_history.back() - x.t_cutoff) < 1e-6);
  CHECK(std::abs(x.tgo_history[5] - x.t_cutoff) < 2.0);
}

TEST_CASE("vacuum insertion from dispersed states and a dispersed vehicle", "[guidance][upfg]") {
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> n01(0, 1);
  double worst_r = 0, worst_v = 0, worst_fpa = 0, worst_plane = 0;
  for (int k = 0; k < 40; ++k) {
    UpperStage truth;
    truth.thrust *= 1 + 0.03 * n01(rng);  // 3 % thrust, 1 % Isp, 1 % mass (1 sigma): unknown to the guidance
    truth.isp *= 1 + 0.01 * n01(rng);
    const Flight f = upper_stage_flight(truth, 1.0);
    Eigen::Vector3d r, v;
    ignition_state(f.target, r, v, 140e3 + 2e3 * n01(rng), 5400 + 20 * n01(rng), 8 + 0.5 * n01(rng));
    r += Eigen::Vector3d(0, 2e3 * n01(rng), 2e3 * n01(rng));
    v += Eigen::Vector3d(0, 10 * n01(rng), 10 * n01(rng));
    const Result x = fly(f, r, v, 10600 * (1 + 0.01 * n01(rng)));
    REQUIRE(x.ok);
    const Errors e = errors(x, f.target);
    worst_r = std::max(worst_r, std::abs(e.radius));
    worst_v = std::max(worst_v, std::abs(e.speed));
    worst_fpa = std::max(worst_fpa, std::abs(e.flight_path_angle));
    worst_plane = std::max(worst_plane, e.plane);
  }
  std::printf("dispersed insertions: worst radius %.2f m, speed %.4f m/s, fpa %.5f deg, plane %.5f deg\n", worst_r,
              worst_v, worst_fpa * 180 / M_PI, worst_plane * 180 / M_PI);
  // Stated tolerances: 100 m, 0.1 m/s, 0.01 deg, 0.01 deg.
  CHECK(worst_r < 100.0);
  CHECK(worst_v < 0.1);
  CHECK(worst_fpa < 0.01 * M_PI / 180);
  CHECK(worst_plane < 0.01 * M_PI / 180);
}

TEST_CASE("two burns with a coast between: guidance through staging", "[guidance][upfg]") {
  // First stage's last 60 s (its propellant known), 5.7 t dropped at staging, a 14 s coast,
  // then the second stage, as the Delta II flies from activation to SECO.
  const double f1 = 1.054e6, ve1 = 302 * kG0, flow1 = f1 / ve1, upper = 10600, dry1 = 5700;
  const double m0 = upper + dry1 + flow1 * 60;
  Flight f = upper_stage_flight(UpperStage{}, 1.0);
  f.truth = {{Stage::Mode::constant_thrust, f1, ve1, 0, 60, 0},
             {Stage::Mode::coast, 0, 0, 0, 14, dry1},
             {Stage::Mode::constant_thrust, 43657, 319 * kG0, 0, 440, 0}};
  Stage s1, c, s2 = f.model[0];
  s1.thrust = f1, s1.exhaust_velocity = ve1, s1.mass = m0, s1.burn_time = 60;
  c.mode = Stage::Mode::coast, c.burn_time = 14;
  f.model = {s1, c, s2};
  Eigen::Vector3d r, v;
  ignition_state(f.target, r, v, 90e3, 3300, 22);
  const Result x = fly(f, r, v, m0);
  REQUIRE(x.ok);
  const Errors e = errors(x, f.target);
  std::printf("two burns: cutoff %.1f s, radius %.2f m, speed %.4f m/s, fpa %.5f deg\n", x.t_cutoff, e.radius, e.speed,
              e.flight_path_angle * 180 / M_PI);
  CHECK(x.t_cutoff > 74);
  CHECK(std::abs(e.radius) < 100.0);
  CHECK(std::abs(e.speed) < 0.1);
  CHECK(std::abs(e.flight_path_angle) < 0.01 * M_PI / 180);
  CHECK(e.plane < 0.01 * M_PI / 180);
}

TEST_CASE("the result does not depend on the major cycle beyond a stated bound", "[guidance][upfg]") {
  Eigen::Vector3d r, v;
  std::vector<Result> runs;
  for (double cycle : {0.5, 1.0, 2.0}) {
    const Flight f = upper_stage_flight(UpperStage{}, cycle);
    ignition_state(f.target, r, v);
    runs.push_back(fly(f, r, v, 10600));
    REQUIRE(runs.back().ok);
  }
  for (const Result& x : runs) {
    // Within 0.2 s of cutoff time, 30 m and 0.05 m/s of the half-second cycle's.
    CHECK(std::abs(x.t_cutoff - runs[0].t_cutoff) < 0.2);
    CHECK(std::abs(x.r.norm() - runs[0].r.norm()) < 30.0);
    CHECK(std::abs(x.v.norm() - runs[0].v.norm()) < 0.05);
    CHECK(std::abs(x.mass - runs[0].mass) < 5.0);
  }
}

TEST_CASE("targets from orbit elements", "[guidance][target]") {
  const Target t = fp::guidance::perigee_insertion(185e3, 1000e3, kReq, kMuEarth, Eigen::Vector3d::UnitZ());
  const double rp = kReq + 185e3, ra = kReq + 1000e3;
  CHECK(t.radius == rp);
  // The perigee speed from angular momentum: v_p = sqrt(2 mu ra / (rp (ra + rp))).
  CHECK(t.speed == Approx(std::sqrt(2 * kMuEarth * ra / (rp * (ra + rp)))).epsilon(1e-14));
  CHECK_THROWS(fp::guidance::perigee_insertion(300e3, 200e3, kReq, kMuEarth, Eigen::Vector3d::UnitZ()));
  // A plane of 28.6 deg through a pad at 28.45 N: contains the pad, has that inclination, and its
  // motion over the pad heads north-east (ascending) or south-east.
  const double lat = 28.4458 * M_PI / 180, lon = 0.3;
  const Eigen::Vector3d pad(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  for (bool ascending : {true, false}) {
    const Eigen::Vector3d n = fp::guidance::plane_through(6.4e6 * pad, 28.6 * M_PI / 180, ascending);
    CHECK(std::abs(n.dot(pad)) < 1e-12);
    CHECK(fp::guidance::inclination_of(n) == Approx(28.6 * M_PI / 180).epsilon(1e-12));
    const Eigen::Vector3d motion = n.cross(pad);
    CHECK((motion.z() > 0) == ascending);
  }
  CHECK_THROWS_WITH(fp::guidance::plane_through(6.4e6 * pad, 20 * M_PI / 180, true), Catch::Contains("cannot pass over"));
}
