#pragma once
// The registry of environment fitters (acda/registry.hpp). The fitters are solver back-ends (solvers/newton,
// solvers/ceres), which add themselves with acda::solvers::register_solvers(); a user's fitter is added
// with fitter_registry().add(name, description, factory).
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "acda/learning/environment_fitter.hpp"
#include "acda/registry.hpp"

namespace acda::learning {

/// What a fitter is made with. A back-end takes what applies to it and ignores the rest.
struct FitterRequest {
  FitSetup setup;                     ///< the model, bounds, initial guess and noise.
  std::size_t window_length = 20;     ///< samples of a sliding-window fit, >= 3
  double gain_min_prior_sd_db = 0.0;  ///< > 0: a prior on G_min at the setup's initial guess (dB, sd)
};

/// Makes a fitter for a request.
using FitterFactory = std::function<std::unique_ptr<EnvironmentFitter>(const FitterRequest&)>;
/// The registry of environment fitters.
using FitterRegistry = Registry<FitterFactory>;

/// The one registry of fitters (empty until the solver back-ends or a user register theirs).
FitterRegistry& fitter_registry();

/// The fitter registered as `name`, made for `request`. Throws InvalidArgument naming `field` for an
/// unknown or unavailable name, and whatever the fitter's options refuse.
std::unique_ptr<EnvironmentFitter> make_fitter(const std::string& name, const FitterRequest& request,
                                               const std::string& field = "fitter");

}  // namespace acda::learning
