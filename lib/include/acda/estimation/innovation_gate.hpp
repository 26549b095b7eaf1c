#pragma once
// The innovation gate of the measurement updates (the UKF's and the particle filter's): a measurement whose
// normalised innovation squared d^2 = nu^T S^-1 nu (nu = z - z_hat, S its predicted covariance) exceeds the
// chi-square (1 - p) quantile of its dimension is not used. For a consistent filter d^2 of a correct
// measurement is chi-square distributed, so it is gated with probability p; a GPS jump of kilometres or an
// RSSI value 50 dB off lies far beyond any such quantile.
//
// A measurement is gated by its parts (GatePart): the fused [x, y, RSSI] is a fix and an RSSI value, each
// tested on the marginal of its own rows (nu_b^T S_bb^-1 nu_b), and only the parts that pass are used, so a
// bad RSSI value does not take the good fix with it. Several hypotheses of one prior (the switching
// estimator's branches, the IMM's models) gate one measurement together: a part passes when one hypothesis
// explains it.
//
// Recovery: after a long gap or a real manoeuvre the predicted covariance is large and the gate opens by
// itself; a filter that has diverged (overconfident and far off) would gate every measurement for ever. So
// once `recovery_after` consecutive updates have each had a part gated, the next one that would be is used
// whole instead (a recovery, counted), the filter inflating its prior first (ukf.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "acda/estimation/small_cholesky.hpp"
#include "acda/estimation/state_space.hpp"

namespace acda::estimation {

/// What a measurement component is, for the gate: the components of one part form one block, tested on
/// their joint marginal, each part with its own noise margin (GateOptions).
enum class GatePart : int {
  kWhole = 0,          ///< a measurement on its own (a GPS fix, an RSSI value alone), or its fix part
  kRssiBesideFix = 1,  ///< the RSSI value of a fused measurement, gated beside its fix
};
/// The number of GatePart values.
inline constexpr int kGatePartCount = 2;

/// The part of each of a measurement's M components.
template <int M>
using GateParts = std::array<GatePart, M>;

/// d^2 of each part (entry static_cast<int>(part)); 0 for a part the measurement does not have.
using PartSquares = std::array<double, kGatePartCount>;

/// The model's parts (`gate_parts()` when it declares them), else one part: the whole measurement.
template <class Model>
GateParts<Model::kSize> gate_parts_of(const Model& model) {
  if constexpr (requires { model.gate_parts(); }) {
    return model.gate_parts();
  } else {
    GateParts<Model::kSize> parts;
    parts.fill(GatePart::kWhole);
    return parts;
  }
}

/// Which of a measurement's components are used.
template <int M>
using ComponentMask = Eigen::Array<bool, M, 1>;

/// The options of the innovation gate.
struct GateOptions {
  /// The probability that a correct measurement (a GPS fix, an RSSI value) of a consistent filter is gated,
  /// in [0, 0.5); 0 disables the gate. 1e-12 puts the gate at d^2 = 50.8 (7.1 sigma) for RSSI, 55.3 for GPS:
  /// a gate for gross outliers only, since the paper's eq. 24 filter is overconfident (its P_zz too small)
  /// and a tighter gate (1e-6) drops its correct fixes; an RSSI value 50 dB off (25 sigma at 2 dB) or a GPS
  /// jump of kilometres lies orders of magnitude beyond.
  double probability = 1e-12;
  /// A measurement is tested against S + noise_margin^2 R (R: its noise covariance), not S alone, in
  /// [0, 100]: a filter whose own spread is too small (the paper's eq. 24 mixture; an RSSI-only filter that
  /// has lost the remote) does not gate a correct value because it trusts itself too much. 5: a 1-m GPS fix
  /// is gated beyond about 37 m plus the filter's spread; an RSSI value alone (2 dB) beyond about 71 dB.
  double noise_margin = 5.0;
  /// The margin of the RSSI value of a fused measurement, in [0, 100]. Its fix keeps the filter's spread
  /// honest, so a smaller margin can hold: at 2 (the gate about 4 dB plus 7 of the filter's RSSI spread) a
  /// 50-dB outlier beside a good fix is gated. An RSSI value alone keeps noise_margin (why:
  /// papers/liu2020/FINDINGS.md, Table I).
  double rssi_noise_margin = 2.0;
  /// Consecutive updates with a gated part after which the next such update is used whole (a recovery), in
  /// [1, 1000]. 5: a glitch of up to 5 s of 1 Hz GPS is ridden out, a lasting offset is followed after 6 s.
  int recovery_after = 5;
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix) const;
};

/// The largest part dimension the gate has a quantile for.
inline constexpr int kMaxGateDimension = 8;

/// d^2 = nu^T S^-1 nu of the components rows[0], ..., rows[size - 1] (size <= M) of `innovation` and
/// `covariance`, by a factorisation of the part's own size K; +inf when S is not positive definite or d^2 is
/// not finite.
template <int M, int K = M>
double part_innovation_square(const Vector<M>& innovation, const Matrix<M>& covariance,
                              const std::array<int, M>& rows, int size) {
  if constexpr (K > 1) {
    if (size < K)
      return part_innovation_square<M, K - 1>(innovation, covariance, rows, size);
  }
  Vector<K> nu;
  Matrix<K> s;
  for (int i = 0; i < K; ++i) {
    nu[i] = innovation[rows[static_cast<std::size_t>(i)]];
    for (int j = 0; j < K; ++j)
      s(i, j) = covariance(rows[static_cast<std::size_t>(i)], rows[static_cast<std::size_t>(j)]);
  }
  SmallCholesky<K> factor;
  if (!factor.compute(s))
    return std::numeric_limits<double>::infinity();
  const double square = factor.inverse_quadratic_form(nu);
  return std::isfinite(square) ? square : std::numeric_limits<double>::infinity();
}

/// d^2 of each part; +inf for a part whose covariance is not positive definite or whose d^2 is not finite.
template <int M>
PartSquares part_innovation_squares(const Vector<M>& innovation, const Matrix<M>& covariance,
                                    const GateParts<M>& parts) {
  PartSquares squares{};
  for (int part = 0; part < kGatePartCount; ++part) {
    std::array<int, M> rows{};
    int size = 0;
    for (int i = 0; i < M; ++i)
      if (static_cast<int>(parts[static_cast<std::size_t>(i)]) == part)
        rows[static_cast<std::size_t>(size++)] = i;
    if (size > 0)
      squares[static_cast<std::size_t>(part)] = part_innovation_square<M>(innovation, covariance, rows, size);
  }
  return squares;
}

/// What the gate decided for one measurement.
template <int M>
struct GateDecision {
  ComponentMask<M> admitted = ComponentMask<M>::Constant(true);  ///< per component: used.
  bool recovery = false;  ///< used whole after `recovery_after` gated updates in a row
  /// max over the gated parts of d^2 / quantile (>= 1 when recovering): how much too small S was.
  double excess = 1.0;
};

/// The innovation gate of one filter: decides which parts of each measurement are used and when to recover.
class InnovationGate {
 public:
  /// `options` validated by their owner (UkfOptions::validate, ParticleFilterOptions::validate).
  explicit InnovationGate(const GateOptions& options);

  /// probability > 0.
  bool enabled() const { return enabled_; }
  /// The covariance the innovation is tested against: S + D R D, D the diagonal of each component's margin.
  template <int M>
  Matrix<M> tested_covariance(const Matrix<M>& innovation_covariance, const Matrix<M>& noise_covariance,
                              const GateParts<M>& parts) const {
    Vector<M> margin;
    for (int i = 0; i < M; ++i)
      margin[i] = margins_[static_cast<std::size_t>(parts[static_cast<std::size_t>(i)])];
    return innovation_covariance + margin.asDiagonal() * noise_covariance * margin.asDiagonal();
  }
  /// d^2 of each part against tested_covariance(), as decide() reads them (any values when the gate is
  /// disabled: decide() reads none). Exact (part_innovation_squares), but for a measurement whose every part
  /// lies clearly inside the gate by a bound, which is returned instead and spares the factorisation: where
  /// the margins' noise D R D is diagonal with a positive diagonal, sum over a part's rows of
  /// nu_i^2 / (m_i^2 R_ii) >= d^2 (S is positive semi-definite, so (S + D R D)^-1 <= (D R D)^-1). A bound
  /// below (1 - kBoundMargin) of its threshold stands in for d^2: decide() compares a square with its
  /// threshold only, and computes an excess only of a part gated under every hypothesis, so its decisions
  /// are those of the exact squares wherever their rounding is within kBoundMargin (a tested covariance
  /// whose condition number is below about 1e9).
  /// `innovation_covariance`: S, or a callable that gives it, called only where the bound does not decide.
  template <int M, class InnovationCovariance>
  PartSquares part_squares(const Vector<M>& innovation, const InnovationCovariance& innovation_covariance,
                           const Matrix<M>& noise_covariance, const GateParts<M>& parts) const {
    PartSquares bound{};
    if (!enabled_ || inside_by_bound<M>(innovation, noise_covariance, parts, bound))
      return bound;
    Matrix<M> s;
    if constexpr (std::is_invocable_v<const InnovationCovariance&>)
      s = innovation_covariance();
    else
      s = innovation_covariance;
    return part_innovation_squares<M>(innovation, tested_covariance<M>(s, noise_covariance, parts), parts);
  }
  /// The relative margin between a part's bound and its threshold within which part_squares() computes d^2.
  static constexpr double kBoundMargin = 1e-6;

  /// The chi-square (1 - probability) quantile of `dimension` (1..kMaxGateDimension) degrees of freedom.
  double threshold(int dimension) const { return thresholds_[static_cast<std::size_t>(dimension)]; }

  /// Decides on one measurement from the d^2 of its parts (the smallest over the hypotheses that share it);
  /// adds the gated parts to `gated` and a recovery to `recoveries`.
  template <int M>
  GateDecision<M> decide(const PartSquares& squares, const GateParts<M>& parts, long& gated,
                         long& recoveries) {
    static_assert(M <= kMaxGateDimension, "no quantile for parts this large");
    GateDecision<M> decision;
    if (!enabled_)
      return decision;
    int gated_parts = 0;
    for (int part = 0; part < kGatePartCount; ++part) {
      int size = 0;
      for (int i = 0; i < M; ++i)
        size += static_cast<int>(parts[static_cast<std::size_t>(i)]) == part ? 1 : 0;
      if (size == 0)
        continue;
      const double excess = squares[static_cast<std::size_t>(part)] / threshold(size);
      if (excess <= 1.0)
        continue;
      ++gated_parts;
      decision.excess = std::max(decision.excess, excess);
      for (int i = 0; i < M; ++i)
        if (static_cast<int>(parts[static_cast<std::size_t>(i)]) == part)
          decision.admitted[i] = false;
    }
    if (gated_parts == 0) {
      consecutive_gated_ = 0;
      return decision;
    }
    if (consecutive_gated_ >= recovery_after_) {
      consecutive_gated_ = 0;
      ++recoveries;
      decision.admitted.setConstant(true);
      decision.recovery = true;
      return decision;
    }
    ++consecutive_gated_;
    gated += gated_parts;
    return decision;
  }

 private:
  /// Whether every part's bound (part_squares) lies below (1 - kBoundMargin) of its threshold; `bound`
  /// receives the bounds.
  template <int M>
  bool inside_by_bound(const Vector<M>& innovation, const Matrix<M>& noise_covariance,
                       const GateParts<M>& parts, PartSquares& bound) const {
    std::array<int, kGatePartCount> sizes{};
    for (int i = 0; i < M; ++i) {
      for (int j = 0; j < M; ++j)
        if (j != i && noise_covariance(i, j) != 0.0)
          return false;
      const auto part = static_cast<std::size_t>(parts[static_cast<std::size_t>(i)]);
      const double variance = margins_[part] * margins_[part] * noise_covariance(i, i);
      if (!(variance > 0.0))
        return false;
      bound[part] += innovation[i] * innovation[i] / variance;
      ++sizes[part];
    }
    for (std::size_t part = 0; part < sizes.size(); ++part)
      if (sizes[part] > 0 &&
          !(bound[part] <= (1.0 - kBoundMargin) * thresholds_[static_cast<std::size_t>(sizes[part])]))
        return false;
    return true;
  }

  bool enabled_;
  int recovery_after_;
  std::array<double, kGatePartCount> margins_{};  ///< by GatePart
  int consecutive_gated_ = 0;
  std::array<double, kMaxGateDimension + 1> thresholds_{};
};

}  // namespace acda::estimation
