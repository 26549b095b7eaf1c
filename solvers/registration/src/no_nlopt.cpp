// Compiled into acda::solvers when solvers/nlopt is left out of the build (ACDA_WITH_NLOPT=OFF).
#include <mutex>

#include "acda/control/optimizer_registry.hpp"
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

namespace acda::solvers::nlopt {

void register_nlopt_optimizers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const std::string& name : nlopt_algorithm_names())
      control::optimizer_registry().add_unavailable(name, nlopt_algorithm_description(name),
                                                    "acda was built without NLopt (ACDA_WITH_NLOPT=OFF)");
  });
}

}  // namespace acda::solvers::nlopt
