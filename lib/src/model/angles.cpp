#include "acda/model/angles.hpp"

#include <cmath>

#include "acda/uq/batch_math.hpp"
#include "angles_kernel.hpp"

namespace acda::model {

static_assert(detail::kPiForWraps == kPi);

double wrap_angle(double angle_rad) {
  if (angle_rad > -kPi && angle_rad <= kPi)
    return angle_rad;
  // remainder() gives a result in [-pi, pi] exactly (no drift for large arguments); map -pi to +pi.
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);
  if (wrapped <= -kPi)
    wrapped += 2.0 * kPi;
  return wrapped;
}

void wrap_angles(double* angles_rad, std::ptrdiff_t count) {
  // Within a turn, remainder(a, 2 pi) is a -+ 2 pi, and that subtraction is exact (Sterbenz): the same bits.
  static const bool avx2 = uq::batch_math_supported(uq::BatchMathKernel::kAvx2);  // the CPU has AVX2
  if (avx2 ? detail::wrap_within_a_turn_avx2(angles_rad, count)
           : detail::wrap_within_a_turn(angles_rad, count))
    return;
  for (std::ptrdiff_t i = 0; i < count; ++i)
    angles_rad[i] = wrap_angle(angles_rad[i]);
}

double circular_mean(const Eigen::Ref<const Eigen::VectorXd>& angles_rad,
                     const Eigen::Ref<const Eigen::VectorXd>& weights) {
  double sin_sum = 0.0;
  double cos_sum = 0.0;
  for (Eigen::Index i = 0; i < angles_rad.size(); ++i) {
    sin_sum += weights[i] * std::sin(angles_rad[i]);
    cos_sum += weights[i] * std::cos(angles_rad[i]);
  }
  return circular_mean_of_sums(sin_sum, cos_sum, angles_rad.size() > 0 ? angles_rad[0] : 0.0);
}

double circular_mean_of_sums(double sin_sum, double cos_sum, double first_angle_rad) {
  if (sin_sum == 0.0 && cos_sum == 0.0)
    return wrap_angle(first_angle_rad);
  return wrap_angle(std::atan2(sin_sum, cos_sum));
}

}  // namespace acda::model
