#pragma once
/// \file
/// Scalar distributions for dispersed parameters, implemented here so that the numbers do not
/// depend on the standard library's <random> (whose distributions differ between
/// implementations).
///
/// Consumption rule: every `sample` consumes exactly one 64-bit word of the stream, whatever the
/// distribution and whatever the value drawn (all samplers are inverse-CDF transforms, no
/// rejection). The k-th draw of a stream therefore always uses the k-th word.
///
/// Constructors validate their parameters and throw std::invalid_argument with a message naming
/// the distribution and the offending value; a constructed object is always valid. Bit-for-bit
/// equality holds across thread counts and run orders for a given build; across different libm
/// implementations std::log / std::exp / std::erfc may differ in the last ulp.
#include <variant>

#include "dispersions/stream.hpp"

namespace fp::dispersions {

/// Uniform on [lower, upper]: lower + (upper - lower) u, u = Stream::uniform01().
/// Requires finite lower <= upper (lower == upper gives the constant).
class Uniform {
public:
  Uniform(double lower, double upper);
  double sample(Stream& stream) const;
  double quantile(double u) const;  ///< the inverse CDF at u
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  bool operator==(const Uniform&) const = default;

private:
  double lower_, upper_;
};

/// Normal N(mean, sigma^2): mean + sigma Phi^-1(u), u = Stream::uniform_open01(), with the
/// AS 241 quantile (see gaussian.hpp). Requires finite mean, finite sigma >= 0.
class Normal {
public:
  Normal(double mean, double sigma);
  double sample(Stream& stream) const;
  double quantile(double u) const;  ///< the inverse CDF at u
  double mean() const { return mean_; }
  double sigma() const { return sigma_; }
  bool operator==(const Normal&) const = default;

private:
  double mean_, sigma_;
};

/// Normal N(mean, sigma^2) conditioned on lower <= x <= upper (bounds may be infinite), by the
/// inverse CDF: with alpha = (lower - mean)/sigma, beta = (upper - mean)/sigma and
/// u = Stream::uniform_open01(), z = Phi^-1(Phi(alpha) + u (Phi(beta) - Phi(alpha))), evaluated
/// through the upper tail, z = -Phi^-1(Q(beta) + (1 - u)(Q(alpha) - Q(beta))) with Q = 1 - Phi,
/// when the target probability exceeds 1/2, so that one-sided tails keep full precision.
/// Requires finite mean, finite sigma >= 0, lower < upper, and a truncation interval holding
/// non-zero probability in double precision (about 37 sigma from the mean at most);
/// sigma = 0 requires lower <= mean <= upper and gives the constant mean.
class TruncatedNormal {
public:
  TruncatedNormal(double mean, double sigma, double lower, double upper);
  double sample(Stream& stream) const;
  double quantile(double u) const;  ///< the inverse CDF at u
  double mean() const { return mean_; }  ///< of the parent normal, not of the truncated law
  double sigma() const { return sigma_; }
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  bool operator==(const TruncatedNormal&) const = default;

private:
  double mean_, sigma_, lower_, upper_;
  double alpha_ = 0, beta_ = 0;                ///< standardised bounds
  double p_lo_ = 0, p_hi_ = 0, q_lo_ = 0, q_hi_ = 0;  ///< Phi and 1 - Phi at alpha, beta
};

/// Triangular on [lower, upper] with peak at mode, by the inverse CDF with u = uniform01():
/// x = lower + sqrt(u (upper - lower)(mode - lower)) if u < (mode - lower)/(upper - lower),
/// else x = upper - sqrt((1 - u)(upper - lower)(upper - mode)).
/// Requires finite lower <= mode <= upper (all equal gives the constant).
class Triangular {
public:
  Triangular(double lower, double mode, double upper);
  double sample(Stream& stream) const;
  double quantile(double u) const;  ///< the inverse CDF at u
  double lower() const { return lower_; }
  double mode() const { return mode_; }
  double upper() const { return upper_; }
  bool operator==(const Triangular&) const = default;

private:
  double lower_, mode_, upper_;
};

/// Lognormal: x = exp(mu + sigma z), z standard normal drawn as in Normal. mu and sigma are the
/// mean and standard deviation of ln x. Requires finite mu, finite sigma >= 0.
class Lognormal {
public:
  Lognormal(double mu, double sigma);
  /// From the median m > 0 and the one-sigma multiplicative factor k >= 1 (68 % of draws lie in
  /// [m/k, m k]): mu = ln m, sigma = ln k.
  static Lognormal from_median_factor(double median, double factor);
  /// From the mean > 0 and standard deviation sd >= 0 of x itself:
  /// sigma^2 = ln(1 + sd^2/mean^2), mu = ln(mean) - sigma^2/2.
  static Lognormal from_mean_sd(double mean, double sd);
  double sample(Stream& stream) const;
  double quantile(double u) const;  ///< the inverse CDF at u
  double mu() const { return mu_; }
  double sigma() const { return sigma_; }
  bool operator==(const Lognormal&) const = default;

private:
  double mu_, sigma_;
};

/// Any of the scalar distributions, as a value.
using Distribution = std::variant<Uniform, Normal, TruncatedNormal, Triangular, Lognormal>;

/// One draw from `distribution` (exactly one word of `stream`).
double sample(const Distribution& distribution, Stream& stream);
/// The inverse CDF at u in (0, 1): sample() is quantile() of the stream's next word.
double quantile(const Distribution& distribution, double u);
/// The u that sample() would take from the stream (one word): quantile(d, uniform_of(d, s))
/// equals sample(d, s) on an identical stream.
double uniform_of(const Distribution& distribution, Stream& stream);

}  // namespace fp::dispersions
