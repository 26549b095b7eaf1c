#pragma once
// The progress line of the long commands, on standard error: "acda estimate: 7/10 realisations, 3.2 s
// elapsed, about 1.4 s left", rewritten in place. Silent when standard error is not a terminal or when
// asked to be quiet, so logs and pipes get only the results.
#include <chrono>
#include <string>

namespace acda::app {

class ProgressLine {
 public:
  /// `label`: what runs, e.g. "acda estimate"; `quiet`: never print.
  ProgressLine(std::string label, bool quiet);
  /// (completed, total) as the studies report it; the last call ends the line.
  void operator()(int completed, int total) const;
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace acda::app
