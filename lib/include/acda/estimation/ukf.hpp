#pragma once
// The unscented Kalman filter of the paper's Step 3 (a)-(d), general in its models and fixed in its sizes.
//   predict: sigma points of the estimate (sigma_points.hpp) through the caller's process f, weighted mean
//            (circular for angle components), covariance + process noise Q;
//   update:  sigma points of the prediction through the measurement model h, P_zz = cov(Z) + R, P_xz,
//            K = P_xz P_zz^-1 by a Cholesky solve, x = x + K (z - z_hat), P = P - K P_zz K^T (PAPER-NOTES).
// Innovations and residuals are wrapped for angle components. A covariance that fails its factorisation is
// repaired (covariance_repair.hpp); NaN/Inf measurements are rejected; all of it counted in summary().
//
// A measurement model is a class with
//   static constexpr int kSize;                                   // M
//   Vector<M> predict(const Vector<N>& state) const;              // h, noise-free
//   Matrix<M> noise_covariance() const;                           // R (additive)
//   AngleComponents<M> angles() const;                            // which entries of z are angles
#include <cmath>
#include <concepts>
#include <type_traits>

#include <Eigen/Cholesky>

#include "acda/estimation/covariance_repair.hpp"
#include "acda/estimation/sigma_points.hpp"
#include "acda/estimation/state_space.hpp"
#include "acda/estimation/ukf_options.hpp"
#include "acda/uq/expectation.hpp"

namespace acda::estimation {

/// What one measurement update did. For a rejected update the estimate is unchanged.
template <int M>
struct UpdateOutcome {
  bool accepted = false;
  Vector<M> innovation = Vector<M>::Zero();                 ///< z - z_hat (angles wrapped)
  Matrix<M> innovation_covariance = Matrix<M>::Identity();  ///< P_zz
  double log_likelihood = 0.0;                              ///< log N(innovation; 0, P_zz)
};

template <int N, class SigmaPoints = UnscentedSigmaPoints<N>>
class UnscentedKalmanFilter {
 public:
  using Points = typename SigmaPoints::Points;
  static constexpr int kStateSize = N;

  /// `state_angles`: the angle components of the state (the heading). Throws acda::InvalidArgument when the
  /// options are out of range.
  explicit UnscentedKalmanFilter(const UkfOptions& options = {}, AngleComponents<N> state_angles = {})
      : options_((options.validate(N), options)), rule_(options.sigma_points), angles_(state_angles) {}

  /// Step 1: the initial estimate. A covariance that is not positive definite is repaired at the next step.
  void initialize(const Vector<N>& mean, const Matrix<N>& covariance) {
    estimate_.mean = add<N>(mean, Vector<N>::Zero(), angles_);
    estimate_.covariance = covariance;
  }
  const Gaussian<N>& estimate() const { return estimate_; }
  const Vector<N>& mean() const { return estimate_.mean; }
  const Matrix<N>& covariance() const { return estimate_.covariance; }
  const AngleComponents<N>& angles() const { return angles_; }
  const UkfSummary& summary() const { return summary_; }
  const UkfOptions& options() const { return options_; }

  /// Predicts the own estimate through `process` with process noise Q. `process` is a callable Vector<N> ->
  /// Vector<N>, or a batch mapping of uq (expectation.hpp, Value = Vector<N>) that maps all sigma points in
  /// one call; a batch process may also give the sines and cosines of its output angles, (points, next,
  /// sines, cosines) -> AngleComponents<N> of the rows it filled (AngleTrig), which the circular mean uses.
  template <class Process>
  void predict(const Process& process, const Matrix<N>& process_noise) {
    estimate_ = propagate(estimate_, sigma_points_of(estimate_), process, process_noise);
  }

  /// Updates the own estimate with measurement `z` of `model`.
  template <class Model>
  UpdateOutcome<Model::kSize> update(const Model& model, const Vector<Model::kSize>& z) {
    return correct(estimate_, model, z);
  }

  // The same steps on an estimate the caller holds: several branches that share one prior (the switching
  // estimator of Theorem 1, the IMM) factor the prior once and propagate its points through each branch.

  /// The sigma points of `estimate`, whose covariance is repaired in place when it is not positive definite.
  Points sigma_points_of(Gaussian<N>& estimate) {
    const Matrix<N> lower = cholesky_with_repair<N>(estimate.covariance, options_, summary_);
    return rule_.place(estimate.mean, lower, angles_);
  }

  /// The prediction of `prior` (whose sigma points are `prior_points`) through `process`, plus Q.
  template <class Process>
  Gaussian<N> propagate(const Gaussian<N>& prior, const Points& prior_points, const Process& process,
                        const Matrix<N>& process_noise) {
    ++summary_.predictions;
    Points points;
    AngleTrig<N, SigmaPoints::kCount> trig;
    if constexpr (requires {
                    { process(prior_points, points, trig.sin, trig.cos) } -> std::same_as<AngleComponents<N>>;
                  }) {
      trig.known = process(prior_points, points, trig.sin, trig.cos);  // and the trig of its angles
    } else if constexpr (uq::BatchMapping<Process>) {
      static_assert(std::is_same_v<typename Process::Value, Vector<N>>,
                    "a batch process maps N-states to N-states");
      process(prior_points, points);  // all sigma points in one call (e.g. vectorised trig)
    } else {
      for (int j = 0; j < SigmaPoints::kCount; ++j)
        points.col(j) = process(Vector<N>(prior_points.col(j)));
    }
    Gaussian<N> predicted;
    if (!points.allFinite()) {
      ++summary_.nonfinite_predictions;
      predicted.mean = prior.mean;
      predicted.covariance = prior.covariance + process_noise;
      return predicted;
    }
    predicted.mean = weighted_mean<N, SigmaPoints::kCount>(points, rule_.mean_weights(), angles_,
                                                           options_.angle_mean, &trig);
    predicted.covariance = weighted_covariance<N, SigmaPoints::kCount>(points, predicted.mean, angles_,
                                                                       rule_.covariance_weights()) +
                           process_noise;
    return predicted;
  }

  /// The measurement update of `estimate` in place (Step 3(c)-(d)).
  template <class Model>
  UpdateOutcome<Model::kSize> correct(Gaussian<N>& estimate, const Model& model,
                                      const Vector<Model::kSize>& z) {
    constexpr int M = Model::kSize;
    constexpr int kCount = SigmaPoints::kCount;
    UpdateOutcome<M> outcome;
    if (!z.allFinite()) {
      ++summary_.rejected_measurements;
      return outcome;
    }
    const Points points = sigma_points_of(estimate);
    Eigen::Matrix<double, M, kCount> predicted;
    for (int j = 0; j < kCount; ++j)
      predicted.col(j) = model.predict(Vector<N>(points.col(j)));
    const AngleComponents<M> z_angles = model.angles();
    const Vector<M> z_mean =
        weighted_mean<M, kCount>(predicted, rule_.mean_weights(), z_angles, options_.angle_mean);
    const Eigen::Matrix<double, M, kCount> dz = residuals<M, kCount>(predicted, z_mean, z_angles);
    const Eigen::Matrix<double, N, kCount> dx = residuals<N, kCount>(points, estimate.mean, angles_);
    const Matrix<M> pzz =
        weighted_covariance<M, kCount>(dz, rule_.covariance_weights()) + model.noise_covariance();
    const Eigen::Matrix<double, N, M> pxz = dx * rule_.covariance_weights().asDiagonal() * dz.transpose();
    SmallCholesky<M> pzz_factor;
    if (!predicted.allFinite() || !pzz_factor.compute(pzz)) {
      ++summary_.rejected_updates;
      return outcome;
    }
    // K = P_xz P_zz^-1 = (P_zz^-1 P_xz^T)^T (P_zz symmetric)
    const Eigen::Matrix<double, N, M> gain = pzz_factor.template solve<N>(pxz.transpose()).transpose();
    outcome.innovation = residual<M>(z, z_mean, z_angles);
    const Vector<N> mean = add<N>(estimate.mean, gain * outcome.innovation, angles_);
    Matrix<N> covariance = estimate.covariance - gain * pzz * gain.transpose();
    covariance = 0.5 * (covariance + covariance.transpose()).eval();
    if (!mean.allFinite() || !covariance.allFinite()) {
      ++summary_.rejected_updates;
      return outcome;
    }
    estimate.mean = mean;
    estimate.covariance = covariance;
    outcome.accepted = true;
    outcome.innovation_covariance = pzz;
    constexpr double kLogTwoPi = 1.8378770664093453;
    outcome.log_likelihood = -0.5 * (pzz_factor.inverse_quadratic_form(outcome.innovation) +
                                     pzz_factor.log_determinant() + M * kLogTwoPi);
    ++summary_.updates;
    return outcome;
  }

 private:
  UkfOptions options_;
  SigmaPoints rule_;
  AngleComponents<N> angles_;
  Gaussian<N> estimate_;
  UkfSummary summary_;
};

}  // namespace acda::estimation
