#include "dispersions/distributions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "dispersions/gaussian.hpp"

namespace fp::dispersions {

namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

[[noreturn]] void fail(const char* what, const std::string& message) {
  throw std::invalid_argument(std::string(what) + " distribution: " + message);
}

void require_finite(const char* what, const char* name, double x) {
  if (!std::isfinite(x)) fail(what, std::string(name) + " must be finite, got " + num(x));
}

void require_sigma(const char* what, double sigma, const char* name = "sigma") {
  require_finite(what, name, sigma);
  if (sigma < 0.0) fail(what, std::string(name) + " must be >= 0, got " + num(sigma));
}

}  // namespace

Uniform::Uniform(double lower, double upper) : lower_(lower), upper_(upper) {
  require_finite("uniform", "lower bound", lower);
  require_finite("uniform", "upper bound", upper);
  if (lower > upper) fail("uniform", "lower bound " + num(lower) + " > upper bound " + num(upper));
}

double Uniform::sample(Stream& stream) const { return quantile(stream.uniform01()); }
double Uniform::quantile(double u) const { return lower_ + (upper_ - lower_) * u; }

Normal::Normal(double mean, double sigma) : mean_(mean), sigma_(sigma) {
  require_finite("normal", "mean", mean);
  require_sigma("normal", sigma);
}

double Normal::sample(Stream& stream) const { return quantile(stream.uniform_open01()); }
double Normal::quantile(double u) const { return mean_ + sigma_ * normal_quantile(u); }

TruncatedNormal::TruncatedNormal(double mean, double sigma, double lower, double upper)
    : mean_(mean), sigma_(sigma), lower_(lower), upper_(upper) {
  const char* what = "truncated normal";
  require_finite(what, "mean", mean);
  require_sigma(what, sigma);
  if (std::isnan(lower) || std::isnan(upper)) fail(what, "truncation bounds must not be NaN");
  if (!(lower < upper)) {
    fail(what, "truncation bounds [" + num(lower) + ", " + num(upper) +
                   "] must satisfy lower < upper");
  }
  if (sigma == 0.0) {
    if (mean < lower || mean > upper) {
      fail(what, "sigma = 0 and mean " + num(mean) + " outside the truncation bounds [" +
                     num(lower) + ", " + num(upper) + "]");
    }
    return;
  }
  alpha_ = (lower - mean) / sigma;
  beta_ = (upper - mean) / sigma;
  p_lo_ = normal_cdf(alpha_);
  p_hi_ = normal_cdf(beta_);
  q_lo_ = normal_cdf(-alpha_);
  q_hi_ = normal_cdf(-beta_);
  if (!(p_hi_ - p_lo_ > 0.0) && !(q_lo_ - q_hi_ > 0.0)) {
    fail(what, "truncation bounds [" + num(lower) + ", " + num(upper) +
                   "] exclude all of N(" + num(mean) + ", " + num(sigma) +
                   "^2) in double precision (standardised bounds [" + num(alpha_) + ", " +
                   num(beta_) + "])");
  }
}

double TruncatedNormal::sample(Stream& stream) const { return quantile(stream.uniform_open01()); }
double TruncatedNormal::quantile(double u) const {
  if (sigma_ == 0.0) return mean_;
  const double p = p_lo_ + u * (p_hi_ - p_lo_);
  const double z = p <= 0.5 ? normal_quantile(p)
                            : -normal_quantile(q_hi_ + (1.0 - u) * (q_lo_ - q_hi_));
  const double x = mean_ + sigma_ * std::clamp(z, alpha_, beta_);
  return std::clamp(x, lower_, upper_);
}

Triangular::Triangular(double lower, double mode, double upper)
    : lower_(lower), mode_(mode), upper_(upper) {
  require_finite("triangular", "lower bound", lower);
  require_finite("triangular", "mode", mode);
  require_finite("triangular", "upper bound", upper);
  if (lower > upper) {
    fail("triangular", "lower bound " + num(lower) + " > upper bound " + num(upper));
  }
  if (mode < lower || mode > upper) {
    fail("triangular", "mode " + num(mode) + " outside [" + num(lower) + ", " + num(upper) + "]");
  }
}

double Triangular::sample(Stream& stream) const { return quantile(stream.uniform01()); }
double Triangular::quantile(double u) const {
  const double width = upper_ - lower_;
  if (width == 0.0) return lower_;
  const double split = (mode_ - lower_) / width;
  const double x = u < split ? lower_ + std::sqrt(u * width * (mode_ - lower_))
                             : upper_ - std::sqrt((1.0 - u) * width * (upper_ - mode_));
  return std::clamp(x, lower_, upper_);
}

Lognormal::Lognormal(double mu, double sigma) : mu_(mu), sigma_(sigma) {
  require_finite("lognormal", "mu (mean of the log)", mu);
  require_sigma("lognormal", sigma, "sigma (standard deviation of the log)");
}

Lognormal Lognormal::from_median_factor(double median, double factor) {
  if (!(std::isfinite(median) && median > 0.0)) {
    fail("lognormal", "median must be finite and > 0, got " + num(median));
  }
  if (!(std::isfinite(factor) && factor >= 1.0)) {
    fail("lognormal", "one-sigma factor must be finite and >= 1, got " + num(factor));
  }
  return Lognormal(std::log(median), std::log(factor));
}

Lognormal Lognormal::from_mean_sd(double mean, double sd) {
  if (!(std::isfinite(mean) && mean > 0.0)) {
    fail("lognormal", "mean must be finite and > 0, got " + num(mean));
  }
  require_sigma("lognormal", sd, "standard deviation");
  const double s2 = std::log1p((sd / mean) * (sd / mean));
  return Lognormal(std::log(mean) - 0.5 * s2, std::sqrt(s2));
}

double Lognormal::sample(Stream& stream) const { return quantile(stream.uniform_open01()); }
double Lognormal::quantile(double u) const { return std::exp(mu_ + sigma_ * normal_quantile(u)); }

double sample(const Distribution& distribution, Stream& stream) {
  return std::visit([&stream](const auto& d) { return d.sample(stream); }, distribution);
}

double quantile(const Distribution& distribution, double u) {
  return std::visit([u](const auto& d) { return d.quantile(u); }, distribution);
}

double uniform_of(const Distribution& distribution, Stream& stream) {
  // The word each sampler turns into its u (Uniform and Triangular take [0, 1), the others (0, 1)).
  const bool closed = std::holds_alternative<Uniform>(distribution) || std::holds_alternative<Triangular>(distribution);
  return closed ? stream.uniform01() : stream.uniform_open01();
}

}  // namespace fp::dispersions
