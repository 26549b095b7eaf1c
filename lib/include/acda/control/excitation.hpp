#pragma once
// The commands of a learned controller that excite its learning and tracking instead of following the
// policy: the probing sweep (an aim offset the policy maximises the value of), the opening lobes of the
// learning phase and the sequential lobing of GPS-denied control steps (lobing.hpp; each lobed command
// points the antenna off the predicted optimum, past the policy). The search for a lost remote is
// remote_search.hpp.
#include <functional>
#include <optional>

#include "acda/control/lobing.hpp"

namespace acda::control {

/// The excitation commands of a learned controller: probing sweep, opening lobes, sequential lobing.
struct ExcitationOptions {
  double probe_amplitude_rad = 0.0;  ///< >= 0, < pi/2; 0: no probing sweep.
  double probe_period_s = 7.0;       ///< > 0.
  int opening_lobe_steps = 0;        ///< >= 0: how many commands of the learning phase are opening lobes.
  double opening_lobe_amplitude_rad = 0.0;  ///< in [0, pi/2); 0: no opening lobes.
  SequentialLobing lobing;                  ///< off when its amplitude is 0; its code is the opening's too.
};

/// Which excitation a lobed command belongs to: kOpening, an opening lobe of the learning phase; kSequential,
/// the sequential lobing of the control phase (lobing.hpp).
enum class LobeKind { kOpening, kSequential };

/// A lobed command: its kind and its offset from the optimum predicted for the next step (rad).
struct Lobe {
  LobeKind kind = LobeKind::kOpening;  ///< which excitation it belongs to.
  double offset_rad = 0.0;             ///< offset from the optimum predicted for the next step (rad).
};

/// The commands that excite a learned controller's learning and tracking instead of following the policy
/// (the probing sweep's offset, the opening lobes, the sequential lobes); it counts the lobes gone out.
class Excitation {
 public:
  /// The options are the controller's, validated there.
  explicit Excitation(const ExcitationOptions& options) : options_(options) {}

  /// A new flight: no lobe commanded yet.
  void reset();
  /// The probing sweep's aim offset (rad) for the command at `time_s` that the antenna reaches one step of
  /// `step_s` later; 0 outside the learning phase or with no sweep.
  double probe_offset_rad(bool learning, double time_s, double step_s) const;
  /// This step's lobe, or nullopt (the policy's step): an opening lobe while `opening` (a learning-phase
  /// step that learns) and fewer than `opening_lobe_steps` have gone out, else a sequential lobe on a
  /// `gps_denied_control` step. `bearing_std_rad` is called for a sequential lobe only.
  std::optional<Lobe> lobe(bool opening, bool gps_denied_control,
                           const std::function<double()>& bearing_std_rad);
  /// A lobe's command went out (finite): the opening lobes count only those.
  void commanded(LobeKind kind);
  /// The opening lobes gone out since reset().
  long opening_commands() const { return opening_commands_; }

 private:
  ExcitationOptions options_;
  long opening_commands_ = 0;  // opening lobes gone out
  long sequential_lobes_ = 0;  // sequential lobes asked for, the code's index
};

}  // namespace acda::control
