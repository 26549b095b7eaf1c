// The registry of uncertainty backends, and the check of what a backend returns: a user's backend is named
// like the library's own, and a set that does not fit its distribution is refused naming the backend.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "acda/uq/backend_registry.hpp"
#include "acda/uq/expectation.hpp"
#include "acda/uq/mpcm.hpp"
#include "paper_inputs.hpp"

namespace acda::uq {
namespace {

/// A backend that returns whatever set it is given, to test the check of generate().
class FixedSetBackend final : public PointSetBackend {
 public:
  explicit FixedSetBackend(WeightedPoints set) : set_(std::move(set)) {}
  std::string name() const override { return "fixed-set"; }

 protected:
  WeightedPoints build(const JointDistribution&, std::string&) const override { return set_; }

 private:
  WeightedPoints set_;
};

/// The midpoint rule on a uniform grid of the inputs' quantiles: a user's deterministic backend.
class QuantileGridBackend final : public PointSetBackend {
 public:
  explicit QuantileGridBackend(Eigen::Index per_input) : per_input_(per_input) {}
  std::string name() const override { return "quantile-grid " + std::to_string(per_input_); }

 protected:
  WeightedPoints build(const JointDistribution& joint, std::string&) const override {
    const Eigen::Index d = joint.dimension(), n = per_input_;
    Eigen::Index size = 1;
    for (Eigen::Index i = 0; i < d; ++i)
      size *= n;
    WeightedPoints set;
    set.points.resize(d, size);
    set.weights = Eigen::VectorXd::Constant(size, 1.0 / static_cast<double>(size));
    for (Eigen::Index j = 0; j < size; ++j) {
      Eigen::Index rest = j;
      for (Eigen::Index i = 0; i < d; ++i, rest /= n)
        set.points(i, j) =
            joint.marginal(i).quantile((static_cast<double>(rest % n) + 0.5) / static_cast<double>(n));
    }
    return set;
  }

 private:
  Eigen::Index per_input_;
};

WeightedPoints two_point_set() {
  WeightedPoints set;
  set.points = Eigen::MatrixXd{{10.0, 15.0}, {-0.01, 0.01}};
  set.weights = Eigen::Vector2d(0.5, 0.5);
  return set;
}

std::string refusal(const WeightedPoints& set) {
  try {
    FixedSetBackend(set).generate(testing::paper_maneuver());
  } catch (const InvalidArgument& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(BackendRegistry, HoldsTheLibrarysBackends) {
  for (const char* name :
       {"mpcm", "mpcm-offd", "unscented", "unscented-merwe", "smolyak", "sobol", "monte-carlo"})
    EXPECT_TRUE(backend_registry().contains(name)) << name;
  // The MPCM 3x3 of the registry is the tensor Gauss rule of the inputs (Lemma 1).
  const auto made = make_backend("mpcm", {3, 1});
  const JointDistribution joint = testing::paper_maneuver();
  EXPECT_EQ(made->generate(joint).points, MpcmBackend({{3, 3}}).generate(joint).points);
}

TEST(BackendRegistry, RefusesAnUnknownNameAndASizeBelowOne) {
  try {
    make_backend("latin-hypercube", {}, "control.backend");
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "control.backend");
    EXPECT_NE(std::string(error.what()).find("mpcm, mpcm-offd, unscented"), std::string::npos)
        << error.what();
  }
  try {
    make_backend("mpcm", {0, 1}, "control.backend", "control.backend_points");
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "control.backend_points");
  }
}

TEST(BackendRegistry, AUsersBackendIsMadeByNameAndRefusedASecondTime) {
  const auto factory = [](const BackendRequest& request) {
    return std::make_shared<QuantileGridBackend>(request.size);
  };
  backend_registry().add("quantile-grid", "midpoint rule on the quantiles; size: points per input", factory);
  EXPECT_THROW(backend_registry().add("quantile-grid", "again", factory), InvalidArgument);
  const auto backend = make_backend("quantile-grid", {40, 1});
  // E[v] for v ~ U[10, 15] is 12.5; the midpoint rule on a uniform's quantiles is exact for a linear g.
  const auto mean =
      expectation([](const auto& x) { return x[0]; }, backend->generate(testing::paper_maneuver()));
  EXPECT_NEAR(mean.mean, 12.5, 1e-12);
  EXPECT_EQ(mean.evaluations, 1600);
}

TEST(BackendOutput, AValidSetPasses) {
  EXPECT_EQ(refusal(two_point_set()), "(accepted)");
}

TEST(BackendOutput, ASetWithTheWrongNumberOfRowsIsRefusedNamingTheBackend) {
  WeightedPoints set = two_point_set();
  set.points.conservativeResize(1, Eigen::NoChange);  // one row for a two-input distribution
  const std::string message = refusal(set);
  EXPECT_NE(message.find("backend \"fixed-set\""), std::string::npos) << message;
  EXPECT_NE(message.find("one row per input"), std::string::npos) << message;
}

TEST(BackendOutput, AnEmptySetOrAWeightCountOtherThanThePointsIsRefused) {
  WeightedPoints set = two_point_set();
  set.weights = Eigen::VectorXd::Constant(3, 1.0 / 3.0);
  EXPECT_NE(refusal(set).find("one weight per point"), std::string::npos);
  set.points.resize(2, 0);
  set.weights.resize(0);
  EXPECT_NE(refusal(set).find("at least one point"), std::string::npos);
  set = two_point_set();
  set.covariance_weights = Eigen::Vector3d(0.2, 0.3, 0.5);
  EXPECT_NE(refusal(set).find("covariance weights"), std::string::npos);
}

TEST(BackendOutput, ANonFinitePointOrWeightIsRefused) {
  WeightedPoints set = two_point_set();
  set.points(1, 0) = std::nan("");
  EXPECT_NE(refusal(set).find("non-finite point"), std::string::npos);
  set = two_point_set();
  set.weights[1] = INFINITY;
  EXPECT_NE(refusal(set).find("non-finite weight"), std::string::npos);
}

TEST(BackendOutput, WeightsThatDoNotSumToOneAreRefused) {
  WeightedPoints set = two_point_set();
  set.weights = Eigen::Vector2d(1.0, 1.0);  // would double every expectation
  const std::string message = refusal(set);
  EXPECT_NE(message.find("weights summing to 2"), std::string::npos) << message;
  set.weights = Eigen::Vector2d(1.5, -0.5);  // negative weights that sum to one are a valid rule
  EXPECT_EQ(refusal(set), "(accepted)");
}

}  // namespace
}  // namespace acda::uq
