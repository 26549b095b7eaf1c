// acda.uq: the uq module's distributions, Gauss rules, registered backends and expectations, with numpy
// arrays in and out. Point sets are (n, d) arrays in Python (one row a point), d x n matrices in C++.
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "acda/error.hpp"
#include "acda/uq/backend_registry.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/joint_distribution.hpp"
#include "acda/uq/point_set.hpp"
#include "bindings.hpp"
#include "python_component.hpp"
#include "python_expectation.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

using uq::Distribution;
using DistributionPtr = std::shared_ptr<Distribution>;  // pybind11's holder; the library's are const

DistributionPtr held(std::shared_ptr<const Distribution> distribution) {
  return std::const_pointer_cast<Distribution>(std::move(distribution));
}

uq::WeightedPoints points_from_arrays(const Eigen::MatrixXd& points, const Eigen::VectorXd& weights) {
  if (points.rows() != weights.size())
    throw InvalidArgument("WeightedPoints.weights", std::to_string(weights.size()) + " weights",
                          "must be one per row of points (" + std::to_string(points.rows()) + ")");
  uq::WeightedPoints set;
  set.points = points.transpose();
  set.weights = weights;
  uq::validate_points(set, set.points.rows(), "WeightedPoints");
  return set;
}

void bind_distributions(py::module_& uq) {
  py::class_<Distribution, DistributionPtr>(
      uq, "Distribution", "One uncertain input: a probability distribution on the real line.")
      .def("describe", &Distribution::describe, "The family and parameters as a config writes them.")
      .def("__repr__", &Distribution::describe)
      .def_property_readonly(
          "support",
          [](const Distribution& d) { return py::make_tuple(d.support().lower, d.support().upper); },
          "(lower, upper); infinite where unbounded.")
      .def("mean", &Distribution::mean)
      .def("variance", &Distribution::variance)
      .def("pdf", py::vectorize(&Distribution::pdf), py::arg("x"),
           "The density at x (numpy arrays elementwise).")
      .def("quantile", py::vectorize(&Distribution::quantile), py::arg("probability"),
           "The inverse cdf at probabilities in (0, 1) (numpy arrays elementwise).")
      .def(
          "sample",
          [](const Distribution& d, Eigen::Index count, std::uint64_t seed) {
            if (count < 0)
              throw InvalidArgument("count", std::to_string(count), "must be >= 0");
            Eigen::RowVectorXd draws(count);
            Rng rng = make_stream(seed, 0);
            d.sample(rng, draws);
            return Eigen::VectorXd(draws.transpose());
          },
          py::arg("count"), py::arg("seed") = 1, "count independent draws from the seeded stream `seed`.");
  py::class_<uq::Uniform, Distribution, std::shared_ptr<uq::Uniform>>(uq, "Uniform", "U[lower, upper].")
      .def(py::init<double, double>(), py::arg("lower"), py::arg("upper"));
  py::class_<uq::Normal, Distribution, std::shared_ptr<uq::Normal>>(uq, "Normal", "N(mean, std^2).")
      .def(py::init<double, double>(), py::arg("mean"), py::arg("std"));
  py::class_<uq::Exponential, Distribution, std::shared_ptr<uq::Exponential>>(
      uq, "Exponential", "Exponential of rate on [0, inf).")
      .def(py::init<double>(), py::arg("rate"));
  py::class_<uq::Beta, Distribution, std::shared_ptr<uq::Beta>>(uq, "Beta", "Beta(a, b) on [lower, upper].")
      .def(py::init<double, double, double, double>(), py::arg("a"), py::arg("b"), py::arg("lower") = 0.0,
           py::arg("upper") = 1.0);
  py::class_<uq::TruncatedNormal, Distribution, std::shared_ptr<uq::TruncatedNormal>>(
      uq, "TruncatedNormal", "N(mean, std^2) truncated to [lower, upper].")
      .def(py::init<double, double, double, double>(), py::arg("mean"), py::arg("std"), py::arg("lower"),
           py::arg("upper"));
  uq.def(
      "parse_distribution",
      [](const std::string& text, const std::string& field) {
        return held(uq::parse_distribution(field, text));
      },
      py::arg("text"), py::arg("field") = "distribution",
      "A distribution from its config text: \"uniform:10,15\", \"normal:0,0.01\", \"beta:2,5,10,15\", ...");

  py::class_<uq::JointDistribution>(uq, "JointDistribution",
                                    "Independent inputs: the product of the marginals.")
      .def(py::init([](const std::vector<DistributionPtr>& marginals, std::vector<std::string> names) {
             return uq::JointDistribution(
                 std::vector<std::shared_ptr<const Distribution>>(marginals.begin(), marginals.end()),
                 std::move(names));
           }),
           py::arg("marginals"), py::arg("names") = std::vector<std::string>{})
      .def_property_readonly("dimension", &uq::JointDistribution::dimension)
      .def_property_readonly("names",
                             [](const uq::JointDistribution& joint) {
                               std::vector<std::string> names;
                               for (Eigen::Index i = 0; i < joint.dimension(); ++i)
                                 names.push_back(joint.name(i));
                               return names;
                             })
      .def(
          "marginal",
          [](const uq::JointDistribution& joint, Eigen::Index input) -> const Distribution& {
            if (input < 0 || input >= joint.dimension())
              throw InvalidArgument("input", std::to_string(input),
                                    "must be in [0, " + std::to_string(joint.dimension()) + ")");
            return joint.marginal(input);
          },
          py::arg("input"), py::return_value_policy::reference_internal, "The distribution of one input.")
      .def("mean", &uq::JointDistribution::mean)
      .def("covariance", &uq::JointDistribution::covariance);

  uq.def(
      "gauss_rule",
      [](const Distribution& distribution, int points) {
        if (points < 1)
          throw InvalidArgument("points", std::to_string(points), "must be >= 1");
        const uq::GaussRule rule = uq::gauss_rule(distribution, points);
        return py::make_tuple(rule.nodes, rule.weights);
      },
      py::arg("distribution"), py::arg("points"),
      "The points-point Gauss rule of the distribution: (nodes increasing, weights summing to 1).");
}

/// A backend written in Python: its object's build(joint) returns (points (n, d), weights (n,)), checked as
/// every backend's output is. Studies call it from their worker threads: each call takes the interpreter's
/// lock.
class PythonBackend final : public uq::PointSetBackend {
 public:
  PythonBackend(std::string name, py::object object) : name_(std::move(name)), object_(std::move(object)) {}
  std::string name() const override { return name_; }

 protected:
  uq::WeightedPoints build(const uq::JointDistribution& joint, std::string& details) const override {
    py::gil_scoped_acquire gil;
    const py::tuple result =
        object_.get().attr("build")(py::cast(&joint, py::return_value_policy::reference));
    if (result.size() != 2)
      throw InvalidArgument("backend \"" + name_ + "\"", "build()'s result", "must be (points, weights)");
    uq::WeightedPoints set;
    set.points = result[0].cast<Eigen::MatrixXd>().transpose();
    set.weights = result[1].cast<Eigen::VectorXd>();
    details = "written in Python";
    return set;
  }

 private:
  std::string name_;
  HeldObject object_;
};

void register_backend(const std::string& name, const std::string& description, const py::function& factory) {
  uq::backend_registry().add(
      name, description,
      [name, make = python_factory("backend", name, factory, "build")](
          const uq::BackendRequest& request) -> std::shared_ptr<const uq::PointSetBackend> {
        return std::make_shared<const PythonBackend>(name,
                                                     make(request.size, request.seed, request.dimension));
      });
}

void bind_point_sets(py::module_& uq) {
  py::class_<uq::WeightedPoints>(uq, "WeightedPoints",
                                 "A weighted point set: E[g(X)] ~ sum_j w_j g(x_j). points is (n, d).")
      .def(py::init(&points_from_arrays), py::arg("points"), py::arg("weights"),
           "From an (n, d) array of points and their n weights (checked: finite, summing to 1).")
      .def_property_readonly("points", &points_array, "The (n, d) array of the points, one per row.")
      .def_property_readonly("weights", [](const uq::WeightedPoints& s) { return s.weights; })
      .def_property_readonly("covariance_weights",
                             [](const uq::WeightedPoints& s) { return s.weights_of_covariance(); })
      .def_readonly("independent_draws", &uq::WeightedPoints::independent_draws)
      .def_property_readonly("size", &uq::WeightedPoints::size)
      .def_property_readonly("dimension", &uq::WeightedPoints::dimension)
      .def("__len__", &uq::WeightedPoints::size);

  py::class_<uq::PointSetBackend, std::shared_ptr<uq::PointSetBackend>>(
      uq, "PointSetBackend", "An uncertainty backend: a joint distribution in, a weighted point set out.")
      .def_property_readonly("name", &uq::PointSetBackend::name)
      .def(
          "generate",
          [](const uq::PointSetBackend& b, const uq::JointDistribution& joint) { return b.generate(joint); },
          py::arg("joint"), "The weighted point set of the joint distribution (checked).");

  uq.def(
      "backend",
      [](const std::string& name, Eigen::Index size, std::uint64_t seed, Eigen::Index dimension) {
        uq::BackendRequest request;
        request.size = size;
        request.seed = seed;
        request.dimension = dimension;
        return std::const_pointer_cast<uq::PointSetBackend>(uq::make_backend(name, request, "name", "size"));
      },
      py::arg("name"), py::arg("size") = 3, py::arg("seed") = 1, py::arg("dimension") = 0,
      "The registered backend `name` (acda list backends), made with its size and seed.");
  uq.def(
      "backends",
      [] {
        std::vector<py::tuple> rows;
        for (const auto& entry : uq::backend_registry().entries())
          rows.push_back(py::make_tuple(entry.name, entry.description, entry.available()));
        return rows;
      },
      "Every registered backend: (name, description, available).");
  uq.def(
      "register_backend", &register_backend, py::arg("name"), py::arg("description"), py::arg("factory"),
      "Registers a backend written in Python: factory(size, seed, dimension) returns an object with "
      "build(joint) -> (points (n, d), weights (n,)). Every study and config can then name it (the learned "
      "controllers' control.backend, uq.backend).");
  uq.def("expectation", &python_expectation, py::arg("points"), py::arg("f"),
         "sum_j w_j f(x_j), calling f once with the (n, d) array of every point; f returns (n,) or (n, m) "
         "values, and the result is a float or an (m,) array.");
}

}  // namespace

void bind_uq(py::module_ uq) {
  bind_distributions(uq);
  bind_point_sets(uq);
}

}  // namespace acda::python
