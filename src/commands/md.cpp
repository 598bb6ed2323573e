// knudsen md: event-driven molecular dynamics of the horizontal array (paper Sec. II).
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "common/params.h"
#include "common/scene_keys.h"
#include "observers/profile_statistics.h"
#include "runs/md_run.h"

namespace knudsen {
namespace {

const std::vector<ParamSpec>& md_specs() {
  using K = ParamKind;
  static const std::vector<ParamSpec> specs = with_foreign_scene_keys({
      {"N", K::Integer, 187, "number of rods"},
      {"L", K::Real, 1000.0, "tube length"},
      {"d", K::Real, 1.0, "rod diameter (0: point particles)"},
      {"e", K::Real, 0.9999, "coefficient of restitution, 0 < e <= 1"},
      {"T0", K::Real, 1.0, "temperature of the hot wall"},
      {"init", K::Choice, "cluster", "initial condition", {"cluster", "homogeneous"}},
      {"transient", K::Real, 0.0, "simulated and discarded before averaging, in t0 = L sqrt(m/T0)"},
      {"duration", K::Real, nullptr, "averaging time, in t0"},
      {"seed", K::Integer, 1, "random seed (same seed and binary: same bits)"},
      {"bin", K::Real, nullptr, "bin width of the profiles [default d, or L/1000 when d = 0]", {}, true},
      {"trace-every", K::Real, nullptr, "interval of the x_CM trace, in t0 [default duration/4096]", {}, true},
      {"out", K::Text, nullptr, "output JSON file", {}, false, false},
      {"csv", K::Text, nullptr, "also write the profile as CSV", {}, true, false},
      {"quiet", K::Switch, nullptr, "no progress on stderr", {}, false, false},
      {"duration-scale", K::Real, 1.0, "multiplies the duration (the pipeline's fidelity levels)", {}, false, false},
  });
  return specs;
}

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

nlohmann::json finite_or_null(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return a;
}

int run_md_command(int argc, char** argv) {
  Params p = Params::parse("md", md_specs(), argc, argv);
  runs::MdConfig c;
  c.system.N = static_cast<int>(std::min<long long>(p.integer("N"), std::numeric_limits<int>::max()));
  require(p.integer("N") >= 1 && p.integer("N") <= 100000000, "N", "an integer in [1, 1e8]",
          std::to_string(p.integer("N")));
  c.system.L = p.real("L");
  c.system.d = p.real("d");
  c.system.e = p.real("e");
  c.system.T0 = p.real("T0");
  c.system.validate();
  p.derive("bin", c.system.d > 0 ? c.system.d : c.system.L / 1000);
  p.derive("trace-every", p.real("duration") * p.real("duration-scale") / 4096);
  const double t0 = c.system.t0();
  const double scale = p.real("duration-scale");
  require(std::isfinite(scale) && scale > 0, "duration-scale", "> 0", num(scale));
  const double duration = p.real("duration") * scale, transient = p.real("transient");
  const double bin = p.real("bin"), trace = p.real("trace-every");
  require(std::isfinite(duration) && duration > 0, "duration", "> 0 (in t0)", num(duration));
  require(std::isfinite(transient) && transient >= 0, "transient", ">= 0 (in t0)", num(transient));
  require(std::isfinite(bin) && bin > 0 && bin <= c.system.L, "bin", "in (0, L]", num(bin));
  require(c.system.L / bin <= 1e6, "bin", "at least L/1e6 (at most a million bins)", num(bin));
  require(std::isfinite(trace) && trace > 0, "trace-every", "> 0 (in t0)", num(trace));
  require(duration / trace <= 1e7, "trace-every", "at least duration/1e7 (at most 1e7 samples)", num(trace));
  require(p.integer("seed") >= 0, "seed", "a non-negative integer", std::to_string(p.integer("seed")));
  c.init = p.text("init");
  c.transient = transient * t0;
  c.duration = duration * t0;
  c.seed = static_cast<std::uint64_t>(p.integer("seed"));
  c.bin = bin;
  c.trace_every = trace * t0;
  const std::string out = p.text("out");
  check_writable(out, "--out");
  if (p.has("csv")) check_writable(p.text("csv"), "--csv");

  const bool quiet = p.on("quiet");
  double last = 0;
  auto progress = [&](double f, const runs::MdRun& r) {
    if (quiet || r.wall_seconds < last + 2.0) return;
    last = r.wall_seconds;
    const double rate = r.chain.counters().collisions / std::max(r.wall_seconds, 1e-9);
    std::fprintf(stderr, "md: t = %.4g / %.4g t0 (%5.1f%%), %.3g collisions/s, ETA %.0f s\n",
                 r.chain.time() / t0, transient + duration, 100 * f, rate,
                 f > 0 ? r.wall_seconds * (1 - f) / f : 0.0);
  };
  const runs::MdRun run = runs::run_md(c, progress);
  const observers::ProfileStatistics st = observers::profile_statistics(run.recorder.profile);

  nlohmann::json j;
  j["meta"] = provenance("md", p, argc, argv);
  auto& m = j["meta"];
  const auto& cnt = run.chain.counters();
  m["seed"] = c.seed;
  m["t0"] = t0;
  m["epsilon"] = c.system.epsilon();
  m["N_epsilon"] = c.system.N * c.system.epsilon();
  m["wall_seconds"] = run.wall_seconds;
  m["collisions"] = run.collisions();
  m["wall_hits"] = run.hot_wall_hits();
  m["collisions_total"] = cnt.collisions;
  m["collisions_per_second"] = cnt.collisions / std::max(run.wall_seconds, 1e-9);
  m["simulated_time_t0"] = run.chain.time() / t0;
  m["averaged_time_t0"] = run.recorder.profile.averaged_time() / t0;
  m["energy"] = {{"injected", static_cast<double>(cnt.energy_injected)},
                 {"dissipated", static_cast<double>(cnt.energy_dissipated)},
                 {"kinetic_now", run.chain.kinetic_energy()}};
  m["errors"] = {{"method", "batch means with automatic blocking (Flyvbjerg-Petersen levels, Jonsson's test)"},
                 {"batches", st.batches},
                 {"batch_length_t0", st.batch_length / t0},
                 {"bins_visited", st.bins_considered},
                 {"plateau_reached", {{"n", st.n_converged}, {"T", st.T_converged}, {"E_exch", st.E_converged}}},
                 {"all_converged", st.n_converged == st.bins_considered && st.T_converged == st.bins_considered}};
  j["profile"] = {{"x", st.x},           {"n", st.n},
                  {"n_err", st.n_err},   {"T", finite_or_null(st.T)},
                  {"T_err", finite_or_null(st.T_err)}, {"u", finite_or_null(st.u)},
                  {"u_err", finite_or_null(st.u_err)}, {"E_exch", st.E},
                  {"E_exch_err", st.E_err}};
  std::vector<double> trace_t0;
  for (double t : run.recorder.trace_t) trace_t0.push_back(t / t0);
  j["trace"] = {{"t", trace_t0}, {"x_cm", run.recorder.trace_x_cm}};

  if (p.has("csv")) {
    write_file_atomically(
        p.text("csv"),
        csv_table({std::string("knudsen md ") + version(), "params " + p.to_json().dump()},
                  {"x", "n", "n_err", "T", "T_err", "u", "u_err", "E_exch", "E_exch_err"},
                  {&st.x, &st.n, &st.n_err, &st.T, &st.T_err, &st.u, &st.u_err, &st.E, &st.E_err}));
  }
  write_file_atomically(out, dump_json(j));
  if (!quiet)
    std::fprintf(stderr, "md: %llu collisions in %.2f s (%.3g /s), wrote %s\n",
                 static_cast<unsigned long long>(cnt.collisions), run.wall_seconds,
                 cnt.collisions / std::max(run.wall_seconds, 1e-9), out.c_str());
  return 0;
}

const CommandRegistration reg{"md", "event-driven molecular dynamics of the rods", &run_md_command};

}  // namespace
}  // namespace knudsen
