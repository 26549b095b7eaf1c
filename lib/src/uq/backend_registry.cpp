#include "acda/uq/backend_registry.hpp"

#include "acda/uq/monte_carlo.hpp"
#include "acda/uq/mpcm.hpp"
#include "acda/uq/mpcm_offd.hpp"
#include "acda/uq/smolyak.hpp"
#include "acda/uq/sobol_qmc.hpp"
#include "acda/uq/unscented.hpp"

namespace acda::uq {

namespace {

int as_int(Eigen::Index size) {
  return size > Eigen::Index{1} << 30 ? 1 << 30 : static_cast<int>(size);  // larger: refused by the options
}

void register_builtin_backends(BackendRegistry& registry) {
  registry.add("mpcm", "tensor Gauss rule of the inputs' pdfs (MPCM, Lemma 1); size: points per input",
               [](const BackendRequest& r) {
                 MpcmOptions options;
                 options.default_points = as_int(r.size);
                 if (r.dimension > 0)
                   options.points_per_input.assign(static_cast<std::size_t>(r.dimension), as_int(r.size));
                 return std::make_shared<MpcmBackend>(options);
               });
  registry.add("mpcm-offd", "MPCM on an orthogonal fractional factorial design; size: interaction order tau",
               [](const BackendRequest& r) {
                 return std::make_shared<MpcmOffdBackend>(MpcmOffdOptions{as_int(r.size)});
               });
  registry.add("unscented", "Julier's sigma points (kappa = 3 - n, the paper's UKF); size ignored",
               [](const BackendRequest&) { return std::make_shared<UnscentedBackend>(); });
  registry.add("unscented-merwe", "scaled sigma points (alpha 1e-3, beta 2); size ignored",
               [](const BackendRequest&) {
                 UnscentedOptions merwe;
                 merwe.scheme = SigmaPointScheme::kMerwe;
                 return std::make_shared<UnscentedBackend>(merwe);
               });
  registry.add(
      "smolyak", "sparse grid of Gauss rules, linear growth; size: level", [](const BackendRequest& r) {
        return std::make_shared<SmolyakBackend>(SmolyakOptions{as_int(r.size), SmolyakGrowth::kLinear});
      });
  registry.add("sobol", "randomly shifted Sobol points; size: points, seed: of the shift",
               [](const BackendRequest& r) {
                 return std::make_shared<SobolBackend>(SobolOptions{r.size, r.seed, true});
               });
  registry.add("monte-carlo", "independent draws; size: samples, seed: of the draws",
               [](const BackendRequest& r) {
                 return std::make_shared<MonteCarloBackend>(MonteCarloOptions{r.size, r.seed});
               });
}

}  // namespace

BackendRegistry& backend_registry() {
  static BackendRegistry registry("uncertainty backend", register_builtin_backends);
  return registry;
}

std::shared_ptr<const PointSetBackend> make_backend(const std::string& name, const BackendRequest& request,
                                                    const std::string& field, const std::string& size_field) {
  const BackendFactory factory = backend_registry().factory(field, name);
  if (request.size < 1)
    throw InvalidArgument(size_field, std::to_string(request.size), "must be >= 1");
  try {
    return factory(request);
  } catch (const InvalidArgument& e) {
    // The backend's own options are made from the size alone: its refusal is of the size the user gave.
    if (e.value() != std::to_string(request.size))
      throw;
    throw InvalidArgument(size_field, e.value(), e.allowed() + " for backend " + name);
  }
}

}  // namespace acda::uq
