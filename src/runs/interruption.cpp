#include "runs/interruption.h"

#include <atomic>
#include <csignal>
#include <string>

namespace knudsen::runs {

namespace {
// Written by a signal handler, read by the replicas' threads: it must be lock-free.
std::atomic<int> pending{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal) {
  request_stop(signal);
}
}  // namespace

void stop_on_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

void request_stop(int signal) {
  pending.store(signal, std::memory_order_relaxed);
}

int stop_requested() {
  return pending.load(std::memory_order_relaxed);
}

void clear_stop() {
  pending.store(0, std::memory_order_relaxed);
}

void throw_if_stop_requested() {
  if (const int s = stop_requested()) throw Interrupted(s);
}

Interrupted::Interrupted(int s)
    : std::runtime_error("stopped by signal " + std::to_string(s)), signal(s) {}

}  // namespace knudsen::runs
