// knudsen md: event-driven molecular dynamics of the horizontal array (paper Sec. II).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <optional>

#include "commands/scene_specs.h"
#include "common/command.h"
#include "common/error.h"
#include "common/number_list.h"
#include "common/output.h"
#include "common/params.h"
#include "runs/ensemble.h"
#include "runs/gas_statistics.h"
#include "runs/interruption.h"
#include "runs/result_json.h"
#include "runs/run_control.h"

namespace knudsen {
namespace {

// How many replicas md runs and what it multiplies the scene's duration by: --duration-scale,
// and with --replicas-at-most K a run of more replicas cut to K, each longer by replicas over K so
// that the total is kept. A level that cuts the averaging time cuts replicas before their
// length: a replica's length decides which of the cluster's rare slow expansions it can meet, the
// count only how well their scatter is known. md-plan prints it for the shard plan
// (tools/shard-plan.sh).
struct Averaging {
  long long replicas = 1;
  double scale = 1;
};

Averaging averaging_of(const Params& p) {
  require(p.integer("replicas") >= 1 && p.integer("replicas") <= 4096, "replicas", "in [1, 4096]",
          std::to_string(p.integer("replicas")));
  Averaging a{p.integer("replicas"), p.real("duration-scale")};
  require(std::isfinite(a.scale) && a.scale > 0, "duration-scale", "> 0", to_text(a.scale));
  if (p.has("replicas-at-most")) {
    const long long most = p.integer("replicas-at-most");
    require(most >= 1 && most <= 4096, "replicas-at-most", "in [1, 4096]", std::to_string(most));
    if (a.replicas > most) {
      a.scale *= static_cast<double>(a.replicas) / static_cast<double>(most);
      a.replicas = most;
    }
  }
  return a;
}

int run_md_command(int argc, char** argv) {
  Params p = Params::parse("md", commands::scene_specs("md"), argc, argv);
  runs::EnsembleConfig e;
  runs::MdConfig& c = e.md;
  c.system = commands::system_of(p);
  const Averaging averaging = averaging_of(p);
  const long long replicas = averaging.replicas;
  const double scale = averaging.scale;
  p.derive("bin", c.system.d > 0 ? c.system.d : c.system.L / 1000);
  p.derive("trace-every", p.real("duration") * scale / 4096);
  const double t0 = c.system.t0();
  const double duration = p.real("duration") * scale, transient = p.real("transient");
  const double bin = p.real("bin"), trace = p.real("trace-every");
  require(std::isfinite(duration) && duration > 0, "duration", "> 0 (in t0)", to_text(duration));
  require(std::isfinite(transient) && transient >= 0, "transient", ">= 0 (in t0)",
          to_text(transient));
  require(std::isfinite(bin) && bin > 0 && bin <= c.system.L, "bin", "in (0, L]", to_text(bin));
  require(c.system.L / bin <= 1e6, "bin", "at least L/1e6 (at most a million bins)", to_text(bin));
  require(std::isfinite(trace) && trace > 0, "trace-every", "> 0 (in t0)", to_text(trace));
  require(duration / trace <= 1e7, "trace-every", "at least duration/1e7 (at most 1e7 samples)",
          to_text(trace));
  require(p.integer("seed") >= 0, "seed", "a non-negative integer",
          std::to_string(p.integer("seed")));
  require(p.integer("first-replica") >= 0 && p.integer("first-replica") <= 1000000000,
          "first-replica", "in [0, 1e9]", std::to_string(p.integer("first-replica")));
  require(p.integer("threads") >= 1 && p.integer("threads") <= 256, "threads", "in [1, 256]",
          std::to_string(p.integer("threads")));
  if (p.has("max-duration")) {
    const double longest = p.real("max-duration");
    require(std::isfinite(longest) && longest >= duration, "max-duration", ">= duration (in t0)",
            to_text(longest));
    e.max_duration = longest * t0;
  }
  // A flag that acts on the rounds of --max-duration is refused without it.
  const auto needs_rounds = [&](const std::string& flag, const std::string& why) {
    require(p.has("max-duration"), "max-duration", "given with --" + flag + " (" + why + ")",
            "unset");
  };
  if (p.has("target-error")) {
    const double te = p.real("target-error");
    require(std::isfinite(te) && te > 0, "target-error", "> 0", to_text(te));
    needs_rounds("target-error", "the longest averaging time, in t0");
    // The error aimed at compares blocking with the replicas' scatter, which needs two.
    require(replicas >= 2, "replicas", "at least 2 with --target-error", std::to_string(replicas));
    e.target_error = te;
  }
  if (p.has("max-collisions")) {
    const double cap = p.real("max-collisions");
    needs_rounds("max-collisions", "the cap ends the rounds that --max-duration asks for");
    require(std::isfinite(cap) && cap >= 1 && cap <= 1e18, "max-collisions", "in [1, 1e18]",
            to_text(cap));
    e.max_collisions = cap;
  }
  if (p.has("after-clustering")) {
    const double after = p.real("after-clustering");
    needs_rounds("after-clustering", "the budget of a replica that does not cluster, in t0");
    require(std::isfinite(after) && after > 0, "after-clustering", "> 0 (in t0)", to_text(after));
    e.after_clustering_t0 = after;
  }
  if (p.has("snapshot-every")) {
    const double every = p.real("snapshot-every");
    require(std::isfinite(every) && every > 0 && duration / every <= 1e9, "snapshot-every",
            "> 0 and at least duration/1e9 (in t0)", to_text(every));
    c.snapshot_every = every * t0;
  }
  if (p.has("snapshot-at")) {
    // Every time must lie within the run; with a target the run may last up to max-duration.
    const double last = transient + (e.max_duration > 0 ? e.max_duration / t0 : duration);
    const std::string allowed =
        "comma-separated times in t0, each in [0, transient + duration] = [0, " + to_text(last) +
        "], at most 10000 of them";
    std::vector<double> at = parse_number_list(p.text("snapshot-at"), "snapshot-at", allowed);
    for (double t : at) require(t >= 0 && t <= last, "snapshot-at", allowed, to_text(t));
    require(at.size() <= 10000 && at.size() * static_cast<double>(c.system.N) <= 1e8, "snapshot-at",
            allowed + " and at most 1e8 rod positions in all",
            std::to_string(at.size()) + " times");
    std::sort(at.begin(), at.end());
    for (double t : at) c.snapshot_at.push_back(t * t0);
  }
  e.observable = p.text("observable");
  e.replicas = static_cast<int>(replicas);
  e.first_replica = static_cast<int>(p.integer("first-replica"));
  e.threads = static_cast<int>(p.integer("threads"));
  c.init = p.text("init");
  c.transient = transient * t0;
  c.duration = duration * t0;
  c.seed = static_cast<std::uint64_t>(p.integer("seed"));
  c.bin = bin;
  c.trace_every = trace * t0;
  c.observe = 0;
  {
    const std::string allowed = "a comma-separated list of profile, exchange, trace";
    const std::string list = p.text("observe");
    std::size_t from = 0;
    for (;;) {
      const std::size_t comma = list.find(',', from);
      const std::string item = list.substr(from, comma == std::string::npos ? comma : comma - from);
      if (item == "profile")
        c.observe |= observers::kProfile;
      else if (item == "exchange")
        c.observe |= observers::kExchange;
      else if (item == "trace")
        c.observe |= observers::kTrace;
      else
        require(false, "observe", allowed, "\"" + list + "\"");
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
  }
  // The TC model and checkpoints.
  const double tc = p.real("tc");
  require(std::isfinite(tc) && tc >= 0, "tc", ">= 0 (in t0; 0: the TC model off)", to_text(tc));
  c.tc = tc * t0;
  const double every = p.real("checkpoint-every");
  require(std::isfinite(every) && every >= 0, "checkpoint-every", ">= 0 (seconds)", to_text(every));
  if (p.has("checkpoint")) {
    check_writable(p.text("checkpoint"), "--checkpoint");
    e.checkpoint.path = p.text("checkpoint");
  }
  e.checkpoint.every = every;
  if (p.has("resume")) e.checkpoint.resume = p.text("resume");
  // A checkpoint belongs to the parameters the trajectories depend on, not to the run control.
  e.checkpoint.params = runs::trajectory_params(p.to_json()).dump();

  // Read before the run, so that a bad reference fails at once, not after hours.
  std::optional<runs::KnownGasRate> known;
  if (p.has("rare-reference")) known = runs::known_gas_rate(p.text("rare-reference"), c.system);

  const std::string out = p.text("out");
  check_writable(out, "--out");
  if (p.has("csv")) check_writable(p.text("csv"), "--csv");
  if (p.has("partial")) {
    check_writable(p.text("partial"), "--partial");
    require(p.has("max-duration") && p.text("partial") != out, "partial",
            "a file other than --out, with --max-duration (written after every round)",
            p.text("partial"));
  }

  const bool quiet = p.on("quiet");
  double last = 0;
  auto progress = [&](double f, double collisions, double wall) {
    if (quiet || wall < last + 2.0) return;
    last = wall;
    std::fprintf(stderr, "md: %5.1f%% of %s, %.3g collisions, %.3g collisions/s, ETA %.0f s\n",
                 100 * f, e.max_duration > 0 ? "max-duration" : "the run", collisions,
                 collisions / std::max(wall, 1e-9), f > 0 ? wall * (1 - f) / f : 0.0);
  };
  // With a checkpoint, SIGTERM (a scheduler's time limit, preemption, scancel) and SIGINT save
  // the run and end it; without one they end it at once, as they always do.
  if (!e.checkpoint.path.empty()) runs::stop_on_signals();
  const auto w0 = std::chrono::steady_clock::now();
  // The result as it stands after `rounds` rounds, stopped for `reason`.
  auto write_output = [&](const runs::EnsembleResult& res, const std::string& to) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    nlohmann::json j;
    j["meta"] = provenance("md", p, argc, argv);
    runs::write_results(j, res.records, c.system, bin, known ? &*known : nullptr);
    auto& m = j["meta"];
    m["seed"] = c.seed;
    m["wall_seconds"] = wall;
    m["collisions_per_second"] = m["collisions"].get<double>() / std::max(wall, 1e-9);
    m["simulated_time_t0"] = res.records.front().simulated_time / t0;
    m["averaged_time_per_replica_t0"] = res.averaged_time / t0;
    m["stop"] = {{"reason", res.stop_reason}, {"rounds", res.rounds}};
    if (e.max_collisions > 0) m["stop"]["max_collisions"] = e.max_collisions;
    if (e.target_error > 0)
      m["stop"]["target"] = {{"observable", e.observable},
                             {"target_error", e.target_error},
                             {"value", res.target.value},
                             {"error", res.target.error},
                             {"converged", res.target.converged}};
    if (e.target_error > 0 && !res.target.converged)
      m["stop"]["target"]["not_converged_because"] = res.target.reason;
    if (p.has("csv") && to == out) write_file_atomically(p.text("csv"), runs::profile_csv(j));
    write_file_atomically(to, dump_json(j));
    return m["collisions"].get<double>();
  };
  // A long run can also write its result after every round, marked as running, so that what it
  // has found is at hand before it ends (never into --out, whose presence says the run ended).
  if (p.has("partial"))
    e.round_done = [&](const std::vector<runs::Replica>& replicas, int rounds) {
      runs::EnsembleResult now;
      for (const auto& r : replicas) now.records.push_back(runs::make_record(r));
      now.rounds = rounds;
      now.averaged_time = replicas.front().recorder.profile.averaged_time();
      now.stop_reason = "running: the result after round " + std::to_string(rounds);
      write_output(now, p.text("partial"));
    };
  runs::EnsembleResult res;
  try {
    res = runs::run_ensemble(e, progress);
  } catch (const runs::Interrupted& stop) {
    std::fprintf(stderr,
                 "md: stopped by %s; the run is saved in %s (rerun with --resume %s to continue "
                 "it)\n",
                 stop.signal == SIGINT ? "SIGINT" : "SIGTERM", e.checkpoint.path.c_str(),
                 e.checkpoint.path.c_str());
    if (stop.signal == SIGINT) {  // end as interrupted, so that a calling shell stops too
      std::signal(SIGINT, SIG_DFL);
      std::raise(SIGINT);
    }
    return runs::kInterruptedStatus;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double collisions = write_output(res, out);
  if (!quiet)
    std::fprintf(stderr, "md: %s; %.4g collisions in %.2f s (%.3g /s); wrote %s\n",
                 res.stop_reason.c_str(), collisions, wall, collisions / std::max(wall, 1e-9),
                 out.c_str());
  return 0;
}

// md's parameters without its outputs: what md-plan reads of a run.
std::vector<ParamSpec> plan_specs() {
  std::vector<ParamSpec> specs;
  for (auto& s : commands::scene_specs("md"))
    if (s.name != "out") specs.push_back(std::move(s));
  return specs;
}

// The replicas md would run and each one's averaging time in t0, one per line
// ("replicas R", "duration D", D to round-trip precision), without running it.
int run_md_plan_command(int argc, char** argv) {
  const Params p = Params::parse("md-plan", plan_specs(), argc, argv);
  const Averaging a = averaging_of(p);
  const double duration = p.real("duration") * a.scale;
  require(std::isfinite(duration) && duration > 0, "duration", "> 0 (in t0)", to_text(duration));
  std::printf("replicas %lld\nduration %s\n", a.replicas, to_text(duration).c_str());
  return 0;
}

const CommandRegistration reg{"md", "event-driven molecular dynamics of the rods", &run_md_command};
const CommandRegistration plan_reg{
    "md-plan", "the replicas and averaging time md would run with these flags (the shard plan)",
    &run_md_plan_command};

}  // namespace
}  // namespace knudsen
