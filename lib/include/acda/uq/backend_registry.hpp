#pragma once
// The registry of uncertainty backends (acda/registry.hpp): every point-set backend by name, so that a
// study, a config file or a user's code names it. The library registers its own on first use:
//   mpcm             tensor Gauss rule of the inputs' pdfs (MPCM, Lemma 1); size: points per input
//   mpcm-offd        MPCM on an orthogonal fractional factorial design; size: interaction order tau
//   unscented        Julier's sigma points (the paper's UKF, kappa = 3 - n); size ignored
//   unscented-merwe  scaled sigma points (alpha 1e-3, beta 2); size ignored
//   smolyak          sparse grid of Gauss rules, linear growth; size: level
//   sobol            randomly shifted Sobol points; size: points; seed: of the shift
//   monte-carlo      independent draws; size: samples; seed: of the draws
// A user's backend is added with backend_registry().add(name, description, factory).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "acda/registry.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// What a backend is made with: one size (its meaning is the backend's, as its description says) and the
/// seed of a random backend.
struct BackendRequest {
  Eigen::Index size = 3;   ///< >= 1
  std::uint64_t seed = 1;  ///< ignored by deterministic backends
  /// The number of inputs of the distributions the backend will see, when the caller knows it (0: any).
  /// MPCM then fixes its rule per input ("mpcm 3x3"), else it takes `size` for every input ("3 per input").
  Eigen::Index dimension = 0;
};

/// Makes a point-set backend for a request.
using BackendFactory = std::function<std::shared_ptr<const PointSetBackend>(const BackendRequest&)>;
/// The registry of uncertainty backends.
using BackendRegistry = Registry<BackendFactory>;

/// The one registry of backends, with the library's own registered.
BackendRegistry& backend_registry();

/// The backend registered as `name`, made for `request`. Throws InvalidArgument naming `field` for an unknown
/// name (listing the known ones) or a size below 1 (naming `size_field`), and whatever the backend's options
/// refuse.
std::shared_ptr<const PointSetBackend> make_backend(const std::string& name, const BackendRequest& request,
                                                    const std::string& field = "backend",
                                                    const std::string& size_field = "backend.size");

}  // namespace acda::uq
