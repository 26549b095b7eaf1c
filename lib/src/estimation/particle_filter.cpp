#include "acda/estimation/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/estimation/maneuver_uncertainty.hpp"
#include "acda/memory.hpp"
#include "acda/model/angles.hpp"
#include "acda/require.hpp"
#include "acda/uq/batch_math.hpp"
#include "particle_motion_kernel.hpp"
#include "systematic_resampling.hpp"

namespace acda::estimation {

static_assert(detail::kPiForMotion == model::kPi);

namespace {

/// sum_i w_i s_i s_i^T over the columns s_i of `spread` (K rows), entry by entry: no temporary of the
/// cloud's size.
template <int K, class Spread>
Matrix<K> weighted_outer_sum(const Spread& spread, const Eigen::VectorXd& weights) {
  Matrix<K> sum;
  for (int a = 0; a < K; ++a)
    for (int b = 0; b <= a; ++b)
      sum(a, b) = sum(b, a) =
          (spread.row(a).array() * spread.row(b).array() * weights.transpose().array()).sum();
  return sum;
}

/// Whether the CPU has AVX2 (uq's AVX2 kernel runs on it): then the loops compiled for AVX2 run, to the
/// portable loops' bits.
bool wide_loops() {
  static const bool avx2 = uq::batch_math_supported(uq::BatchMathKernel::kAvx2);
  return avx2;
}

}  // namespace

void ParticleFilterOptions::validate(const std::string& prefix) const {
  validate_switching_model(prefix, mobility, step_s, switch_probability);
  if (particle_count < 1)
    throw InvalidArgument(prefix + "particle_count", std::to_string(particle_count), "must be >= 1");
  require_fits_in_memory(prefix + "particle_count", particle_count, ParticleFilter::kBytesPerParticle,
                         "the particles");
  require_in_range(prefix + "resample_threshold", resample_threshold, 0.0, 1.0);
  require_non_negative(prefix + "roughening.position_std_m", roughening.position_std_m);
  require_non_negative(prefix + "roughening.heading_std_rad", roughening.heading_std_rad);
  require_non_negative(prefix + "roughening.speed_std_mps", roughening.speed_std_mps);
  require_non_negative(prefix + "roughening.curvature_std_per_m", roughening.curvature_std_per_m);
  require_non_negative(prefix + "regeneration_distance_sigmas", regeneration_distance_sigmas);
  require_positive(prefix + "gps_noise_std_m", gps_noise_std_m);
  rssi.validate(prefix + "rssi.");
  gate.validate(prefix + "gate.");
}

std::string ParticleFilterSummary::report() const {
  std::ostringstream out;
  out << "particles: " << particle_count << "\nswitch probability: " << switch_probability
      << "\nsteps: " << steps << "\npredict-only steps: " << predict_only_steps
      << "\nrejected measurements (NaN/Inf): " << rejected_measurements
      << "\nscreened RSSI values: " << screened_rssi << "\nresamples: " << resamples
      << "\ndegenerate updates (no finite likelihood, measurement ignored): " << degenerate_updates
      << "\nnon-finite likelihoods (particles weighted zero): " << nonfinite_likelihoods
      << "\ngated measurements (innovation gate): " << gated_measurements
      << "\ngate recoveries: " << gate_recoveries << "\nregenerations around a fix: " << regenerations
      << "\nminimum effective sample size: " << min_effective_sample_size << "\n";
  return out.str();
}

ParticleFilter::ParticleFilter(const ParticleFilterOptions& options)
    : options_((options.validate(), options)),
      switch_probability_(options.mobility.switch_probability(options.step_s, options.switch_probability)),
      rng_(make_stream(options.seed, 0)),
      particles_(5, options.particle_count),
      weights_(Eigen::VectorXd::Constant(options.particle_count, 1.0 / options.particle_count)),
      log_likelihood_(options.particle_count),
      residuals_(3, options.particle_count),
      resampled_(5, options.particle_count),
      draws_(options.seed, 1),
      draws_row_(options.particle_count),
      log_weights_(Eigen::VectorXd::Constant(options.particle_count, -std::log(options.particle_count))),
      masked_weights_(options.particle_count),
      whitened_(3, options.particle_count),
      heading_cos_sin_(2, options.particle_count),
      predicted_rssi_(options.particle_count) {
  particles_.setZero();
  heading_cos_sin_.row(0).setOnes();  // cos and sin of the zero headings
  heading_cos_sin_.row(1).setZero();
  switching_.reserve(static_cast<std::size_t>(options.particle_count));
  reset_summary();
}

void ParticleFilter::reset_summary() {
  summary_ = {};
  summary_.particle_count = options_.particle_count;
  summary_.switch_probability = switch_probability_;
  summary_.min_effective_sample_size = static_cast<double>(options_.particle_count);
}

std::string ParticleFilter::name() const {
  return "particle filter (" + std::to_string(options_.particle_count) + " particles)";
}

void ParticleFilter::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance) {
  rng_ = make_stream(options_.seed, 0);
  // A square root of a positive semi-definite covariance (negative eigenvalues of rounding clipped).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Matrix3d root =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  boost::random::normal_distribution<double> normal;
  for (Eigen::Index i = 0; i < particles_.cols(); ++i) {
    // One statement per draw: a constructor's arguments are evaluated in an unspecified order (GCC the last
    // first, clang the first first), and the draws must not depend on the compiler. GCC's order is kept.
    const double heading_draw = normal(rng_);
    const double y_draw = normal(rng_);
    const double x_draw = normal(rng_);
    const Eigen::Vector3d draw(x_draw, y_draw, heading_draw);
    model::UavState state = mean + root * draw;
    state[model::kStateHeading] = model::wrap_angle(state[model::kStateHeading]);
    const model::Maneuver maneuver = model::draw_maneuver(options_.mobility, rng_);
    particles_.col(i) << state, maneuver.speed_mps, maneuver.curvature_per_m;
  }
  set_equal_weights();
  draws_ = uq::BlockDraws(options_.seed, 1);
  gate_ = InnovationGate(options_.gate);
  rssi_screen_ = RssiScreen(options_.rssi.screen);
  reset_summary();
  compute_estimate();
}

void ParticleFilter::propagate() {
  const Eigen::Index count = particles_.cols();
  // Step 0's maneuver is in force over the first step; a switch can start a maneuver from step 1 on.
  if (summary_.steps > 1 && switch_probability_ > 0.0)
    switch_maneuvers();
  // The smooth turn of eq. (4) over the whole cloud, with the headings' cosines and sines of the last
  // estimate (the particles have not changed since).
  if (options_.integrator == model::MotionIntegrator::kPaperEuler) {
    const detail::CloudRows cloud{particles_.row(0).data(),
                                  particles_.row(1).data(),
                                  particles_.row(2).data(),
                                  particles_.row(kSpeedRow).data(),
                                  particles_.row(kCurvatureRow).data(),
                                  heading_cos_sin_.row(0).data(),
                                  heading_cos_sin_.row(1).data()};
    const std::ptrdiff_t beyond_a_turn = wide_loops()
                                             ? detail::euler_motion_avx2(cloud, options_.step_s, count)
                                             : detail::euler_motion(cloud, options_.step_s, count);
    if (beyond_a_turn > 0)
      model::wrap_angles(cloud.heading, count);
  } else {
    for (Eigen::Index i = 0; i < count; ++i) {
      const model::UavState moved = model::step_smooth_turn(
          model::UavState(particles_(0, i), particles_(1, i), particles_(2, i)), heading_cos_sin_(0, i),
          heading_cos_sin_(1, i), {particles_(kSpeedRow, i), particles_(kCurvatureRow, i)}, options_.step_s,
          options_.integrator);
      for (int row = 0; row < 3; ++row)
        particles_(row, i) = moved[row];
    }
  }
  // The roughening, component by component in blocks of draws.
  const Roughening& roughening = options_.roughening;
  const Vector<5> roughening_std(roughening.position_std_m, roughening.position_std_m,
                                 roughening.heading_std_rad, roughening.speed_std_mps,
                                 roughening.curvature_std_per_m);
  for (int row = 0; row < 5; ++row) {
    if (!(roughening_std[row] > 0.0))
      continue;
    draws_.fill_standard_normal(draws_row_.data(), count);
    particles_.row(row) += roughening_std[row] * draws_row_.transpose();
  }
  if (roughening.heading_std_rad > 0.0)
    model::wrap_angles(particles_.row(model::kStateHeading).data(), count);
}

void ParticleFilter::switch_maneuvers() {
  const Eigen::Index count = particles_.cols();
  draws_.fill_uniform(draws_row_.data(), count);
  // The indices of the switching particles, appended without a branch (a switch is no rarer than 1 in 3).
  switching_.resize(static_cast<std::size_t>(count));
  std::size_t switches = 0;
  for (Eigen::Index i = 0; i < count; ++i) {
    switching_[switches] = i;
    switches += draws_row_[i] < switch_probability_ ? 1 : 0;
  }
  switching_.resize(switches);
  const model::MobilityModel& mobility = options_.mobility;
  if (mobility.speed_pdf || mobility.curvature_pdf) {  // a caller's pdfs: their own draws, one at a time
    for (const Eigen::Index i : switching_) {
      const model::Maneuver fresh = model::draw_maneuver(mobility, rng_);
      particles_(kSpeedRow, i) = fresh.speed_mps;
      particles_(kCurvatureRow, i) = fresh.curvature_per_m;
    }
    return;
  }
  // The paper's pdfs in blocks: speed ~ U[min, max] (eq. 2), curvature ~ N(mean, std^2) (eq. 3).
  const auto fresh = static_cast<Eigen::Index>(switching_.size());
  draws_.fill_uniform(draws_row_.data(), fresh);
  for (Eigen::Index k = 0; k < fresh; ++k)
    particles_(kSpeedRow, switching_[static_cast<std::size_t>(k)]) =
        mobility.speed_min_mps + (mobility.speed_max_mps - mobility.speed_min_mps) * draws_row_[k];
  draws_.fill_standard_normal(draws_row_.data(), fresh);
  for (Eigen::Index k = 0; k < fresh; ++k)
    particles_(kCurvatureRow, switching_[static_cast<std::size_t>(k)]) =
        mobility.curvature_mean_per_m + mobility.curvature_std_per_m * draws_row_[k];
}

template <class Model>
void ParticleFilter::cloud_residuals(const Model& model, const Vector<Model::kSize>& z) {
  const Eigen::Index count = particles_.cols();
  // The RSSI row of an RSSI or a fused measurement, over the whole cloud (model/batch_link.hpp).
  const auto rssi_row = [&](const RssiMeasurement<5>& rssi, double measured, int row) {
    const model::LinkEnd local{rssi.geometry.local_position_m, rssi.geometry.local_antenna_heading_rad,
                               &rssi.rssi->local_antenna};
    model::batch_rssi_dbm(rssi.rssi->link, local, rssi.rssi->remote_antenna,
                          rssi.geometry.remote_antenna_heading_rad, particles_.row(0).data(),
                          particles_.row(1).data(), predicted_rssi_.data(), count);
    residuals_.row(row) = (measured - predicted_rssi_.array()).matrix().transpose();
  };
  if constexpr (std::is_same_v<Model, RssiMeasurement<5>>) {
    rssi_row(model, z[0], 0);
  } else if constexpr (std::is_same_v<Model, FusedMeasurement<5>>) {
    residuals_.row(0) = (z[0] - particles_.row(0).array()).matrix();
    residuals_.row(1) = (z[1] - particles_.row(1).array()).matrix();
    rssi_row(model.rssi, z[2], 2);
  } else {
    for (Eigen::Index i = 0; i < count; ++i)
      residuals_.col(i).template head<Model::kSize>() = z - model.predict(Vector<5>(particles_.col(i)));
  }
}

template <class Model>
void ParticleFilter::reweight(const Model& model, const Vector<Model::kSize>& z) {
  constexpr int kSize = Model::kSize;
  // The residuals z - h(x_i), and the gate (innovation_gate.hpp) on the cloud's predicted measurement: the
  // innovation is their weighted mean, its covariance their weighted covariance + R, as the UKF's P_zz. A
  // particle with a non-finite residual takes no part in either (its weight masked to 0).
  cloud_residuals(model, z);
  const auto residuals = residuals_.topRows<kSize>();
  masked_weights_ =
      residuals.array().isFinite().colwise().all().transpose().select(weights_.array(), 0.0).matrix();
  const double finite_weight = masked_weights_.sum();
  const GateParts<kSize> parts = gate_parts_of(model);
  GateDecision<kSize> decision;
  if (finite_weight > 0.0) {
    auto spread = whitened_.topRows<kSize>();
    spread = residuals.array().isFinite().select(residuals.array(), 0.0).matrix();
    const Vector<kSize> innovation = spread * masked_weights_ / finite_weight;
    // Its covariance over the cloud only where the gate's bound does not decide (innovation_gate.hpp).
    const auto innovation_covariance = [&] {
      spread.colwise() -= innovation;
      return Matrix<kSize>(model.noise_covariance() +
                           weighted_outer_sum<kSize>(spread, masked_weights_) / finite_weight);
    };
    decision = gate_.decide<kSize>(
        gate_.part_squares<kSize>(innovation, innovation_covariance, model.noise_covariance(), parts), parts,
        summary_.gated_measurements, summary_.gate_recoveries);
  }
  if (!decision.admitted.any())
    return;  // gated: the weights are kept
  // The likelihood of the admitted rows: N(selected residual; 0, selected R), the whitening padded with zero
  // rows to K x K so that the cloud's products have fixed sizes.
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, kSize, 0, kSize, kSize>;
  using Sub = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kSize, kSize>;
  const Eigen::Index admitted = decision.admitted.count();
  Rows select = Rows::Zero(admitted, kSize);
  for (int i = 0, row = 0; i < kSize; ++i)
    if (decision.admitted[i])
      select(row++, i) = 1.0;
  const Eigen::LLT<Sub> noise(Sub(select * model.noise_covariance() * select.transpose()));
  const Rows admitted_whiten = noise.matrixL().solve(select);  // L^-1 S: the admitted rows, whitened
  Matrix<kSize> whiten = Matrix<kSize>::Zero();
  for (Eigen::Index row = 0; row < admitted; ++row)
    for (int column = 0; column < kSize; ++column)
      whiten(row, column) = admitted_whiten(row, column);
  whitened_.topRows<kSize>().noalias() = whiten * residuals;
  log_likelihood_ = -0.5 * whitened_.topRows<kSize>().colwise().squaredNorm().transpose();
  // In logs, so that no product of small weights and likelihoods underflows before it is normalised; the
  // log-weights are kept beside the weights, so that no log is taken here. One pass: a NaN likelihood
  // counted and made -inf, the log-weight added, the largest kept.
  double log_top = -std::numeric_limits<double>::infinity();
  long nonfinite = 0;
  for (Eigen::Index i = 0; i < log_likelihood_.size(); ++i) {
    double& value = log_likelihood_[i];
    if (std::isnan(value)) {
      ++nonfinite;
      value = -std::numeric_limits<double>::infinity();
    } else {
      value += log_weights_[i];
    }
    log_top = std::max(log_top, value);
  }
  summary_.nonfinite_likelihoods += nonfinite;
  // The GPS rows (the first two of the GPS and fused models), when admitted: what a regeneration centres on.
  std::optional<Eigen::Vector2d> fix;
  if constexpr (kSize >= 2)
    if (decision.admitted[0] && decision.admitted[1])
      fix = z.template head<2>();
  if (!std::isfinite(log_top)) {  // no particle of non-zero weight explains the measurement
    if (!(fix && regenerate_if_unreachable(*fix, true)))
      ++summary_.degenerate_updates;  // the weights are kept
    return;
  }
  log_likelihood_.array() -= log_top;
  uq::batch_exp(log_likelihood_.data(), weights_.data(), weights_.size());
  const double total = weights_.sum(), log_total = std::log(total);
  for (Eigen::Index i = 0; i < weights_.size(); ++i) {
    weights_[i] /= total;
    log_weights_[i] = log_likelihood_[i] - log_total;
  }
  if (fix && regenerate_if_unreachable(*fix, false))
    return;
  const double effective_sample_size = 1.0 / weights_.squaredNorm();
  summary_.min_effective_sample_size = std::min(summary_.min_effective_sample_size, effective_sample_size);
  resample_if_needed(effective_sample_size);
}

void ParticleFilter::set_equal_weights() {
  const auto count = static_cast<double>(particles_.cols());
  weights_.setConstant(1.0 / count);
  log_weights_.setConstant(-std::log(count));
}

void ParticleFilter::resample_if_needed(double effective_sample_size) {
  const Eigen::Index count = particles_.cols();
  if (!(effective_sample_size < options_.resample_threshold * static_cast<double>(count)))
    return;
  detail::systematic_resample(particles_, resampled_, weights_, rng_);
  set_equal_weights();
  ++summary_.resamples;
}

bool ParticleFilter::regenerate_if_unreachable(const Eigen::Vector2d& fix, bool unexplained) {
  const double sigmas = options_.regeneration_distance_sigmas;
  if (!(sigmas > 0.0))
    return false;
  const Eigen::Vector2d updated_mean = particles_.topRows<2>() * weights_;
  if (!unexplained && (updated_mean - fix).norm() <= sigmas * options_.gps_noise_std_m)
    return false;
  boost::random::normal_distribution<double> normal;
  boost::random::uniform_real_distribution<double> heading(-model::kPi, model::kPi);
  for (Eigen::Index i = 0; i < particles_.cols(); ++i) {
    const model::Maneuver maneuver = model::draw_maneuver(options_.mobility, rng_);
    particles_.col(i) << fix.x() + options_.gps_noise_std_m * normal(rng_),
        fix.y() + options_.gps_noise_std_m * normal(rng_), model::wrap_angle(heading(rng_)),
        maneuver.speed_mps, maneuver.curvature_per_m;
  }
  set_equal_weights();
  ++summary_.regenerations;
  return true;
}

void ParticleFilter::step(const RemoteObservation& observation) {
  ++summary_.steps;
  propagate();
  advance_with<5>(observation, options_.rssi, options_.gps_noise_std_m, rssi_screen_,
                  summary_.rejected_measurements, summary_.predict_only_steps,
                  [this](const auto* model, const auto* z) {
                    if (model != nullptr)
                      reweight(*model, *z);
                  });
  compute_estimate();
}

void ParticleFilter::compute_estimate() {
  mean_.head<2>() = particles_.topRows<2>() * weights_;
  // The circular mean, the headings' sines and cosines in one batch (kept for the next step's motion).
  uq::batch_sincos(particles_.row(model::kStateHeading).data(), heading_cos_sin_.row(1).data(),
                   heading_cos_sin_.row(0).data(), particles_.cols());
  mean_[model::kStateHeading] =
      model::circular_mean_of_sums(heading_cos_sin_.row(1).dot(weights_.transpose()),
                                   heading_cos_sin_.row(0).dot(weights_.transpose()), particles_(2, 0));
  // The covariance of the cloud as the mixture it stands for: each particle a kernel of the roughening's
  // spread, so sum_i w_i r_i r_i^T + K. Positive definite when roughening is on, even when the weights have
  // all gone to one particle (its sample covariance alone is then 0). The residuals r_i, heading wrapped,
  // in the resampling copy's rows (scratch here).
  const Roughening& roughening = options_.roughening;
  auto spread = resampled_.topRows<3>();
  spread = particles_.topRows<3>().colwise() - mean_;
  model::wrap_angles(spread.row(model::kStateHeading).data(), spread.cols());
  covariance_ =
      Eigen::Vector3d(roughening.position_std_m, roughening.position_std_m, roughening.heading_std_rad)
          .array()
          .square()
          .matrix()
          .asDiagonal();
  covariance_ += weighted_outer_sum<3>(spread, weights_);
}

void ParticleFilter::set_rssi_model(const RssiModel& rssi) {
  options_.rssi = keeping_screen(rssi, options_.rssi);
}

model::Maneuver ParticleFilter::mean_maneuver() const {
  return {particles_.row(kSpeedRow).dot(weights_), particles_.row(kCurvatureRow).dot(weights_)};
}

ParticleFilterSummary ParticleFilter::summary() const {
  ParticleFilterSummary s = summary_;
  s.screened_rssi = rssi_screen_.screened();
  return s;
}

}  // namespace acda::estimation
