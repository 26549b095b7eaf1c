#pragma once
// The remote UAV's random-switching estimator (paper Section III-A1, Theorem 1, Steps 1-5, Remark 1):
//   Step 3: a UKF step under the previous maneuver (given, or estimated from the two last estimates as in
//           Remark 1: speed |p[k-1] - p[k-2]| / delta, turn rate wrap(phi[k-1] - phi[k-2]) / delta);
//   Step 4: a UKF step under each point (speed, curvature) of the new maneuver's point set, made once by an
//           uncertainty backend (MPCM 3x3 as the paper; Monte Carlo, unscented for comparison), combined with
//           the set's weights (the mean of the reduced mappings G'_x, G'_P, Lemma 1);
//   Step 5: the mix of the two with switching probability P = switch_rate * delta (eqs. 21, 23) and the
//           covariance of eq. (24) or moment-matched (gaussian_mixture.hpp); headings on the circle.
// All branches start from the same prior, whose sigma points are computed once per step.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/estimation/gaussian_mixture.hpp"
#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/remote_estimator.hpp"
#include "acda/estimation/smooth_turn_process.hpp"
#include "acda/estimation/ukf.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::estimation {

/// How Step 4's points and Step 5's two hypotheses are weighted.
enum class BranchWeighting {
  kPrior,     ///< the paper: the point set's weights and P, 1 - P (Theorem 1), whatever the measurement says
  kPosterior  ///< Bayes: those weights times each branch's measurement likelihood, renormalised
};
/// "prior weights", "posterior weights": its ChoiceNames' name (below) and " weights", for descriptions.
std::string to_string(BranchWeighting weighting);

}  // namespace acda::estimation

template <>
/// The names of BranchWeighting's forms, as a config writes them.
struct acda::ChoiceNames<acda::estimation::BranchWeighting> {
  /// The enum.
  using BranchWeighting = acda::estimation::BranchWeighting;
  /// Each form with its name.
  static constexpr std::pair<BranchWeighting, std::string_view> entries[] = {
      {BranchWeighting::kPrior, "prior"}, {BranchWeighting::kPosterior, "posterior"}};
};

namespace acda::estimation {

/// The options of the remote UAV's random-switching estimator (RandomSwitchingEstimator).
struct SwitchingEstimatorOptions {
  /// The remote UAV's maneuver pdfs (a proper pdf of each: validate_switching_model) and switch rate.
  model::MobilityModel mobility;
  double step_s = 1.0;  ///< delta, > 0; switch_rate * delta <= 1 with the paper's form
  /// How each branch's state is advanced over a step.
  model::MotionIntegrator integrator = model::MotionIntegrator::kPaperEuler;
  /// The point set of the new maneuver; null: MPCM with 3 points per input (the paper's 3x3).
  std::shared_ptr<const uq::PointSetBackend> backend;
  /// The library's default is the moment-matched mixture; eq. (24) as printed (kPaper) is what the paper's
  /// estimator does (studies::ControlPreset::kPaper, Table I's "mpcm-ukf paper" row).
  CovarianceMixing covariance_mixing = CovarianceMixing::kMomentMatched;
  /// P of eq. (21), or the exact 1 - exp(-lambda delta).
  model::SwitchProbabilityForm switch_probability = model::SwitchProbabilityForm::kPaper;
  BranchWeighting branch_weighting = BranchWeighting::kPosterior;  ///< the paper: kPrior
  /// Remark 1's estimated maneuver is clamped to the pdfs' support: speed to the speed pdf's support,
  /// curvature to its mean +- 4 standard deviations (our addition: without it an RSSI-only track feeds its
  /// own jumps back as speed).
  bool clamp_estimated_maneuver = true;
  /// Q of every branch (our choice: covers the error of Remark 1's maneuver estimate).
  ProcessNoise process_noise{0.3, 0.03};
  double gps_noise_std_m = 1.0;  ///< > 0
  RssiModel rssi;                ///< used when observations carry RSSI
  UkfOptions ukf;                ///< the sigma points, gate and covariance repair of the UKF.
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "switching_estimator.") const;
};

/// The counts of a RandomSwitchingEstimator since its construction.
struct SwitchingEstimatorSummary {
  std::string point_set;            ///< the backend's name, e.g. "mpcm 3x3"
  long new_maneuver_points = 0;     ///< size of Step 4's set
  double switch_probability = 0.0;  ///< P of Step 5
  long steps = 0;                   ///< step() calls.
  long predict_only_steps = 0;      ///< no usable measurement
  long branch_steps = 0;            ///< UKF steps over all branches
  long rejected_measurements = 0;   ///< non-finite GPS/RSSI values dropped
  long screened_rssi = 0;           ///< RSSI values dropped by the outlier screen (rssi_screen.hpp)
  UkfSummary ukf;                   ///< the counts of the UKF steps over all branches.
  /// Every count, one "name: value" per line.
  std::string report() const;
};

/// The paper's MPCM-UKF of the remote UAV (Section III-A1, Theorem 1, Steps 1-5): a UKF step under the
/// previous maneuver and one under each point of the new maneuver's point set, mixed with the switching
/// probability.
class RandomSwitchingEstimator final : public RemoteEstimator {
 public:
  /// Throws acda::InvalidArgument naming the field when the options are out of range.
  explicit RandomSwitchingEstimator(const SwitchingEstimatorOptions& options = {});

  /// "mpcm-ukf (<point set>, <covariance mixing>, <branch weighting>)".
  std::string name() const override;
  void initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) override;
  void step(const RemoteObservation& observation) override;
  model::UavState state() const override { return estimate_.mean; }
  Eigen::Matrix3d covariance() const override { return estimate_.covariance; }
  std::string report() const override { return summary().report(); }

  /// The remote UAV's maneuver in force over the coming step when it is known; nullopt: Remark 1's estimate.
  void set_previous_maneuver(std::optional<model::Maneuver> maneuver) { given_maneuver_ = maneuver; }
  /// The RSSI model of the updates from now on (a learned model in place of the first); the estimate, the
  /// history Remark 1 reads and the counts are kept, and the outlier screen keeps its values and options.
  /// Throws acda::InvalidArgument naming the field when `rssi` is out of range.
  void set_rssi_model(const RssiModel& rssi) override;
  /// The maneuver Step 3 used at the last step.
  const model::Maneuver& last_previous_maneuver() const { return previous_maneuver_; }
  /// last_previous_maneuver(): Remark 1's estimate (or the given maneuver) of the last step.
  std::optional<model::Maneuver> maneuver_estimate() const override { return previous_maneuver_; }
  /// Step 4's point set of the new maneuver (rows: speed, curvature).
  const uq::WeightedPoints& new_maneuver_points() const { return new_maneuvers_; }
  /// The counts so far.
  SwitchingEstimatorSummary summary() const;

 private:
  template <class Model>
  void advance(const Model* model, const Vector<Model::kSize>* z);
  model::Maneuver remark1_maneuver() const;
  /// weights = `prior` times the likelihoods exp(log_likelihood) (kPosterior) or `prior` alone, normalised;
  /// `log_weight` is its scratch. Neither may be an argument.
  void branch_weights(const Eigen::VectorXd& prior, const Eigen::VectorXd& log_likelihood,
                      Eigen::VectorXd& log_weight, Eigen::VectorXd& weights) const;

  SwitchingEstimatorOptions options_;
  UnscentedKalmanFilter<3> ukf_;
  Matrix<3> process_noise_;
  uq::WeightedPoints new_maneuvers_;  // rows: speed, curvature
  std::string point_set_name_;
  double switch_probability_ = 0.0;
  Gaussian<3> estimate_;
  std::optional<Vector<3>> earlier_mean_;  // x_hat[k-2] at the next step
  std::optional<model::Maneuver> given_maneuver_;
  model::Maneuver previous_maneuver_;
  std::vector<Gaussian<3>> switched_branches_;
  // Scratch of advance(), kept to reuse their storage: every branch (unchanged first) and its likelihood.
  std::vector<Gaussian<3>*> branch_pointers_;
  Eigen::VectorXd branch_log_likelihood_;
  Eigen::VectorXd switched_log_likelihood_;
  Eigen::VectorXd turns_, turn_sines_, turn_cosines_;  // of every branch's turn (rad)
  // The branches' weights and the two hypotheses' (unchanged, switched), with their priors, likelihoods and
  // log-weights.
  Eigen::VectorXd point_weights_, prior_point_weights_, log_weights_, log_terms_;
  Eigen::VectorXd hypothesis_prior_, hypothesis_log_likelihood_, hypothesis_weights_;
  long steps_ = 0, predict_only_steps_ = 0, branch_steps_ = 0, rejected_measurements_ = 0;
  RssiScreen rssi_screen_{options_.rssi.screen};
};

}  // namespace acda::estimation
