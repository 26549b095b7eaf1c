#pragma once
// A UAV's part of a config, by the number a user writes (1 or 2).
#include <cstddef>
#include <string>

#include "acda/error.hpp"
#include "config_keys.hpp"

namespace acda::python {

/// UAV 1's or 2's settings; throws acda::InvalidArgument naming "uav" for another number.
inline const sim::UavConfig& uav_of(const app::Config& config, int uav) {
  if (uav != 1 && uav != 2)
    throw InvalidArgument("uav", std::to_string(uav), "must be 1 or 2");
  return config.scenario.uavs[static_cast<std::size_t>(uav - 1)];
}

}  // namespace acda::python
