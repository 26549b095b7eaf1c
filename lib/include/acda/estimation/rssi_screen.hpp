#pragma once
// The outlier screen of an RSSI stream (a Hampel identifier): a value farther than `threshold_db` from the
// median of the last `window` values received is not used. It needs no belief, so it holds where the
// innovation gate (innovation_gate.hpp) cannot: an RSSI-only filter that has lost the remote predicts the
// RSSI with a spread wide enough to take a 50-dB outlier for a real value. The median runs over every value
// received, screened or not, so a lasting change of the RSSI (an obstacle, a new antenna) is followed after
// window / 2 + 1 values.
#include <string>
#include <vector>

namespace acda::estimation {

/// The options of the RSSI outlier screen (RssiScreen).
struct RssiScreenOptions {
  int window = 5;  ///< values of the running median, in [3, 101]; the screen starts once it holds 3
  /// dB, > 0 and finite (1e9: off in effect). 30: fifteen sigmas of the default 2-dB noise, while a 50-dB
  /// outlier lies beyond it (the default's reason: papers/liu2020/FINDINGS.md, Table I).
  double threshold_db = 30.0;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// The outlier screen of an RSSI stream (a Hampel identifier): a value farther than threshold_db from the
/// running median of the last `window` values received is not used.
class RssiScreen {
 public:
  /// Throws acda::InvalidArgument naming the field when `options` are out of range.
  explicit RssiScreen(const RssiScreenOptions& options = {});
  /// Whether the finite `rssi_dbm` is used; it joins the running median either way.
  bool admit(double rssi_dbm);
  /// Values not used so far.
  long screened() const { return screened_; }
  /// Forgets the values received (a new flight); the count runs on, as an estimator's other counts.
  void reset();

 private:
  RssiScreenOptions options_;
  std::vector<double> recent_;  ///< a ring of the last `window` values
  std::vector<double> sorted_;  ///< scratch: their copy for the median
  std::size_t next_ = 0;
  long screened_ = 0;
};

}  // namespace acda::estimation
