#pragma once
// The binding of each library module into its Python submodule.
#include <pybind11/pybind11.h>

namespace acda::python {

/// acda.uq: distributions, joint distributions, Gauss rules, the backend registry's backends and their
/// point sets as numpy arrays, and the expectation of a vectorised Python callable over a point set.
void bind_uq(pybind11::module_ uq);

}  // namespace acda::python
