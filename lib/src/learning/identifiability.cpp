#include "acda/learning/identifiability.hpp"

#include <vector>

#include <Eigen/Eigenvalues>

#include "acda/require.hpp"

namespace acda::learning {

Identifiability assess_identifiability(const RssiModel& model, const EnvironmentParameters& parameters,
                                       std::span<const RssiSample> samples, double rssi_noise_sigma_db,
                                       double rank_tolerance) {
  std::vector<PreparedSample> prepared;
  prepared.reserve(samples.size());
  for (const RssiSample& sample : samples)
    prepared.push_back(model.prepare(sample));
  return assess_identifiability(model, parameters, std::span<const PreparedSample>(prepared),
                                rssi_noise_sigma_db, rank_tolerance);
}

Identifiability assess_identifiability(const RssiModel& model, const EnvironmentParameters& parameters,
                                       std::span<const PreparedSample> samples, double rssi_noise_sigma_db,
                                       double rank_tolerance) {
  require_positive("rssi_noise_sigma_db", rssi_noise_sigma_db);
  Identifiability result;
  Eigen::RowVector3d row;
  for (const PreparedSample& sample : samples) {
    model.predict_rssi_dbm(parameters, sample, &row);
    result.fisher_information.noalias() += row.transpose() * row;
  }
  result.fisher_information /= rssi_noise_sigma_db * rssi_noise_sigma_db;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.compute(result.fisher_information);  // iterative: computeDirect loses small eigenvalues
  result.eigenvalues = eigen.eigenvalues().cwiseMax(0.0);
  const double largest = result.eigenvalues[2];
  if (!(largest > 0.0))
    return result;
  result.reciprocal_condition = result.eigenvalues[0] / largest;
  result.rank = static_cast<int>((result.eigenvalues.array() > rank_tolerance * largest).count());
  if (result.rank == 3) {
    result.covariance_bound = eigen.eigenvectors() * result.eigenvalues.cwiseInverse().asDiagonal() *
                              eigen.eigenvectors().transpose();
    result.standard_deviation_bound = result.covariance_bound.diagonal().cwiseSqrt();
  }
  return result;
}

}  // namespace acda::learning
