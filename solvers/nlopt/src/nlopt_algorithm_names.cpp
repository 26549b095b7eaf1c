// NLopt-free: also compiled into acda::solvers when NLopt is left out, so that its names answer "not
// available".
#include "acda/solvers/nlopt/nlopt_policy_optimizer.hpp"

namespace acda::solvers::nlopt {

const std::vector<std::string>& nlopt_algorithm_names() {
  static const std::vector<std::string> names{"LN_COBYLA", "LN_BOBYQA",   "LN_NELDERMEAD", "LN_SBPLX",
                                              "GN_DIRECT", "GN_DIRECT_L", "LD_MMA",        "LD_CCSAQ",
                                              "LD_SLSQP",  "LD_LBFGS"};
  return names;
}

std::string nlopt_algorithm_description(const std::string& name) {
  if (name.starts_with("LN_"))
    return "NLopt " + name + ", derivative-free local, from the previous rate";
  if (name.starts_with("GN_"))
    return "NLopt " + name + ", global over the motor's range";
  return "NLopt " + name + ", gradient-based local (dV/du), from the previous rate";
}

}  // namespace acda::solvers::nlopt
