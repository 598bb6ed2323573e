#include "runs/interruption.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "approx.h"
#include "cli.h"
#include "runs/ensemble.h"
#include "runs/result_json.h"

using namespace knudsen;

namespace {
// Four replicas of N = 20 at e = 0.99 on two threads, about a second of work. Few rods leave long
// stretches without an event, where a clock moved on by a slice end used to change the rounding
// of a resumed run.
runs::EnsembleConfig run_to_stop(const std::string& checkpoint) {
  runs::EnsembleConfig e;
  e.md.system = {20, 1000.0, 1.0, 0.99, 1.0};
  e.md.duration = 1e5 * e.md.system.t0();
  e.md.transient = 1000 * e.md.system.t0();
  e.md.seed = 11;
  e.md.bin = 10.0;  // coarse bins: a small checkpoint
  e.md.trace_every = e.md.duration / 256;
  e.replicas = 4;
  e.threads = 2;
  e.checkpoint.path = checkpoint;
  e.checkpoint.every = 600;  // only a stop writes the file
  e.checkpoint.params = "interruption test";
  return e;
}

nlohmann::json stopped_results(const std::vector<runs::ReplicaRecord>& records) {
  nlohmann::json j;
  runs::write_results(j, records, run_to_stop("").md.system, run_to_stop("").md.bin);
  return {
      {"profile", j["profile"]}, {"trace", j["trace"]}, {"collisions", j["meta"]["collisions"]}};
}

// Runs `config`, asking it to stop after `delay` seconds; returns the signal it was stopped by
// (0 when it ran to its end first).
int stopped_after(const runs::EnsembleConfig& config, double delay) {
  std::thread stopper([delay] {
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    runs::request_stop(SIGTERM);
  });
  int signal = 0;
  try {
    runs::run_ensemble(config);
  } catch (const runs::Interrupted& stop) {
    signal = stop.signal;
  }
  stopper.join();
  runs::clear_stop();
  return signal;
}
}  // namespace

TEST_CASE(
    "A run asked to stop saves every replica where it stands, and resuming it gives the "
    "uninterrupted run's bits",
    "[runs][checkpoint]") {
  const std::string ckpt = test::scratch("interrupted.ckpt");
  std::remove(ckpt.c_str());
  const auto start = std::chrono::steady_clock::now();
  const auto expected = stopped_results(runs::run_ensemble(run_to_stop("")).records);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  SECTION("stopped during the run") {
    CAPTURE(seconds);
    REQUIRE(stopped_after(run_to_stop(ckpt), 0.3 * seconds) == SIGTERM);
  }
  SECTION("stopped before the first event") {
    runs::request_stop(SIGTERM);
    CHECK_THROWS_AS(runs::run_ensemble(run_to_stop(ckpt)), runs::Interrupted);
    runs::clear_stop();
  }
  REQUIRE(test::file_exists(ckpt));
  auto resumed = run_to_stop(ckpt);
  resumed.checkpoint.resume = ckpt;
  CHECK(stopped_results(runs::run_ensemble(resumed).records) == expected);
  std::remove(ckpt.c_str());
}

TEST_CASE("Without a checkpoint a stop request still ends the run", "[runs]") {
  CHECK(stopped_after(run_to_stop(""), 0.0) == SIGTERM);
}
