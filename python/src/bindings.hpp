#pragma once
// The binding of each library module into its Python submodule.
#include <pybind11/pybind11.h>

namespace acda::python {

/// acda.uq: distributions, joint distributions, Gauss rules, the backend registry's backends and their
/// point sets as numpy arrays, and the expectation of a vectorised Python callable over a point set.
void bind_uq(pybind11::module_ uq);

/// acda.uq: MpcmBackend, MpcmOffdBackend, UnscentedBackend, SmolyakBackend, SobolBackend, MonteCarloBackend,
/// each with its own options (after bind_uq: they derive from its PointSetBackend).
void bind_uq_backends(pybind11::module_ uq);

/// acda.uq.compare: the backend comparison on a vectorised Python callable.
void bind_uq_compare(pybind11::module_ uq);

/// acda.model: MobilityModel, and maneuver processes written in Python registered by name.
void bind_maneuver_process(pybind11::module_ model);

/// acda.model: the gain pattern, the link budget and the RSSI vectorised over numpy arrays; the paper's
/// maneuver mappings as built-in callables, with their overloads of acda.uq.expectation.
void bind_model(pybind11::module_ model, pybind11::module_ uq);

/// acda.estimation: the local UKF, every registered remote estimator and the intention estimator, stepped
/// with numpy inputs.
void bind_estimation(pybind11::module_ estimation);

/// acda.estimation.register_remote_estimator: a remote estimator written in Python, by name.
void bind_python_estimator(pybind11::module_ estimation);

/// acda: Config and its loaders (the command line's keys, defaults and messages).
void bind_config(pybind11::module_ acda);

/// acda.sim: simulate() returning trajectory.csv as a numpy record array, the registered controllers.
void bind_sim(pybind11::module_ sim);

/// acda.control: ControllerInput, controllers written in Python registered by name, the learned
/// controller's trace.
void bind_control(pybind11::module_ control);

/// acda.studies: Tables I-III, the solver and backend comparisons, the reproduction protocol, their tables
/// as dicts of numpy columns.
void bind_studies(pybind11::module_ studies);
/// The swarm: acda.sim.register_network_predictor, network_predictors; acda.studies.network.
void bind_network(pybind11::module_ sim, pybind11::module_ studies);

}  // namespace acda::python
