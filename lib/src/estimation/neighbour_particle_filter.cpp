#include "acda/estimation/neighbour_particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/error.hpp"
#include "acda/estimation/maneuver_uncertainty.hpp"
#include "acda/memory.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/batch_link.hpp"
#include "acda/require.hpp"
#include "acda/uq/batch_math.hpp"
#include "particle_motion_kernel.hpp"
#include "systematic_resampling.hpp"

namespace acda::estimation {
namespace {

// What one particle holds, in doubles: its state and the resampling copy (5 + 5), weight, log-weight and
// log-likelihood (3), two rows of scratch (2).
constexpr double kBytesPerParticle = 15 * sizeof(double);

/// Throws acda::InvalidArgument naming `where` when a pointer of `geometry` is null.
void require_complete(const RssiGeometry3d& geometry, const char* where) {
  if (geometry.own_antenna == nullptr || geometry.neighbour_pattern == nullptr || geometry.link == nullptr)
    throw InvalidArgument(where, "a null pointer", "must name the antennas and link");
}

}  // namespace

void NeighbourParticleFilterOptions::validate(const std::string& prefix) const {
  validate_switching_model(prefix, mobility, step_s, model::SwitchProbabilityForm::kExact);
  vertical.validate(prefix + "vertical.");
  if (particle_count < 1)
    throw InvalidArgument(prefix + "particle_count", std::to_string(particle_count), "must be >= 1");
  require_fits_in_memory(prefix + "particle_count", particle_count, kBytesPerParticle, "the particles");
  require_in_range(prefix + "resample_threshold", resample_threshold, 0.0, 1.0);
  gps.validate(prefix + "gps.");
  require_positive(prefix + "rssi_noise_std_db", rssi_noise_std_db);
  require_non_negative(prefix + "rssi_model_std_db", rssi_model_std_db);
  require_positive(prefix + "outlier_sigmas", outlier_sigmas);
  require_non_negative(prefix + "regeneration_distance_sigmas", regeneration_distance_sigmas);
  require_non_negative(prefix + "position_std_m", position_std_m);
  require_non_negative(prefix + "heading_std_rad", heading_std_rad);
  require_non_negative(prefix + "speed_std_mps", speed_std_mps);
  require_non_negative(prefix + "curvature_std_per_m", curvature_std_per_m);
}

NeighbourParticleFilter::NeighbourParticleFilter(const NeighbourParticleFilterOptions& options)
    : options_((options.validate(), options)),
      switch_probability_(-std::expm1(-options.mobility.switch_rate_per_s * options.step_s)),
      climb_(options.vertical, options.step_s, options.gps.vertical_noise_std_m),
      particles_(5, options.particle_count),
      resampled_(5, options.particle_count),
      weights_(options.particle_count),
      log_weights_(options.particle_count),
      log_likelihood_(options.particle_count),
      scratch_(2, options.particle_count),
      rng_(make_stream(options.seed, 0)),
      draws_(options.seed, 1) {
  particles_.setZero();
  set_equal_weights();
}

void NeighbourParticleFilter::initialize(const model::UavState& mean, const Eigen::Matrix3d& covariance,
                                         double altitude_m, double altitude_variance_m2) {
  if (!mean.allFinite() || !covariance.allFinite())
    throw InvalidArgument("neighbour_filter.initialize", "a non-finite mean or covariance", "must be finite");
  climb_.initialize(altitude_m, altitude_variance_m2);
  rng_ = make_stream(options_.seed, 0);
  draws_ = uq::BlockDraws(options_.seed, 1);
  // A square root of a positive semi-definite covariance (negative eigenvalues of rounding clipped).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Matrix3d root =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  boost::random::normal_distribution<double> normal;
  for (Eigen::Index i = 0; i < particles_.cols(); ++i) {
    // One statement per draw: their order must not depend on the compiler.
    const double x_draw = normal(rng_);
    const double y_draw = normal(rng_);
    const double heading_draw = normal(rng_);
    const Eigen::Vector3d state = mean + root * Eigen::Vector3d(x_draw, y_draw, heading_draw);
    particles_(kX, i) = state[0];
    particles_(kY, i) = state[1];
    particles_(kHeading, i) = model::wrap_angle(state[2]);
    draw_maneuver(i);
  }
  set_equal_weights();
  summary_ = {};
}

void NeighbourParticleFilter::draw_maneuver(Eigen::Index i) {
  const model::Maneuver maneuver = model::draw_maneuver(options_.mobility, rng_);
  particles_(kSpeed, i) = maneuver.speed_mps;
  particles_(kCurvature, i) = maneuver.curvature_per_m;
}

double NeighbourParticleFilter::held(double altitude_m) const {
  return std::clamp(altitude_m, options_.vertical.altitude_min_m, options_.vertical.altitude_max_m);
}

void NeighbourParticleFilter::predict() {
  ++summary_.steps;
  climb_.predict();
  const Eigen::Index count = particles_.cols();
  // Step 0's maneuver holds over the first step; a switch can start one from step 1 on.
  if (summary_.steps > 1) {
    draws_.fill_uniform(scratch_.row(0).data(), count);
    for (Eigen::Index i = 0; i < count; ++i)
      if (scratch_(0, i) < switch_probability_)
        draw_maneuver(i);
  }
  // eq. (4) as printed over the cloud, as step_smooth_turn moves one UAV.
  uq::batch_sincos(particles_.row(kHeading).data(), scratch_.row(1).data(), scratch_.row(0).data(), count);
  const detail::CloudRows cloud{
      particles_.row(kX).data(),     particles_.row(kY).data(),         particles_.row(kHeading).data(),
      particles_.row(kSpeed).data(), particles_.row(kCurvature).data(), scratch_.row(0).data(),
      scratch_.row(1).data()};
  if (detail::euler_motion(cloud, options_.step_s, count) > 0)
    model::wrap_angles(cloud.heading, count);
  // The roughening, component by component in blocks of draws.
  const double roughening[5] = {options_.position_std_m, options_.position_std_m, options_.heading_std_rad,
                                options_.speed_std_mps, options_.curvature_std_per_m};
  for (int row = 0; row < 5; ++row) {
    if (!(roughening[row] > 0.0))
      continue;
    draws_.fill_standard_normal(scratch_.row(0).data(), count);
    particles_.row(row) += roughening[row] * scratch_.row(0);
  }
  if (options_.heading_std_rad > 0.0)
    model::wrap_angles(particles_.row(kHeading).data(), count);
}

void NeighbourParticleFilter::update_gps(const Eigen::Vector3d& fix_m) {
  if (!fix_m.allFinite()) {
    ++summary_.rejected_measurements;
    return;
  }
  ++summary_.gps_updates;
  climb_.update(fix_m[2]);
  const double inverse_variance =
      1.0 / (options_.gps.horizontal.noise_std_m * options_.gps.horizontal.noise_std_m);
  log_likelihood_ = (-0.5 * inverse_variance) * ((fix_m[0] - particles_.row(kX).array()).square() +
                                                 (fix_m[1] - particles_.row(kY).array()).square())
                                                    .matrix()
                                                    .transpose();
  const double reach_m = options_.regeneration_distance_sigmas * options_.gps.horizontal.noise_std_m;
  const bool weighted = reweight();
  if (!(reach_m > 0.0) || (weighted && (position().head<2>() - fix_m.head<2>()).norm() <= reach_m))
    return;
  // The cloud cannot reach the fix (it strayed during a long gap): drawn again around it, the heading
  // unknown, the maneuvers from the pdfs.
  boost::random::normal_distribution<double> normal;
  boost::random::uniform_real_distribution<double> heading(-model::kPi, model::kPi);
  for (Eigen::Index i = 0; i < particles_.cols(); ++i) {
    particles_(kX, i) = fix_m[0] + options_.gps.horizontal.noise_std_m * normal(rng_);
    particles_(kY, i) = fix_m[1] + options_.gps.horizontal.noise_std_m * normal(rng_);
    particles_(kHeading, i) = model::wrap_angle(heading(rng_));
    draw_maneuver(i);
  }
  set_equal_weights();
  ++summary_.regenerations;
}

void NeighbourParticleFilter::update_rssi(double rssi_dbm, const RssiGeometry3d& geometry) {
  require_complete(geometry, "neighbour_filter.update_rssi");
  if (!std::isfinite(rssi_dbm) || !geometry.own_position_m.allFinite()) {
    ++summary_.rejected_measurements;
    return;
  }
  ++summary_.rssi_updates;
  predict_rssi_dbm(geometry, log_likelihood_);
  const double inverse_std = 1.0 / std::hypot(options_.rssi_noise_std_db, options_.rssi_model_std_db);
  const double bound = options_.outlier_sigmas * options_.outlier_sigmas;
  const Eigen::ArrayXd squares = ((rssi_dbm - log_likelihood_.array()) * inverse_std).square();
  log_likelihood_ = -0.5 * squares.isNaN().select(squares, squares.min(bound));  // a NaN stays NaN
  reweight();  // bounded: every particle explains a reading to some degree
}

void NeighbourParticleFilter::predict_rssi_dbm(const RssiGeometry3d& geometry, Eigen::VectorXd& out) const {
  require_complete(geometry, "neighbour_filter.predict_rssi_dbm");
  out.resize(particles_.cols());
  model::batch_rssi_dbm_3d(*geometry.link, {geometry.own_position_m, geometry.own_axis, geometry.own_antenna},
                           *geometry.neighbour_pattern, geometry.neighbour_aim, particles_.row(kX).data(),
                           particles_.row(kY).data(), held(climb_.mean()[0]), out.data(), out.size());
}

bool NeighbourParticleFilter::reweight() {
  log_likelihood_ = log_likelihood_.array().isNaN().select(-std::numeric_limits<double>::infinity(),
                                                           log_likelihood_.array() + log_weights_.array());
  const double top = log_likelihood_.maxCoeff();
  if (!std::isfinite(top))
    return false;
  // In logs: the weights are normalised after the largest is taken out, so nothing underflows first.
  weights_ = (log_likelihood_.array() - top).exp().matrix();
  const double total = weights_.sum();
  weights_ /= total;
  log_weights_ = log_likelihood_.array() - top - std::log(total);
  resample_if_needed();
  return true;
}

void NeighbourParticleFilter::set_equal_weights() {
  const auto count = static_cast<double>(particles_.cols());
  weights_.setConstant(1.0 / count);
  log_weights_.setConstant(-std::log(count));
}

void NeighbourParticleFilter::resample_if_needed() {
  const Eigen::Index count = particles_.cols();
  const double effective_sample_size = 1.0 / weights_.squaredNorm();
  if (!(effective_sample_size < options_.resample_threshold * static_cast<double>(count)))
    return;
  detail::systematic_resample(particles_, resampled_, weights_, rng_);
  set_equal_weights();
  ++summary_.resamples;
}

Eigen::Vector3d NeighbourParticleFilter::position() const {
  return {particles_.row(kX).dot(weights_), particles_.row(kY).dot(weights_), held(climb_.mean()[0])};
}

double NeighbourParticleFilter::bearing_std_rad(const Eigen::Vector3d& from_m) const {
  double sum_cos = 0.0, sum_sin = 0.0;
  for (Eigen::Index i = 0; i < particles_.cols(); ++i) {
    const double dx = particles_(kX, i) - from_m.x(), dy = particles_(kY, i) - from_m.y();
    const double norm = std::hypot(dx, dy);
    if (norm > 0.0) {
      sum_cos += weights_[i] * dx / norm;
      sum_sin += weights_[i] * dy / norm;
    }
  }
  const double resultant = std::min(std::hypot(sum_cos, sum_sin), 1.0);
  return resultant > 0.0 ? std::sqrt(-2.0 * std::log(resultant)) : model::kPi;
}

Eigen::Vector3d NeighbourParticleFilter::predicted_position() const {
  // The deterministic half of predict(): each particle along its heading.
  const Eigen::Index count = particles_.cols();
  uq::batch_sincos(particles_.row(kHeading).data(), scratch_.row(1).data(), scratch_.row(0).data(), count);
  const auto distance = (options_.step_s * particles_.row(kSpeed)).array();
  return {(particles_.row(kX).array() + distance * scratch_.row(0).array()).matrix().dot(weights_),
          (particles_.row(kY).array() + distance * scratch_.row(1).array()).matrix().dot(weights_),
          held(climb_.predicted_altitude_m())};
}

}  // namespace acda::estimation
