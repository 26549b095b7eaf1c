#include "acda/model/mobility.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/uq/distributions.hpp"

namespace acda::model {
namespace {

constexpr int kSamples = 20000;

TEST(DrawManeuver, SpeedIsUniformWithinItsBounds) {
  MobilityModel model;  // U[10, 15]
  Rng rng = make_stream(7, 1);
  double sum = 0.0, sum_squares = 0.0, lowest = 1e9, highest = -1e9;
  for (int i = 0; i < kSamples; ++i) {
    const double v = draw_maneuver(model, rng).speed_mps;
    sum += v;
    sum_squares += v * v;
    lowest = std::min(lowest, v);
    highest = std::max(highest, v);
  }
  const double mean = sum / kSamples;
  const double variance = (sum_squares - kSamples * mean * mean) / (kSamples - 1);
  // Uniform[a,b]: mean (a+b)/2, variance (b-a)^2/12, fourth central moment (b-a)^4/80.
  const double width = 5.0, true_variance = width * width / 12.0;
  const double mean_se = std::sqrt(true_variance / kSamples);
  const double variance_se =
      std::sqrt((std::pow(width, 4) / 80.0 - true_variance * true_variance) / kSamples);
  EXPECT_NEAR(mean, 12.5, 4.0 * mean_se);
  EXPECT_NEAR(variance, true_variance, 4.0 * variance_se);
  EXPECT_GE(lowest, 10.0);
  EXPECT_LE(highest, 15.0);
}

TEST(DrawManeuver, CurvatureIsNormalWithTheGivenMeanAndSpread) {
  MobilityModel model;
  model.curvature_mean_per_m = 0.002;
  Rng rng = make_stream(8, 1);
  double sum = 0.0, sum_squares = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double kappa = draw_maneuver(model, rng).curvature_per_m;
    sum += kappa;
    sum_squares += kappa * kappa;
  }
  const double mean = sum / kSamples;
  const double variance = (sum_squares - kSamples * mean * mean) / (kSamples - 1);
  const double sigma2 = 1e-4;
  EXPECT_NEAR(mean, 0.002, 4.0 * std::sqrt(sigma2 / kSamples));
  EXPECT_NEAR(variance, sigma2,
              4.0 * sigma2 * std::sqrt(2.0 / (kSamples - 1)));  // Var(s^2) = 2 sigma^4/(N-1)
}

TEST(ManeuverSchedule, SwitchesOnAStepWithProbabilityOneMinusExpOfMinusRateDelta) {
  MobilityModel model;  // rate 0.5 /s
  Rng rng = make_stream(9, 1);
  const int steps = 40000;
  const ManeuverSchedule schedule = sample_maneuver_schedule(model, steps, 1.0, rng);
  ASSERT_EQ(schedule.maneuvers.size(), static_cast<std::size_t>(steps));
  EXPECT_EQ(schedule.switched[0], 0);
  int switches = 0;
  for (int k = 1; k < steps; ++k) {
    switches += schedule.switched[k];
    if (!schedule.switched[k]) {
      EXPECT_EQ(schedule.maneuvers[k].speed_mps, schedule.maneuvers[k - 1].speed_mps);
      EXPECT_EQ(schedule.maneuvers[k].curvature_per_m, schedule.maneuvers[k - 1].curvature_per_m);
    }
  }
  // A Poisson process has at least one event in a step with probability 1 - exp(-lambda delta).
  const double p = 1.0 - std::exp(-0.5);
  const double fraction = static_cast<double>(switches) / (steps - 1);
  EXPECT_NEAR(fraction, p, 4.0 * std::sqrt(p * (1 - p) / (steps - 1)));
  EXPECT_NEAR(model.switch_probability_exact(1.0), p, 1e-15);
  EXPECT_DOUBLE_EQ(model.switch_probability(1.0), 0.5);  // eq. (21)'s first-order form
}

TEST(DrawManeuver, AFixedSpeedOrCurvatureIsDrawnAsItIs) {
  MobilityModel model;
  model.speed_min_mps = model.speed_max_mps = 12.0;
  model.curvature_std_per_m = 0.0;
  model.curvature_mean_per_m = 0.003;
  Rng rng = make_stream(3, 1);
  for (int i = 0; i < 10; ++i) {
    const Maneuver m = draw_maneuver(model, rng);
    EXPECT_EQ(m.speed_mps, 12.0);
    EXPECT_EQ(m.curvature_per_m, 0.003);
  }
}

TEST(ManeuverSchedule, ZeroRateNeverSwitches) {
  MobilityModel model;
  model.switch_rate_per_s = 0.0;
  Rng rng = make_stream(10, 1);
  const ManeuverSchedule schedule = sample_maneuver_schedule(model, 100, 1.0, rng);
  for (int k = 0; k < 100; ++k)
    EXPECT_EQ(schedule.switched[k], 0);
}

TEST(StepSmoothTurn, ZeroCurvatureFliesAStraightLineExactly) {
  for (MotionIntegrator integrator : {MotionIntegrator::kPaperEuler, MotionIntegrator::kExactArc}) {
    UavState state(1.0, -2.0, 0.0);
    const Maneuver straight{12.0, 0.0};
    for (int k = 1; k <= 100; ++k) {
      state = step_smooth_turn(state, straight, 1.0, integrator);
      EXPECT_EQ(state[kStateY], -2.0);
      EXPECT_EQ(state[kStateX], 1.0 + 12.0 * k);
      EXPECT_EQ(state[kStateHeading], 0.0);
    }
  }
}

TEST(StepSmoothTurn, ExactArcClosesACircleOfRadiusOneOverCurvature) {
  const Maneuver turn{12.0, 0.02};  // radius 50 m
  UavState state(0.0, 0.0, 0.3);
  const Eigen::Vector2d center = state.head<2>() + 50.0 * Eigen::Vector2d(-std::sin(0.3), std::cos(0.3));
  const int steps_per_lap = 1000;
  const double step_s = 2.0 * kPi * 50.0 / 12.0 / steps_per_lap;
  for (int k = 0; k < steps_per_lap; ++k) {
    state = step_smooth_turn(state, turn, step_s, MotionIntegrator::kExactArc);
    EXPECT_NEAR((state.head<2>() - center).norm(), 50.0, 1e-9);
  }
  EXPECT_NEAR(state[kStateX], 0.0, 1e-8);  // back at the start after one lap
  EXPECT_NEAR(state[kStateY], 0.0, 1e-8);
  EXPECT_NEAR(angle_difference(state[kStateHeading], 0.3), 0.0, 1e-10);
}

TEST(StepSmoothTurn, PaperEulerVisitsARegularPolygonInscribedInItsCircle) {
  // eq. (4) moves along chords of length v delta turning by omega delta: the vertices lie on a circle of
  // radius v delta / (2 sin(omega delta / 2)), which tends to 1/kappa as delta -> 0.
  const Maneuver turn{12.0, 0.02};
  const double step_s = 1.0, turn_per_step = 12.0 * 0.02;
  const double radius = 12.0 / (2.0 * std::sin(turn_per_step / 2.0));
  UavState state(0.0, 0.0, 0.0);
  // Centre: perpendicular to the first chord's midpoint, at distance radius cos(turn/2).
  const Eigen::Vector2d center(6.0, radius * std::cos(turn_per_step / 2.0));
  for (int k = 0; k < 200; ++k) {
    state = step_smooth_turn(state, turn, step_s);
    EXPECT_NEAR((state.head<2>() - center).norm(), radius, 1e-9);
  }
  EXPECT_NEAR(radius, 50.0, 0.25);
}

TEST(StepSmoothTurn, HeadingWrapsAcrossPiWithoutAJump) {
  UavState state(0.0, 0.0, 3.0);
  const Maneuver turn{10.0, 0.01};  // 0.1 rad per step
  for (int k = 0; k < 200; ++k) {
    const UavState next = step_smooth_turn(state, turn, 1.0);
    EXPECT_GT(next[kStateHeading], -kPi);
    EXPECT_LE(next[kStateHeading], kPi);
    EXPECT_NEAR(angle_difference(next[kStateHeading], state[kStateHeading]), 0.1, 1e-12);
    EXPECT_NEAR((next.head<2>() - state.head<2>()).norm(), 10.0, 1e-12);
    state = next;
  }
}

TEST(MobilityModel, RejectsBadValuesNamingTheField) {
  MobilityModel model;
  model.speed_min_mps = 16.0;
  EXPECT_EQ(testing_support::rejected_field([&] { model.validate("uav2.mobility."); }),
            "uav2.mobility.speed_min_mps");
  model = MobilityModel{};
  model.speed_max_mps = -1.0;
  EXPECT_THROW(model.validate(""), InvalidArgument);
  model = MobilityModel{};
  model.curvature_std_per_m = std::nan("");
  EXPECT_THROW(model.validate(""), InvalidArgument);
  model = MobilityModel{};
  model.switch_rate_per_s = -0.1;
  EXPECT_THROW(model.validate(""), InvalidArgument);
}

}  // namespace
}  // namespace acda::model

namespace acda::model {
namespace {

// A beta speed pdf on [10, 15] m/s (a = 2, b = 5: mean 10 + 5 * 2/7, variance 25 * 10 / (49 * 8)).
std::shared_ptr<const uq::Distribution> beta_speed() {
  return std::make_shared<uq::Beta>(2.0, 5.0, 10.0, 15.0);
}

TEST(MobilitySeam, WithoutItsOwnPdfsAModelIsTheUniformAndNormalOfItsFields) {
  const MobilityModel model;
  const uq::JointDistribution pdf = model.maneuver_distribution();
  EXPECT_EQ(pdf.marginal(0).describe(), "uniform:10,15");
  EXPECT_EQ(pdf.marginal(1).describe(), "normal:0,0.01");
  EXPECT_EQ(model.mean_speed_mps(), 12.5);
  EXPECT_DOUBLE_EQ(model.speed_variance(), 25.0 / 12.0);
  EXPECT_EQ(model.curvature_spread_per_m(), 0.01);
}

TEST(MobilitySeam, ABetaSpeedPdfIsWhatEveryDrawComesFrom) {
  MobilityModel model;
  model.speed_pdf = beta_speed();
  const double mean = 10.0 + 5.0 * 2.0 / 7.0, variance = 25.0 * 10.0 / (49.0 * 8.0);
  EXPECT_DOUBLE_EQ(model.mean_speed_mps(), mean);
  EXPECT_NEAR(model.speed_variance(), variance, 1e-12);
  EXPECT_EQ(model.maneuver_distribution().marginal(0).describe(), "beta:2,5,10,15");
  // Sample moments of the speeds of many drawn maneuvers, within 5 standard errors (the variance's from the
  // sample's fourth central moment): the draws come from the beta, not from U[10, 15] (mean 12.5).
  Rng rng = make_stream(7, 0);
  const int n = 40000;
  std::vector<double> speeds;
  for (int i = 0; i < n; ++i) {
    const Maneuver m = draw_maneuver(model, rng);
    ASSERT_GE(m.speed_mps, 10.0);
    ASSERT_LE(m.speed_mps, 15.0);
    speeds.push_back(m.speed_mps);
  }
  double sample_mean = 0.0;
  for (const double v : speeds)
    sample_mean += v / n;
  double m2 = 0.0, m4 = 0.0;
  for (const double v : speeds) {
    m2 += (v - sample_mean) * (v - sample_mean) / n;
    m4 += std::pow(v - sample_mean, 4) / n;
  }
  EXPECT_NEAR(sample_mean, mean, 5.0 * std::sqrt(variance / n));
  EXPECT_NEAR(m2, variance, 5.0 * std::sqrt((m4 - m2 * m2) / n));
}

TEST(MobilitySeam, AScheduleDrawsItsManeuversFromTheModelsPdfs) {
  MobilityModel model;
  model.speed_pdf = std::make_shared<uq::Uniform>(20.0, 20.5);
  Rng rng = make_stream(3, 0);
  const ManeuverSchedule schedule = sample_maneuver_schedule(model, 200, 1.0, rng);
  for (const Maneuver& m : schedule.maneuvers) {
    EXPECT_GE(m.speed_mps, 20.0);
    EXPECT_LE(m.speed_mps, 20.5);
  }
}

TEST(MobilitySeam, ASpeedPdfReachingBelowZeroIsRefused) {
  MobilityModel model;
  model.speed_pdf = std::make_shared<uq::Normal>(12.0, 2.0);
  EXPECT_THROW(model.validate("uav2.mobility."), InvalidArgument);
  model.speed_pdf = beta_speed();
  EXPECT_NO_THROW(model.validate("uav2.mobility."));
}

}  // namespace
}  // namespace acda::model
