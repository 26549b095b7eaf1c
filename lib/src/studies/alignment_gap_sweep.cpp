#include "acda/studies/alignment_gap_sweep.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "acda/error.hpp"
#include "acda/studies/table2.hpp"

namespace acda::studies {

namespace {

void require_all_in(const std::string& field, const std::vector<double>& values, double low, double high,
                    bool whole) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (!(v > low && v <= high) || (whole && v != std::round(v))) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", v);
      char allowed[96];
      std::snprintf(allowed, sizeof allowed, "must be %sin (%g, %g]", whole ? "a whole number " : "", low,
                    high);
      throw InvalidArgument("gap_sweep." + field + "[" + std::to_string(i) + "]", text, allowed);
    }
  }
}

Table2Spec table2_spec_of(const AlignmentGapSpec& spec) {
  Table2Spec table2;
  table2.control = spec.control;
  table2.controllers = {"learned-fused", "gps-alignment"};
  table2.first_seed = spec.first_seed;
  table2.realizations = spec.realizations;
  table2.jobs = spec.jobs;
  return table2;
}

}  // namespace

void AlignmentGapSpec::validate() const {
  table2_spec_of(*this).validate(scenario);
  require_all_in("environment_shift_scale", environment_shift_scale, 0.0, 5.0, false);
  require_all_in("element_count", element_count, 0.0, 64.0, true);
  require_all_in("element_spacing", element_spacing, 0.0, 0.5, false);
  require_all_in("grid_element_count", grid_element_count, 0.0, 64.0, true);
  require_all_in("grid_element_spacing", grid_element_spacing, 0.0, 0.5, false);
  for (double g : gain_min_dbi)
    for (const sim::UavConfig& uav : scenario.uavs)
      if (!(g < uav.antenna.pattern.gain_max_dbi) || !std::isfinite(g))
        throw InvalidArgument(
            "gap_sweep.gain_min_dbi", std::to_string(g),
            "must be finite and below G_max (" + std::to_string(uav.antenna.pattern.gain_max_dbi) + " dBi)");
  for (double scale : environment_shift_scale)
    with_gap_parameter(scenario, GapParameter::kEnvironmentShiftScale, scale).validate();
}

const char* to_string(GapParameter parameter) {
  switch (parameter) {
    case GapParameter::kEnvironmentShiftScale:
      return "environment_shift_scale";
    case GapParameter::kElementCount:
      return "element_count";
    case GapParameter::kElementSpacing:
      return "element_spacing_wavelengths";
    case GapParameter::kGainMin:
      return "gain_min_dbi";
  }
  return "";
}

sim::Scenario with_gap_parameter(const sim::Scenario& scenario, GapParameter parameter, double value) {
  sim::Scenario changed = scenario;
  for (sim::UavConfig& uav : changed.uavs) {
    model::AntennaInEnvironment& antenna = uav.antenna;
    switch (parameter) {
      case GapParameter::kEnvironmentShiftScale:
        antenna.environment_shift_rad *= value;
        break;
      case GapParameter::kElementCount:
        antenna.pattern.element_count = static_cast<int>(value);
        break;
      case GapParameter::kElementSpacing:
        antenna.pattern.element_spacing_wavelengths = value;
        break;
      case GapParameter::kGainMin:
        antenna.pattern.gain_min_dbi = value;
        break;
    }
  }
  return changed;
}

double model_gap_db(const sim::Scenario& scenario) {
  double gap = 0.0;
  for (const sim::UavConfig& uav : scenario.uavs)
    gap +=
        uav.antenna.pattern.gain_dbi(0.0) - uav.antenna.pattern.gain_dbi(uav.antenna.environment_shift_rad);
  return gap;
}

AlignmentGapSweep run_alignment_gap_sweep(const AlignmentGapSpec& spec) {
  spec.validate();
  const Table2Spec table2 = table2_spec_of(spec);
  AlignmentGapSweep sweep;
  // A setting the sweep meets again (the scenario's own value of each parameter) is run once.
  std::vector<std::pair<std::array<double, 4>, AlignmentGapPoint>> done;
  const auto sweep_one = [&](GapParameter parameter, const std::vector<double>& values) {
    for (double value : values) {
      const sim::Scenario scenario = with_gap_parameter(spec.scenario, parameter, value);
      const model::AntennaInEnvironment& antenna = scenario.uavs[0].antenna;
      const std::array<double, 4> key = {parameter == GapParameter::kEnvironmentShiftScale ? value : 1.0,
                                         static_cast<double>(antenna.pattern.element_count),
                                         antenna.pattern.element_spacing_wavelengths,
                                         antenna.pattern.gain_min_dbi};
      const auto seen = std::find_if(done.begin(), done.end(), [&](const auto& d) { return d.first == key; });
      if (seen != done.end()) {
        AlignmentGapPoint again = seen->second;
        again.parameter = parameter;
        again.value = value;
        sweep.points.push_back(again);
        continue;
      }
      const sim::ExperimentResult result = run_table2(scenario, table2);
      AlignmentGapPoint p;
      p.parameter = parameter;
      p.value = value;
      p.model_gap_db = model_gap_db(scenario);
      p.measured_gap_db = result.paired_rssi_difference(0, 1);
      p.learned_angle_error_rad = result.summaries[0].antenna_error_both_rad;
      p.gps_angle_error_rad = result.summaries[1].antenna_error_both_rad;
      p.paper_like = p.measured_gap_db.mean >= kPaperGapLowDb && p.measured_gap_db.mean <= kPaperGapHighDb &&
                     std::abs(p.gps_angle_error_rad.mean - kPaperGpsAngleErrorRad) <= 0.05;
      sweep.points.push_back(p);
      done.push_back({key, p});
    }
  };
  sweep_one(GapParameter::kEnvironmentShiftScale, spec.environment_shift_scale);
  sweep_one(GapParameter::kElementCount, spec.element_count);
  sweep_one(GapParameter::kElementSpacing, spec.element_spacing);
  sweep_one(GapParameter::kGainMin, spec.gain_min_dbi);
  for (double gain_min : spec.gain_min_dbi)
    for (double count : spec.grid_element_count)
      for (double spacing : spec.grid_element_spacing) {
        sim::Scenario s = with_gap_parameter(spec.scenario, GapParameter::kGainMin, gain_min);
        s = with_gap_parameter(s, GapParameter::kElementCount, count);
        s = with_gap_parameter(s, GapParameter::kElementSpacing, spacing);
        sweep.grid.push_back({gain_min, count, spacing, model_gap_db(s)});
      }
  return sweep;
}

}  // namespace acda::studies
