// An uncertainty backend of your own: equal-probability midpoints, a tensor grid of n points per input
// (the midpoint rule on each input's quantile scale). Registered by name, it joins the library's backend
// comparison and becomes the learned controller's backend of Table II (control.backend).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "acda/solvers/register.hpp"
#include "acda/studies/backend_comparison.hpp"
#include "acda/studies/table2.hpp"
#include "acda/uq/backend_registry.hpp"

namespace {

class MidpointBackend final : public acda::uq::PointSetBackend {
 public:
  explicit MidpointBackend(Eigen::Index per_input) : per_input_(per_input) {}
  std::string name() const override { return "midpoint " + std::to_string(per_input_); }

 protected:
  // Point j holds, for input i, the quantile at (digit_i(j) + 1/2) / n: digit_i is j's i-th base-n digit.
  acda::uq::WeightedPoints build(const acda::uq::JointDistribution& joint,
                                 std::string& details) const override {
    const Eigen::Index d = joint.dimension();
    const auto size = static_cast<Eigen::Index>(std::pow(static_cast<double>(per_input_), d));
    acda::uq::WeightedPoints set;
    set.points.resize(d, size);
    set.weights = Eigen::VectorXd::Constant(size, 1.0 / static_cast<double>(size));
    for (Eigen::Index j = 0; j < size; ++j)
      for (Eigen::Index i = 0, rest = j; i < d; ++i, rest /= per_input_) {
        const double level = (static_cast<double>(rest % per_input_) + 0.5) / static_cast<double>(per_input_);
        set.points(i, j) = joint.marginal(i).quantile(level);
      }
    details = std::to_string(per_input_) + " per input";
    return set;
  }

 private:
  Eigen::Index per_input_;
};

}  // namespace

int main() {
  using namespace acda;
  solvers::register_solvers();  // the learned controllers' fitter (Ceres) and optimiser (NLopt)
  uq::backend_registry().add(
      "midpoint", "equal-probability midpoints, a tensor grid; size: points per input",
      [](const uq::BackendRequest& request) { return std::make_shared<MidpointBackend>(request.size); });

  // The remote's new-maneuver pdf of the paper (speed U[10, 15] m/s, curvature N(0, 0.01^2)): on a symmetric
  // pdf the midpoints are symmetric about the mean, so the rule gives each input's mean exactly.
  const uq::JointDistribution maneuver = sim::Scenario{}.uavs[1].mobility.maneuver_distribution();
  const uq::WeightedPoints set = uq::make_backend("midpoint", {.size = 4})->generate(maneuver);
  const Eigen::VectorXd mean = set.points * set.weights;
  std::printf("midpoint 4: %ld points, mean speed %.12f m/s, mean curvature %.1e 1/m\n",
              static_cast<long>(set.size()), mean[0], mean[1]);
  if (std::abs(mean[0] - 12.5) > 1e-12 || std::abs(mean[1]) > 1e-15)
    return 1;

  // The library's backend comparison (acda uq compare) with it after its own sweeps.
  studies::BackendComparisonSpec comparison;
  comparison.mpcm_max_points = 4;
  comparison.smolyak_max_level = 2;
  comparison.sobol_max_exponent = 6;
  comparison.monte_carlo_max_exponent = 3;
  comparison.extra_backends = {{"midpoint", 4}, {"midpoint", 16}};
  for (const studies::MappingResult& mapping : studies::compare_backends(comparison))
    for (const uq::ComparisonRow& row : mapping.rows)
      if (mapping.mapping == "one-step" && (row.backend.starts_with("midpoint") || row.backend == "mpcm 4x4"))
        std::printf("%s, backend %s: %ld evaluations, error %.2e\n", mapping.mapping.c_str(),
                    row.backend.c_str(), static_cast<long>(row.evaluations), row.absolute_error);

  // Table II with the learned controller's value function integrated by it (control.backend).
  studies::Table2Spec table;
  table.control.backend = "midpoint";
  table.control.backend_points = 3;
  table.controllers = {"oracle", "learned-fused"};
  table.realizations = 2;
  for (const sim::ArmSummary& arm : studies::run_table2(sim::Scenario{}, table).summaries)
    std::printf("controller %s on midpoint 3: mean RSSI %.2f dBm\n", arm.name.c_str(),
                arm.rssi_true_dbm.mean);
  return 0;
}
