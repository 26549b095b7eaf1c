// The Python module acda._core: acda's errors as Python exceptions, and the submodules.
#include <pybind11/pybind11.h>

#include "acda/error.hpp"
#include "acda/solvers/register.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "acda's C++ library (import acda, not this)";
  m.attr("__version__") = ACDA_VERSION;
  // acda::InvalidArgument (bad user input) is a ValueError; a numeric routine's failure a RuntimeError.
  pybind11::register_exception<acda::InvalidArgument>(m, "InvalidArgument", PyExc_ValueError);
  pybind11::register_exception<acda::uq::NumericalFailure>(m, "NumericalFailure", PyExc_RuntimeError);
  acda::solvers::register_solvers();  // the Newton, Ceres and NLopt back-ends of this build, by name
  pybind11::module_ uq =
      m.def_submodule("uq", "Distributions, Gauss rules, uncertainty backends, expectations");
  acda::python::bind_uq(uq);
  acda::python::bind_uq_backends(uq);
  acda::python::bind_uq_compare(uq);
  pybind11::module_ model =
      m.def_submodule("model", "The radio, the maneuver mappings, the mobility and its maneuver processes");
  acda::python::bind_model(model, uq);
  acda::python::bind_maneuver_process(model);
  acda::python::bind_config(m);
  pybind11::module_ estimation =
      m.def_submodule("estimation", "The local UKF, the remote estimators, the intention estimator");
  acda::python::bind_estimation(estimation);
  acda::python::bind_python_estimator(estimation);
  pybind11::module_ sim =
      m.def_submodule("sim", "One simulated realisation of the two UAVs; the swarm's predictors");
  acda::python::bind_sim(sim);
  acda::python::bind_control(
      m.def_submodule("control", "Antenna controllers: their input, your own by name"));
  pybind11::module_ studies = m.def_submodule("studies", "The paper's studies, with your components");
  acda::python::bind_studies(studies);
  acda::python::bind_network(sim, studies);
}
