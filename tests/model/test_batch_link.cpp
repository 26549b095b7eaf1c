// The batch RSSI of a particle cloud against rssi_dbm point by point: random geometries (bearings all round,
// headings across +-pi, distances below the clamp), coincident positions, the array factor's removable
// singularity, the element counts at both ends of their range, on every kernel this CPU runs; an empty
// batch; the AVX2 loops against the portable loops with the same cos and log, bit for bit. The 3-D batch
// against pan_tilt.hpp's rssi_dbm: random geometries with shifts and the other end's axis or its best gain,
// a position straight above, a coincident one, a NaN, a null antenna.
#include "acda/model/batch_link.hpp"

#include "../../lib/src/model/batch_link_constants.hpp"

#include "acda/error.hpp"
#include "acda/model/angles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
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
                        double remote_heading, const Cloud& cloud) {
  std::vector<double> out(cloud.x.size());
  batch_rssi_dbm(link, local, remote, remote_heading, cloud.x.data(), cloud.y.data(), out.data(),
                 static_cast<std::ptrdiff_t>(out.size()));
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
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d position(100.0 * angle(rng), 100.0 * angle(rng));
    const LinkEnd local{position, angle(rng), &local_antenna};
    remote_antenna.pattern.element_count = 4 + trial % 8;  // other shapes too
    expect_as_rssi_dbm(link, local, remote_antenna, angle(rng), random_cloud(rng, 1 + 97 * trial, position));
  }
}

TEST(BatchLink, CoincidentPositionsAndTheSingularPhaseEqualRssiDbm) {
  const LinkBudget link;
  const AntennaInEnvironment antenna{AntennaPattern{}, 0.0};
  const LinkEnd local{Eigen::Vector2d(5.0, -3.0), 0.7, &antenna};
  expect_as_rssi_dbm(link, local, antenna, -2.0, Cloud{{5.0, 6.0}, {-3.0, -3.0}});
  // sin(psi / 2) = 0 where psi / 2 = 2 pi d (cos a - 1) / 2 - pi / (2 n) = -pi: with n = 2 and d = 0.375
  // wavelengths, at cos a = -1 (the remote straight behind the antenna).
  AntennaInEnvironment quarter{AntennaPattern{}, 0.0};
  quarter.pattern.element_count = 2;
  quarter.pattern.element_spacing_wavelengths = 0.375;
  const LinkEnd facing{Eigen::Vector2d(0.0, 0.0), kPi, &quarter};  // the remote straight behind: cos a = -1
  expect_as_rssi_dbm(link, facing, quarter, 0.0, Cloud{{50.0, 60.0}, {0.0, 1.0}});
}

/// batch_rssi_dbm_3d against rssi_dbm (3-D) at each (x, y, altitude): the other antenna along `axis`, or
/// pointed back at its best gain.
void expect_as_rssi_dbm_3d(const LinkBudget& link, const LinkEnd3d& own, const PanTiltAntenna& other,
                           const std::optional<Pointing>& axis, const Cloud& cloud, double altitude_m) {
  std::vector<double> out(cloud.x.size());
  batch_rssi_dbm_3d(link, own, other.pattern, axis, cloud.x.data(), cloud.y.data(), altitude_m, out.data(),
                    static_cast<std::ptrdiff_t>(out.size()));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Vector3d there(cloud.x[i], cloud.y[i], altitude_m);
    const Pointing other_axis = axis ? *axis : direction_to(there, own.position_m);
    const double expected = rssi_dbm(link, own, {there, other_axis, &other});
    if (std::isnan(expected)) {
      EXPECT_TRUE(std::isnan(out[i])) << i;
      continue;
    }
    EXPECT_NEAR(out[i], expected, 1e-9 * std::max(1.0, std::abs(expected))) << i;
  }
}

TEST(BatchLink, In3dEqualsRssiDbmPointByPoint) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi), tilt(-1.2, 1.2), height(-60.0, 60.0);
  const LinkBudget link;
  PanTiltAntenna own, other;  // the other end's shift is in its axis
  for (int trial = 0; trial < 20; ++trial) {
    own.azimuth_shift_rad = 0.3 * angle(rng) / kPi;
    own.elevation_shift_rad = 0.1 * angle(rng) / kPi;
    other.pattern.element_count = 4 + trial % 8;
    const Eigen::Vector3d position(100.0 * angle(rng), 100.0 * angle(rng), 100.0);
    const LinkEnd3d end{position, {angle(rng), tilt(rng)}, &own};
    const Cloud cloud = random_cloud(rng, 1 + 97 * trial, position.head<2>());
    const double altitude = 100.0 + height(rng);
    expect_as_rssi_dbm_3d(link, end, other, Pointing{angle(rng), tilt(rng)}, cloud, altitude);
    expect_as_rssi_dbm_3d(link, end, other, std::nullopt, cloud, altitude);
  }
}

TEST(BatchLink, In3dAboveCoincidentAndNanPositionsAreRssiDbms) {
  const LinkBudget link;
  PanTiltAntenna own;
  own.azimuth_shift_rad = 0.2;
  own.elevation_shift_rad = -0.05;
  const LinkEnd3d end{Eigen::Vector3d(5.0, -3.0, 100.0), {0.7, 0.4}, &own};
  const Cloud cloud{{5.0, 5.0, NAN}, {-3.0, -3.0, 1.0}};  // straight above (or level with it), NaN
  const PanTiltAntenna other;                             // its shift is in its axis
  for (double altitude : {130.0, 100.0})
    expect_as_rssi_dbm_3d(link, end, other, Pointing{-2.0, -0.3}, cloud, altitude);
  std::vector<double> out(1);
  EXPECT_THROW(batch_rssi_dbm_3d(link, {end.position_m, end.axis, nullptr}, own.pattern, std::nullopt,
                                 cloud.x.data(), cloud.y.data(), 100.0, out.data(), 1),
               InvalidArgument);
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
    expect_as_rssi_dbm(link, local, antenna, -1.0, random_cloud(rng, 500, local.position_m));
  }
}

TEST(BatchLink, EqualsRssiDbmOnEveryKernel) {
  std::mt19937_64 rng(5);
  const LinkBudget link;
  const AntennaInEnvironment local_antenna{AntennaPattern{}, 0.3}, remote_antenna{AntennaPattern{}, -0.2};
  const LinkEnd local{Eigen::Vector2d(-20.0, 7.0), 2.5, &local_antenna};
  Cloud cloud = random_cloud(rng, 1000, local.position_m);
  cloud.x[600] = local.position_m.x();  // a coincident position past the first block
  cloud.y[600] = local.position_m.y();
  for (const auto kernel : {uq::BatchMathKernel::kScalar, uq::BatchMathKernel::kSse2,
                            uq::BatchMathKernel::kAvx2, uq::BatchMathKernel::kAvx512}) {
    if (!uq::batch_math_supported(kernel))
      continue;
    std::vector<double> out(cloud.x.size());
    batch_rssi_dbm(kernel, link, local, remote_antenna, -1.2, cloud.x.data(), cloud.y.data(), out.data(),
                   static_cast<std::ptrdiff_t>(out.size()));
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double expected =
          rssi_dbm(link, local, {Eigen::Vector2d(cloud.x[i], cloud.y[i]), -1.2, &remote_antenna});
      EXPECT_NEAR(out[i], expected, 1e-9 * std::max(1.0, std::abs(expected))) << uq::to_string(kernel) << i;
    }
  }
}

// Where it is built, BatchMathKernel::kAvx2 runs the loops compiled for AVX2; they round as the portable
// loops do with the AVX2 kernel's cos and log.
TEST(BatchLink, TheAvx2LoopsGiveThePortableLoopsBits) {
  if (!uq::batch_math_supported(uq::BatchMathKernel::kAvx2))
    GTEST_SKIP() << "no AVX2 kernel on this CPU or in this build";
  std::mt19937_64 rng(9);
  const LinkBudget link;
  AntennaInEnvironment local_antenna{AntennaPattern{}, 0.3}, remote_antenna{AntennaPattern{}, -0.2};
  for (const int n : {1, 3, 8, 40}) {
    local_antenna.pattern.element_count = n;
    const LinkEnd local{Eigen::Vector2d(4.0, -9.0), -3.0, &local_antenna};
    const Cloud cloud = random_cloud(rng, 777, local.position_m);  // three blocks and a tail
    const auto count = static_cast<std::ptrdiff_t>(cloud.x.size());
    std::vector<double> wide(cloud.x.size()), portable(cloud.x.size());
    batch_rssi_dbm(uq::BatchMathKernel::kAvx2, link, local, remote_antenna, 0.4, cloud.x.data(),
                   cloud.y.data(), wide.data(), count);
    const auto with_avx2 = [](auto map) {
      return [map](const double* in, double* out, std::ptrdiff_t size) {
        map(uq::BatchMathKernel::kAvx2, in, out, size);
      };
    };
    const std::ptrdiff_t coincident =
        detail::rssi_blocks(detail::rssi_constants(link, local, remote_antenna, 0.4), cloud.x.data(),
                            cloud.y.data(), portable.data(), count,
                            with_avx2([](uq::BatchMathKernel k, const double* in, double* out,
                                         std::ptrdiff_t size) { uq::batch_cos(k, in, out, size); }),
                            with_avx2([](uq::BatchMathKernel k, const double* in, double* out,
                                         std::ptrdiff_t size) { uq::batch_log(k, in, out, size); }));
    ASSERT_EQ(coincident, 0);
    for (std::size_t i = 0; i < wide.size(); ++i)
      ASSERT_EQ(wide[i], portable[i]) << "n " << n << ", position " << i;
  }
}

TEST(BatchLink, RefusesAKernelThatIsNotThere) {
  const LinkBudget link;
  const AntennaInEnvironment antenna{AntennaPattern{}, 0.0};
  double out = 0.0;
  const double x = 10.0, y = 0.0;
  EXPECT_THROW(batch_rssi_dbm(static_cast<uq::BatchMathKernel>(99), link,
                              {Eigen::Vector2d::Zero(), 0.0, &antenna}, antenna, 0.0, &x, &y, &out, 1),
               InvalidArgument);
}

TEST(BatchLink, AnEmptyBatchWritesNothing) {
  const LinkBudget link;
  const AntennaInEnvironment antenna{AntennaPattern{}, 0.0};
  double out = 42.0;
  batch_rssi_dbm(link, {Eigen::Vector2d::Zero(), 0.0, &antenna}, antenna, 0.0, nullptr, nullptr, &out, 0);
  EXPECT_EQ(out, 42.0);
}

}  // namespace
}  // namespace acda::model
