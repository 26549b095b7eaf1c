#include "acda/estimation/ukf_options.hpp"

#include <sstream>

#include "acda/require.hpp"

namespace acda::estimation {

void UkfOptions::validate(int state_size, const std::string& prefix) const {
  sigma_points.validate(state_size);
  if (!(repair_jitter > 0.0 && repair_jitter < 1.0))
    throw InvalidArgument(prefix + "repair_jitter", to_text(repair_jitter), "must be in (0, 1)");
  if (repair_attempts < 0 || repair_attempts > 20)
    throw InvalidArgument(prefix + "repair_attempts", std::to_string(repair_attempts), "must be in [0, 20]");
  require_positive(prefix + "covariance_floor", covariance_floor);
  gate.validate(prefix + "gate.");
}

UkfSummary& UkfSummary::operator+=(const UkfSummary& other) {
  predictions += other.predictions;
  updates += other.updates;
  rejected_measurements += other.rejected_measurements;
  rejected_updates += other.rejected_updates;
  nonfinite_predictions += other.nonfinite_predictions;
  covariance_repairs += other.covariance_repairs;
  covariance_resets += other.covariance_resets;
  gated_measurements += other.gated_measurements;
  gate_recoveries += other.gate_recoveries;
  return *this;
}

std::string UkfSummary::report() const {
  std::ostringstream out;
  out << "predictions: " << predictions << "\nupdates: " << updates
      << "\nrejected measurements (NaN/Inf): " << rejected_measurements
      << "\nrejected updates: " << rejected_updates << "\nnon-finite predictions: " << nonfinite_predictions
      << "\ncovariance repairs (jitter): " << covariance_repairs
      << "\ncovariance resets (eigenvalue floor): " << covariance_resets
      << "\ngated measurements (innovation gate): " << gated_measurements
      << "\ngate recoveries: " << gate_recoveries << "\n";
  return out.str();
}

}  // namespace acda::estimation
