#pragma once
// Angles: every heading in acda is wrapped to (-pi, pi] (papers/liu2020/README.md, eqs. 12-13).
#include <Eigen/Core>

namespace acda::model {

/// pi.
inline constexpr double kPi = 3.14159265358979323846;

/// `angle_rad` wrapped to (-pi, pi]. NaN stays NaN; +-Inf gives NaN.
double wrap_angle(double angle_rad);
/// angles_rad[i] = wrap_angle(angles_rad[i]) for i < count, bit for bit, in place: one vectorisable pass
/// when every angle is within a turn of the range (|a| < 3 pi, a single exact +-2 pi), wrap_angle itself
/// otherwise (a NaN stays NaN).
void wrap_angles(double* angles_rad, std::ptrdiff_t count);

/// The signed smallest rotation from `from_rad` to `to_rad`, in (-pi, pi].
inline double angle_difference(double to_rad, double from_rad) {
  return wrap_angle(to_rad - from_rad);
}

/// Weighted circular mean atan2(sum w sin a, sum w cos a), wrapped. Weights may be negative (unscented
/// weights are); if the resultant vector vanishes the first angle is returned.
double circular_mean(const Eigen::Ref<const Eigen::VectorXd>& angles_rad,
                     const Eigen::Ref<const Eigen::VectorXd>& weights);
/// The same from the weighted sums of the sines and the cosines (a caller that has them, e.g. from a batch
/// sincos); `first_angle_rad` is returned when both vanish.
double circular_mean_of_sums(double sin_sum, double cos_sum, double first_angle_rad);

}  // namespace acda::model
