#include <algorithm>
#include <memory>
#include <mutex>

#include "acda/learning/fitter_registry.hpp"
#include "acda/learning/pan_tilt_fitter.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"
#include "acda/solvers/ceres/ceres_pan_tilt_fitter.hpp"

namespace acda::solvers::ceres {

void register_ceres_fitters() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy})
      learning::fitter_registry().add(ceres_fitter_name(loss), ceres_fitter_description(loss),
                                      [loss](const learning::FitterRequest& request) {
                                        CeresFitterOptions options;
                                        options.setup = request.setup;
                                        options.window_length =
                                            std::max<std::size_t>(request.window_length, 3);
                                        options.gain_min_prior_sd_db = request.gain_min_prior_sd_db;
                                        options.loss = loss;
                                        return std::make_unique<CeresFitter>(options);
                                      });
    for (const RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy})
      learning::pan_tilt_fitter_registry().add(
          ceres_fitter_name(loss), ceres_fitter_description(loss) + " (3-D)",
          [loss](const learning::PanTiltFitSetup& setup) -> std::unique_ptr<learning::PanTiltFitter> {
            CeresPanTiltFitterOptions options;
            options.setup = setup;
            options.loss = loss;
            return std::make_unique<CeresPanTiltFitter>(options);
          });
  });
}

}  // namespace acda::solvers::ceres
