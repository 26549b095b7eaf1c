// acda::solvers::register_solvers(): the back-ends of this build reach the library's registries by name, and
// made by name they are the same solvers as made by hand.
#include <string>

#include <gtest/gtest.h>

#include "acda/control/optimizer_registry.hpp"
#include "acda/learning/fitter_registry.hpp"
#include "acda/solvers/ceres/ceres_fitter.hpp"
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"
#include "acda/solvers/register.hpp"

namespace acda::solvers {
namespace {

TEST(RegisterSolvers, PutsEveryBackEndOfThisBuildIntoTheRegistriesOnce) {
  register_solvers();
  register_solvers();  // a second call adds nothing (and so refuses nothing)
  for (const char* name : {"newton", "ceres", "ceres-huber", "ceres-cauchy"})
    EXPECT_TRUE(learning::fitter_registry().contains(name)) << name;
  for (const std::string& name : nlopt::nlopt_algorithm_names())
    EXPECT_TRUE(control::optimizer_registry().contains(name)) << name;
  EXPECT_TRUE(control::optimizer_registry().contains("golden_section"));  // the library's own stay
  EXPECT_EQ(learning::fitter_registry().names().size(), 4u);
}

TEST(RegisterSolvers, AFitterMadeByNameHasTheRequestsSettings) {
  register_solvers();
  learning::FitterRequest request;
  request.window_length = 7;
  request.gain_min_prior_sd_db = 3.0;
  const auto fitter = learning::make_fitter("ceres-huber", request);
  EXPECT_EQ(fitter->name(), "ceres-huber");
  const auto* ceres_fitter = dynamic_cast<const ceres::CeresFitter*>(fitter.get());
  ASSERT_NE(ceres_fitter, nullptr);
  EXPECT_EQ(ceres_fitter->options().window_length, 7u);
  EXPECT_EQ(ceres_fitter->options().gain_min_prior_sd_db, 3.0);
  EXPECT_EQ(ceres_fitter->options().loss, ceres::RobustLoss::huber);
  EXPECT_EQ(learning::make_fitter("newton", request)->name(), "newton");
}

TEST(RegisterSolvers, AnOptimizerMadeByNameRunsTheNamedAlgorithmWithTheCommonOptions) {
  register_solvers();
  control::PolicyOptimizerOptions common;
  common.max_evaluations = 40;
  const auto optimizer = control::make_optimizer("LD_MMA", common);
  EXPECT_EQ(optimizer->name(), "nlopt-LD_MMA");
  EXPECT_TRUE(optimizer->needs_derivative());
  EXPECT_EQ(optimizer->options().max_evaluations, 40);
  // The maximiser of -(u - 0.3)^2 on [-1, 1].
  control::ScalarObjective objective;
  objective.value = [](double u) { return -(u - 0.3) * (u - 0.3); };
  objective.value_and_derivative = [](double u, double& derivative) {
    derivative = -2.0 * (u - 0.3);
    return -(u - 0.3) * (u - 0.3);
  };
  EXPECT_NEAR(optimizer->maximize(objective, 1.0).rate_radps, 0.3, 1e-5);
}

TEST(RegisterSolvers, AnUnknownFitterListsTheRegisteredOnes) {
  register_solvers();
  try {
    learning::make_fitter("gauss-newton", {}, "control.fitter");
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(std::string(error.what()),
              "control.fitter = \"gauss-newton\": must be one of newton, ceres, ceres-huber, ceres-cauchy");
  }
}

}  // namespace
}  // namespace acda::solvers
