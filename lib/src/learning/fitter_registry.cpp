#include "acda/learning/fitter_registry.hpp"

namespace acda::learning {

FitterRegistry& fitter_registry() {
  static FitterRegistry registry("environment fitter");
  return registry;
}

std::unique_ptr<EnvironmentFitter> make_fitter(const std::string& name, const FitterRequest& request,
                                               const std::string& field) {
  return fitter_registry().factory(field, name)(request);
}

}  // namespace acda::learning
