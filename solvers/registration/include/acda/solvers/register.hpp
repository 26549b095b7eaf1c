#pragma once
// acda::solvers: the solver back-ends of this build in the library's registries, by name. Each back-end that
// was built adds its components (Newton and Ceres to learning::fitter_registry(), NLopt's algorithms to
// control::optimizer_registry()); each one left out of the build adds its names as "not available in this
// build", so that asking for one says why instead of "unknown". No call site needs to know which were built.
namespace acda::solvers {

/// Registers every back-end of this build (once: later calls do nothing). Thread-safe.
void register_solvers();

}  // namespace acda::solvers
