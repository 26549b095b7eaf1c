#pragma once
// The remote UAV's uncertain new maneuver (eqs. 2-3) as uq sees it, shared by every estimator and controller
// that takes an expectation over it (Theorem 1's Step 4, the value function of eq. 25, the particle filter).
#include <memory>
#include <string>

#include "acda/model/mobility.hpp"
#include "acda/uq/joint_distribution.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::estimation {

/// Speed U[speed_min, speed_max] and curvature N(mean, std^2), in that order ("speed_mps",
/// "curvature_per_m").
uq::JointDistribution new_maneuver_distribution(const model::MobilityModel& mobility);

/// `backend`, or MPCM with 3 points per input (the paper's 3x3) when it is null.
std::shared_ptr<const uq::PointSetBackend> maneuver_backend_or_default(
    const std::shared_ptr<const uq::PointSetBackend>& backend);

/// What a switching model needs beyond MobilityModel::validate: speed_min < speed_max and curvature std > 0
/// (a proper new-maneuver pdf), and P <= 1 for `form` at `step_s`. Throws acda::InvalidArgument naming
/// `prefix` + the field.
void validate_switching_model(const std::string& prefix, const model::MobilityModel& mobility, double step_s,
                              model::SwitchProbabilityForm form);

}  // namespace acda::estimation
