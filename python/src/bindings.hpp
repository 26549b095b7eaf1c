#pragma once
// The binding of each library module into its Python submodule.
#include <pybind11/pybind11.h>

namespace acda::python {

/// acda.uq: distributions, joint distributions, Gauss rules, the backend registry's backends and their
/// point sets as numpy arrays, and the expectation of a vectorised Python callable over a point set.
void bind_uq(pybind11::module_ uq);

/// acda: Config and its loaders (the command line's keys, defaults and messages).
void bind_config(pybind11::module_ acda);

/// acda.sim: simulate() returning trajectory.csv's columns as numpy arrays, the registered controllers.
void bind_sim(pybind11::module_ sim);

/// acda.control: ControllerInput, and controllers written in Python registered by name.
void bind_control(pybind11::module_ control);

/// acda.studies: Table II with per-realisation metrics as numpy arrays.
void bind_studies(pybind11::module_ studies);

}  // namespace acda::python
