#pragma once
// The local UAV's measurements of the remote UAV (paper Sections II-B, III-B), as measurement models of the
// UKF (ukf.hpp) on any state whose components 0, 1 are the remote position (m):
//   GpsMeasurement:   z = [x, y] (eq. 9), the remote UAV's GPS received over the link, R = std^2 I;
//   RssiMeasurement:  z = RSSI (dBm) of eq. (10)-(13) at the local UAV, a function of the remote position
//   given
//                     the local position and both antennas' headings, with given or learned environment
//                     parameters (G_max, G_min, theta_env of each antenna); R = rssi std^2;
//   FusedMeasurement: z = [x, y, RSSI], both in one joint update (R block diagonal: independent noises),
//                     gated part by part.
// The same classes serve any filter that needs h and R (a particle filter's likelihood included).
#include <array>
#include <string>

#include <Eigen/Core>

#include "acda/estimation/innovation_gate.hpp"
#include "acda/estimation/rssi_screen.hpp"
#include "acda/estimation/state_space.hpp"
#include "acda/model/link.hpp"

namespace acda::estimation {

/// The RSSI model the estimator assumes: the link budget, both antennas in their environment (true values
/// when "given", a fitter's output when "learned"), and the RSSI noise.
struct RssiModel {
  model::LinkBudget link;  ///< the radio: transmit power, carrier frequency, distance clamp.
  model::AntennaInEnvironment local_antenna;   ///< the local UAV's antenna with its environment parameters.
  model::AntennaInEnvironment remote_antenna;  ///< the remote UAV's antenna with its environment parameters.
  double noise_std_db = 2.0;                   ///< the RSSI noise's standard deviation (dB), > 0.
  /// The outlier screen of the RSSI stream (rssi_screen.hpp).
  RssiScreenOptions screen;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// `replacement` validated (acda::InvalidArgument naming the field) with `current`'s outlier screen: an
/// estimator that swaps its RSSI model (e.g. for a learned one) keeps screening as before.
RssiModel keeping_screen(const RssiModel& replacement, const RssiModel& current);

/// What the RSSI depends on besides the remote position, at one step.
struct LinkGeometry {
  Eigen::Vector2d local_position_m = Eigen::Vector2d::Zero();  ///< the local UAV's (estimated) position
  double local_antenna_heading_rad = 0.0;                      ///< the local antenna's heading (rad).
  double remote_antenna_heading_rad = 0.0;                     ///< the remote antenna's heading (rad).
};

/// Noise-free RSSI (dBm) of eq. (10) at the local UAV for the remote UAV at `remote_position_m`.
double predicted_rssi_dbm(const RssiModel& rssi, const LinkGeometry& geometry,
                          const Eigen::Vector2d& remote_position_m);

/// The remote UAV's GPS fix received over the link (eq. 9): z = [x, y] (m), R = noise_std_m^2 I, on a state
/// of N components whose first two are the remote position.
template <int N>
struct GpsMeasurement {
  static constexpr int kSize = 2;  ///< the dimension of z.
  double noise_std_m = 1.0;        ///< per axis (m), > 0.
  /// h(x) = [x, y].
  Vector<2> predict(const Vector<N>& state) const { return state.template head<2>(); }
  /// R (m^2).
  Matrix<2> noise_covariance() const { return noise_std_m * noise_std_m * Matrix<2>::Identity(); }
  /// No angle components in z.
  AngleComponents<2> angles() const { return {}; }
  /// H of h(x) = H x: the first two rows of the identity.
  Eigen::Matrix<double, 2, N> linear_map() const { return Eigen::Matrix<double, 2, N>::Identity(); }
};

/// The RSSI at the local UAV (eqs. 10-13), z in dBm, as a function of the remote position in the state.
template <int N>
struct RssiMeasurement {
  static constexpr int kSize = 1;   ///< the dimension of z.
  const RssiModel* rssi = nullptr;  ///< the model; must be set and outlive the measurement.
  LinkGeometry geometry;            ///< the local position and both antennas' headings at this step.
  /// h(x): the noise-free RSSI (dBm) for the remote at the state's position.
  Vector<1> predict(const Vector<N>& state) const {
    return Vector<1>(predicted_rssi_dbm(*rssi, geometry, state.template head<2>()));
  }
  /// R = noise_std_db^2 (dB^2).
  Matrix<1> noise_covariance() const { return Matrix<1>(rssi->noise_std_db * rssi->noise_std_db); }
  /// No angle components in z.
  AngleComponents<1> angles() const { return {}; }
};

/// The fix and the RSSI in one joint update: z = [x, y, RSSI], R block diagonal (independent noises).
template <int N>
struct FusedMeasurement {
  static constexpr int kSize = 3;  ///< the dimension of z.
  GpsMeasurement<N> gps;           ///< the fix part.
  RssiMeasurement<N> rssi;         ///< the RSSI part.
  /// h(x) = [x, y, RSSI(x)].
  Vector<3> predict(const Vector<N>& state) const {
    Vector<3> z;
    z << gps.predict(state), rssi.predict(state);
    return z;
  }
  /// R = diag(gps R, rssi R).
  Matrix<3> noise_covariance() const {
    Matrix<3> r = Matrix<3>::Zero();
    r.template topLeftCorner<2, 2>() = gps.noise_covariance();
    r(2, 2) = rssi.noise_covariance()(0, 0);
    return r;
  }
  /// No angle components in z.
  AngleComponents<3> angles() const { return {}; }
  /// Gated part by part (innovation_gate.hpp): the fix, then the RSSI beside it.
  GateParts<3> gate_parts() const { return {GatePart::kWhole, GatePart::kWhole, GatePart::kRssiBesideFix}; }
};

}  // namespace acda::estimation
