// Checkpoint and resume from the outside: a run killed with SIGKILL at random moments and
// resumed from its checkpoint each time writes the same profiles, trace and gas counts, bit for
// bit, as the run that was never interrupted.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "approx.h"
#include "cli.h"

using namespace knudsen::test;

namespace {

// Starts the binary with `args`; sends it `signal` after `delay` seconds unless it ended, and
// returns its wait status.
int run_signalled(const std::vector<std::string>& args, double delay, int signal) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = KNUDSEN_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(delay);
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, signal);
  ::waitpid(pid, &status, 0);
  return status;
}

// Kills the binary with SIGKILL after `delay` seconds unless it ended; true when it ran to its
// end (exit status 0).
bool run_or_kill(const std::vector<std::string>& args, double delay) {
  const int status = run_signalled(args, delay, SIGKILL);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Runs args to the end (killed after 600 s), requires exit status 0, and returns its wall
// seconds: the uninterrupted reference that the interrupted runs are timed against.
double timed_reference(const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  REQUIRE(run_or_kill(args, 600));
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json results(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  nlohmann::json gas = nlohmann::json::array();
  for (const auto& r : j.at("replicas")) gas.push_back(r.at("gas"));
  return {{"profile", j.at("profile")},
          {"trace", j.at("trace")},
          {"collisions", j.at("meta").at("collisions")},
          {"gas", j.at("meta").at("gas")},
          {"state", j.at("meta").value("state", nlohmann::json())},
          {"replica_gas", gas}};
}

}  // namespace

TEST_CASE("A run killed at random moments and resumed each time gives the uninterrupted run's bits",
          "[cli][checkpoint][kill]") {
  const std::string ref = scratch("resume_ref.json"), out = scratch("resume_out.json");
  const std::string ckpt = scratch("resume.ckpt");
  // A few seconds of work: transient and averaging, cluster start, with the trace on.
  // Slices of ~0.02 s, and ~4 s of work (2.9e7 collisions) in all.
  const std::vector<std::string> base = {"md",     "--N",         "187",  "--e",
                                         "0.9999", "--transient", "5000", "--duration",
                                         "100000", "--seed",      "5",    "--quiet"};
  std::vector<std::string> plain = base;
  plain.insert(plain.end(), {"--out", ref});
  const double seconds = timed_reference(plain);
  const nlohmann::json expected = results(ref);

  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 3; ++trial) {
    std::remove(ckpt.c_str());
    std::remove(out.c_str());
    std::vector<double> kills;
    bool done = false;
    for (int attempt = 0; !done; ++attempt) {
      REQUIRE(attempt < 200);
      std::vector<std::string> args = base;
      args.insert(args.end(), {"--out", out, "--checkpoint", ckpt, "--checkpoint-every", "0.5"});
      if (file_exists(ckpt)) args.insert(args.end(), {"--resume", ckpt});
      // Kill after a random fraction of the uninterrupted run's time (a checkpoint is written about
      // once a second); after six kills the run may finish.
      const double delay = std::uniform_real_distribution<double>(0.1, 0.45)(rng) * seconds;
      done = run_or_kill(args, attempt < 6 ? delay : 600);
      if (!done) kills.push_back(delay);
    }
    CAPTURE(trial, kills, seconds);
    std::printf("checkpoint kill-and-resume trial %d: killed after %zu runs of", trial,
                kills.size());
    for (double k : kills) std::printf(" %.2f s", k);
    std::printf(" (uninterrupted: %.2f s)\n", seconds);
    CHECK(kills.size() >= 1);
    CHECK(results(out) == expected);
  }
  for (const auto& f : {ref, out, ckpt}) std::remove(f.c_str());
  // A kill during a write leaves the temporary file of the write behind (the target is intact).
  for (const auto& entry : std::filesystem::directory_iterator("."))
    for (const auto& f : {ckpt, out})
      if (entry.path().filename().string().rfind(f + ".tmp.", 0) == 0)
        std::filesystem::remove(entry.path());
}

TEST_CASE(
    "A run sent SIGTERM saves its state and exits with status 75, and resumed it gives the "
    "uninterrupted run's bits",
    "[cli][checkpoint][kill]") {
  const std::string ref = scratch("term_ref.json"), out = scratch("term_out.json");
  const std::string ckpt = scratch("term.ckpt");
  // Two replicas of N = 20 (long stretches without an event, see tests/runs/interruption_test)
  // on two threads, about a second of work, in coarse bins (a small checkpoint); the periodic
  // checkpoint is far off, so only the signal can write one.
  const std::vector<std::string> base = {
      "md",         "--N",   "20",         "--e",     "0.99",      "--transient", "1000",
      "--duration", "1e5",   "--replicas", "2",       "--threads", "2",           "--seed",
      "7",          "--bin", "10",         "--quiet", "--out"};
  std::vector<std::string> plain = base;
  plain.push_back(ref);
  const double seconds = timed_reference(plain);
  std::vector<std::string> args = base;
  args.insert(args.end(), {out, "--checkpoint", ckpt, "--checkpoint-every", "600"});

  SECTION("SIGTERM during the averaging") {
    const double delay = 0.4 * seconds;
    const int status = run_signalled(args, delay, SIGTERM);
    CAPTURE(seconds, delay, status);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 75);
  }
  SECTION("SIGINT (Ctrl-C) saves it too, and the run ends as interrupted") {
    const double delay = 0.4 * seconds;
    const int status = run_signalled(args, delay, SIGINT);
    CAPTURE(seconds, delay, status);
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == SIGINT);
  }
  CHECK(file_exists(ckpt));
  CHECK_FALSE(file_exists(out));
  std::vector<std::string> resumed = args;
  resumed.insert(resumed.end(), {"--resume", ckpt});
  REQUIRE(WEXITSTATUS(run_signalled(resumed, 600, SIGKILL)) == 0);
  CHECK(results(out) == results(ref));
  for (const auto& f : {ref, out, ckpt}) std::remove(f.c_str());
}

TEST_CASE("Without a checkpoint, SIGTERM ends a run at once, as it always did", "[cli]") {
  const std::string out = scratch("term_plain.json");
  const int status = run_signalled(
      {"md", "--N", "567", "--duration", "1e6", "--quiet", "--out", out}, 0.3, SIGTERM);
  CAPTURE(status);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK_FALSE(file_exists(out));
}

TEST_CASE(
    "A run that ends its replicas once they have clustered, stopped by SIGTERM and resumed, gives "
    "the uninterrupted run's bits and stops where it does",
    "[cli][checkpoint][kill][state]") {
  const std::string ref = scratch("cl_ref.json"), out = scratch("cl_out.json");
  const std::string ckpt = scratch("cl.ckpt"), partial = scratch("cl_partial.json");
  // N = 20, e = 0.99 from the homogeneous start clusters within 2e4 t0; each replica then stops
  // at the first round end 3e4 t0 later, at different rounds.
  const std::vector<std::string> base = {"md",          "--N",
                                         "20",          "--e",
                                         "0.99",        "--init",
                                         "homogeneous", "--duration",
                                         "1000",        "--max-duration",
                                         "1024000",     "--after-clustering",
                                         "30000",       "--replicas",
                                         "4",           "--seed",
                                         "1",           "--bin",
                                         "10",          "--quiet",
                                         "--out"};
  std::vector<std::string> plain = base;
  plain.push_back(ref);
  const double seconds = timed_reference(plain);
  const nlohmann::json expected = results(ref);
  const nlohmann::json r = read_json(ref);
  CHECK(r.at("meta").at("stop").at("reason") ==
        "every replica clustered and averaged after-clustering beyond it");
  for (const auto& rep : r.at("replicas")) {
    const auto& c = rep.at("state").at("clustering");
    CAPTURE(rep.at("index"), c.dump());
    REQUIRE(c.at("seen").get<bool>());
    // It ran at least 3e4 t0 past clustering, and stopped at the first round end that did: the
    // round before would have been short of it.
    const double t = rep.at("averaged_time").get<double>() / 1000, tc = c.at("t0").get<double>();
    CHECK(t - tc >= 30000);
    CHECK(t / 2 - tc < 30000);
  }
  std::vector<std::string> args = base;
  args.insert(args.end(),
              {out, "--checkpoint", ckpt, "--checkpoint-every", "0", "--partial", partial});
  int stops = 0;
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::vector<std::string> a = args;
    if (file_exists(ckpt)) a.insert(a.end(), {"--resume", ckpt});
    const int status = run_signalled(a, attempt < 3 ? 0.3 * seconds : 600, SIGTERM);
    REQUIRE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 0) break;
    CHECK(WEXITSTATUS(status) == 75);
    ++stops;
  }
  CAPTURE(seconds, stops);
  CHECK(stops >= 1);
  CHECK(results(out) == expected);
  for (const auto& f : {ref, out, ckpt, partial}) std::remove(f.c_str());
}
