// An environment fitter of your own: Levenberg-Marquardt on a sliding window of RSSI samples, with the
// RSSI model's analytic Jacobian and the parameters clamped into their bounds. Registered by name, it
// runs in the library's solver comparison beside Newton and Ceres, and learns for Table II's learned
// controller (control.fitter).
#include <cmath>
#include <cstdio>
#include <memory>
#include <span>
#include <string>

#include <Eigen/Cholesky>

#include "acda/learning/fitter_registry.hpp"
#include "acda/solvers/register.hpp"
#include "acda/studies/solver_comparison.hpp"
#include "acda/studies/table2.hpp"

namespace {

class LevenbergMarquardtFitter final : public acda::learning::EnvironmentFitter {
 public:
  LevenbergMarquardtFitter(acda::learning::FitSetup setup, std::size_t window_length)
      : EnvironmentFitter(std::move(setup), window_length, 3) {}
  std::string name() const override { return "levenberg-marquardt"; }

 protected:
  void fit(std::span<const acda::learning::PreparedSample> window, Eigen::Vector3d& estimate,
           acda::learning::FitSummary& summary) override {
    using acda::learning::EnvironmentParameters;
    summary.termination = acda::learning::FitTermination::max_iterations;
    double damping = 1e-3, cost = sum_of_squares(window, estimate);
    for (int iteration = 1; iteration <= 50; ++iteration) {
      summary.iterations = iteration;
      Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();    // J^T J
      Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  // J^T r
      Eigen::RowVector3d row;
      for (const acda::learning::PreparedSample& sample : window) {
        const double residual =
            setup().model.predict_rssi_dbm(EnvironmentParameters::from_vector(estimate), sample, &row) -
            sample.rssi_dbm;
        normal += row.transpose() * row;
        gradient += row.transpose() * residual;
      }
      Eigen::Matrix3d damped = normal;
      damped.diagonal() *= 1.0 + damping;  // Marquardt's scaling: each parameter damped by its own curvature
      const Eigen::LDLT<Eigen::Matrix3d> solver(damped);
      if (solver.info() != Eigen::Success || !(solver.rcond() > 1e-14)) {  // singular: keep the estimate
        ++summary.ill_conditioned_steps;
        summary.termination = acda::learning::FitTermination::ill_conditioned;
        return;
      }
      const Eigen::Vector3d trial = setup().bounds.clamp(estimate - solver.solve(gradient));
      const double trial_cost = sum_of_squares(window, trial);
      if (trial_cost < cost) {
        const bool small_step = (trial - estimate).norm() < 1e-9;
        estimate = trial;
        cost = trial_cost;
        damping = std::max(damping / 10.0, 1e-12);
        if (small_step) {
          summary.termination = acda::learning::FitTermination::converged;
          return;
        }
      } else if ((damping *= 10.0) > 1e8) {  // no descent left at any damping: a (bounded) minimum
        summary.termination = acda::learning::FitTermination::converged;
        return;
      }
    }
  }

 private:
  double sum_of_squares(std::span<const acda::learning::PreparedSample> window,
                        const Eigen::Vector3d& estimate) const {
    double sum = 0.0;
    for (const acda::learning::PreparedSample& sample : window) {
      const double residual = setup().model.predict_rssi_dbm(
                                  acda::learning::EnvironmentParameters::from_vector(estimate), sample) -
                              sample.rssi_dbm;
      sum += residual * residual;
    }
    return sum;
  }
};

}  // namespace

int main() {
  using namespace acda;
  solvers::register_solvers();  // Newton and Ceres, to compare with; NLopt for Table II's optimiser
  learning::fitter_registry().add("levenberg-marquardt", "Levenberg-Marquardt on the sliding window",
                                  [](const learning::FitterRequest& request) {
                                    return std::make_unique<LevenbergMarquardtFitter>(request.setup,
                                                                                      request.window_length);
                                  });

  // The solver comparison (acda compare-solvers): every registered fitter on the same synthetic samples.
  studies::SolverComparisonSettings settings;
  settings.samples = 40;
  settings.repetitions = 3;
  const sim::Scenario scenario;
  const studies::SolverComparisonRuns runs =
      studies::run_solver_comparison(scenario, settings, 0, settings.repetitions);
  for (const studies::FitterRow& row : studies::fitter_rows(runs, settings.samples))
    if (row.fitter == "levenberg-marquardt" || row.fitter == "newton" || row.fitter == "ceres")
      std::printf("fitter %s, %s: G_max error %.2f dB, theta_env error %.3f rad, %ld failures\n",
                  row.fitter.c_str(), row.data.c_str(), row.gain_max_error_dbi, row.shift_error_rad,
                  row.failures);

  // Table II's learned controller learning with it.
  studies::Table2Spec table;
  table.control.fitter = "levenberg-marquardt";
  table.controllers = {"oracle", "learned-fused"};
  table.realizations = 2;
  for (const sim::ArmSummary& arm : studies::run_table2(scenario, table).summaries)
    std::printf("controller %s with levenberg-marquardt: mean RSSI %.2f dBm\n", arm.name.c_str(),
                arm.rssi_true_dbm.mean);
  return 0;
}
