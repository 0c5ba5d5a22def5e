#include "guidance/upfg.hpp"

#include <algorithm>
#include <cmath>

#include "guidance/conic.hpp"

namespace fp::guidance {
namespace {

using Eigen::Vector3d;

bool finite(const Vector3d& x) { return x.allFinite(); }

/// Velocity each burn gives (L_i), the time it takes (t_b,i), its characteristic time tau_i =
/// v_e / a_i and exhaust velocity, with the last needed stage's burn solved for |v_go|.
struct Burns {
  std::array<double, kMaxStages> l{}, tb{}, tu{}, ve{}, tgo{};
  std::array<Stage::Mode, kMaxStages> mode{};
  int n = 0;
  bool over_capacity = false;
  bool ok = false;
};

Burns time_to_go(const Stages& stages, double vgo) {
  Burns b;
  const int n = stages.count;
  if (n <= 0) return b;
  double total = 0;
  int last = n - 1;
  for (int i = 0; i < n; ++i) {
    const Stage& s = stages.stage[static_cast<std::size_t>(i)];
    const auto k = static_cast<std::size_t>(i);
    b.mode[k] = s.mode;
    b.ve[k] = s.exhaust_velocity;
    b.tb[k] = s.burn_time;
    if (s.mode == Stage::Mode::constant_thrust) {
      if (!(s.thrust > 0 && s.mass > 0 && s.exhaust_velocity > 0)) return b;
      b.tu[k] = s.exhaust_velocity * s.mass / s.thrust;  // thesis-free rocket equation: tau = m v_e / F
    }
    if (i == n - 1) break;
    double li = 0;
    if (s.mode == Stage::Mode::constant_thrust) {
      if (!(b.tb[k] < b.tu[k])) return b;  // burns past the stage's whole mass
      li = s.exhaust_velocity * std::log(b.tu[k] / (b.tu[k] - b.tb[k]));
    } else if (s.mode == Stage::Mode::constant_acceleration) {
      li = s.acceleration * b.tb[k];
    }
    if (total + li > vgo && s.mode != Stage::Mode::coast) {  // this burn already suffices: it is the last
      last = i;
      break;
    }
    b.l[k] = li;
    total += li;
  }
  b.n = last + 1;
  const auto kl = static_cast<std::size_t>(last);
  const Stage& s = stages.stage[kl];
  b.l[kl] = vgo - total;
  if (s.mode == Stage::Mode::constant_thrust) {
    b.tb[kl] = b.tu[kl] * (1.0 - std::exp(-b.l[kl] / s.exhaust_velocity));
  } else if (s.mode == Stage::Mode::constant_acceleration) {
    if (!(s.acceleration > 0)) return b;
    b.tb[kl] = b.l[kl] / s.acceleration;
  } else {
    return b;  // a coast cannot end the burn
  }
  b.over_capacity = last == n - 1 && b.tb[kl] > s.burn_time;
  double t = 0;
  for (int i = 0; i < b.n; ++i) {
    t += b.tb[static_cast<std::size_t>(i)];
    b.tgo[static_cast<std::size_t>(i)] = t;
  }
  b.ok = b.tb[kl] >= 0 && std::isfinite(t);
  return b;
}

/// Jaggers' thrust integrals over the remaining burns: L = int a, J = int a t, S = int int a,
/// Q = int int a t, P = int int a t^2, H = J t_go - Q.
struct Integrals {
  double l = 0, j = 0, s = 0, q = 0, p = 0, h = 0;
};

Integrals thrust_integrals(const Burns& b) {
  Integrals x;
  for (int i = 0; i < b.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double tb = b.tb[k], li = b.l[k], t0 = i > 0 ? b.tgo[k - 1] : 0.0;
    double ji = 0, si = 0, qi = 0, pi = 0;
    if (b.mode[k] == Stage::Mode::constant_thrust) {
      const double tu = b.tu[k], ve = b.ve[k];
      ji = tu * li - ve * tb;
      si = -ji + tb * li;
      qi = si * (tu + t0) - 0.5 * ve * tb * tb;
      pi = qi * (tu + t0) - 0.5 * ve * tb * tb * (tb / 3.0 + t0);
    } else if (b.mode[k] == Stage::Mode::constant_acceleration) {
      ji = 0.5 * li * tb;
      si = ji;
      qi = si * (tb / 3.0 + t0);
      pi = si * (b.tgo[k] * b.tgo[k] + 2.0 * b.tgo[k] * t0 + 3.0 * t0 * t0) / 6.0;
    }
    // Shift the stage's own integrals to the start of the burn sequence.
    ji += li * t0;
    si += x.l * tb;
    qi += x.j * tb;
    pi += x.h * tb;
    x.l += li;
    x.j += ji;
    x.s += si;
    x.q += qi;
    x.p += pi;
    x.h = x.j * b.tgo[k] - x.q;
  }
  return x;
}

Vector3d target_velocity(const Target& target, const Vector3d& rd, const Vector3d& iy) {
  const Vector3d ix = rd.normalized(), iz = ix.cross(iy);
  return target.speed * (std::sin(target.flight_path_angle) * ix + std::cos(target.flight_path_angle) * iz);
}

}  // namespace

void initialise(Memory& m, const Target& target, double t, const Vector3d& r, const Vector3d& v, double ahead) {
  const Vector3d n = target.normal.normalized();
  const Vector3d rp = (r - r.dot(n) * n).normalized();
  const Vector3d rd = target.radius * (std::cos(ahead) * rp + std::sin(ahead) * n.cross(rp));
  m = Memory{};
  m.started = true;
  m.t = t;
  m.r = r;
  m.v = v;
  m.rd = rd;
  m.vgo = target_velocity(target, rd, -n) - v;
}

Steering cycle(const Stages& stages, const Target& target, double t, const Vector3d& r, const Vector3d& v, double mu,
               Memory& m) {
  Steering out;
  out.t = t;
  if (!m.started) {
    // The range angle of the burn: the horizontal speed now and half the speed to be gained,
    // over the t_go of a first estimate.
    initialise(m, target, t, r, v, 0.0);
    const Burns first = time_to_go(stages, m.vgo.norm());
    const double t0 = first.ok ? first.tgo[static_cast<std::size_t>(first.n - 1)] : 0.0;
    const double horizontal = (v - v.dot(r.normalized()) * r.normalized()).norm();
    initialise(m, target, t, r, v, std::min(1.0, (horizontal + 0.5 * m.vgo.norm()) * t0 / target.radius));
  }
  const Vector3d iy = -target.normal.normalized();  // Jaggers' i_y: minus the orbit normal

  // (1) velocity gained from thrust since the last cycle
  auto gravity = [mu](const Vector3d& x) { return Vector3d(-mu * x / (x.squaredNorm() * x.norm())); };
  const Vector3d gained = (v - m.v) - 0.5 * (t - m.t) * (gravity(r) + gravity(m.r));
  Vector3d vgo = m.vgo - gained;
  // (2) time to go
  const Burns b = time_to_go(stages, vgo.norm());
  if (!b.ok) return out;
  const double tgo = b.tgo[static_cast<std::size_t>(b.n - 1)];
  out.tgo = tgo;
  out.stages_used = b.n;
  out.over_capacity = b.over_capacity;
  // What a valid cycle carries to the next.
  auto remember = [&](const Vector3d& vgo_now) { m.t = t, m.tgo = tgo, m.r = r, m.v = v, m.vgo = vgo_now; };
  if (m.frozen || (m.tgo > 0 && tgo < target.freeze_tgo)) {
    // Terminal phase: hold the steering, count down t_go from the velocity still to be gained.
    m.frozen = true;
    out.lambda = m.lambda;
    out.lambda_dot = m.lambda_dot;
    out.t_lambda = m.t_lambda;
    out.vgo = vgo;
    out.valid = std::isfinite(tgo);
    remember(vgo);
    return out;
  }
  // (3) thrust integrals
  const Integrals in = thrust_integrals(b);
  if (!(in.l > 0 && in.j > 0 && tgo > 0)) return out;
  // (4) steering: lambda along v_go, lambda_dot from the position to be gained
  const Vector3d lambda = vgo.normalized();
  Vector3d rgrav = m.rgrav;
  if (m.tgo > 0) rgrav *= (tgo / m.tgo) * (tgo / m.tgo);
  Vector3d rgo = m.rd - (r + v * tgo + rgrav);
  const Vector3d iz = m.rd.cross(iy).normalized();
  const Vector3d rgoxy = rgo - iz.dot(rgo) * iz;
  // The downrange position is free: its component is what the thrust integral S gives.
  const double rgoz = (in.s - lambda.dot(rgoxy)) / lambda.dot(iz);
  rgo = rgoxy + rgoz * iz + m.rbias;
  const double denominator = in.q - in.s * in.j / in.l;
  const Vector3d lambda_dot = (rgo - in.s * lambda) / denominator;
  const Vector3d i_f = (lambda - lambda_dot * in.j / in.l).normalized();
  const double phi = std::acos(std::clamp(i_f.dot(lambda), -1.0, 1.0));
  const double phidot = -phi * in.l / in.j;
  const Vector3d vthrust = (in.l - 0.5 * in.l * phi * phi - in.j * phi * phidot - 0.5 * in.h * phidot * phidot) * lambda;
  Vector3d rthrust = (in.s - 0.5 * in.s * phi * phi - in.q * phi * phidot - 0.5 * in.p * phidot * phidot) * lambda;
  if (lambda_dot.norm() > 0) rthrust -= (in.s * phi + in.q * phidot) * lambda_dot.normalized();
  const Vector3d vbias = vgo - vthrust, rbias = rgo - rthrust;
  // (5) gravity: a conic from a state biased by the thrust's effect (Jaggers' weights)
  const Vector3d rc1 = r - 0.1 * rthrust - (tgo / 30.0) * vthrust;
  const Vector3d vc1 = v + 1.2 * rthrust / tgo - 0.1 * vthrust;
  const ConicState c2 = propagate_conic(rc1, vc1, tgo, mu);
  rgrav = c2.r - rc1 - vc1 * tgo;
  const Vector3d vgrav = c2.v - vc1;
  // (6) the predicted cutoff position into the target plane; the target velocity there
  Vector3d rp = r + v * tgo + rgrav + rthrust;
  rp -= rp.dot(iy) * iy;
  const Vector3d rd = target.radius * rp.normalized();
  vgo = target_velocity(target, rd, iy) - v - vgrav + vbias;

  out.lambda = lambda;
  out.lambda_dot = lambda_dot;
  out.t_lambda = t + in.j / in.l;
  out.vgo = vgo;
  out.valid = c2.converged && std::isfinite(tgo) && finite(lambda_dot) && finite(vgo) && finite(rd) &&
              std::isfinite(denominator) && denominator != 0;
  if (!out.valid) return out;
  remember(vgo);
  m.rd = rd;
  m.rgrav = rgrav;
  m.rbias = rbias;
  m.lambda = out.lambda;
  m.lambda_dot = out.lambda_dot;
  m.t_lambda = out.t_lambda;
  return out;
}

Steering converge(const Stages& stages, const Target& target, double t, const Vector3d& r, const Vector3d& v, double mu,
                  Memory& m, double tolerance, int max_iterations, int& iterations) {
  Steering s;
  double previous = -1;
  for (iterations = 1; iterations <= max_iterations; ++iterations) {
    s = cycle(stages, target, t, r, v, mu, m);
    if (!s.valid) break;
    if (previous > 0 && std::abs(s.tgo - previous) < tolerance * s.tgo) return s;
    previous = s.tgo;
  }
  iterations = max_iterations + 1;
  return s;
}

}  // namespace fp::guidance
