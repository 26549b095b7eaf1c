#include "acda/studies/fusion_gain_sweep.hpp"

#include <cmath>
#include <cstdio>

#include "acda/error.hpp"
#include "acda/studies/reproduce_protocol.hpp"

namespace acda::studies {

namespace {

void require_positive(const std::string& field, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(values[i] > 0.0) || !std::isfinite(values[i])) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", values[i]);
      throw InvalidArgument("fusion_sweep." + field + "[" + std::to_string(i) + "]", text,
                            "must be finite and > 0");
    }
}

}  // namespace

void FusionGainSweepSpec::validate() const {
  scenario.validate();
  bound.validate();
  require_positive("rssi_noise_db", rssi_noise_db);
  require_positive("separation_m", separation_m);
  require_positive("gps_noise_m", gps_noise_m);
}

const char* to_string(SweptParameter parameter) {
  switch (parameter) {
    case SweptParameter::kRssiNoise:
      return "rssi_noise_db";
    case SweptParameter::kSeparation:
      return "separation_m";
    case SweptParameter::kGpsNoise:
      return "gps_noise_m";
  }
  return "";
}

sim::Scenario with_swept(const sim::Scenario& scenario, SweptParameter parameter, double value) {
  sim::Scenario swept = scenario;
  switch (parameter) {
    case SweptParameter::kRssiNoise:
      swept.rssi_noise_std_db = value;
      break;
    case SweptParameter::kSeparation:
      swept = with_separation(scenario, value);
      break;
    case SweptParameter::kGpsNoise:
      for (sim::UavConfig& uav : swept.uavs)
        uav.gps.noise_std_m = value;
      break;
  }
  return swept;
}

FusionGainSweep run_fusion_gain_sweep(const FusionGainSweepSpec& spec,
                                      const std::function<void(int, int)>& progress) {
  spec.validate();
  const int total =
      static_cast<int>(spec.rssi_noise_db.size() + spec.separation_m.size() + spec.gps_noise_m.size() +
                       (spec.bound_grid ? spec.rssi_noise_db.size() * spec.separation_m.size() : 0));
  int done = 0;
  const auto tick = [&] {
    if (progress)
      progress(++done, total);
  };
  FusionGainSweep sweep;
  const auto sweep_one = [&](SweptParameter parameter, const std::vector<double>& values) {
    for (double value : values) {
      sweep.points.push_back(
          {parameter, value,
           sim::run_position_bound_study(with_swept(spec.scenario, parameter, value), spec.bound)});
      tick();
    }
  };
  sweep_one(SweptParameter::kRssiNoise, spec.rssi_noise_db);
  sweep_one(SweptParameter::kSeparation, spec.separation_m);
  sweep_one(SweptParameter::kGpsNoise, spec.gps_noise_m);
  if (!spec.bound_grid)
    return sweep;
  sim::PositionBoundOptions bound_only = spec.bound;
  bound_only.estimation.remote_estimators.clear();
  for (double noise : spec.rssi_noise_db) {
    std::vector<sim::PositionBoundResult>& row = sweep.grid.emplace_back();
    const sim::Scenario noisy = with_swept(spec.scenario, SweptParameter::kRssiNoise, noise);
    for (double separation : spec.separation_m) {
      bound_only.fixed_separation_m = separation;
      row.push_back(sim::run_position_bound_study(noisy, bound_only));
      tick();
    }
  }
  return sweep;
}

}  // namespace acda::studies
