#include "two_uav_data.hpp"

#include <boost/random/normal_distribution.hpp>

#include "acda/model/link.hpp"

namespace acda::estimation::testing {

RssiModel default_rssi_model() {
  RssiModel rssi;
  rssi.local_antenna.environment_shift_rad = 0.3;
  rssi.remote_antenna.environment_shift_rad = -0.2;
  rssi.noise_std_db = 2.0;
  return rssi;
}

model::MobilityModel default_mobility() {
  return {};
}

TwoUavData make_two_uav_data(std::uint64_t seed, int steps, const model::GpsModel& gps) {
  const double dt = 1.0;
  const model::MobilityModel mobility = default_mobility();
  Rng maneuvers[2] = {make_stream(seed, 1), make_stream(seed, 2)};
  Rng gps_rng[2] = {make_stream(seed, 3), make_stream(seed, 4)};
  Rng rssi_rng = make_stream(seed, 5);
  boost::random::normal_distribution<double> rssi_noise(0.0, 2.0);
  const model::ManeuverSchedule local = model::sample_maneuver_schedule(mobility, steps, dt, maneuvers[0]);
  const model::ManeuverSchedule remote = model::sample_maneuver_schedule(mobility, steps, dt, maneuvers[1]);
  const RssiModel rssi = default_rssi_model();
  TwoUavData data;
  model::UavState x1(0.0, 0.0, 0.0), x2(40.0, 0.0, 0.0);
  for (int k = 0; k < steps; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    data.local_truth.push_back(x1);
    data.remote_truth.push_back(x2);
    data.local_maneuvers.push_back(local.maneuvers[kk]);
    data.remote_maneuvers.push_back(remote.maneuvers[kk]);
    data.local_gps.push_back(model::measure_gps(x1, gps, k * dt, gps_rng[0]));
    data.remote_gps.push_back(model::measure_gps(x2, gps, k * dt, gps_rng[1]));
    const double heading1 =
        model::optimal_antenna_heading(x1.head<2>(), x2.head<2>(), rssi.local_antenna.environment_shift_rad);
    const double heading2 =
        model::optimal_antenna_heading(x2.head<2>(), x1.head<2>(), rssi.remote_antenna.environment_shift_rad);
    data.local_antenna_heading_rad.push_back(heading1);
    data.remote_antenna_heading_rad.push_back(heading2);
    const LinkGeometry truth{x1.head<2>(), heading1, heading2};
    data.rssi_at_local_dbm.push_back(predicted_rssi_dbm(rssi, truth, x2.head<2>()) + rssi_noise(rssi_rng));
    x1 = model::step_smooth_turn(x1, local.maneuvers[kk], dt);
    x2 = model::step_smooth_turn(x2, remote.maneuvers[kk], dt);
  }
  return data;
}

std::vector<RemoteObservation> remote_observations(const TwoUavData& data,
                                                   const std::vector<model::UavState>& local_track) {
  std::vector<RemoteObservation> observations;
  for (int k = 1; k < data.steps(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    RemoteObservation o;
    o.gps_m = data.remote_gps[kk];
    o.rssi_dbm = data.rssi_at_local_dbm[kk];
    o.geometry = {local_track[kk].head<2>(), data.local_antenna_heading_rad[kk],
                  data.remote_antenna_heading_rad[kk]};
    observations.push_back(o);
  }
  return observations;
}

}  // namespace acda::estimation::testing
