#pragma once
// The studies' results as Python dicts of numpy columns (one entry per row, or per realisation), the
// columns of the CSV files the commands write.
#include <cstddef>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/intention_study.hpp"
#include "acda/studies/backend_comparison.hpp"
#include "acda/studies/reproduce.hpp"
#include "acda/studies/solver_comparison.hpp"

namespace acda::python {

/// A numpy column of f(row) over `rows` (a float64 array; a list of str when f gives strings).
template <class Row, class Field>
pybind11::object column(const std::vector<Row>& rows, const Field& f) {
  using Value = std::decay_t<decltype(f(rows.front()))>;
  if constexpr (std::is_same_v<Value, std::string>) {
    pybind11::list out;
    for (const Row& row : rows)
      out.append(f(row));
    return out;
  } else {
    pybind11::array_t<Value> out(static_cast<pybind11::ssize_t>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      out.mutable_at(static_cast<pybind11::ssize_t>(i)) = f(rows[i]);
    return out;
  }
}

/// (K, 3) rows of states [x, y, heading].
pybind11::array_t<double> state_rows(const std::vector<model::UavState>& states);

/// Table I: {'seeds': (R,), 'rows': [{'estimator', 'mode', 'description', 'mean_error_m',
/// 'standard_error_m', 'worst_error_over_separation', 'diverged_realizations', 'errors_m': (R,),
/// 'traced_estimates': (K, 3)}]}.
pybind11::dict table1_arrays(const sim::EstimationStudyResult& result);
/// Table II: {'seeds': (R,), 'arms': {name: {'rssi_true_mean_dbm': (R,), 'rssi_measured_mean_dbm': (R, 2),
/// 'angle_error_rad': (R, 2)}}}.
pybind11::dict table2_arrays(const sim::ExperimentResult& result);
/// Table III: {'seeds': (R,), 'quantity', 'symbol', 'unit', 'true_value', 'estimated_value',
/// 'standard_error' (a column each, table3.csv's rows), 'per_realization': {estimate field: (R,)}}.
pybind11::dict table3_arrays(const sim::IntentionStudyResult& result);
/// The backend comparison: {mapping: {'backend', 'size', 'evaluations', 'absolute_error', 'seconds',
/// 'replicates', 'absolute_error_std'}} (compare.csv's rows of that mapping).
pybind11::dict backend_comparison_arrays(const std::vector<studies::MappingResult>& results,
                                         const std::vector<studies::BackendChoice>& backends);
/// One mapping's rows as above.
pybind11::dict comparison_rows_arrays(const std::vector<uq::ComparisonRow>& rows,
                                      const std::vector<studies::BackendChoice>& backends);
/// The solver comparison: {'fitters': fitters.csv's columns, 'optimizers': optimizers.csv's,
/// 'optimizers_by_set': optimizers_by_set.csv's}.
pybind11::dict solver_comparison_arrays(const std::vector<studies::FitterRow>& fitters,
                                        const std::vector<studies::OptimizerRow>& optimizers,
                                        const std::vector<studies::OptimizerRow>& optimizers_by_set);
/// Every part of `acda reproduce`: {'table1', 'table2', 'table3', 'threshold_sweep', 'backends',
/// 'estimated_mobility', 'table1_estimated_pdfs', 'table2_estimated_pdfs', 'table2_backends',
/// 'table2_long_link'}, each as the functions above give it.
pybind11::dict reproduce_arrays(const studies::ReproduceResult& result, const studies::ReproduceSpec& spec);

}  // namespace acda::python
