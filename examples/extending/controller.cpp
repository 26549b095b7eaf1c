// An antenna controller of your own: GPS-free hill climbing on the RSSI. The antenna sweeps at a fixed rate
// in the world frame and turns back whenever the RSSI has fallen since the last step. Registered by name,
// it flies Table II (the library's controller study) beside the library's controllers on the same seeds.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "acda/control/antenna_controller.hpp"
#include "acda/solvers/register.hpp"
#include "acda/studies/table2.hpp"

namespace {

class RssiHillClimb final : public acda::control::AntennaController {
 public:
  explicit RssiHillClimb(double sweep_rate_radps) : sweep_rate_radps_(sweep_rate_radps) {}
  std::string name() const override { return "rssi hill climb"; }
  void reset() override {
    last_rssi_dbm_.reset();
    direction_ = 1.0;
  }
  double command(const acda::control::ControllerInput& input) override {
    if (!std::isfinite(input.rssi_measured_dbm))  // a lost measurement: hold the world heading
      return acda::control::hold_world_heading_rate(input);
    if (last_rssi_dbm_ && input.rssi_measured_dbm < *last_rssi_dbm_)
      direction_ = -direction_;
    last_rssi_dbm_ = input.rssi_measured_dbm;
    // eq. (8): the antenna turns with its UAV, so the UAV's own turn is taken out of the sweep.
    return acda::control::hold_world_heading_rate(input) + direction_ * sweep_rate_radps_;
  }

 private:
  double sweep_rate_radps_;
  std::optional<double> last_rssi_dbm_;
  double direction_ = 1.0;
};

}  // namespace

int main() {
  using namespace acda;
  solvers::register_solvers();  // Table II's learned controllers: Ceres and NLopt by name
  studies::controller_registry().add(
      "rssi-climb", "GPS-free hill climbing on the RSSI, 0.1 rad/s sweeps",
      [](const studies::ControllerRequest&) { return std::make_unique<RssiHillClimb>(0.1); });

  studies::Table2Spec table;
  table.controllers = {"oracle", "rssi-climb", "hold", "learned-rssi"};
  table.realizations = 4;
  const sim::ExperimentResult result = studies::run_table2(sim::Scenario{}, table);
  for (const sim::ArmSummary& arm : result.summaries)
    std::printf("controller %s: mean RSSI %.2f +- %.2f dBm, antenna error %.3f rad\n", arm.name.c_str(),
                arm.rssi_true_dbm.mean, arm.rssi_true_dbm.standard_error, arm.antenna_error_both_rad.mean);
  // The oracle turns each antenna onto the true optimum every step, as far as the motor's limit allows: on
  // these seeds no other controller's RSSI beats it.
  for (std::size_t r = 0; r < result.seeds.size(); ++r)
    for (std::size_t arm = 1; arm < result.arms.size(); ++arm)
      if (result.metrics[arm][r].rssi_true_mean_dbm > result.metrics[0][r].rssi_true_mean_dbm + 1e-9)
        return 1;
  return 0;
}
