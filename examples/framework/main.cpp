// An outside project on acda as a framework: a Halton-sequence uncertainty backend and a GPS-extrapolating
// antenna controller of its own, registered by name, then the library's backend comparison and Table II
// run with them beside the built-ins, the remote flying a beta speed pdf of its own.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "acda/control/antenna_controller.hpp"
#include "acda/model/angles.hpp"
#include "acda/solvers/register.hpp"
#include "acda/studies/backend_comparison.hpp"
#include "acda/studies/table2.hpp"
#include "acda/uq/backend_registry.hpp"
#include "acda/uq/distributions.hpp"

namespace {

/// The radical inverse of `index` in base `base`: the Halton sequence's coordinate.
double radical_inverse(long index, int base) {
  double value = 0.0, scale = 1.0 / base;
  for (; index > 0; index /= base, scale /= base)
    value += static_cast<double>(index % base) * scale;
  return value;
}

/// Equal-weight Halton points (bases 2, 3, 5, ...) mapped through each input's quantile.
class HaltonBackend final : public acda::uq::PointSetBackend {
 public:
  explicit HaltonBackend(Eigen::Index points) : points_(points) {}
  std::string name() const override { return "halton " + std::to_string(points_); }

 protected:
  acda::uq::WeightedPoints build(const acda::uq::JointDistribution& joint,
                                 std::string& details) const override {
    static constexpr int kBases[] = {2, 3, 5, 7, 11, 13, 17, 19};
    acda::uq::WeightedPoints set;
    set.points.resize(joint.dimension(), points_);
    set.weights = Eigen::VectorXd::Constant(points_, 1.0 / static_cast<double>(points_));
    for (Eigen::Index j = 0; j < points_; ++j)
      for (Eigen::Index i = 0; i < joint.dimension(); ++i)
        set.points(i, j) = joint.marginal(i).quantile(radical_inverse(j + 1, kBases[i % 8]));
    details = "bases 2, 3, ...";
    return set;
  }

 private:
  Eigen::Index points_;
};

/// Points the antenna where the remote will be one step on, extrapolated from its last two GPS fixes.
class GpsLeadController final : public acda::control::AntennaController {
 public:
  std::string name() const override { return "gps-lead"; }
  void reset() override { last_remote_.reset(); }
  double command(const acda::control::ControllerInput& input) override {
    if (!input.own_gps_m || !input.remote_gps_m)
      return acda::control::hold_world_heading_rate(input);
    const Eigen::Vector2d remote = *input.remote_gps_m;
    const Eigen::Vector2d ahead = last_remote_ ? Eigen::Vector2d(2.0 * remote - *last_remote_) : remote;
    last_remote_ = remote;
    const Eigen::Vector2d line = ahead - *input.own_gps_m;
    const double target = std::atan2(line.y(), line.x());
    const double rate = acda::control::rate_towards(target, input.antenna_heading_rad,
                                                    input.own_maneuver.turn_rate_radps(), input.step_s);
    return std::isfinite(rate) ? rate : 0.0;
  }

 private:
  std::optional<Eigen::Vector2d> last_remote_;
};

}  // namespace

int main() {
  using namespace acda;
  solvers::register_solvers();  // Ceres, NLopt, Newton by name: the learned controllers use them
  uq::backend_registry().add(
      "halton", "equal-weight Halton points through the quantiles; size: points",
      [](const uq::BackendRequest& request) { return std::make_shared<HaltonBackend>(request.size); });
  studies::controller_registry().add(
      "gps-lead", "the antenna on the remote's GPS fix extrapolated a step",
      [](const studies::ControllerRequest&) { return std::make_unique<GpsLeadController>(); });

  // The library's backend comparison with the Halton backend added after its own sweeps.
  studies::BackendComparisonSpec spec;
  spec.mpcm_max_points = 4;
  spec.smolyak_max_level = 2;
  spec.sobol_max_exponent = 8;
  spec.monte_carlo_max_exponent = 3;
  spec.replicates = 5;
  spec.extra_backends = {{"halton", 64}, {"halton", 1024}};
  for (const studies::MappingResult& mapping : studies::compare_backends(spec)) {
    if (mapping.mapping != "one-step")
      continue;
    for (const uq::ComparisonRow& row : mapping.rows)
      std::printf("backend %s: %ld evaluations, error %.3e (%d replicates, sd %.1e)\n", row.backend.c_str(),
                  static_cast<long>(row.evaluations), row.absolute_error, row.replicates,
                  row.absolute_error_std);
  }

  // Table II with the new controller beside two of the library's, both UAVs flying a beta speed pdf on
  // [10, 15] m/s (mean 11.4 m/s): drawn by the simulator, integrated over by the learned controllers.
  sim::Scenario scenario;
  for (sim::UavConfig& uav : scenario.uavs)
    uav.mobility.speed_pdf = std::make_shared<uq::Beta>(2.0, 5.0, 10.0, 15.0);
  std::printf("speed pdf %s\n", scenario.uavs[1].mobility.speed_pdf->describe().c_str());
  studies::Table2Spec table;
  table.controllers = {"oracle", "gps-lead", "learned-fused", "gps-alignment"};
  table.realizations = 4;
  const sim::ExperimentResult result = studies::run_table2(scenario, table);
  for (const sim::ArmSummary& arm : result.summaries)
    std::printf("controller %s: mean RSSI %.2f dBm, angle error %.3f rad\n", arm.name.c_str(),
                arm.rssi_true_dbm.mean, arm.antenna_error_both_rad.mean);
  return 0;
}
