#include "acda/learning/fit_summary.hpp"

#include <sstream>

namespace acda::learning {

const char* to_string(FitTermination termination) {
  switch (termination) {
    case FitTermination::converged:
      return "converged";
    case FitTermination::max_iterations:
      return "max_iterations";
    case FitTermination::ill_conditioned:
      return "ill_conditioned";
    case FitTermination::waiting_for_samples:
      return "waiting_for_samples";
    case FitTermination::rejected_sample:
      return "rejected_sample";
    case FitTermination::failed:
      return "failed";
  }
  return "unknown";
}

bool FitSummary::updated() const {
  return termination == FitTermination::converged || termination == FitTermination::max_iterations;
}

std::string FitSummary::brief_report() const {
  std::ostringstream out;
  out << to_string(termination) << ": G_max " << parameters.gain_max_dbi << " dBi, G_min "
      << parameters.gain_min_dbi << " dBi, theta_env " << parameters.environment_shift_rad << " rad; "
      << iterations << " iterations, rms " << initial_rms_residual_db << " -> " << final_rms_residual_db
      << " dB, " << time_s * 1e6 << " us";
  return out.str();
}

std::string FitSummary::full_report() const {
  std::ostringstream out;
  out << "Environment fit\n"
      << "  termination             " << to_string(termination)
      << (message.empty() ? "" : " (" + message + ")") << "\n  gain_max_dbi            "
      << parameters.gain_max_dbi << "\n  gain_min_dbi            " << parameters.gain_min_dbi
      << "\n  environment_shift_rad   " << parameters.environment_shift_rad << "\n  at_bound                "
      << (at_bound ? "yes" : "no") << "\n  samples_used            " << samples_used
      << "\n  iterations              " << iterations << "\n  ill_conditioned_steps   "
      << ill_conditioned_steps << "\n  rms residual (dB)       " << initial_rms_residual_db << " -> "
      << final_rms_residual_db << "\n  reciprocal_condition    " << reciprocal_condition
      << "\n  time (us)               " << time_s * 1e6;
  if (covariance)
    out << "\n  standard deviations     " << covariance->diagonal().cwiseSqrt().transpose();
  else
    out << "\n  covariance              (singular)";
  out << '\n';
  return out.str();
}

std::ostream& operator<<(std::ostream& out, const FitSummary& summary) {
  return out << summary.full_report();
}

}  // namespace acda::learning
