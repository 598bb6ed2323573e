#pragma once
// Stopping a run early on request: SIGTERM (what a batch scheduler sends at a time limit, on
// preemption and on scancel) or SIGINT (Ctrl-C). The replicas stop at their next event boundary,
// the run writes its checkpoint and ends, and --resume then continues it bit-identically.
#include <stdexcept>

namespace knudsen::runs {

// The exit status of a run stopped this way: EX_TEMPFAIL of sysexits.h ("try again"). It is not
// zero, so make counts the target as not made and runs it again, which resumes.
constexpr int kInterruptedStatus = 75;

// Installs handlers of SIGTERM and SIGINT that request a stop.
void stop_on_signals();
// Asks every running replica to stop (async-signal-safe); `signal` says why.
void request_stop(int signal);
// The signal of a pending request, 0 when there is none.
int stop_requested();
// Withdraws a request (for tests that run several ensembles in one process).
void clear_stop();
// Throws Interrupted when a stop has been requested.
void throw_if_stop_requested();

struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal);
  int signal;
};

}  // namespace knudsen::runs
