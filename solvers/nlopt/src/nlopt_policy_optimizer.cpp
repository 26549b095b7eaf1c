#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

#include <algorithm>
#include <exception>
#include <memory>

#include <nlopt.h>

#include "acda/require.hpp"

namespace acda::solvers::nlopt {

namespace {

/// What NLopt's C callback needs; an exception thrown by the objective is kept and rethrown after
/// nlopt_optimize (NLopt's C++ wrapper would swallow it).
struct CallbackData {
  nlopt_opt opt;
  control::CountedObjective* objective;
  bool with_derivative;
  std::exception_ptr error;
};

double callback(unsigned, const double* x, double* gradient, void* data) {
  auto& call = *static_cast<CallbackData*>(data);
  try {
    if (gradient != nullptr && call.with_derivative)
      return call.objective->value_and_derivative(x[0], gradient[0]);
    return call.objective->value(x[0]);
  } catch (...) {
    call.error = std::current_exception();
    nlopt_force_stop(call.opt);
    return 0.0;
  }
}

control::PolicyTermination termination_of(nlopt_result result) {
  switch (result) {
    case NLOPT_MAXEVAL_REACHED:
    case NLOPT_MAXTIME_REACHED:
      return control::PolicyTermination::max_evaluations;
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
    case NLOPT_ROUNDOFF_LIMITED:  // the best point is as good as floating point allows
      return control::PolicyTermination::converged;
    default:
      return control::PolicyTermination::failed;
  }
}

}  // namespace

void NloptPolicyOptions::validate() const {
  common.validate("common.");
  const auto& names = nlopt_algorithm_names();
  if (std::find(names.begin(), names.end(), algorithm) == names.end()) {
    std::string allowed = "must be one of:";
    for (const std::string& name : names)
      allowed += " " + name;
    throw InvalidArgument("algorithm", algorithm, allowed);
  }
  if (!(initial_step_fraction > 0.0 && initial_step_fraction <= 1.0))
    throw InvalidArgument("initial_step_fraction", to_text(initial_step_fraction), "must be in (0, 1]");
}

NloptPolicyOptimizer::NloptPolicyOptimizer(NloptPolicyOptions options)
    : PolicyOptimizer((options.validate(), options.common)), options_(std::move(options)) {}

bool NloptPolicyOptimizer::needs_derivative() const {
  return options_.algorithm.starts_with("LD_");
}

void NloptPolicyOptimizer::search(control::CountedObjective& objective, double rate_limit_radps,
                                  double initial_rate_radps, control::PolicyOptimizationSummary& summary) {
  const std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(
      nlopt_create(nlopt_algorithm_from_string(options_.algorithm.c_str()), 1), &nlopt_destroy);
  CallbackData data{opt.get(), &objective, needs_derivative(), nullptr};
  const double lower = -rate_limit_radps, upper = rate_limit_radps;
  nlopt_set_lower_bounds1(opt.get(), lower);
  nlopt_set_upper_bounds1(opt.get(), upper);
  nlopt_set_max_objective(opt.get(), callback, &data);
  nlopt_set_xtol_abs1(opt.get(), options().rate_tolerance_radps);
  nlopt_set_maxeval(opt.get(), options().max_evaluations);
  if (!options_.algorithm.starts_with("GN_")) {
    const double step = options_.initial_step_fraction * (upper - lower);
    nlopt_set_initial_step1(opt.get(), step);
  }
  double x = initial_rate_radps, value = 0.0;
  const nlopt_result result = nlopt_optimize(opt.get(), &x, &value);
  if (data.error)
    std::rethrow_exception(data.error);
  summary.termination = termination_of(result);
  summary.iterations = nlopt_get_numevals(opt.get());
  summary.message = nlopt_result_to_string(result);
}

}  // namespace acda::solvers::nlopt
