#pragma once
// What an interrupted run undoes before it dies. SIGINT, SIGTERM and SIGHUP are blocked in every thread
// and taken by one watcher thread (InterruptWatcher, made first thing in main): it runs every registered
// cleanup, then lets the signal end the process as it would have (exit status 128 + signal to a shell).
// SIGXFSZ is ignored, so a write past the file-size limit fails (and is reported) instead of killing.
#include <functional>
#include <mutex>

namespace acda::app {

/// Starts the watcher; made once, before any other thread (MPI's and the studies' threads inherit the
/// blocked signals from it).
class InterruptWatcher {
 public:
  InterruptWatcher();
  InterruptWatcher(const InterruptWatcher&) = delete;
  InterruptWatcher& operator=(const InterruptWatcher&) = delete;
};

/// A cleanup run on a signal while this object lives. The watcher holds interrupt_mutex() while it runs
/// the cleanups, so work that must not be cut in two (creating a file, renaming into place) holds it too.
/// Cleanups run on the watcher thread, with interrupt_mutex() held: they must not lock it.
class InterruptCleanup {
 public:
  explicit InterruptCleanup(std::function<void()> cleanup);
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;

 private:
  std::function<void()> cleanup_;
};

/// Held by the watcher while it cleans up; see InterruptCleanup.
std::mutex& interrupt_mutex();

}  // namespace acda::app
