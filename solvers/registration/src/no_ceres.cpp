// Compiled into acda::solvers when solvers/ceres is left out of the build (ACDA_WITH_CERES=OFF).
#include <mutex>

#include "acda/learning/fitter_registry.hpp"
#include "acda/learning/pan_tilt_fitter.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"

namespace acda::solvers::ceres {

void register_ceres_fitters() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy})
      learning::fitter_registry().add_unavailable(ceres_fitter_name(loss), ceres_fitter_description(loss),
                                                  "acda was built without Ceres (ACDA_WITH_CERES=OFF)");
    for (const RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy})
      learning::pan_tilt_fitter_registry().add_unavailable(
          ceres_fitter_name(loss), ceres_fitter_description(loss) + " (3-D)",
          "acda was built without Ceres (ACDA_WITH_CERES=OFF)");
  });
}

}  // namespace acda::solvers::ceres
