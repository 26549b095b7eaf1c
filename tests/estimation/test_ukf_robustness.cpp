// Numeric trouble is recovered and counted, never a crash or a NaN: a covariance that is not positive
// definite (or not finite), NaN and Inf measurements, a process that returns NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/estimation/measurement_models.hpp"
#include "acda/estimation/smooth_turn_process.hpp"
#include "acda/estimation/ukf.hpp"

namespace acda::estimation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool positive_definite(const Matrix<3>& p) {
  return Eigen::LLT<Matrix<3>>(p).info() == Eigen::Success;
}

UnscentedKalmanFilter<3> filter_at(const Matrix<3>& covariance) {
  UnscentedKalmanFilter<3> filter({}, uav_state_angles());
  filter.initialize(Vector<3>(0.0, 0.0, 3.1), covariance);
  return filter;
}

const SmoothTurnProcess kTurn{{12.0, 0.01}, 1.0, model::MotionIntegrator::kPaperEuler};
const Matrix<3> kQ = ProcessNoise{}.covariance();

TEST(UkfRobustness, IndefiniteCovarianceIsRepairedAndCounted) {
  UnscentedKalmanFilter<3> filter = filter_at(Vector<3>(1.0, -0.5, 0.01).asDiagonal());
  filter.predict(kTurn, kQ);
  EXPECT_TRUE(filter.mean().allFinite());
  EXPECT_TRUE(positive_definite(filter.covariance()));
  EXPECT_EQ(filter.summary().covariance_repairs + filter.summary().covariance_resets, 1);
}

TEST(UkfRobustness, SlightlyIndefiniteCovarianceIsRepairedByJitter) {
  Matrix<3> p = Matrix<3>::Ones();  // rank one: the Cholesky of a positive semidefinite matrix may fail
  p(2, 2) = 1.0 - 1e-13;
  UnscentedKalmanFilter<3> filter = filter_at(p);
  filter.predict(kTurn, kQ);
  EXPECT_TRUE(positive_definite(filter.covariance()));
  EXPECT_TRUE(filter.mean().allFinite());
}

TEST(UkfRobustness, NonFiniteCovarianceIsResetToTheFloor) {
  Matrix<3> p = Matrix<3>::Identity();
  p(0, 1) = kNan;
  UnscentedKalmanFilter<3> filter = filter_at(p);
  filter.predict(kTurn, kQ);
  EXPECT_EQ(filter.summary().covariance_resets, 1);
  EXPECT_TRUE(filter.covariance().allFinite());
  EXPECT_TRUE(positive_definite(filter.covariance()));
}

TEST(UkfRobustness, NanAndInfMeasurementsAreRejectedAndCounted) {
  UnscentedKalmanFilter<3> filter = filter_at(Matrix<3>::Identity());
  const GpsMeasurement<3> gps{1.0};
  const Vector<3> before = filter.mean();
  EXPECT_FALSE(filter.update(gps, Vector<2>(kNan, 0.0)).accepted);
  EXPECT_FALSE(filter.update(gps, Vector<2>(0.0, kInf)).accepted);
  EXPECT_FALSE(filter.update(gps, Vector<2>(-kInf, kNan)).accepted);
  EXPECT_EQ(filter.summary().rejected_measurements, 3);
  EXPECT_EQ(filter.summary().updates, 0);
  EXPECT_EQ(filter.mean(), before);
  EXPECT_TRUE(filter.update(gps, Vector<2>(0.5, 0.5)).accepted);
  EXPECT_EQ(filter.summary().updates, 1);
}

TEST(UkfRobustness, ProcessReturningNanKeepsThePriorAndCounts) {
  UnscentedKalmanFilter<3> filter = filter_at(Matrix<3>::Identity());
  filter.predict([](const Vector<3>&) { return Vector<3>::Constant(kNan); }, kQ);
  EXPECT_EQ(filter.summary().nonfinite_predictions, 1);
  EXPECT_TRUE(filter.mean().allFinite());
  EXPECT_TRUE(positive_definite(filter.covariance()));
}

TEST(UkfRobustness, OptionsOutOfRangeNameTheField) {
  UkfOptions options;
  options.covariance_floor = -1.0;
  EXPECT_EQ(testing_support::rejected_field([&] { UnscentedKalmanFilter<3> filter(options); }),
            "ukf.covariance_floor");
}

}  // namespace
}  // namespace acda::estimation
