#include "acda/estimation/rssi_screen.hpp"

#include <algorithm>
#include <cmath>

#include "acda/require.hpp"

namespace acda::estimation {

void RssiScreenOptions::validate(const std::string& prefix) const {
  if (window < 3 || window > 101)
    throw InvalidArgument(prefix + "window", std::to_string(window), "must be in [3, 101]");
  require_positive(prefix + "threshold_db", threshold_db);
}

RssiScreen::RssiScreen(const RssiScreenOptions& options) : options_(options) {
  recent_.reserve(static_cast<std::size_t>(options_.window));
  sorted_.reserve(static_cast<std::size_t>(options_.window));
}

bool RssiScreen::admit(double rssi_dbm) {
  constexpr std::size_t kSmallestWindow = 3;
  bool used = true;
  if (recent_.size() >= kSmallestWindow) {
    sorted_.assign(recent_.begin(), recent_.end());  // within its reserved capacity: no allocation
    const auto middle = sorted_.begin() + static_cast<std::ptrdiff_t>(sorted_.size() / 2);
    std::nth_element(sorted_.begin(), middle, sorted_.end());
    used = std::abs(rssi_dbm - *middle) <= options_.threshold_db;
  }
  if (recent_.size() < static_cast<std::size_t>(options_.window))
    recent_.push_back(rssi_dbm);
  else
    recent_[next_] = rssi_dbm;
  next_ = (next_ + 1) % static_cast<std::size_t>(options_.window);
  screened_ += used ? 0 : 1;
  return used;
}

void RssiScreen::reset() {
  recent_.clear();
  next_ = 0;
}

}  // namespace acda::estimation
