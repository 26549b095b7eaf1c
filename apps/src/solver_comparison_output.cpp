#include "solver_comparison_output.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "acda/control/optimizer_registry.hpp"
#include "acda/learning/fitter_registry.hpp"
#include "output_number.hpp"

namespace acda::app {

std::string fitters_csv(const std::vector<studies::FitterRow>& rows) {
  std::ostringstream csv;
  csv << "fitter,data,gain_max_error_dbi,gain_min_error_dbi,environment_shift_error_rad,iterations_per_"
         "update,"
         "time_per_update_us,updates,failures,ill_conditioned_steps,estimator_gain_max_error_dbi,"
         "estimator_gain_min_error_dbi,estimator_shift_error_rad,solver_gain_max_error_dbi,"
         "solver_gain_min_error_dbi,solver_shift_error_rad,runs,solved,ambiguous,median_reciprocal_"
         "condition\n";
  for (const studies::FitterRow& r : rows)
    csv << r.fitter << ',' << r.data << ',' << number_text(r.gain_max_error_dbi) << ','
        << number_text(r.gain_min_error_dbi) << ',' << number_text(r.shift_error_rad) << ','
        << number_text(r.iterations_per_update) << ',' << number_text(r.time_per_update_us) << ','
        << r.updates << ',' << r.failures << ',' << r.ill_conditioned_steps << ','
        << number_text(r.estimator_error.gain_max_dbi) << ',' << number_text(r.estimator_error.gain_min_dbi)
        << ',' << number_text(r.estimator_error.shift_rad) << ',' << number_text(r.solver_error.gain_max_dbi)
        << ',' << number_text(r.solver_error.gain_min_dbi) << ',' << number_text(r.solver_error.shift_rad)
        << ',' << r.runs << ',' << r.solved << ',' << r.ambiguous << ','
        << number_text(r.median_reciprocal_condition) << '\n';
  return csv.str();
}

std::string optimizers_csv(const std::vector<studies::OptimizerRow>& rows, bool by_set) {
  std::ostringstream csv;
  csv << (by_set ? "problems," : "")
      << "optimizer,calls,mean_rate_error_radps,max_rate_error_radps,mean_value_shortfall,"
         "evaluations_per_call,time_per_call_us,failures,wrong_answers\n";
  for (const studies::OptimizerRow& r : rows)
    csv << (by_set ? r.problems + "," : "") << r.optimizer << ',' << r.calls << ','
        << number_text(r.mean_rate_error_radps) << ',' << number_text(r.max_rate_error_radps) << ','
        << number_text(r.mean_value_shortfall) << ',' << number_text(r.evaluations_per_call) << ','
        << number_text(r.time_per_call_us) << ',' << r.failures << ',' << r.wrong_answers << '\n';
  return csv.str();
}

std::string references_csv(const studies::SolverComparisonRuns& runs) {
  std::ostringstream csv;
  csv << "problem_set,problem,rate_radps,value,grid_rate_radps,grid_value,check_rate_radps,check_value,"
         "local_maxima,verified\n";
  for (std::size_t s = 0; s < runs.references.size(); ++s)
    for (std::size_t r = 0; r < runs.references[s].size(); ++r) {
      const studies::PolicyReference& ref = runs.references[s][r];
      csv << runs.problem_sets[s] << ',' << r << ',' << number_text(ref.rate_radps) << ','
          << number_text(ref.value) << ',' << number_text(ref.grid_rate_radps) << ','
          << number_text(ref.grid_value) << ',' << number_text(ref.check_rate_radps) << ','
          << number_text(ref.check_value) << ',' << ref.local_maxima << ',' << (ref.verified ? 1 : 0) << '\n';
    }
  return csv.str();
}

namespace {

void write_profile(std::ostringstream& csv, const char* solvers, const char* kind,
                   const std::vector<std::string>& names, const std::vector<double>& x,
                   const std::vector<std::vector<double>>& fraction) {
  for (std::size_t s = 0; s < fraction.size(); ++s)
    for (std::size_t i = 0; i < x.size(); ++i)
      csv << solvers << ',' << kind << ',' << names[s] << ',' << number_text(x[i]) << ','
          << number_text(fraction[s][i]) << '\n';
}

}  // namespace

std::string profiles_csv(const studies::SolverComparisonRuns& runs) {
  std::ostringstream csv;
  csv << "solvers,profile,solver,x,fraction\n";
  const std::vector<std::string> optimizers = control::optimizer_registry().names();
  const std::vector<std::string> fitters = learning::fitter_registry().names();
  const studies::PerformanceProfile op = studies::optimizer_profile(runs);
  write_profile(csv, "optimizers", "performance", optimizers, op.tau, op.fraction);
  const studies::DataProfile od = studies::optimizer_data_profile(runs);
  write_profile(csv, "optimizers", "data", optimizers, od.budget, od.fraction);
  const studies::PerformanceProfile fp = studies::fitter_profile(runs);
  write_profile(csv, "fitters", "performance", fitters, fp.tau, fp.fraction);
  const studies::DataProfile fd = studies::fitter_data_profile(runs);
  write_profile(csv, "fitters", "data", fitters, fd.budget, fd.fraction);
  return csv.str();
}

namespace {

void fitters_section(std::ostringstream& md, const std::vector<studies::FitterRow>& rows,
                     const studies::SolverComparisonSettings& settings) {
  md << "## Environment fitters\n\n"
     << settings.repetitions << " seeds x " << settings.samples
     << " samples per setting (UAV 1's antenna as the truth). Errors are means of |a - b| over the runs: "
        "*final* is the estimate against the truth; *estimator* the global least-squares minimum of the "
        "fitter's last window against the truth (what the data allow); *solver* the estimate against that "
        "minimum (what the solver left). A run *solved* its window when its RMS residual is within "
     << format_text("%g", settings.fit_tolerance_db)
     << " dB of the minimum's (`--fit-tolerance-db`); *ambiguous* runs have a second basin that fits as "
        "well; 1/cond is the median reciprocal condition of the window's Fisher information at the truth "
        "(0: not identified). Robust fitters minimise another cost than least squares: their solver error "
        "includes that difference.\n\n"
        "| fitter | data | final G_max / G_min / theta_env | estimator | solver | solved | ambiguous | "
        "1/cond | "
        "iterations / update | us / update | failures |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const studies::FitterRow& r : rows)
    md << format_text(
        "| %s | %s | %.3g / %.3g / %.3g | %.3g / %.3g / %.3g | %.3g / %.3g / %.3g | %d / %d | %d "
        "| %.2g | %.2f | %.1f | %ld |\n",
        r.fitter.c_str(), r.data.c_str(), r.gain_max_error_dbi, r.gain_min_error_dbi, r.shift_error_rad,
        r.estimator_error.gain_max_dbi, r.estimator_error.gain_min_dbi, r.estimator_error.shift_rad,
        r.solver_error.gain_max_dbi, r.solver_error.gain_min_dbi, r.solver_error.shift_rad, r.solved, r.runs,
        r.ambiguous, r.median_reciprocal_condition, r.iterations_per_update, r.time_per_update_us,
        r.failures);
}

void references_section(std::ostringstream& md, const studies::SolverComparisonRuns& runs,
                        const studies::SolverComparisonSettings& settings) {
  int problems = 0, verified = 0, multimodal = 0, check_better = 0;
  double largest_gap = 0.0;
  for (const auto& set : runs.references)
    for (const studies::PolicyReference& r : set) {
      ++problems;
      verified += r.verified ? 1 : 0;
      multimodal += r.local_maxima > 1 ? 1 : 0;
      check_better +=
          r.check_value - r.grid_value > settings.value_tolerance * std::max(std::abs(r.grid_value), 1.0) ? 1
                                                                                                          : 0;
      if (std::isfinite(r.check_value))
        largest_gap = std::max(
            largest_gap, std::abs(r.check_value - r.grid_value) / std::max(std::abs(r.grid_value), 1.0));
    }
  md << "\n## Policy optimisers\n\n"
     << problems << " value functions of eq. (25) (" << runs.problem_sets.size()
     << " problem sets: random geometries and steps of the scenario's flights, at look-ahead lengths and "
        "backends; `problem_set` in the CSVs), each optimiser from "
     << runs.starts
     << " starts (fractions of the motor limit: `--start-fractions`). Each reference maximum is a "
     << studies::ReferenceOptions{}.grid_points
     << "-point grid with every local maximum refined by golden section, checked by "
     << (settings.reference_check.empty() ? std::string("no global method")
                                          : "`" + settings.reference_check + "`")
     << ": " << verified << " of " << problems << " references verified (grid and check within "
     << format_text("%g", settings.value_tolerance) << " x |maximum|; largest relative difference "
     << format_text("%.2g", largest_gap) << "; the check better than the grid by more than that on "
     << check_better << "); " << multimodal << " of " << problems
     << " value functions have more than one local maximum on the grid (`references.csv`).\n\n"
        "Failures are the optimiser's own error codes; wrong answers are calls that returned a value more "
        "than "
     << format_text("%g", settings.value_tolerance)
     << " x |maximum| below the reference's (`--value-tolerance`). Per problem set: "
        "`optimizers_by_set.csv`.\n\n"
        "| optimiser | mean rate error (rad/s) | max rate error (rad/s) | mean value shortfall | "
        "evaluations / call | us / call | failures | wrong answers | calls |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
}

}  // namespace

std::string solver_comparison_markdown(const studies::SolverComparisonRuns& runs,
                                       const studies::SolverComparisonSettings& settings,
                                       const std::vector<std::string>& figures) {
  std::ostringstream md;
  md << "# Solver comparison\n\n";
  fitters_section(md, studies::fitter_rows(runs, settings.samples), settings);
  references_section(md, runs, settings);
  for (const studies::OptimizerRow& r : studies::optimizer_rows(runs))
    md << format_text("| %s | %.2e | %.2e | %.2e | %.1f | %.1f | %d | %d | %d |\n", r.optimizer.c_str(),
                      r.mean_rate_error_radps, r.max_rate_error_radps, r.mean_value_shortfall,
                      r.evaluations_per_call, r.time_per_call_us, r.failures, r.wrong_answers, r.calls);
  md << "\n## Profiles\n\n"
        "`profiles.csv`: performance profiles (Dolan and More: the fraction of problems each solver solves "
        "within tau times the cheapest solver's cost) and data profiles (More and Wild: the fraction solved "
        "within a budget of simplex gradients, n + 1 evaluations) of the optimisers (cost: evaluations) and "
        "the fitters (cost: back-end iterations over the run). A call that failed, gave a wrong answer or "
        "did "
        "not solve its window does not solve its problem.\n";
  if (figures.empty())
    md << "\nNo figures were drawn (`--no-plots`, or no Python with matplotlib: see the terminal).\n";
  for (const std::string& figure : figures)
    md << "\n![" << figure << "](figures/" << figure << ")\n";
  return md.str();
}

}  // namespace acda::app
