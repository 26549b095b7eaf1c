#pragma once
// GPS in 3-D flight (beyond the paper): the horizontal fix of eq. (9) as gps.hpp gives it, and the altitude
// with an error of its own, larger as a GPS receiver's vertical error is.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "acda/model/gps.hpp"
#include "acda/model/vertical_mobility.hpp"
#include "acda/random.hpp"

namespace acda::model {

/// The GPS of one UAV in 3-D: the horizontal model (noise per axis, denied windows) and the altitude's noise.
struct GpsModel3d {
  GpsModel horizontal;                ///< x and y as in 2-D; its denied windows deny the altitude too
  double vertical_noise_std_m = 2.0;  ///< the altitude's noise (m), > 0: twice the default horizontal
  /// R = diag(h^2, h^2, v^2) (m^2), h the horizontal noise, v the vertical.
  Eigen::Matrix3d covariance() const;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// The measured (x, y, altitude), or nothing when GPS is denied at `time_s`. Draws x's and y's noise as
/// measure_gps does (the same draws), then the altitude's: three normals whether or not GPS is available.
std::optional<Eigen::Vector3d> measure_gps_3d(const UavState3d& state, const GpsModel3d& gps, double time_s,
                                              Rng& rng);

}  // namespace acda::model
