#include "python_expectation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <Eigen/Core>

#include "acda/error.hpp"

namespace py = pybind11;

namespace acda::python {

py::array_t<double> points_array(const uq::WeightedPoints& set) {
  // The d x n column-major matrix holds the points one after the other: the memory of a C-order (n, d).
  py::array_t<double> points(
      {static_cast<py::ssize_t>(set.size()), static_cast<py::ssize_t>(set.dimension())});
  std::copy_n(set.points.data(), set.points.size(), points.mutable_data());
  return points;
}

py::object python_expectation(const uq::WeightedPoints& set, const py::function& f) {
  const Eigen::Index n = set.size();
  const auto values =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(f(points_array(set)));
  if (!values || values.ndim() < 1 || values.ndim() > 2 || values.shape(0) != n)
    throw InvalidArgument("expectation", "the callable's result",
                          "must be an array of shape (n,) or (n, m) for the n = " + std::to_string(n) +
                              " rows of points it was given");
  const Eigen::Index m = values.ndim() == 2 ? values.shape(1) : 1;
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> v(
      values.data(), n, m);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < m; ++i)
      if (!std::isfinite(v(j, i)))
        throw InvalidArgument("expectation", std::to_string(v(j, i)),
                              "the callable's value at point " + std::to_string(j) + " must be finite");
  if (values.ndim() == 1)
    return py::float_(v.col(0).dot(set.weights));
  py::array_t<double> mean(m);
  Eigen::Map<Eigen::VectorXd>(mean.mutable_data(), m) = v.transpose() * set.weights;
  return mean;
}

}  // namespace acda::python
