// The maneuver processes: smooth-turn is the paper's schedule itself; gauss-markov's moments, correlation
// and support against their closed forms over a long schedule; the registry's refusals.
#include "acda/model/maneuver_process.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"

namespace acda::model {
namespace {

struct Moments {
  double mean = 0.0, variance = 0.0, lag1_correlation = 0.0;
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  const double n = static_cast<double>(x.size());
  for (double v : x)
    m.mean += v / n;
  double lag = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    m.variance += (x[k] - m.mean) * (x[k] - m.mean) / n;
    if (k > 0)
      lag += (x[k] - m.mean) * (x[k - 1] - m.mean) / (n - 1.0);
  }
  m.lag1_correlation = lag / m.variance;
  return m;
}

TEST(ManeuverProcess, SmoothTurnIsThePapersSchedule) {
  const MobilityModel mobility;
  Rng a = make_stream(7, 0), b = make_stream(7, 0);
  const ManeuverSchedule process = SmoothTurnProcess().sample(mobility, 500, 1.0, a);
  const ManeuverSchedule paper = sample_maneuver_schedule(mobility, 500, 1.0, b);
  ASSERT_EQ(process.maneuvers.size(), 500u);
  for (std::size_t k = 0; k < 500; ++k) {
    EXPECT_EQ(process.maneuvers[k].speed_mps, paper.maneuvers[k].speed_mps) << k;
    EXPECT_EQ(process.maneuvers[k].curvature_per_m, paper.maneuvers[k].curvature_per_m) << k;
    EXPECT_EQ(process.switched[k], paper.switched[k]) << k;
  }
}

// An AR(1) of correlation a over n steps: the sample mean's variance is sigma^2 / n (1 + a) / (1 - a), the
// sample variance's 2 sigma^4 / n (1 + a^2) / (1 - a^2), the lag-1 correlation's (1 - a^2) / n; each
// checked within 5 of its standard deviations.
TEST(ManeuverProcess, GaussMarkovHasThePdfsMomentsAndTheSwitchRatesCorrelation) {
  MobilityModel mobility;  // curvature N(0, 0.01^2), lambda 0.5 /s
  const double step_s = 1.0, a = std::exp(-mobility.switch_rate_per_s * step_s);
  constexpr int kSteps = 200000;
  Rng rng = make_stream(3, 0);
  const ManeuverSchedule schedule = GaussMarkovProcess().sample(mobility, kSteps, step_s, rng);
  std::vector<double> curvature, speed;
  for (const Maneuver& m : schedule.maneuvers) {
    curvature.push_back(m.curvature_per_m);
    speed.push_back(m.speed_mps);
  }
  const double n = kSteps, sigma2 = 1e-4;
  const Moments c = moments(curvature);
  EXPECT_NEAR(c.mean, 0.0, 5.0 * std::sqrt(sigma2 / n * (1.0 + a) / (1.0 - a)));
  EXPECT_NEAR(c.variance, sigma2, 5.0 * std::sqrt(2.0 * sigma2 * sigma2 / n * (1.0 + a * a) / (1.0 - a * a)));
  EXPECT_NEAR(c.lag1_correlation, a, 5.0 * std::sqrt((1.0 - a * a) / n));
  // Speed: N(12.5, 25/12) clamped into U[10, 15]'s support, +-c sigma with c = 2.5 / sqrt(25/12): the mean
  // stays (symmetric), the variance is the clamped normal's, sigma^2 (1 - 2 Q - 2 c phi(c) + 2 c^2 Q).
  const Moments s = moments(speed);
  const double speed_var = 25.0 / 12.0, cut = 2.5 / std::sqrt(speed_var);
  const double tail = 0.5 * std::erfc(cut / std::sqrt(2.0)),
               density = std::exp(-0.5 * cut * cut) / std::sqrt(2.0 * 3.14159265358979323846);
  const double clamped_var = speed_var * (1.0 - 2.0 * tail - 2.0 * cut * density + 2.0 * cut * cut * tail);
  EXPECT_NEAR(s.mean, 12.5, 5.0 * std::sqrt(clamped_var / n * (1.0 + a) / (1.0 - a)));
  EXPECT_NEAR(s.variance, clamped_var,
              5.0 * std::sqrt(2.0 * speed_var * speed_var / n * (1.0 + a * a) / (1.0 - a * a)));
  for (double v : speed) {
    ASSERT_GE(v, 10.0);
    ASSERT_LE(v, 15.0);
  }
  for (char switched : schedule.switched)
    ASSERT_EQ(switched, 0);  // it drifts, it never switches
}

TEST(ManeuverProcess, GaussMarkovKeepsABetaSpeedInItsSupport) {
  MobilityModel mobility;
  mobility.speed_pdf = std::make_shared<const uq::Beta>(2.0, 5.0, 10.0, 15.0);
  Rng rng = make_stream(5, 0);
  for (const Maneuver& m : GaussMarkovProcess().sample(mobility, 5000, 1.0, rng).maneuvers) {
    ASSERT_GE(m.speed_mps, 10.0);
    ASSERT_LE(m.speed_mps, 15.0);
  }
  EXPECT_TRUE(GaussMarkovProcess().sample(mobility, 0, 1.0, rng).maneuvers.empty());
}

TEST(ManeuverProcess, TheRegistryMakesTheLibrarysAndRefusesUnknownAndSecondNames) {
  EXPECT_EQ(make_maneuver_process("uav1.mobility.process", "smooth-turn")->name(), "smooth-turn");
  EXPECT_EQ(make_maneuver_process("uav1.mobility.process", "gauss-markov")->name(), "gauss-markov");
  try {
    make_maneuver_process("uav1.mobility.process", "levy");
    FAIL() << "an unknown name was made";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "uav1.mobility.process");
    EXPECT_NE(std::string(error.what()).find("smooth-turn, gauss-markov"), std::string::npos) << error.what();
  }
  EXPECT_THROW(maneuver_process_registry().add("smooth-turn", "again",
                                               [] { return std::make_shared<const SmoothTurnProcess>(); }),
               InvalidArgument);
  if (!maneuver_process_registry().contains("test-null"))
    maneuver_process_registry().add("test-null", "makes none",
                                    [] { return std::shared_ptr<const ManeuverProcess>(); });
  EXPECT_THROW(make_maneuver_process("uav2.mobility.process", "test-null"), InvalidArgument);
}

}  // namespace
}  // namespace acda::model
