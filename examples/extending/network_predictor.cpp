// A network predictor of your own (the swarm of `acda network`): every UAV led on from its last GPS fix by
// the velocity of its last two fixes, no environment shift. Registered by name, `acda network --predictors`
// and the network study name it; here the study runs it beside GPS alignment and the tracking filters on the
// same seeds, and judges it against GPS alignment on the paired realisations.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acda/sim/network_predictor.hpp"
#include "acda/sim/paired_verdict.hpp"
#include "acda/studies/network_study.hpp"

namespace {

class GpsLeadPredictor final : public acda::sim::NetworkPredictor {
 public:
  std::string name() const override { return "gps-lead"; }
  void reset(const acda::sim::NetworkScenario&, int,
             std::span<const acda::model::UavState3d> initial_states) override {
    last_.clear();
    for (const acda::model::UavState3d& state : initial_states)
      last_.push_back(acda::model::position_of(state));
    before_ = last_;
  }
  void predict(const acda::sim::NetworkObservation& observation, const acda::sim::NetworkTruth*,
               acda::sim::NetworkPrediction& prediction) override {
    for (std::size_t u = 0; u < last_.size(); ++u) {
      if (const std::optional<Eigen::Vector3d>& fix = observation.gps_m[u]; fix && fix->allFinite()) {
        before_[u] = last_[u];
        last_[u] = *fix;
      }
      // One step on at the velocity of the last two fixes (the two fixes a step apart while GPS is there).
      prediction.positions[u] = last_[u] + (last_[u] - before_[u]);
    }
  }

 private:
  std::vector<Eigen::Vector3d> last_, before_;
};

std::vector<double> mean_rssi(const std::vector<acda::sim::NetworkMetrics>& metrics) {
  std::vector<double> values;
  for (const acda::sim::NetworkMetrics& m : metrics)
    values.push_back(m.mean_rssi_dbm);
  return values;
}

}  // namespace

int main() {
  using namespace acda;
  sim::network_predictor_registry().add("gps-lead", "each UAV led on by the velocity of its last two fixes",
                                        [] { return std::make_unique<GpsLeadPredictor>(); });

  studies::NetworkStudySpec spec;
  spec.predictors = {"gps-lead", "gps-alignment", "tracking"};
  spec.realizations = 40;
  const studies::NetworkStudyResult result = studies::run_network_study(sim::NetworkScenario{}, spec);
  for (std::size_t p = 0; p < result.predictors.size(); ++p) {
    double sum = 0.0;
    for (const double rssi : mean_rssi(result.metrics[p]))
      sum += rssi;
    std::printf("predictor %s: mean RSSI over the links %.2f dBm\n", result.predictors[p].c_str(),
                sum / static_cast<double>(result.seeds.size()));
  }
  const sim::PairedVerdict lead = sim::judge_paired(
      mean_rssi(result.metrics[0]), mean_rssi(result.metrics[1]), sim::ClaimDirection::kFirstLarger);
  std::printf("gps-lead - gps-alignment: %+.2f dB over %d paired seeds: %s\n", lead.mean_difference,
              lead.realizations, sim::to_string(lead.verdict));
  return 0;
}
