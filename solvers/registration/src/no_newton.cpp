// Compiled into acda::solvers when solvers/newton is left out of the build (ACDA_WITH_NEWTON=OFF).
#include <mutex>

#include "acda/learning/fitter_registry.hpp"
#include "acda/solvers/newton/newton_fitter.hpp"

namespace acda::solvers::newton {

void register_newton_fitter() {
  static std::once_flag once;
  std::call_once(once, [] {
    learning::fitter_registry().add_unavailable("newton", kNewtonDescription,
                                                "acda was built with ACDA_WITH_NEWTON=OFF");
  });
}

}  // namespace acda::solvers::newton
