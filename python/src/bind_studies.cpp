// The paper's studies from Python, with the options of their commands, returning their tables as dicts of
// numpy columns (study_tables.hpp): Tables I, II and III, the solver comparison, the backend comparison and
// the whole reproduction protocol. Every study runs without the interpreter's lock; components written in
// Python take it when called.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "acda/studies/reproduce.hpp"
#include "acda/studies/study_runner.hpp"
#include "acda/studies/table2.hpp"
#include "bindings.hpp"
#include "config_keys.hpp"
#include "python_component.hpp"
#include "study_tables.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

/// Calls progress(title, seconds) as each part of the protocol ends (under the interpreter's lock).
class ProgressObserver final : public studies::ReproduceObserver {
 public:
  explicit ProgressObserver(std::optional<py::function> progress) : progress_(std::move(progress)) {}
  void part_finished(studies::ReproducePart, const std::string& title, double seconds,
                     const studies::ReproduceResult&) override {
    if (!progress_)
      return;
    py::gil_scoped_acquire gil;
    (*progress_)(title, seconds);
  }

 private:
  std::optional<py::function> progress_;
};

py::dict table3(const app::Config& config, int realizations, std::uint64_t seed, int jobs) {
  sim::IntentionStudyOptions study;
  study.first_seed = seed;
  study.realizations = realizations;
  study.jobs = jobs;
  return table3_arrays(unlocked([&] { return sim::run_intention_study(config.scenario, study); }));
}

py::dict compare_solvers(const app::Config& config, int samples, int repetitions, int ceres_window, int jobs,
                         double value_tolerance, double fit_tolerance_db,
                         const std::vector<int>& look_ahead_steps, const std::vector<std::string>& backends,
                         const std::vector<double>& start_fractions, const std::string& reference_check) {
  const studies::SolverComparisonSettings settings{.samples = samples,
                                                   .repetitions = repetitions,
                                                   .ceres_window = ceres_window,
                                                   .value_tolerance = value_tolerance,
                                                   .fit_tolerance_db = fit_tolerance_db,
                                                   .look_ahead_steps = look_ahead_steps,
                                                   .backends = backends,
                                                   .start_fractions = start_fractions,
                                                   .reference_check = reference_check,
                                                   .jobs = jobs};
  settings.validate("");
  const studies::SolverComparisonRuns runs =
      unlocked([&] { return studies::run_solver_comparison(config.scenario, settings, 0, repetitions); });
  return solver_comparison_arrays(studies::fitter_rows(runs, samples), studies::optimizer_rows(runs),
                                  studies::optimizer_rows_by_set(runs));
}

studies::BackendComparisonSpec comparison_spec(const std::string& speed, const std::string& curvature,
                                               int steps, int mpcm_max_points, int monte_carlo_max_exponent,
                                               int sobol_max_exponent, int smolyak_max_level,
                                               std::uint64_t seed, int replicates,
                                               const std::vector<std::pair<std::string, Eigen::Index>>& extra,
                                               const std::string& climb_rate) {
  studies::BackendComparisonSpec spec{speed,
                                      curvature,
                                      steps,
                                      mpcm_max_points,
                                      monte_carlo_max_exponent,
                                      sobol_max_exponent,
                                      smolyak_max_level,
                                      seed,
                                      replicates,
                                      {},
                                      climb_rate};
  for (const auto& [name, size] : extra)
    spec.extra_backends.push_back({name, size});
  spec.validate();
  return spec;
}

py::dict reproduce(const app::Config& config, int realizations, std::uint64_t seed, int jobs,
                   std::optional<py::function> progress, int verdict_realizations) {
  studies::ReproduceSpec spec;
  spec.scenario = config.scenario;
  spec.control = config.control;
  spec.estimation = config.estimation;
  spec.first_seed = seed;
  spec.realizations = realizations;
  spec.jobs = jobs;
  spec.verdict_realizations = verdict_realizations;
  studies::InProcessRunner runner;
  ProgressObserver observer(std::move(progress));
  const studies::ReproduceResult result =
      unlocked([&] { return studies::run_reproduce(spec, runner, observer); });
  return reproduce_arrays(result, spec);
}

}  // namespace

void bind_studies(py::module_ studies) {
  studies.def(
      "table1",
      [](const app::Config& config, int realizations, std::uint64_t seed, int jobs,
         const std::optional<std::vector<std::string>>& estimators) {
        sim::EstimationStudyOptions study = config.estimation;
        study.first_seed = seed;
        study.realizations = realizations;
        study.jobs = jobs;
        if (estimators)
          study.remote_estimators = *estimators;
        return table1_arrays(unlocked([&] { return sim::run_estimation_study(config.scenario, study); }));
      },
      py::arg("config"), py::arg("realizations") = 10, py::arg("seed") = 1, py::arg("jobs") = 1,
      py::arg("estimators") = py::none(),
      "Table I (acda estimate): every remote estimator named in `estimators` (None: Table I's; "
      "acda.estimation.remote_estimators() lists them, yours among them) in each of its modes, and the local "
      "filter, on the same seeds. Returns {'seeds': (R,), 'rows': [{'estimator', 'mode', 'description', "
      "'mean_error_m', "
      "'standard_error_m', 'worst_error_over_separation', 'diverged_realizations', 'errors_m': (R,), "
      "'traced_estimates': (K, 3)}]} (table1.csv's columns, the per-realisation errors, the first seed's "
      "estimates step by step).");
  studies.def(
      "table2",
      [](const app::Config& config, int realizations, std::uint64_t seed,
         std::optional<std::vector<std::string>> names, int jobs) {
        studies::Table2Spec spec;
        spec.control = config.control;
        spec.first_seed = seed;
        spec.realizations = realizations;
        spec.jobs = jobs;
        if (names)
          spec.controllers = *names;
        return table2_arrays(unlocked([&] { return studies::run_table2(config.scenario, spec); }));
      },
      py::arg("config"), py::arg("realizations") = 10, py::arg("seed") = 1,
      py::arg("controllers") = py::none(), py::arg("jobs") = 1,
      "Table II (acda control): every controller (Table II's, or the registered names given) on the same "
      "seeds. Returns {'seeds': (R,), 'arms': {name: {'rssi_true_mean_dbm': (R,), 'rssi_measured_mean_dbm': "
      "(R, 2), 'angle_error_rad': (R, 2)}}}, realisation by realisation (realizations.csv).");
  studies.def("table3", &table3, py::arg("config"), py::arg("realizations") = 10, py::arg("seed") = 1,
              py::arg("jobs") = 1,
              "Table III (acda reproduce's intention study): R flights of 10 min, the remote UAV's pdfs "
              "estimated from its smoothed GPS. Returns table3.csv's columns ('quantity', 'symbol', 'unit', "
              "'true_value', 'estimated_value', 'standard_error', 'relative_error', 'paper_estimated', "
              "'paper_real'), 'seeds' and 'per_realization' estimates.");
  const studies::SolverComparisonSettings defaults;
  studies.def(
      "compare_solvers", &compare_solvers, py::arg("config"), py::arg("samples") = 60,
      py::arg("repetitions") = 20, py::arg("ceres_window") = 20, py::arg("jobs") = 1,
      py::arg("value_tolerance") = defaults.value_tolerance,
      py::arg("fit_tolerance_db") = defaults.fit_tolerance_db,
      py::arg("look_ahead_steps") = defaults.look_ahead_steps, py::arg("backends") = defaults.backends,
      py::arg("start_fractions") = defaults.start_fractions,
      py::arg("reference_check") = defaults.reference_check,
      "The solver comparison (acda compare-solvers): every registered environment fitter on the same "
      "synthetic RSSI data, judged against each window's global least-squares minimum (solved within "
      "fit_tolerance_db); every policy optimiser from each of start_fractions x the motor limit on the "
      "value functions of the problem sets (random geometries and the scenario's flights, at "
      "look_ahead_steps and backends), against references checked by reference_check (a call whose "
      "value falls value_tolerance x |maximum| below the reference's is a wrong answer). Returns "
      "{'fitters': fitters.csv's columns, 'optimizers': optimizers.csv's, 'optimizers_by_set': "
      "optimizers_by_set.csv's}.");
  studies.def(
      "compare_backends",
      [](const std::string& speed, const std::string& curvature, int steps, int mpcm_max_points,
         int monte_carlo_max_exponent, int sobol_max_exponent, int smolyak_max_level, std::uint64_t seed,
         int replicates, const std::vector<std::pair<std::string, Eigen::Index>>& extra,
         const std::string& climb_rate) {
        const studies::BackendComparisonSpec spec =
            comparison_spec(speed, curvature, steps, mpcm_max_points, monte_carlo_max_exponent,
                            sobol_max_exponent, smolyak_max_level, seed, replicates, extra, climb_rate);
        return backend_comparison_arrays(unlocked([&] { return studies::compare_backends(spec); }),
                                         studies::compared_backends(spec));
      },
      py::arg("speed") = "uniform:10,15", py::arg("curvature") = "normal:0,0.01", py::arg("steps") = 5,
      py::arg("mpcm_max_points") = 10, py::arg("monte_carlo_max_exponent") = 6,
      py::arg("sobol_max_exponent") = 16, py::arg("smolyak_max_level") = 8, py::arg("seed") = 1,
      py::arg("replicates") = 1,
      py::arg("extra_backends") = std::vector<std::pair<std::string, Eigen::Index>>{},
      py::arg("climb_rate") = studies::BackendComparisonSpec{}.climb_rate,
      "The backend comparison (acda uq compare) on the paper's mappings and, with a climb_rate "
      "distribution (\"\": none), their 3-D twins, with extra_backends [(name, size)] (yours among them) "
      "after the library's sweeps. Returns {mapping: compare.csv's columns of it, with 'largest_std', "
      "'inputs' and 'mpcm_points_for' (n of the smallest tensor rule of n points per input within 1e-3 and "
      "1e-6)}.");
  studies.def("reproduce", &reproduce, py::arg("config"), py::arg("realizations") = 10, py::arg("seed") = 1,
              py::arg("jobs") = 1, py::arg("progress") = py::none(),
              py::arg("verdict_realizations") = studies::ReproduceSpec{}.verdict_realizations,
              "The reproduction protocol (acda reproduce): Tables I-III, the threshold sweep, the backend "
              "comparison, the loop of Fig. 3 closed, Table II with other backends and on a long link, and "
              "the orderings of Tables I and II judged on verdict_realizations paired realisations "
              "(verdicts.csv's columns under 'verdicts'). progress(title, seconds) is called as each part "
              "ends. Returns a dict of the parts' tables.");
}

}  // namespace acda::python
