#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace acda::app {

ProgressLine::ProgressLine(std::string label, bool quiet)
    : label_(std::move(label)),
      enabled_(!quiet && ::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressLine::operator()(int completed, int total) const {
  if (!enabled_ || total <= 0)
    return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double remaining = completed > 0 ? elapsed * (total - completed) / completed : 0.0;
  char line[160];
  std::snprintf(line, sizeof line, "\r%s: %d/%d realisations, %.1f s elapsed, about %.1f s left\033[K",
                label_.c_str(), completed, total, elapsed, remaining);
  std::cerr << line << (completed == total ? "\n" : "") << std::flush;
}

}  // namespace acda::app
