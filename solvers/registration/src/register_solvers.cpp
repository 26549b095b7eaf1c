#include "acda/solvers/register.hpp"

#include "acda/solvers/ceres/ceres_fitter.hpp"
#include "acda/solvers/newton/newton_fitter.hpp"
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

namespace acda::solvers {

void register_solvers() {
  newton::register_newton_fitter();
  ceres::register_ceres_fitters();
  nlopt::register_nlopt_optimizers();
}

}  // namespace acda::solvers
