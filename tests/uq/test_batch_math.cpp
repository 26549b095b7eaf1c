// Vectorised cos / sin / log / exp (batch_math.hpp): every kernel this CPU runs is within SLEEF's 1.0 ULP of
// a long double reference on ordinary, large, tiny and special arguments, at every tail length, in place
// too; log and exp keep the C library's special values.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "acda/error.hpp"
#include "acda/random.hpp"
#include "acda/uq/batch_math.hpp"
#include "acda/uq/distribution.hpp"

namespace acda::uq {
namespace {

constexpr BatchMathKernel kKernels[] = {BatchMathKernel::kScalar, BatchMathKernel::kSse2,
                                        BatchMathKernel::kAvx2, BatchMathKernel::kAvx512};

std::vector<double> test_angles() {
  std::vector<double> angles = {0.0,
                                -0.0,
                                1e-300,
                                -1e-20,
                                1e-8,
                                0.3,
                                1.5707963267948966,
                                3.14159265358979,
                                -2.5,
                                6.283185307179586,
                                100.0,
                                -12345.678,
                                1e6,
                                1e15,
                                -1e22,
                                1e300,
                                std::numeric_limits<double>::denorm_min()};
  Rng rng = make_stream(3, 0);
  for (int i = 0; i < 300; ++i)
    angles.push_back(40.0 * (open_unit_uniform(rng) - 0.5));
  return angles;
}

/// |value - reference| in units in the last place of the double nearest the reference.
double ulp_error(double value, long double reference) {
  const double nearest = static_cast<double>(reference);
  const double ulp =
      std::nextafter(std::abs(nearest), std::numeric_limits<double>::infinity()) - std::abs(nearest);
  return static_cast<double>(std::abs(static_cast<long double>(value) - reference)) / ulp;
}

TEST(BatchMath, TheKernelInUseIsSupportedAndScalarAlwaysIs) {
  EXPECT_TRUE(batch_math_supported(batch_math_kernel()));
  EXPECT_TRUE(batch_math_supported(BatchMathKernel::kScalar));
  std::printf("batch math kernel: %s\n", to_string(batch_math_kernel()));
}

TEST(BatchMath, EveryKernelIsWithinOneUlpOfALongDoubleReference) {
  const std::vector<double> angles = test_angles();
  const auto count = static_cast<std::ptrdiff_t>(angles.size());
  for (BatchMathKernel kernel : kKernels) {
    if (!batch_math_supported(kernel))
      continue;
    SCOPED_TRACE(to_string(kernel));
    std::vector<double> c(angles.size()), s(angles.size()), s2(angles.size()), c2(angles.size());
    batch_cos(kernel, angles.data(), c.data(), count);
    batch_sin(kernel, angles.data(), s.data(), count);
    batch_sincos(kernel, angles.data(), s2.data(), c2.data(), count);
    for (size_t i = 0; i < angles.size(); ++i) {
      const long double a = angles[i];
      EXPECT_LE(ulp_error(c[i], std::cos(a)), 1.0) << "cos(" << angles[i] << ")";
      EXPECT_LE(ulp_error(s[i], std::sin(a)), 1.0) << "sin(" << angles[i] << ")";
      EXPECT_LE(ulp_error(c2[i], std::cos(a)), 1.0) << "sincos(" << angles[i] << ")";
      EXPECT_LE(ulp_error(s2[i], std::sin(a)), 1.0) << "sincos(" << angles[i] << ")";
    }
  }
}

TEST(BatchMath, LogAndExpAreWithinOneUlpOfALongDoubleReference) {
  std::vector<double> positives = {std::numeric_limits<double>::denorm_min(),
                                   1e-300,
                                   1e-20,
                                   0.5,
                                   1.0,
                                   1.0 + 1e-15,
                                   2.0,
                                   10.0,
                                   1e20,
                                   1e300};
  std::vector<double> exponents = {-700.0, -300.0, -1.0, -1e-12, 0.0, 1e-12, 0.5, 1.0, 30.0, 700.0};
  Rng rng = make_stream(4, 0);
  for (int i = 0; i < 300; ++i) {
    positives.push_back(std::exp(80.0 * (open_unit_uniform(rng) - 0.5)));
    exponents.push_back(60.0 * (open_unit_uniform(rng) - 0.5));
  }
  for (BatchMathKernel kernel : kKernels) {
    if (!batch_math_supported(kernel))
      continue;
    SCOPED_TRACE(to_string(kernel));
    std::vector<double> logs(positives.size()), exps(exponents.size());
    batch_log(kernel, positives.data(), logs.data(), static_cast<std::ptrdiff_t>(positives.size()));
    batch_exp(kernel, exponents.data(), exps.data(), static_cast<std::ptrdiff_t>(exponents.size()));
    for (size_t i = 0; i < positives.size(); ++i)
      EXPECT_LE(ulp_error(logs[i], std::log(static_cast<long double>(positives[i]))), 1.0)
          << "log(" << positives[i] << ")";
    for (size_t i = 0; i < exponents.size(); ++i)
      EXPECT_LE(ulp_error(exps[i], std::exp(static_cast<long double>(exponents[i]))), 1.0)
          << "exp(" << exponents[i] << ")";
  }
}

TEST(BatchMath, LogAndExpKeepTheCLibrarysSpecialValues) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double log_in[] = {0.0, -0.0, -1.0, kInf, nan};
  const double exp_in[] = {-kInf, -800.0, 800.0, kInf, nan};
  for (BatchMathKernel kernel : kKernels) {
    if (!batch_math_supported(kernel))
      continue;
    SCOPED_TRACE(to_string(kernel));
    double logs[5], exps[5];
    batch_log(kernel, log_in, logs, 5);
    batch_exp(kernel, exp_in, exps, 5);
    EXPECT_EQ(logs[0], -kInf);
    EXPECT_EQ(logs[1], -kInf);
    EXPECT_TRUE(std::isnan(logs[2]));
    EXPECT_EQ(logs[3], kInf);
    EXPECT_TRUE(std::isnan(logs[4]));
    EXPECT_EQ(exps[0], 0.0);
    EXPECT_EQ(exps[1], 0.0);  // underflow
    EXPECT_EQ(exps[2], kInf);
    EXPECT_EQ(exps[3], kInf);
    EXPECT_TRUE(std::isnan(exps[4]));
  }
}

TEST(BatchMath, EveryTailLengthAndInPlaceGiveTheSameValues) {
  std::vector<double> angles(19);
  for (size_t i = 0; i < angles.size(); ++i)
    angles[i] = 0.37 * static_cast<double>(i) - 2.0;
  for (BatchMathKernel kernel : kKernels) {
    if (!batch_math_supported(kernel))
      continue;
    SCOPED_TRACE(to_string(kernel));
    std::vector<double> all(angles.size());
    batch_cos(kernel, angles.data(), all.data(), static_cast<std::ptrdiff_t>(angles.size()));
    for (std::ptrdiff_t n = 0; n <= static_cast<std::ptrdiff_t>(angles.size()); ++n) {
      std::vector<double> out(angles.size() + 1, -7.0), in_place(angles.begin(), angles.end());
      batch_cos(kernel, angles.data(), out.data(), n);
      batch_cos(kernel, in_place.data(), in_place.data(), n);
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        EXPECT_EQ(out[static_cast<size_t>(i)], all[static_cast<size_t>(i)]);
        EXPECT_EQ(in_place[static_cast<size_t>(i)], all[static_cast<size_t>(i)]);
      }
      EXPECT_EQ(out[static_cast<size_t>(n)], -7.0) << "wrote past the end at n = " << n;
    }
  }
}

TEST(BatchMath, NanAndInfinityGiveNan) {
  const double special[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};
  for (BatchMathKernel kernel : kKernels) {
    if (!batch_math_supported(kernel))
      continue;
    double c[3], s[3];
    batch_sincos(kernel, special, s, c, 3);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(std::isnan(c[i])) << to_string(kernel);
      EXPECT_TRUE(std::isnan(s[i])) << to_string(kernel);
    }
  }
}

TEST(BatchMath, AnUnsupportedKernelIsRejected) {
  for (BatchMathKernel kernel : kKernels) {
    double x = 0.5, y = 0.0;
    if (!batch_math_supported(kernel)) {
      EXPECT_THROW(batch_cos(kernel, &x, &y, 1), InvalidArgument);
    }
  }
}

}  // namespace
}  // namespace acda::uq
