#include "interrupt_cleanup.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>
#include <thread>
#include <vector>

namespace acda::app {
namespace {

sigset_t interrupt_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  return signals;
}

// Never destroyed: a signal may come while static objects are torn down at exit.
std::vector<std::function<void()>*>& cleanups() {
  static auto* registered = new std::vector<std::function<void()>*>;
  return *registered;
}

[[noreturn]] void watch(sigset_t signals) {
  int signal_number = 0;
  while (sigwait(&signals, &signal_number) != 0) {
  }
  interrupt_mutex().lock();  // kept: the process ends below
  for (std::function<void()>* cleanup : cleanups())
    (*cleanup)();
  // The signal's own action now: the process ends as an uncaught signal ends it.
  ::signal(signal_number, SIG_DFL);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal_number);
  pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
  ::raise(signal_number);
  std::_Exit(128 + signal_number);  // not reached
}

}  // namespace

std::mutex& interrupt_mutex() {
  static auto* mutex = new std::mutex;
  return *mutex;
}

InterruptWatcher::InterruptWatcher() {
  ::signal(SIGXFSZ, SIG_IGN);
  const sigset_t signals = interrupt_signals();
  if (const int error = pthread_sigmask(SIG_BLOCK, &signals, nullptr); error != 0)
    throw std::system_error(error, std::generic_category(), "cannot block the interrupt signals");
  std::thread(watch, signals).detach();
}

InterruptCleanup::InterruptCleanup(std::function<void()> cleanup) : cleanup_(std::move(cleanup)) {
  const std::lock_guard<std::mutex> lock(interrupt_mutex());
  cleanups().push_back(&cleanup_);
}

InterruptCleanup::~InterruptCleanup() {
  const std::lock_guard<std::mutex> lock(interrupt_mutex());
  auto& registered = cleanups();
  registered.erase(std::remove(registered.begin(), registered.end(), &cleanup_), registered.end());
}

}  // namespace acda::app
