#include <memory>
#include <mutex>

#include "acda/learning/fitter_registry.hpp"
#include "acda/solvers/newton/newton_fitter.hpp"

namespace acda::solvers::newton {

void register_newton_fitter() {
  static std::once_flag once;
  std::call_once(once, [] {
    learning::fitter_registry().add("newton", kNewtonDescription, [](const learning::FitterRequest& request) {
      NewtonFitterOptions options;  // three equations, three unknowns: no window, no room for a prior
      options.setup = request.setup;
      return std::make_unique<NewtonFitter>(options);
    });
  });
}

}  // namespace acda::solvers::newton
