#include "acda/sim/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "acda/error.hpp"

namespace acda::sim {

int resolve_jobs(int requested, const std::string& key) {
  if (requested < 0)
    throw InvalidArgument(key, std::to_string(requested), "must be >= 0 (0: every core)");
  if (requested > 0)
    return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void for_each_index(int count, int jobs, const std::function<void(int index)>& task,
                    const IndexProgress& progress) {
  if (count <= 0)
    return;
  const int threads = std::min(resolve_jobs(jobs), count);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards completed, first_error and the progress callback
  int completed = 0;
  std::exception_ptr first_error;
  const auto work = [&] {
    for (int i = next++; i < count && !failed; i = next++) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first_error)
          first_error = std::current_exception();
        failed = true;
        return;
      }
      const std::lock_guard lock(mutex);
      ++completed;
      if (progress)
        progress(completed, count);
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back(work);
  }  // the jthreads join here
  if (first_error)
    std::rethrow_exception(first_error);
}

}  // namespace acda::sim
