#pragma once
// Synthetic RSSI samples of a 3-D link for the 3-D fits' tests: the truth is model::rssi_dbm's 3-D link
// (pan_tilt.hpp), not the fitted model. The own UAV flies a straight climbing line, the remote one a
// circle above it; the own antenna's axis is the true best axis plus an offset drawn uniformly in
// +-probe_rad in azimuth and in elevation; the remote antenna points along its own best axis.
#include <cmath>
#include <vector>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/learning/pan_tilt_rssi_model.hpp"
#include "acda/model/pan_tilt.hpp"
#include "acda/random.hpp"

namespace acda::testing_support {

/// How the samples are drawn.
struct PanTiltLink {
  learning::PanTiltEnvironment truth{11.0, -8.0, 0.15, -0.08};  ///< the own antenna's environment
  double probe_rad = 0.5;                                       ///< the axis's offsets, uniform in +-this
  double rssi_noise_db = 0.0;                                   ///< the RSSI's noise (sd)
  model::LinkBudget link;                                       ///< the radio
};

/// The own antenna of `link.truth` (the 8-element pattern's shape).
inline model::PanTiltAntenna own_antenna_of(const PanTiltLink& link) {
  return learning::PanTiltRssiModel{}.own_antenna(link.truth);
}

/// The fitted model of `link` (same type: the remote has the truth's G_max).
inline learning::PanTiltRssiModel model_of(const PanTiltLink& link) {
  learning::PanTiltRssiModel model;
  model.link = link.link;
  return model;
}

/// `count` samples drawn with `rng`.
inline std::vector<learning::PanTiltRssiSample> pan_tilt_samples(const PanTiltLink& link, int count,
                                                                 Rng& rng) {
  boost::random::uniform_real_distribution<double> offset(-link.probe_rad, link.probe_rad);
  boost::random::normal_distribution<double> noise(0.0, link.rssi_noise_db > 0.0 ? link.rssi_noise_db : 1.0);
  const model::PanTiltAntenna own = own_antenna_of(link);
  model::PanTiltAntenna remote = own;  // of the same type, pointing along its own best axis
  remote.azimuth_shift_rad = -0.05;
  remote.elevation_shift_rad = 0.03;
  std::vector<learning::PanTiltRssiSample> samples;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d here(12.0 * k, 2.0 * k, 80.0 + 1.5 * k);
    const double angle = 0.3 * k;
    const Eigen::Vector3d there = here + Eigen::Vector3d(250.0 * std::cos(angle), 250.0 * std::sin(angle),
                                                         60.0 + 20.0 * std::sin(0.2 * k));
    const model::Pointing best = model::optimal_pointing(here, there, own);
    const model::Pointing axis =
        model::normalized({best.azimuth_rad + offset(rng), best.elevation_rad + offset(rng)});
    const model::LinkEnd3d own_end{here, axis, &own};
    const model::LinkEnd3d remote_end{there, model::optimal_pointing(there, here, remote), &remote};
    double rssi = model::rssi_dbm(link.link, own_end, remote_end);
    if (link.rssi_noise_db > 0.0)
      rssi += noise(rng);
    samples.push_back({here, there, axis, rssi});
  }
  return samples;
}

}  // namespace acda::testing_support
