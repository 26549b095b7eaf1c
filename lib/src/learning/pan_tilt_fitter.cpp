#include "acda/learning/pan_tilt_fitter.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "acda/learning/pan_tilt_least_squares_minimum.hpp"
#include "acda/require.hpp"

namespace acda::learning {

void PanTiltFitSetup::validate(const std::string& prefix) const {
  model.validate(prefix + "model.");
  bounds.validate(prefix + "bounds.");
  require_positive(prefix + "rssi_noise_sigma_db", rssi_noise_sigma_db);
  require_non_negative(prefix + "gain_min_prior_sd_db", gain_min_prior_sd_db);
  require_finite(prefix + "prior_gain_min_dbi", prior_gain_min_dbi);
  require_non_negative(prefix + "azimuth_shift_prior_sd_rad", azimuth_shift_prior_sd_rad);
  require_non_negative(prefix + "elevation_shift_prior_sd_rad", elevation_shift_prior_sd_rad);
}

bool PanTiltFit::updated() const {
  return termination == FitTermination::converged || termination == FitTermination::max_iterations;
}

PanTiltFitter::PanTiltFitter(PanTiltFitSetup setup) : setup_(std::move(setup)) {
  setup_.validate("");
}

namespace {

/// The RMS residual (dB), and the information J^T J / sigma^2 (+ the priors') over the samples at `estimate`.
double assess(const PanTiltFitSetup& setup, const Eigen::Vector4d& estimate,
              std::span<const PreparedPanTiltSample> samples, Eigen::Matrix4d& information) {
  const PanTiltEnvironment parameters = PanTiltEnvironment::from_vector(estimate);
  information.setZero();
  double sum = 0.0;
  Eigen::RowVector4d row;
  for (const PreparedPanTiltSample& sample : samples) {
    const double residual = sample.rssi_dbm - setup.model.predict_rssi_dbm(parameters, sample, &row);
    sum += residual * residual;
    information.noalias() += row.transpose() * row;
  }
  const double variance = setup.rssi_noise_sigma_db * setup.rssi_noise_sigma_db;
  information /= variance;
  const Eigen::Vector3d prior_sd(setup.gain_min_prior_sd_db, setup.azimuth_shift_prior_sd_rad,
                                 setup.elevation_shift_prior_sd_rad);
  for (int i = 0; i < 3; ++i)  // G_min, d_az, d_el
    if (prior_sd[i] > 0.0)
      information(i + 1, i + 1) += 1.0 / (prior_sd[i] * prior_sd[i]);
  return std::sqrt(sum / static_cast<double>(samples.size()));
}

}  // namespace

PanTiltFit PanTiltFitter::fit(std::span<const PanTiltRssiSample> samples, const PanTiltEnvironment& start) {
  PanTiltFit result;
  const Eigen::Vector4d clamped = setup_.bounds.clamp(start.as_vector());
  result.parameters = PanTiltEnvironment::from_vector(clamped);
  if (!clamped.allFinite()) {
    result.termination = FitTermination::failed;
    result.message = "the start is not finite";
    return result;
  }
  prepared_.clear();
  for (const PanTiltRssiSample& sample : samples) {
    if (sample.is_finite())
      prepared_.push_back(setup_.model.prepare(sample));
    else
      ++result.rejected_samples;
  }
  result.samples_used = static_cast<int>(prepared_.size());
  if (result.samples_used < kMinSamples) {
    result.termination = FitTermination::waiting_for_samples;
    return result;
  }
  Eigen::Vector4d estimate = clamped;
  solve(prepared_, estimate, result);
  if (result.updated() && estimate.allFinite()) {
    result.parameters = PanTiltEnvironment::from_vector(setup_.bounds.clamp(estimate));
  } else if (result.updated()) {
    result.termination = FitTermination::failed;
    result.message = "the back-end returned a non-finite estimate";
  }
  Eigen::Matrix4d information;
  result.final_rms_residual_db = assess(setup_, result.parameters.as_vector(), prepared_, information);
  result.at_bound = setup_.bounds.on_bound(result.parameters.as_vector());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(information);
  const Eigen::Vector4d eigenvalues = eigen.eigenvalues().cwiseMax(0.0);
  if (eigenvalues[3] > 0.0)
    result.reciprocal_condition = eigenvalues[0] / eigenvalues[3];
  if (result.reciprocal_condition > 1e-12)
    result.covariance =
        eigen.eigenvectors() * eigenvalues.cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  return result;
}

PanTiltFitterRegistry& pan_tilt_fitter_registry() {
  static PanTiltFitterRegistry registry("3-D environment fitter", [](PanTiltFitterRegistry& r) {
    r.add(kProfileFitterName,
          "the global least-squares minimum: the gains exact, the shifts on a 31 x 31 grid refined by nested "
          "Brent searches (no derivatives; slow)",
          [](const PanTiltFitSetup& setup) { return make_profile_fitter(setup); });
  });
  return registry;
}

std::unique_ptr<PanTiltFitter> make_pan_tilt_fitter(const std::string& name, const PanTiltFitSetup& setup,
                                                    const std::string& field) {
  std::unique_ptr<PanTiltFitter> fitter = pan_tilt_fitter_registry().factory(field, name)(setup);
  if (!fitter)
    throw InvalidArgument(field, name, "the factory made no fitter");
  return fitter;
}

}  // namespace acda::learning
