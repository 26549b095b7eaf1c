// The batch RSSI of a particle cloud against rssi_dbm point by point: random geometries (bearings all round,
// headings across +-pi, distances below the clamp), coincident positions, the array factor's removable
// singularity, the element counts at both ends of their range; an empty batch; scratch arrays that shrink
// and grow between calls.
#include "acda/model/batch_link.hpp"

#include "acda/model/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace acda::model {
namespace {

struct Cloud {
  std::vector<double> x, y;
};

Cloud random_cloud(std::mt19937_64& rng, int count, const Eigen::Vector2d& centre) {
  std::uniform_real_distribution<double> bearing(-kPi, kPi), distance(0.0, 400.0);
  Cloud cloud;
  for (int i = 0; i < count; ++i) {
    const double b = bearing(rng), d = i % 10 == 0 ? 0.3 * distance(rng) / 400.0 : distance(rng);
    cloud.x.push_back(centre.x() + d * std::cos(b));
    cloud.y.push_back(centre.y() + d * std::sin(b));
  }
  return cloud;
}

void expect_as_rssi_dbm(const LinkBudget& link, const LinkEnd& local, const AntennaInEnvironment& remote,
                        double remote_heading, const Cloud& cloud, BatchLinkScratch& scratch) {
  std::vector<double> out(cloud.x.size());
  batch_rssi_dbm(link, local, remote, remote_heading, cloud.x.data(), cloud.y.data(), out.data(),
                 static_cast<std::ptrdiff_t>(out.size()), scratch);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double expected =
        rssi_dbm(link, local, {Eigen::Vector2d(cloud.x[i], cloud.y[i]), remote_heading, &remote});
    EXPECT_NEAR(out[i], expected, 1e-9 * std::max(1.0, std::abs(expected))) << i;
  }
}

TEST(BatchLink, EqualsRssiDbmPointByPoint) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const LinkBudget link;
  AntennaInEnvironment local_antenna{AntennaPattern{}, 0.3}, remote_antenna{AntennaPattern{}, -0.2};
  BatchLinkScratch scratch;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d position(100.0 * angle(rng), 100.0 * angle(rng));
    const LinkEnd local{position, angle(rng), &local_antenna};
    remote_antenna.pattern.element_count = 4 + trial % 8;  // other shapes too
    expect_as_rssi_dbm(link, local, remote_antenna, angle(rng), random_cloud(rng, 1 + 97 * trial, position),
                       scratch);
  }
}

TEST(BatchLink, CoincidentPositionsAndTheSingularPhaseEqualRssiDbm) {
  const LinkBudget link;
  const AntennaInEnvironment antenna{AntennaPattern{}, 0.0};
  const LinkEnd local{Eigen::Vector2d(5.0, -3.0), 0.7, &antenna};
  BatchLinkScratch scratch;
  expect_as_rssi_dbm(link, local, antenna, -2.0, Cloud{{5.0, 6.0}, {-3.0, -3.0}}, scratch);
  // sin(psi / 2) = 0 where psi / 2 = 2 pi d (cos a - 1) / 2 - pi / (2 n) = -pi: with n = 2 and d = 0.375
  // wavelengths, at cos a = -1 (the remote straight behind the antenna).
  AntennaInEnvironment quarter{AntennaPattern{}, 0.0};
  quarter.pattern.element_count = 2;
  quarter.pattern.element_spacing_wavelengths = 0.375;
  const LinkEnd facing{Eigen::Vector2d(0.0, 0.0), kPi, &quarter};  // the remote straight behind: cos a = -1
  expect_as_rssi_dbm(link, facing, quarter, 0.0, Cloud{{50.0, 60.0}, {0.0, 1.0}}, scratch);
}

// The Chebyshev recurrence of the array factor at its shortest (n = 1: no step) and longest (n = 256: its
// rounding grows as n^2, within the tolerance's 1e-9).
TEST(BatchLink, EqualsRssiDbmAtTheEndsOfTheElementCountRange) {
  std::mt19937_64 rng(11);
  const LinkBudget link;
  for (const int n : {1, 2, 256}) {
    AntennaInEnvironment antenna{AntennaPattern{}, 0.1};
    antenna.pattern.element_count = n;
    const LinkEnd local{Eigen::Vector2d(3.0, 4.0), 0.5, &antenna};
    BatchLinkScratch scratch;
    expect_as_rssi_dbm(link, local, antenna, -1.0, random_cloud(rng, 500, local.position_m), scratch);
  }
}

TEST(BatchLink, AnEmptyBatchWritesNothing) {
  const LinkBudget link;
  const AntennaInEnvironment antenna{AntennaPattern{}, 0.0};
  BatchLinkScratch scratch;
  double out = 42.0;
  batch_rssi_dbm(link, {Eigen::Vector2d::Zero(), 0.0, &antenna}, antenna, 0.0, nullptr, nullptr, &out, 0,
                 scratch);
  EXPECT_EQ(out, 42.0);
}

}  // namespace
}  // namespace acda::model
