#pragma once
// The unscented Kalman filter of the paper's Step 3 (a)-(d), general in its models and fixed in its sizes.
//   predict: sigma points of the estimate (sigma_points.hpp) through the caller's process f, weighted mean
//            (circular for angle components), covariance + process noise Q;
//   update:  sigma points of the prediction through the measurement model h, P_zz = cov(Z) + R, P_xz,
//            K = P_xz P_zz^-1 by a Cholesky solve, x = x + K (z - z_hat), P = P - K P_zz K^T
//            (papers/liu2020/README.md).
// Innovations and residuals are wrapped for angle components. A covariance that fails its factorisation is
// repaired (covariance_repair.hpp); NaN/Inf measurements are rejected; a measurement beyond the innovation
// gate is not used, or used part by part (innovation_gate.hpp); all of it counted in summary().
//
// A measurement model is a class with
//   static constexpr int kSize;                                   // M
//   Vector<M> predict(const Vector<N>& state) const;              // h, noise-free
//   Matrix<M> noise_covariance() const;                           // R (additive)
//   AngleComponents<M> angles() const;                            // which entries of z are angles
//   GateParts<M> gate_parts() const;                              // optional: its parts for the gate
//   Eigen::Matrix<double, M, N> linear_map() const;               // optional: H when h(x) = H x
// A linear model (linear_map(), no angle components in z, zero columns of H at the state's angles) is
// updated in closed form from the moments, which the sigma points reproduce up to rounding:
//   z_hat = H x, P_zz = H P H^T + R, P_xz = P H^T;
// unless an angle's spread could wrap a sigma point's residual (scale() sigma > pi / 2) or the rule has no
// scale(): then through the sigma points like any other model.
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <span>
#include <type_traits>
#include <vector>

#include <Eigen/Cholesky>

#include "acda/estimation/covariance_repair.hpp"
#include "acda/estimation/innovation_gate.hpp"
#include "acda/estimation/sigma_points.hpp"
#include "acda/estimation/state_space.hpp"
#include "acda/estimation/ukf_options.hpp"
#include "acda/uq/expectation.hpp"

namespace acda::estimation {

template <int N, class SigmaPoints>
class UnscentedKalmanFilter;

/// What one measurement update did. For a rejected update the estimate is unchanged.
template <int M>
struct UpdateOutcome {
  bool accepted = false;                                    ///< the estimate was updated.
  Vector<M> innovation = Vector<M>::Zero();                 ///< z - z_hat (angles wrapped)
  Matrix<M> innovation_covariance = Matrix<M>::Identity();  ///< P_zz
  /// log N(innovation; 0, P_zz) of the components the update used; 0 when not accepted. Computed when asked
  /// (its log det takes a log), so that a filter that never reads it does not pay for it.
  double log_likelihood() const {
    if (!accepted)
      return 0.0;
    constexpr double kLogTwoPi = 1.8378770664093453;
    const double log_determinant =
        all_components_ ? SmallCholesky<M>::log_determinant_of(pivots_) : partial_log_determinant_;
    return -0.5 * ((squared_distance_ + log_determinant) + used_ * kLogTwoPi);
  }

 private:
  template <int, class>
  friend class UnscentedKalmanFilter;
  double squared_distance_ = 0.0;         // innovation' P_zz^-1 innovation over the used components
  int used_ = 0;                          // the components used
  bool all_components_ = true;            // P_zz whole: its log det from pivots_
  Vector<M> pivots_ = Vector<M>::Ones();  // P_zz's pivots (SmallCholesky) when all_components_
  double partial_log_determinant_ = 0.0;  // log det of the used part of P_zz otherwise
};

/// The unscented Kalman filter of Step 3 (a)-(d) on an N-state, with any process and measurement model (see
/// the header's comment for a model's members); repairs, rejections and gating counted in summary().
template <int N, class SigmaPoints = UnscentedSigmaPoints<N>>
class UnscentedKalmanFilter {
 public:
  /// The sigma points of one estimate, one per column.
  using Points = typename SigmaPoints::Points;
  static constexpr int kStateSize = N;  ///< N.

  /// `state_angles`: the angle components of the state (the heading). Throws acda::InvalidArgument when the
  /// options are out of range.
  explicit UnscentedKalmanFilter(const UkfOptions& options = {}, AngleComponents<N> state_angles = {})
      : options_((options.validate(N), options)), rule_(options.sigma_points), angles_(state_angles) {}

  /// Step 1: the initial estimate. A covariance that is not positive definite is repaired at the next step.
  void initialize(const Vector<N>& mean, const Matrix<N>& covariance) {
    estimate_.mean = add<N>(mean, Vector<N>::Zero(), angles_);
    estimate_.covariance = covariance;
  }
  /// The current estimate.
  const Gaussian<N>& estimate() const { return estimate_; }
  /// Its mean.
  const Vector<N>& mean() const { return estimate_.mean; }
  /// Its covariance.
  const Matrix<N>& covariance() const { return estimate_.covariance; }
  /// The state's angle components.
  const AngleComponents<N>& angles() const { return angles_; }
  /// The counts since construction.
  const UkfSummary& summary() const { return summary_; }
  /// The options, validated.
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

  /// The measurement update of `estimate` in place (Step 3(c)-(d)), through the innovation gate.
  template <class Model>
  UpdateOutcome<Model::kSize> correct(Gaussian<N>& estimate, const Model& model,
                                      const Vector<Model::kSize>& z) {
    const MeasurementPrediction<Model::kSize> prediction = predict_measurement(estimate, model, z);
    const GateDecision<Model::kSize> decision = gate<Model::kSize>({&prediction, 1}, gate_parts_of(model));
    return decision.recovery ? recover(estimate, model, z, decision)
                             : apply<Model::kSize>(estimate, prediction, decision.admitted);
  }

  // The update in three parts, for several hypotheses that gate one measurement together
  // (innovation_gate.hpp): predict_measurement for each, gate once on all, then apply (or recover) each.

  /// What Step 3(c) predicts of one measurement under one estimate.
  template <int M>
  struct MeasurementPrediction {
    bool valid = false;                        ///< finite measurement and predictions, P_zz positive definite
    Vector<M> innovation = Vector<M>::Zero();  ///< z - z_hat (angles wrapped)
    Matrix<M> innovation_covariance = Matrix<M>::Identity();                             ///< P_zz
    Matrix<M> noise_covariance = Matrix<M>::Identity();                                  ///< R
    Eigen::Matrix<double, N, M> cross_covariance = Eigen::Matrix<double, N, M>::Zero();  ///< P_xz
    SmallCholesky<M> factor;                                                             ///< of P_zz
  };
  /// Step 3(c) on `estimate` (whose covariance is repaired in place when not positive definite); a
  /// measurement with a non-finite entry, or a prediction that fails, gives an invalid prediction, counted.
  template <class Model>
  MeasurementPrediction<Model::kSize> predict_measurement(Gaussian<N>& estimate, const Model& model,
                                                          const Vector<Model::kSize>& z) {
    constexpr int M = Model::kSize;
    constexpr int kCount = SigmaPoints::kCount;
    MeasurementPrediction<M> prediction;
    if (!z.allFinite()) {
      ++summary_.rejected_measurements;
      return prediction;
    }
    if constexpr (requires {
                    model.linear_map();
                    rule_.scale();
                  }) {
      if (predict_linear_measurement(estimate, model, z, prediction))
        return prediction;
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
    prediction.noise_covariance = model.noise_covariance();
    prediction.innovation_covariance =
        weighted_covariance<M, kCount>(dz, rule_.covariance_weights()) + prediction.noise_covariance;
    prediction.cross_covariance = dx * rule_.covariance_weights().asDiagonal() * dz.transpose();
    if (!predicted.allFinite() || !prediction.factor.compute(prediction.innovation_covariance)) {
      ++summary_.rejected_updates;
      return prediction;
    }
    prediction.innovation = residual<M>(z, z_mean, z_angles);
    prediction.valid = true;
    return prediction;
  }

  /// The update of several hypotheses of one prior (branches, models) by one measurement, gated together;
  /// `log_likelihoods[i]` is that of hypothesis i, 0 where it was not updated; an empty span: none wanted
  /// (none computed).
  template <class Model>
  void correct_together(std::span<Gaussian<N>* const> hypotheses, const Model& model,
                        const Vector<Model::kSize>& z, std::span<double> log_likelihoods) {
    constexpr int M = Model::kSize;
    // Reused from update to update (the switching estimator calls this every step): no allocation per call.
    thread_local std::vector<MeasurementPrediction<M>> predictions;
    predictions.clear();
    for (Gaussian<N>* hypothesis : hypotheses)
      predictions.push_back(predict_measurement(*hypothesis, model, z));
    const GateDecision<M> decision = gate<M>(predictions, gate_parts_of(model));
    for (std::size_t i = 0; i < hypotheses.size(); ++i) {
      const UpdateOutcome<M> outcome = decision.recovery
                                           ? recover(*hypotheses[i], model, z, decision)
                                           : apply<M>(*hypotheses[i], predictions[i], decision.admitted);
      if (!log_likelihoods.empty())
        log_likelihoods[i] = outcome.log_likelihood();
    }
  }

  /// The gate's decision on one measurement from its predictions under each hypothesis (the valid ones
  /// count); counted in the summary.
  template <int M>
  GateDecision<M> gate(std::span<const MeasurementPrediction<M>> predictions, const GateParts<M>& parts) {
    PartSquares smallest{};
    bool any_valid = false;
    for (const MeasurementPrediction<M>& prediction : predictions) {
      if (!prediction.valid)
        continue;
      const PartSquares squares = gate_.part_squares<M>(
          prediction.innovation, prediction.innovation_covariance, prediction.noise_covariance, parts);
      for (std::size_t p = 0; p < smallest.size(); ++p)
        smallest[p] = any_valid ? std::min(smallest[p], squares[p]) : squares[p];
      any_valid = true;
    }
    if (!any_valid)
      return {};
    return gate_.decide<M>(smallest, parts, summary_.gated_measurements, summary_.gate_recoveries);
  }

  /// Step 3(d): the update of `estimate` by the `admitted` components of `prediction`'s measurement (the
  /// selected rows of z, z_hat, P_zz and P_xz: the exact update by that part alone). Nothing admitted, or an
  /// invalid prediction: the estimate is unchanged.
  template <int M>
  UpdateOutcome<M> apply(Gaussian<N>& estimate, const MeasurementPrediction<M>& prediction,
                         const ComponentMask<M>& admitted) {
    UpdateOutcome<M> outcome;
    if (!prediction.valid || !admitted.any())
      return outcome;
    outcome.innovation = prediction.innovation;
    outcome.innovation_covariance = prediction.innovation_covariance;
    if (admitted.all()) {
      // K = P_xz P_zz^-1 = (P_zz^-1 P_xz^T)^T (P_zz symmetric)
      const Eigen::Matrix<double, N, M> gain =
          prediction.factor.template solve<N>(prediction.cross_covariance.transpose()).transpose();
      outcome.squared_distance_ = prediction.factor.inverse_quadratic_form(prediction.innovation);
      outcome.pivots_ = prediction.factor.pivots();
      finish_update(estimate, gain * prediction.innovation,
                    gain * prediction.innovation_covariance * gain.transpose(), M, outcome);
      return outcome;
    }
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, M, 0, M, M>;
    const Eigen::Index used = admitted.count();
    Rows select = Rows::Zero(used, M);
    for (int i = 0, row = 0; i < M; ++i)
      if (admitted[i])
        select(row++, i) = 1.0;
    using Sub = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, M, M>;
    const Sub pzz = select * prediction.innovation_covariance * select.transpose();
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, M, 1> innovation = select * prediction.innovation;
    const Eigen::LLT<Sub> factor(pzz);
    if (factor.info() != Eigen::Success) {
      ++summary_.rejected_updates;
      return outcome;
    }
    const Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, M> gain =
        factor.solve(select * prediction.cross_covariance.transpose()).transpose();
    outcome.squared_distance_ = innovation.dot(factor.solve(innovation));
    outcome.all_components_ = false;
    outcome.partial_log_determinant_ = 2.0 * factor.matrixLLT().diagonal().array().log().sum();
    finish_update(estimate, gain * innovation, gain * pzz * gain.transpose(), static_cast<int>(used),
                  outcome);
    return outcome;
  }

  /// A recovery (innovation_gate.hpp): the position block of `estimate` (components 0, 1, which the
  /// measurement models observe) scaled by the gate's excess, so that the measurement lies near the gate (the
  /// smallest prior that explains it, to first order), then the whole update. The other components keep
  /// their spread (D P D, D = diag(s, s, 1, ...): still positive definite): inflating a speed or a heading by
  /// the excess of a 5-km jump would throw them off the physical range.
  template <class Model>
  UpdateOutcome<Model::kSize> recover(Gaussian<N>& estimate, const Model& model,
                                      const Vector<Model::kSize>& z,
                                      const GateDecision<Model::kSize>& decision) {
    if (std::isfinite(decision.excess) && decision.excess > 1.0) {
      Vector<N> scale = Vector<N>::Ones();
      scale.template head<2>().setConstant(std::sqrt(decision.excess));
      estimate.covariance = scale.asDiagonal() * estimate.covariance * scale.asDiagonal();
    }
    constexpr int M = Model::kSize;
    const UpdateOutcome<M> outcome =
        apply<M>(estimate, predict_measurement(estimate, model, z), ComponentMask<M>::Constant(true));
    // The update of a prior inflated by orders of magnitude can lose definiteness to rounding: repaired here.
    cholesky_with_repair<N>(estimate.covariance, options_, summary_);
    return outcome;
  }

 private:
  /// predict_measurement in closed form for a linear `model` (see the header's comment): true when it
  /// applies and `prediction` is filled, false (nothing changed) when the sigma points must be used.
  template <class Model>
  bool predict_linear_measurement(const Gaussian<N>& estimate, const Model& model,
                                  const Vector<Model::kSize>& z,
                                  MeasurementPrediction<Model::kSize>& prediction) {
    constexpr int M = Model::kSize;
    const Eigen::Matrix<double, M, N> map = model.linear_map();
    const AngleComponents<M> z_angles = model.angles();
    const double reach = 0.5 * model::kPi / rule_.scale();  // the largest angle sigma without wrapping
    for (int i = 0; i < M; ++i)
      if (z_angles.is_angle[static_cast<std::size_t>(i)])
        return false;
    for (int i = 0; i < N; ++i)
      if (angles_.is_angle[static_cast<std::size_t>(i)] &&
          (!(estimate.covariance(i, i) <= reach * reach) || !map.col(i).isZero(0.0)))
        return false;
    // The sigma points' test of the covariance (they would repair it in place: left to them), its result
    // read after the products, which do not wait for it.
    SmallCholesky<N> covariance_factor;
    const bool positive_definite =
        covariance_factor.compute(estimate.covariance) && estimate.covariance.allFinite();
    const Vector<M> z_mean = map * estimate.mean;
    const Eigen::Matrix<double, N, M> cross_covariance = estimate.covariance * map.transpose();
    const Matrix<M> noise_covariance = model.noise_covariance();
    const Matrix<M> innovation_covariance = map * cross_covariance + noise_covariance;
    if (!positive_definite)
      return false;
    prediction.noise_covariance = noise_covariance;
    prediction.cross_covariance = cross_covariance;
    prediction.innovation_covariance = innovation_covariance;
    if (!z_mean.allFinite() || !prediction.factor.compute(innovation_covariance)) {
      ++summary_.rejected_updates;
      return true;
    }
    prediction.innovation = z - z_mean;
    prediction.valid = true;
    return true;
  }

  /// x = x + K nu, P = P - K P_zz K^T (symmetrised) unless non-finite, `used` components of the measurement.
  template <int M>
  void finish_update(Gaussian<N>& estimate, const Vector<N>& correction, const Matrix<N>& reduction, int used,
                     UpdateOutcome<M>& outcome) {
    const Vector<N> mean = add<N>(estimate.mean, correction, angles_);
    Matrix<N> covariance = estimate.covariance - reduction;
    covariance = 0.5 * (covariance + covariance.transpose()).eval();
    if (!mean.allFinite() || !covariance.allFinite()) {
      ++summary_.rejected_updates;
      return;
    }
    estimate.mean = mean;
    estimate.covariance = covariance;
    outcome.accepted = true;
    outcome.used_ = used;
    ++summary_.updates;
  }

  UkfOptions options_;
  SigmaPoints rule_;
  AngleComponents<N> angles_;
  Gaussian<N> estimate_;
  UkfSummary summary_;
  InnovationGate gate_{options_.gate};
};

}  // namespace acda::estimation
