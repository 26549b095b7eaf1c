#include "acda/estimation/maneuver_uncertainty.hpp"

#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::estimation {

std::shared_ptr<const uq::PointSetBackend> maneuver_backend_or_default(
    const std::shared_ptr<const uq::PointSetBackend>& backend) {
  if (backend)
    return backend;
  uq::MpcmOptions mpcm;
  mpcm.default_points = 3;
  return std::make_shared<uq::MpcmBackend>(mpcm);
}

void validate_new_maneuver_pdf(const std::string& prefix, const model::MobilityModel& mobility) {
  const std::string why =
      ": the remote estimators' pdf of a new maneuver (Theorem 1, Step 4) needs a spread; for a "
      "near-constant ";
  if (!mobility.speed_pdf && !(mobility.speed_min_mps < mobility.speed_max_mps))
    throw InvalidArgument(prefix + "speed_min_mps", to_text(mobility.speed_min_mps),
                          "must be < speed_max_mps (" + to_text(mobility.speed_max_mps) + ")" + why +
                              "speed give a narrow interval");
  if (!mobility.curvature_pdf && !(mobility.curvature_std_per_m > 0.0))
    throw InvalidArgument(prefix + "curvature_std_per_m", to_text(mobility.curvature_std_per_m),
                          "must be > 0" + why + "curvature give a small spread (e.g. 1e-6)");
  // The pdfs themselves, which refuse a spread too narrow for their Gauss rules (uq's distributions).
  const auto named = [&](const char* key, double value, const auto& make) {
    try {
      make();
    } catch (const InvalidArgument& error) {
      throw InvalidArgument(prefix + key, to_text(value),
                            std::string("the remote estimators' pdf of a new maneuver: ") + error.what());
    }
  };
  if (!mobility.speed_pdf)
    named("speed_max_mps", mobility.speed_max_mps,
          [&] { uq::Uniform(mobility.speed_min_mps, mobility.speed_max_mps); });
  if (!mobility.curvature_pdf)
    named("curvature_std_per_m", mobility.curvature_std_per_m,
          [&] { uq::Normal(mobility.curvature_mean_per_m, mobility.curvature_std_per_m); });
}

void validate_switching_model(const std::string& prefix, const model::MobilityModel& mobility, double step_s,
                              model::SwitchProbabilityForm form) {
  mobility.validate(prefix + "mobility.");
  validate_new_maneuver_pdf(prefix + "mobility.", mobility);
  require_positive(prefix + "step_s", step_s);
  if (mobility.switch_probability(step_s, form) > 1.0)
    throw InvalidArgument(prefix + "mobility.switch_rate_per_s", to_text(mobility.switch_rate_per_s),
                          "switch_rate_per_s * step_s must be <= 1 with the paper's form (eq. 21)");
}

}  // namespace acda::estimation
