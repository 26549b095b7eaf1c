#pragma once
// What every estimator and controller that takes an expectation over the remote UAV's uncertain new maneuver
// (Theorem 1's Step 4, the value function of eq. 25) shares beyond MobilityModel::maneuver_distribution():
// the default point set and the checks of a switching model.
#include <memory>
#include <string>

#include "acda/model/mobility.hpp"
#include "acda/uq/joint_distribution.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::estimation {

/// `backend`, or MPCM with 3 points per input (the paper's 3x3) when it is null.
std::shared_ptr<const uq::PointSetBackend> maneuver_backend_or_default(
    const std::shared_ptr<const uq::PointSetBackend>& backend);

/// What a remote estimator needs of a UAV's mobility beyond MobilityModel::validate: a proper new-maneuver
/// pdf (for the uniform and normal of eqs. 2-3, speed_min < speed_max and curvature std > 0, both wide enough
/// for their Gauss rules in double precision, uq/distributions.hpp; MobilityModel
/// allows a fixed speed and curvature for a simulated flight). Throws acda::InvalidArgument naming `prefix` +
/// the field and why, `prefix` being the mobility's as the user wrote it ("uav2.mobility.").
void validate_new_maneuver_pdf(const std::string& prefix, const model::MobilityModel& mobility);

/// What a switching model needs: MobilityModel::validate, validate_new_maneuver_pdf, and P <= 1 for `form` at
/// `step_s`. Throws acda::InvalidArgument naming `prefix` + the field.
void validate_switching_model(const std::string& prefix, const model::MobilityModel& mobility, double step_s,
                              model::SwitchProbabilityForm form);

}  // namespace acda::estimation
