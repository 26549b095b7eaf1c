#pragma once
// Sequential lobing (beyond the paper): in the GPS-denied phase the antenna is pointed alternately either
// side of the derived optimum, so that the RSSI, whose pattern is flat on the beam axis, tells the remote
// estimator on which side the remote is. Each UAV lobes with its own code, orthogonal to the other's over
// four steps: UAV 1 + - + -, UAV 2 + + - -. With one code on both, each UAV reads the other's lobing as its
// own bearing error (measured in README, Table II).
#include <string>

namespace acda::control {

enum class LobeCode {
  kAlternate,  ///< + - + - ...
  kPairs,      ///< + + - - ...
};

struct SequentialLobing {
  double amplitude_rad = 0.0;  ///< in [0, pi/2); 0: off (the paper's policy decides every command).
  LobeCode code = LobeCode::kAlternate;
  /// Throws InvalidArgument naming `prefix` + "amplitude_rad".
  void validate(const std::string& prefix) const;
  /// The offset from the derived optimum of lobed command number `index` (0, 1, 2, ...).
  double offset_rad(long index) const;
};

}  // namespace acda::control
