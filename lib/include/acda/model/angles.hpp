#pragma once
// Angles: every heading in acda is wrapped to (-pi, pi] (papers/liu2020/README.md, eqs. 12-13).
#include <Eigen/Core>

namespace acda::model {

/// pi.
inline constexpr double kPi = 3.14159265358979323846;

/// `angle_rad` wrapped to (-pi, pi]. NaN stays NaN; +-Inf gives NaN.
double wrap_angle(double angle_rad);

/// The signed smallest rotation from `from_rad` to `to_rad`, in (-pi, pi].
inline double angle_difference(double to_rad, double from_rad) {
  return wrap_angle(to_rad - from_rad);
}

/// Weighted circular mean atan2(sum w sin a, sum w cos a), wrapped. Weights may be negative (unscented
/// weights are); if the resultant vector vanishes the first angle is returned.
double circular_mean(const Eigen::Ref<const Eigen::VectorXd>& angles_rad,
                     const Eigen::Ref<const Eigen::VectorXd>& weights);

}  // namespace acda::model
