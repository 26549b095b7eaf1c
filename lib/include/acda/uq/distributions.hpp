#pragma once
// The families of uncertain inputs. Constructors validate their parameters (acda::InvalidArgument
// naming the parameter). Uniform, normal, exponential and beta have closed-form recurrences (Legendre,
// Hermite, Laguerre, Jacobi); truncated normal and PdfOnInterval use the discretised Stieltjes procedure.
#include <memory>
#include <string>
#include <vector>

#include "acda/uq/distribution.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/stieltjes.hpp"

namespace acda::uq {

/// Uniform on [lower, upper], lower < upper. (The paper's speed, v ~ U[v_min, v_max], eq. 2.)
class Uniform final : public Distribution {
 public:
  /// Throws acda::InvalidArgument unless lower < upper, both finite, with a width (about 1e-12 of the
  /// distance from 0 at least, up to 1e100) that keeps its Gauss nodes distinct doubles.
  Uniform(double lower, double upper);
  std::string describe() const override;
  Support support() const override { return {lower_, upper_}; }
  double mean() const override { return 0.5 * (lower_ + upper_); }
  double variance() const override;
  double pdf(double x) const override;
  double quantile(double probability) const override;
  void sample(Rng& rng, InputRow out) const override;
  RecurrenceCoefficients recurrence(int count) const override;

 private:
  double lower_, upper_;
};

/// Normal N(mean, std^2), std > 0. (The paper's curvature, kappa ~ N(0, sigma^2), eq. 3 corrected.)
class Normal final : public Distribution {
 public:
  /// Throws acda::InvalidArgument unless `mean` is finite and `std` > 0, a std representable against the
  /// mean (as Uniform's width).
  Normal(double mean, double std);
  std::string describe() const override;
  Support support() const override { return {}; }
  double mean() const override { return mean_; }
  double variance() const override { return std_ * std_; }
  double pdf(double x) const override;
  double quantile(double probability) const override;
  void sample(Rng& rng, InputRow out) const override;
  RecurrenceCoefficients recurrence(int count) const override;

 private:
  double mean_, std_;
};

/// Exponential of `rate` > 0 on [0, inf). (The paper's maneuver duration, eq. 1.)
class Exponential final : public Distribution {
 public:
  /// Throws acda::InvalidArgument unless `rate` > 0 with 1 / rate a representable scale.
  explicit Exponential(double rate);
  std::string describe() const override;
  Support support() const override;
  double mean() const override { return 1.0 / rate_; }
  double variance() const override { return 1.0 / (rate_ * rate_); }
  double pdf(double x) const override;
  double quantile(double probability) const override;
  void sample(Rng& rng, InputRow out) const override;
  RecurrenceCoefficients recurrence(int count) const override;

 private:
  double rate_;
};

/// Beta(a, b) on [lower, upper] (default [0, 1]): pdf proportional to t^(a-1) (1-t)^(b-1) of
/// t = (x - lower) / (upper - lower); a, b > 0.
class Beta final : public Distribution {
 public:
  /// Throws acda::InvalidArgument unless a, b in [1e-6, 1e12] and lower < upper, both finite, with a
  /// representable width (as Uniform's).
  Beta(double a, double b, double lower = 0.0, double upper = 1.0);
  std::string describe() const override;
  Support support() const override { return {lower_, upper_}; }
  double mean() const override;
  double variance() const override;
  double pdf(double x) const override;
  double quantile(double probability) const override;
  void sample(Rng& rng, InputRow out) const override;
  RecurrenceCoefficients recurrence(int count) const override;

 private:
  double a_, b_, lower_, upper_, log_normaliser_;
};

/// N(mean, std^2) conditioned on [lower, upper] (either bound may be infinite, lower < upper). Its Gauss
/// rules come from the discretised Stieltjes procedure on [max(lower, mean - 40 std), min(upper,
/// mean + 40 std)], where all but a negligible part of the mass lies.
class TruncatedNormal final : public Distribution {
 public:
  /// `stieltjes`: the discretisation of its recurrence. Throws acda::InvalidArgument unless the mean is
  /// finite, std > 0 (representable), lower < upper (not NaN), [lower, upper] holds positive probability and
  /// `stieltjes` is valid.
  TruncatedNormal(double mean, double std, double lower, double upper, StieltjesOptions stieltjes = {});
  std::string describe() const override;
  Support support() const override { return {lower_, upper_}; }
  double mean() const override;
  double variance() const override;
  double pdf(double x) const override;
  double quantile(double probability) const override;
  RecurrenceCoefficients recurrence(int count) const override;

 private:
  double mean_, std_, lower_, upper_;
  double cdf_lower_, mass_;  // standard-normal cdf at the lower bound, and mass between the bounds
  StieltjesOptions stieltjes_;
};

/// Any pdf given as a function on a finite interval; it need not be normalised (its mass is computed).
/// Mean and variance are alpha_0 and beta_1 of its converged recurrence; the cdf (for quantiles and
/// sampling) comes from the adaptive discretisation.
class PdfOnInterval final : public Distribution {
 public:
  /// `pdf` >= 0 on the finite [lower, upper]; `name` for describe(); `stieltjes`: the discretisation.
  /// Throws acda::InvalidArgument when the discretisation refuses them (discretise_pdf, stieltjes.hpp).
  PdfOnInterval(PdfFunction pdf, double lower, double upper, std::string name = "pdf",
                StieltjesOptions stieltjes = {});
  std::string describe() const override;
  Support support() const override { return {lower_, upper_}; }
  double mean() const override { return mean_; }
  double variance() const override { return variance_; }
  double pdf(double x) const override;
  double quantile(double probability) const override;
  RecurrenceCoefficients recurrence(int count) const override;
  /// The recurrence together with what the Stieltjes procedure did.
  RecurrenceCoefficients recurrence(int count, StieltjesSummary& summary) const;

 private:
  PdfFunction pdf_;
  double lower_, upper_;
  std::string name_;
  StieltjesOptions stieltjes_;
  DiscreteMeasure measure_;    // normalised discretisation (weights sum to 1)
  Eigen::VectorXd panel_cdf_;  // cdf at each panel edge
  GaussRule panel_rule_;       // Gauss-Legendre rule of one panel, for the cdf inside it
  double mass_ = 0.0, mean_ = 0.0, variance_ = 0.0;
};

/// Parses the command line's "uniform:LO,HI", "normal:MU,SIGMA", "exponential:RATE", "beta:A,B" (on [0, 1]),
/// "beta:A,B,LO,HI" (on [LO, HI]), "truncated_normal:MU,SIGMA,LO,HI" (describe() writes these back);
/// throws acda::InvalidArgument naming `field` when the text is not one of them.
std::shared_ptr<const Distribution> parse_distribution(const std::string& field, const std::string& text);

}  // namespace acda::uq
