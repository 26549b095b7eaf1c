#pragma once
// The physical range of every parameter a user sets (a config key, a Python or C++ field): the one source of
// each range, checked by the parameter's validate() and printed by `acda config` after the key's doc. Each is
// generous enough for any real UAV study and excludes nonsense (1e308 dBm, 10^9 elements, 1e20 rad), so that
// every product of the models stays finite. The paper's defaults lie well inside.
#include "acda/value_range.hpp"

namespace acda::ranges {

// Time.
/// s: a flight of up to 116 days (the longest solar-powered UAV flights last about 64); also the period of a
/// probing sweep.
inline constexpr ValueRange kDurationS{.lo = 0.0, .hi = 1e7, .lo_open = true};
/// s: a time within a flight (a GPS-denied window's ends, the learning phase).
inline constexpr ValueRange kTimeS{.lo = 0.0, .hi = 1e7};
/// s: the sampling period, up to a minute.
inline constexpr ValueRange kStepS{.lo = 0.0, .hi = 60.0, .lo_open = true};

// Radio link (eqs. 10-11).
/// dBm: 10 nW to 1 kW.
inline constexpr ValueRange kTxPowerDbm{.lo = -50.0, .hi = 60.0};
/// Hz: the radio bands, 1 MHz to 300 GHz.
inline constexpr ValueRange kCarrierFrequencyHz{.lo = 1e6, .hi = 3e11};
/// m: the far-field clamp of the Friis term, up to 1 km.
inline constexpr ValueRange kMinDistanceM{.lo = 0.0, .hi = 1e3, .lo_open = true};
/// dB: RSSI noise standard deviation.
inline constexpr ValueRange kRssiNoiseStdDb{.lo = 0.0, .hi = 30.0, .lo_open = true};
/// dBi: an antenna's gain, G_max or G_min (a dish reaches about 50 dBi).
inline constexpr ValueRange kGainDbi{.lo = -50.0, .hi = 50.0};
/// n of eq. (11): elements of the end-fire array.
inline constexpr ValueRange kElementCount{.lo = 1.0, .hi = 256.0};
/// d_a / lambda of eq. (11): element spacing in wavelengths.
inline constexpr ValueRange kElementSpacingWavelengths{.lo = 0.0, .hi = 2.0, .lo_open = true};
/// rad: theta_env, the shift of the best direction from the line of sight.
inline constexpr ValueRange kEnvironmentShiftRad{.lo = -1.0, .hi = 1.0, .in_pi = true};

// Where the UAVs are and how they fly (eqs. 1-8).
/// m: a position coordinate, within 100 km of the origin.
inline constexpr ValueRange kPositionM{.lo = -1e5, .hi = 1e5};
/// rad: a heading typed by hand (a UAV's, an antenna's), within two turns either way.
inline constexpr ValueRange kHeadingRad{.lo = -4.0, .hi = 4.0, .in_pi = true};
/// rad/s: the antenna motor's rate limit, up to 5 turns a second.
inline constexpr ValueRange kAntennaRateRadps{.lo = 0.0, .hi = 10.0, .lo_open = true, .in_pi = true};
/// m/s: a speed, up to 300 m/s (about Mach 0.9).
inline constexpr ValueRange kSpeedMps{.lo = 0.0, .hi = 300.0, .lo_open = true};
/// 1/m: a mean curvature, a turn of radius 1 m at the tightest.
inline constexpr ValueRange kCurvatureMeanPerM{.lo = -1.0, .hi = 1.0};
/// 1/m: a curvature's standard deviation.
inline constexpr ValueRange kCurvatureStdPerM{.lo = 0.0, .hi = 1.0};
/// 1/s: the maneuver switching rate lambda, a mean maneuver of 10 ms at the shortest.
inline constexpr ValueRange kSwitchRatePerS{.lo = 0.0, .hi = 100.0};

// Measurements and estimators.
/// m: GPS noise standard deviation per axis.
inline constexpr ValueRange kGpsNoiseStdM{.lo = 0.0, .hi = 1e3, .lo_open = true};
/// m: the standard deviation of an estimator's initial position error.
inline constexpr ValueRange kInitialPositionStdM{.lo = 0.0, .hi = 1e4, .lo_open = true};
/// rad: the standard deviation of an estimator's initial heading error.
inline constexpr ValueRange kInitialHeadingStdRad{.lo = 0.0, .hi = 2.0, .lo_open = true, .in_pi = true};
/// A fraction.
inline constexpr ValueRange kFraction{.lo = 0.0, .hi = 1.0};

// Control (Sections III-A2, IV).
/// alpha of eq. (25).
inline constexpr ValueRange kDiscount{.lo = 0.0, .hi = 1.0, .lo_open = true};
/// N of eq. (25), in steps.
inline constexpr ValueRange kLookAheadSteps{.lo = 0.0, .hi = 10000.0};
/// rad: a deliberate offset of the antenna (probing sweep, lobes), short of a quarter turn.
inline constexpr ValueRange kAntennaOffsetRad{.lo = 0.0, .hi = 0.5, .hi_open = true, .in_pi = true};
/// A number of standard deviations (lobe shrinking, search threshold).
inline constexpr ValueRange kSigmas{.lo = 0.0, .hi = 100.0};
/// dB: the standard deviation of a prior on a gain (0: none).
inline constexpr ValueRange kPriorSdDb{.lo = 0.0, .hi = 100.0};
/// m: the least distance that counts as losing the remote.
inline constexpr ValueRange kSearchFloorM{.lo = 0.0, .hi = 1e5, .lo_open = true};

}  // namespace acda::ranges
