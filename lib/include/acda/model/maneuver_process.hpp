#pragma once
// How a UAV's maneuvers unfold in a simulated flight: the truth's random process, which the simulator draws
// for each UAV. Whatever process flies, the estimators and controllers assume the paper's random switching
// with the UAV's MobilityModel pdfs (so a process other than smooth-turn is a study of model mismatch).
// The library registers two (maneuver_process_registry()):
//   "smooth-turn"   the paper's (eqs. 1-3): Exp(lambda) maneuver durations, each new maneuver drawn from the
//                   mobility model's speed and curvature pdfs (sample_maneuver_schedule);
//   "gauss-markov"  speed and curvature change a little every step, each a first-order Gauss-Markov
//                   process with the pdf's mean and variance and correlation exp(-lambda step_s) from step
//                   to step (lambda: the mobility's switch rate), clamped into the pdf's support; no step
//                   is a switch.
// A user's own derives from ManeuverProcess and is registered by name; a config then names it
// (`uavN.mobility.process`).
#include <functional>
#include <memory>
#include <string>

#include "acda/model/mobility.hpp"
#include "acda/random.hpp"
#include "acda/registry.hpp"

namespace acda::model {

/// The random process of a UAV's true maneuvers in a simulated flight (see the header's comment).
class ManeuverProcess {
 public:
  virtual ~ManeuverProcess() = default;
  /// The name it is registered under (a config writes it back).
  virtual std::string name() const = 0;
  /// The maneuver in force at each step k = 0..steps-1 of the grid t = k * step_s (steps >= 0,
  /// step_s > 0) for a UAV whose maneuver pdfs are `mobility` (validated); every draw from `rng`.
  virtual ManeuverSchedule sample(const MobilityModel& mobility, int steps, double step_s,
                                  Rng& rng) const = 0;
};

/// The paper's process (eqs. 1-3): Exp(lambda) durations, each new maneuver drawn from the pdfs.
class SmoothTurnProcess final : public ManeuverProcess {
 public:
  std::string name() const override { return "smooth-turn"; }
  ManeuverSchedule sample(const MobilityModel& mobility, int steps, double step_s, Rng& rng) const override;
};

/// Speed and curvature as first-order Gauss-Markov processes with the pdfs' means and variances.
class GaussMarkovProcess final : public ManeuverProcess {
 public:
  std::string name() const override { return "gauss-markov"; }
  ManeuverSchedule sample(const MobilityModel& mobility, int steps, double step_s, Rng& rng) const override;
};

/// Makes a maneuver process.
using ManeuverProcessFactory = std::function<std::shared_ptr<const ManeuverProcess>()>;
/// The registry of maneuver processes.
using ManeuverProcessRegistry = Registry<ManeuverProcessFactory>;

/// The registry of maneuver processes, the library's two registered on first use.
ManeuverProcessRegistry& maneuver_process_registry();

/// The process registered as `name`; throws acda::InvalidArgument naming `field` for an unknown name (listing
/// the known ones) or a factory that makes none.
std::shared_ptr<const ManeuverProcess> make_maneuver_process(const std::string& field,
                                                             const std::string& name);

}  // namespace acda::model
