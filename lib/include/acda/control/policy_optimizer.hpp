#pragma once
// Policy improvement (eq. 27) as one-dimensional optimisation: maximise the value V(u) of the antenna's
// angular velocity u = omega' over the motor's range [-rate_limit, rate_limit]. One interface, several
// back-ends: golden-section search and a dense grid here (the baselines), NLopt's algorithms in
// solvers/nlopt. Every back-end returns the best point it evaluated; its summary says how it got there.
#include <functional>
#include <limits>
#include <ostream>
#include <string>

namespace acda::control {

/// The function to maximise. `value` is required; `value_and_derivative` (V(u), with dV/du written to its
/// second argument) only by the optimisers whose needs_derivative() is true.
struct ScalarObjective {
  std::function<double(double rate_radps)> value;  ///< V(u), u in rad/s.
  /// V(u), with dV/du written to the second argument.
  std::function<double(double rate_radps, double& derivative)> value_and_derivative;
};

/// How a policy optimiser's search ended.
enum class PolicyTermination {
  converged,        ///< the rate tolerance (or the back-end's own criterion) was met.
  max_evaluations,  ///< the evaluation budget ran out first.
  failed,           ///< the back-end gave up; the summary still holds the best point evaluated.
};
/// "converged", "max_evaluations", "failed".
const char* to_string(PolicyTermination termination);

/// Options every back-end shares.
struct PolicyOptimizerOptions {
  double rate_tolerance_radps = 1e-6;              ///< how closely the maximiser is wanted, > 0.
  int max_evaluations = 500;                       ///< of the objective, >= 3.
  void validate(const std::string& prefix) const;  ///< throws InvalidArgument naming the field and range.
};

/// What one PolicyOptimizer::maximize did.
struct PolicyOptimizationSummary {
  double rate_radps = 0.0;  ///< the best rate evaluated, within [-rate_limit, rate_limit].
  double value = -std::numeric_limits<double>::infinity();  ///< V there.
  int evaluations = 0;                                      ///< of the objective.
  int non_finite_values = 0;  ///< evaluations that returned NaN or inf (treated as -inf, never the best).
  int iterations = 0;         ///< the back-end's own count (bracket reductions, NLopt: evaluations).
  PolicyTermination termination = PolicyTermination::failed;  ///< how the search ended.
  std::string message;                                        ///< the back-end's own words, may be empty.
  double time_s = 0.0;                                        ///< wall time (s).

  std::string brief_report() const;  ///< one line.
  std::string full_report() const;   ///< several lines, every field.
};
/// Writes summary.brief_report().
std::ostream& operator<<(std::ostream& out, const PolicyOptimizationSummary& summary);

/// The objective as a search sees it: every call counted, non-finite values counted and read as -inf, the
/// best point kept.
class CountedObjective {
 public:
  /// Refers to `objective`, which must outlive this.
  explicit CountedObjective(const ScalarObjective& objective) : objective_(objective) {}
  /// V at `rate_radps`, counted; a non-finite value is counted and returned as -inf.
  double value(double rate_radps);
  /// As value(); a non-finite derivative is returned as 0. Needs objective.value_and_derivative.
  double value_and_derivative(double rate_radps, double& derivative);
  /// Calls so far.
  int evaluations() const { return evaluations_; }
  /// Calls that returned NaN or inf.
  int non_finite_values() const { return non_finite_values_; }
  /// The rate of the best value so far (the first point's until one is better).
  double best_rate_radps() const { return best_rate_; }
  /// The best value so far (-inf before any call or when all were non-finite).
  double best_value() const { return best_value_; }

 private:
  double record(double rate_radps, double value);
  const ScalarObjective& objective_;
  int evaluations_ = 0, non_finite_values_ = 0;
  double best_rate_ = 0.0, best_value_ = -std::numeric_limits<double>::infinity();
};

/// A one-dimensional maximiser of the policy's value over the antenna rate (eq. 27): a back-end.
class PolicyOptimizer {
 public:
  explicit PolicyOptimizer(PolicyOptimizerOptions options);  ///< validates `options`.
  virtual ~PolicyOptimizer() = default;
  /// The back-end's name as a config names it ("golden_section").
  virtual std::string name() const = 0;
  /// Whether maximize() needs ScalarObjective::value_and_derivative.
  virtual bool needs_derivative() const { return false; }
  /// The options, validated.
  const PolicyOptimizerOptions& options() const { return options_; }

  /// The maximiser of `objective` over [-rate_limit_radps, rate_limit_radps]; local back-ends start from
  /// `initial_rate_radps` (clamped into the range). Throws InvalidArgument for a bad call (a limit that is
  /// not positive and finite, a missing function); numeric trouble ends up in the summary.
  PolicyOptimizationSummary maximize(const ScalarObjective& objective, double rate_limit_radps,
                                     double initial_rate_radps = 0.0);

 protected:
  /// The search on `objective` over [-rate_limit, rate_limit] from `initial_rate` (already clamped). It
  /// sets termination, iterations and message; the base class fills in the rest of `summary`.
  virtual void search(CountedObjective& objective, double rate_limit_radps, double initial_rate_radps,
                      PolicyOptimizationSummary& summary) = 0;

 private:
  PolicyOptimizerOptions options_;
};

}  // namespace acda::control
