#pragma once
// The test function for the uq benchmarks, shared by bench_uq_expectation and bench_uq_monte_carlo:
// g = v cos(0.3 + v w) with v ~ U(10, 15), w ~ N(0, 0.01^2).
#include <memory>

#include <Eigen/Core>

#include "acda/uq/batch_math.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/joint_distribution.hpp"

namespace acda::bench {

inline uq::JointDistribution paper_maneuver() {
  return uq::JointDistribution(
      {std::make_shared<uq::Uniform>(10.0, 15.0), std::make_shared<uq::Normal>(0.0, 0.01)});
}

/// g as a batch mapping: the arguments of all points, one vectorised cos over them, the products.
struct TestBatchMapping {
  using Value = double;
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& x, uq::BatchValues<double> y) const {
    y.array() = 0.3 + x.row(0).array() * x.row(1).array();
    uq::batch_cos(y.data(), y.data(), y.size());
    y.array() *= x.row(0).array();
  }
};

}  // namespace acda::bench
