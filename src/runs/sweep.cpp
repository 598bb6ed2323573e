#include "runs/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "common/error.h"
#include "common/json_file.h"
#include "common/number_text.h"
#include "common/output.h"
#include "engine/system.h"
#include "runs/observables.h"

namespace knudsen::runs {
namespace {

// The shortest decimal that reads back as v (flags and comments stay legible).
std::string shortest(double v) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// The key's value checked against its kind; `where` names the file.
struct Reader {
  const nlohmann::json& j;
  std::string where;

  void fail(const std::string& key, const std::string& allowed) const {
    const std::string got = j.contains(key) ? j.at(key).dump() : "unset";
    throw UsageError(where + ": key " + key + " must be " + allowed + " (got " + got + ")");
  }
  double real(const std::string& key, double lo, double hi, const std::string& allowed) const {
    if (!j.contains(key) || !j.at(key).is_number()) fail(key, allowed);
    const double v = j.at(key).get<double>();
    if (!(std::isfinite(v) && v >= lo && v <= hi)) fail(key, allowed);
    return v;
  }
  std::vector<double> reals(const std::string& key, double lo, double hi,
                            const std::string& allowed) const {
    if (!j.contains(key) || !j.at(key).is_array() || j.at(key).empty() || j.at(key).size() > 1000)
      fail(key, "a list of 1 to 1000 numbers, each " + allowed);
    std::vector<double> out;
    for (const auto& v : j.at(key)) {
      if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
          v.get<double>() > hi)
        fail(key, "a list of 1 to 1000 numbers, each " + allowed);
      out.push_back(v.get<double>());
    }
    return out;
  }
  void only(const std::set<std::string>& keys) const {
    if (!j.is_object()) throw UsageError(where + " must be a JSON object");
    for (const auto& [k, v] : j.items())
      if (!keys.count(k)) {
        std::string list;
        for (const auto& a : keys) list += (list.empty() ? "" : ", ") + a;
        throw UsageError(where + ": unknown key " + k + " (allowed: " + list + ")");
      }
  }
};

// The keys of a run, over `runs` (the default, or a budget's override of some of them).
void read_run_keys(const Reader& r, SweepRuns& runs, bool all) {
  auto set = [&](const char* key, double& v, double lo, const std::string& allowed) {
    if (all || r.j.contains(key)) v = r.real(key, lo, 1e18, allowed);
  };
  set("duration", runs.duration, 1e-9, "> 0 (the first round, in t0)");
  set("max-duration", runs.max_duration, 1e-9, "> 0 (the budget in t0)");
  set("max-collisions", runs.max_collisions, 1, "in [1, 1e18] (the budget in collisions)");
  if (r.j.contains("after-clustering"))
    runs.after_clustering =
        r.real("after-clustering", 1e-9, 1e15, "> 0 (t0 averaged after the clustering time)");
  if (!(runs.max_duration >= runs.duration))
    r.fail("max-duration", ">= duration (the budget in t0)");
}

SweepRuns read_runs(const nlohmann::json& j, const std::string& where) {
  const Reader r{j, where};
  r.only({"duration", "max-duration", "max-collisions", "after-clustering"});
  SweepRuns runs;
  read_run_keys(r, runs, true);
  return runs;
}

void write_if_changed(const std::string& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::stringstream old;
    old << in.rdbuf();
    if (old.str() == text) return;
  }
  write_file_atomically(path, text);
}

}  // namespace

std::string SweepRuns::flags() const {
  std::string f = "--duration " + shortest(duration) + " --max-duration " + shortest(max_duration) +
                  " --max-collisions " + shortest(max_collisions);
  if (after_clustering > 0) f += " --after-clustering " + shortest(after_clustering);
  // The x_CM trace of replica 0 at 4096 samples over the budget (md's default, 4096 over the
  // first round, would keep 2e8 samples over a budget of 5e7 t0 at N = 2).
  f += " --trace-every " + shortest(max_duration / 4096);
  return f;
}

SweepRuns runs_for(const Sweep& s, const SweepPoint& p, const std::string& start) {
  SweepRuns r = s.passage.at(start);
  for (const auto& b : s.budgets)
    if (b.N == p.N && (b.start.empty() || b.start == start) &&
        (b.N_epsilon.empty() ||
         std::count_if(b.N_epsilon.begin(), b.N_epsilon.end(), [&](double x) {
           return std::abs(x - p.N_epsilon()) <= 1e-12 * std::max(1.0, x);
         }))) {
      read_run_keys(Reader{b.keys, "budget"}, r, false);
      r.why = b.why;
    }
  return r;
}

Sweep read_sweep(const std::string& path, const std::string& scenes) {
  const nlohmann::json j = read_json_file(path, "sweep file", true);
  const Reader r{j, "sweep file " + path};
  r.only({"_", "base", "N", "e", "N_epsilon", "L", "points", "starts", "replicas", "passage",
          "budgets"});
  Sweep s;
  s.path = path;
  s.name = std::filesystem::path(path).stem().string();
  if (!j.contains("base") || !j.at("base").is_string() || j.at("base").get<std::string>().empty())
    r.fail("base", "the name of a scene in " + scenes);
  s.base = j.at("base").get<std::string>();
  s.base_scene = read_json_file(scenes + "/" + s.base + ".json", "base scene", true);

  const auto Ns = r.reals("N", 2, 1e6, "an integer >= 2");
  for (double n : Ns)
    if (n != std::floor(n)) r.fail("N", "a list of integers >= 2");
  if (j.contains("e") == j.contains("N_epsilon"))
    throw UsageError("sweep file " + path +
                     ": exactly one of the keys e and N_epsilon must be given (the axis of "
                     "inelasticity)");
  const bool by_e = j.contains("e");
  const auto ins = by_e ? r.reals("e", 1e-300, 1, "in (0, 1]")
                        : r.reals("N_epsilon", 0, 1e6, ">= 0 (N (1 - e^2))");
  const double base_L = s.base_scene.value("L", 1000.0);
  const auto Ls = j.contains("L") ? r.reals("L", 1e-300, 1e15, "> 0") : std::vector<double>{};
  const double d = s.base_scene.value("d", 1.0), T0 = s.base_scene.value("T0", 1.0);

  if (!j.contains("starts") || !j.at("starts").is_array() || j.at("starts").empty())
    r.fail("starts", "a list of cluster, homogeneous");
  for (const auto& v : j.at("starts")) {
    if (!v.is_string() || (v != "cluster" && v != "homogeneous") ||
        std::count(s.starts.begin(), s.starts.end(), v.get<std::string>()))
      r.fail("starts", "a list of cluster, homogeneous, each at most once");
    s.starts.push_back(v.get<std::string>());
  }
  const double R = r.real("replicas", 2, 4096, "an integer in [2, 4096]");
  if (R != std::floor(R)) r.fail("replicas", "an integer in [2, 4096]");
  s.replicas = static_cast<long long>(R);
  // Each start's one run: passage.<start> for every start the sweep names.
  const std::string passage_allowed =
      "an object with one run per start (duration, max-duration, max-collisions, and for the "
      "homogeneous start after-clustering)";
  if (!j.contains("passage") || !j.at("passage").is_object()) r.fail("passage", passage_allowed);
  {
    const Reader pr{j.at("passage"), "sweep file " + path + ", passage"};
    pr.only({"cluster", "homogeneous"});
    for (const auto& st : s.starts) {
      if (!j.at("passage").contains(st)) r.fail("passage", passage_allowed + " (no " + st + ")");
      s.passage[st] = read_runs(j.at("passage").at(st), "sweep file " + path + ", passage." + st);
    }
  }
  // Budgets other than the default, each with its reason: {"N": n, "start": s (optional),
  // "why": text, and any of the run's keys}.
  if (j.contains("budgets")) {
    const std::string allowed =
        "a list of objects, each with N, why and some of duration, max-duration, max-collisions, "
        "after-clustering (and optionally start, and N_epsilon: a list of the points it is for)";
    if (!j.at("budgets").is_array()) r.fail("budgets", allowed);
    for (const auto& q : j.at("budgets")) {
      const Reader br{q, "sweep file " + path + ", budgets"};
      br.only({"N", "N_epsilon", "start", "why", "duration", "max-duration", "max-collisions",
               "after-clustering"});
      SweepBudget b;
      b.N = static_cast<long long>(br.real("N", 2, 1e6, "an integer >= 2"));
      if (q.contains("N_epsilon")) b.N_epsilon = br.reals("N_epsilon", 0, 1e6, ">= 0");
      if (q.contains("start")) {
        if (!q.at("start").is_string() ||
            !std::count(s.starts.begin(), s.starts.end(), q.at("start").get<std::string>()))
          br.fail("start", "one of the sweep's starts");
        b.start = q.at("start").get<std::string>();
      }
      if (!q.contains("why") || !q.at("why").is_string() || q.at("why").get<std::string>().empty())
        br.fail("why", "the reason for the budget (text)");
      b.why = q.at("why").get<std::string>();
      b.keys = q;
      s.budgets.push_back(b);
      for (const auto& st : s.starts)  // checked now, so that a bad budget is refused here
        if (b.start.empty() || b.start == st) {
          SweepRuns t = s.passage.at(st);
          read_run_keys(Reader{q, "sweep file " + path + ", budgets"}, t, false);
        }
    }
  }

  std::set<std::string> names;
  // One point: N, an e or an N epsilon (by_e), and L where the sweep names one (named).
  auto add = [&](double n, double v, bool e_given, double L, bool named_L,
                 const std::string& release = "") {
    SweepPoint p;
    p.release = release;
    p.N = static_cast<long long>(n);
    p.L = L;
    p.name = "N" + number_text(n) + (e_given ? "-e" : "-Ne") + number_text(v) +
             (named_L ? "-L" + number_text(L) : "");
    if (e_given) {
      p.e = v;
    } else {
      const double eps = v / n;
      if (!(eps < 1)) {
        s.left_out.push_back(p.name + ": N epsilon = " + number_text(v) +
                             " needs epsilon = " + number_text(eps) + " >= 1");
        return;
      }
      p.e = std::sqrt(1 - eps);
      p.axis_N_epsilon = v;
    }
    // The engine's own checks, so that a point is refused with the message a scene gets.
    try {
      engine::System::checked(p.N, p.L, d, p.e, T0);
    } catch (const UsageError& err) {
      throw UsageError("sweep file " + path + ", point " + p.name + ": " + err.what());
    }
    if (!names.insert(p.name).second)
      throw UsageError("sweep file " + path + ": point " + p.name + " appears twice");
    s.points.push_back(p);
  };
  for (double n : Ns)
    for (double v : ins)
      for (std::size_t l = 0; l < std::max<std::size_t>(1, Ls.size()); ++l)
        add(n, v, by_e, Ls.empty() ? base_L : Ls[l], !Ls.empty());
  // Points beside the grid (the release's own, refinements near a boundary): each an object of
  // N and one of e, N_epsilon, and optionally L.
  if (j.contains("points")) {
    const std::string allowed =
        "a list of objects, each with N and exactly one of e, N_epsilon (and optionally L, and "
        "release: the scene of the release whose run is the point's packed start)";
    if (!j.at("points").is_array()) r.fail("points", allowed);
    for (const auto& q : j.at("points")) {
      const Reader pr{q, "sweep file " + path + ", points"};
      pr.only({"N", "e", "N_epsilon", "L", "release"});
      const double n = pr.real("N", 2, 1e6, "an integer >= 2");
      if (n != std::floor(n)) pr.fail("N", "an integer >= 2");
      if (q.contains("e") == q.contains("N_epsilon")) r.fail("points", allowed);
      const bool qe = q.contains("e");
      const double v = qe ? pr.real("e", 1e-300, 1, "in (0, 1]")
                          : pr.real("N_epsilon", 0, 1e6, ">= 0 (N (1 - e^2))");
      const bool named_L = q.contains("L");
      std::string release;
      if (q.contains("release")) {
        if (!q.at("release").is_string() || q.at("release").get<std::string>().empty() ||
            !std::count(s.starts.begin(), s.starts.end(), "cluster"))
          pr.fail("release", "the name of a release scene (for a sweep with the cluster start)");
        release = q.at("release").get<std::string>();
      }
      add(n, v, qe, named_L ? pr.real("L", 1e-300, 1e15, "> 0") : base_L, named_L, release);
    }
  }
  return s;
}

nlohmann::json point_scene(const Sweep& s, const SweepPoint& p) {
  nlohmann::json j = s.base_scene;
  j["_"] = "Point " + p.name + " of the sweep " + s.path +
           " (N epsilon = " + shortest(p.N_epsilon()) + "): the scene " + s.base +
           " with N, e, L and replicas set.";
  j["N"] = p.N;
  j["e"] = p.e;
  j["L"] = p.L;
  j["replicas"] = s.replicas;
  j["transient"] = 0;
  j["duration"] = s.passage.begin()->second.duration;
  return j;
}

std::string point_key_text(const Sweep& s, const SweepPoint& p) {
  std::string t = dump_json(point_scene(s, p)) + "\nstarts";
  for (const auto& st : s.starts) t += " " + st;
  t += "\n";
  for (const auto& st : s.starts)
    t += st + " " +
         (st == "cluster" && !p.release.empty() ? "release " + p.release
                                                : runs_for(s, p, st).flags()) +
         "\n";
  return t;
}

std::string point_key(const Sweep& s, const SweepPoint& p) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : point_key_text(s, p)) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<std::string> published_points(const Sweep& s, const nlohmann::json& published) {
  std::vector<std::string> taken;
  if (!published.is_object() || !published.contains("points")) return taken;
  for (const auto& p : s.points)
    for (const auto& q : published.at("points"))
      if (q.value("name", "") == p.name && q.value("key", "") == point_key(s, p))
        taken.push_back(p.name);
  return taken;
}

void write_expansion(const Sweep& s, const std::string& dir, const nlohmann::json& published) {
  namespace fs = std::filesystem;
  fs::create_directories(dir + "/points");
  fs::create_directories(dir + "/keys");
  const auto taken = published_points(s, published);
  std::string run, take;
  for (const auto& p : s.points) {
    write_if_changed(dir + "/points/" + p.name + ".json", dump_json(point_scene(s, p)));
    write_if_changed(dir + "/keys/" + p.name + ".txt", point_key_text(s, p));
    (std::count(taken.begin(), taken.end(), p.name) ? take : run) += " " + p.name;
  }
  // Each start's flags, and the collisions the runs to make may take at most: the budget's cap,
  // plus the first round where that alone may pass it (md runs the first round whatever it costs;
  // its cost is not known before the run, so the plan counts the cap).
  std::string flags, plan = "# point start max_collisions max_duration_t0 why\n";
  for (const auto& p : s.points) {
    const bool to_run = !std::count(taken.begin(), taken.end(), p.name);
    if (!p.release.empty()) flags += "SWEEP_RELEASE_" + p.name + " := " + p.release + "\n";
    for (const auto& st : s.starts) {
      const SweepRuns r = runs_for(s, p, st);
      flags += "SWEEP_FLAGS_" + p.name + "_" + st + " := " + r.flags() + "\n";
      if (!to_run) continue;
      const bool released = st == "cluster" && !p.release.empty();
      plan += p.name + " " + st + " " + (released ? "0" : shortest(r.max_collisions)) + " " +
              shortest(r.max_duration) + " " +
              (released        ? "the release's run"
               : r.why.empty() ? "default"
                               : "budget") +
              "\n";
    }
  }
  write_if_changed(dir + "/plan.txt", plan);
  std::string mk = "# Made by knudsen sweep from " + s.path + "; do not edit.\n";
  mk += "SWEEP_POINTS :=" + run + "\n";
  mk += "SWEEP_TAKEN :=" + take + "\n";
  mk += "SWEEP_STARTS :=";
  for (const auto& st : s.starts) mk += " " + st;
  mk += "\nSWEEP_REPLICAS := " + std::to_string(s.replicas) + "\n";
  mk += flags;
  mk += "SWEEP_BASE := " + s.base + "\n";
  write_file_atomically(dir + "/points.mk", mk);
  std::string left;
  for (const auto& l : s.left_out) left += l + "\n";
  write_if_changed(dir + "/left-out.txt", left);
}

}  // namespace knudsen::runs
