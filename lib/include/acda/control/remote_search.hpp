#pragma once
// The search for a remote that a GPS-denied learned controller has lost (beyond the paper). Without GPS
// nothing else brings it back: the estimate runs off, the antenna follows it, and the RSSI, now far below
// the aligned link's, is read as distance. Lost: the estimate moved further in one step than the remote can
// fly, by more than max(floor_m, spread_sigmas x the spread of the estimate's position the step before) (one
// RSSI value moves the estimate of a remote kilometres away by hundreds of metres, and its spread says so).
// Then, in this UAV's own slot (one of two, each scan_steps long, so that the two UAVs never scan at once:
// the other holds its antenna still), the antenna turns a full circle in scan_steps equal steps, the RSSI
// at each heading noted, and the strongest heading is handed back for the caller to put the estimate on;
// cooldown_steps follow without a new search. Until its slot comes a lost UAV holds its antenna's world
// heading.
#include <optional>
#include <string>

#include <Eigen/Core>

namespace acda::control {

/// The search for a lost remote (RemoteSearch); off by default.
struct RemoteSearchOptions {
  double spread_sigmas = 0.0;  ///< >= 0; 0: no search.
  double floor_m = 60.0;       ///< > 0.
  int scan_steps = 4;  ///< >= 2: headings 2 pi / scan_steps apart (4 at 1 s: pi/2 rad/s, the motor limit).
  int slot = 0;        ///< 0 or 1: this UAV's slot (the other UAV has the other).
  int cooldown_steps = 8;  ///< >= 0.
  /// spread_sigmas > 0.
  bool enabled() const { return spread_sigmas > 0.0; }
  /// Throws InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// What the search wants at one step.
struct SearchCommand {
  /// What the search wants of the controller.
  enum class Kind {
    kNone,  ///< not searching: the controller commands as usual
    kHold,  ///< lost, waiting for its slot: hold the antenna's world heading
    kTurn,  ///< scanning: turn the antenna to `target_heading_rad` by the next step
  };
  Kind kind = Kind::kNone;          ///< what to do.
  double target_heading_rad = 0.0;  ///< kTurn: where the antenna is to point at the next step (rad).
  /// Set on the step that ends a scan (kind kNone): the antenna heading of the strongest RSSI, and that RSSI
  /// (NaN when the scan had no finite value).
  std::optional<double> strongest_heading_rad;
  double strongest_rssi_dbm = 0.0;  ///< the strongest RSSI of a finished scan (dBm).
};

/// The search for a remote a GPS-denied learned controller has lost: detects the loss, waits for this UAV's
/// slot, scans a full circle and hands back the strongest heading.
class RemoteSearch {
 public:
  /// Validates `options` (throws acda::InvalidArgument naming the field).
  explicit RemoteSearch(RemoteSearchOptions options = {});
  /// Forgets everything (a new flight); the count runs on.
  void reset();
  /// One GPS-denied control step: `step` counts the flight's steps (the slots are counted on it), the
  /// estimate of the remote after this step's update with its position spread (m, the square root of the
  /// covariance's largest eigenvalue), the remote's largest speed, the antenna heading and the RSSI
  /// measured at it (NaN: none) now.
  SearchCommand step(long step, const Eigen::Vector2d& remote_estimate_m, double position_spread_m,
                     double max_remote_speed_mps, double step_s, double antenna_heading_rad, double rssi_dbm);
  /// The caller has put the estimate here with this spread: a jump to it is no loss.
  void moved_estimate(const Eigen::Vector2d& remote_estimate_m, double position_spread_m);
  /// Scans begun so far.
  long scans() const { return scans_; }

 private:
  RemoteSearchOptions options_;
  std::optional<Eigen::Vector2d> previous_estimate_m_;
  double previous_spread_m_ = 0.0;
  bool lost_ = false;
  int scan_index_ = -1;  ///< -1: not scanning
  double strongest_rssi_dbm_ = 0.0, strongest_heading_rad_ = 0.0;
  int cooldown_ = 0;
  long scans_ = 0;
};

/// The range (m) at which the link's RSSI is `rssi_dbm` when it is `reference_rssi_dbm` at `reference_m`
/// with the same antennas, by the free-space law of eq. (10) (20 dB a decade), within [5 m, 5 km]; the
/// reference range for a non-finite RSSI.
double range_from_rssi_m(double rssi_dbm, double reference_rssi_dbm, double reference_m);

}  // namespace acda::control
