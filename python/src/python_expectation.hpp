#pragma once
// The expectation of a vectorised Python callable over a weighted point set.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "acda/uq/point_set.hpp"

namespace acda::python {

/// The set's points as a C-order (n, d) float64 array, a point per row.
pybind11::array_t<double> points_array(const uq::WeightedPoints& set);

/// sum_j w_j f(x_j), f called once with the (n, d) array of every point and returning (n,) or (n, m) finite
/// values: a float, or an (m,) array. Throws acda::InvalidArgument for a result of another shape or a
/// non-finite value (naming the point).
pybind11::object python_expectation(const uq::WeightedPoints& set, const pybind11::function& f);

}  // namespace acda::python
