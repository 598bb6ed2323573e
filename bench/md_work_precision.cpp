// MD accuracy against cost: the error of the density and temperature profiles against CPU
// seconds, for this code's method (cluster start, exact time averages) and for the paper's
// protocol (homogeneous start, snapshots every 100 time units = 0.1 t0), each measured against
// a long reference run. Prints a table; with --out FILE.json writes it for the report's figure.
//
//   knudsen-bench-md_work_precision [--N 20] [--e 0.99] [--reference 4e6]
//       [--durations 1e3,3e3,1e4,3e4,1e5,3e5] [--out F.json]
// --durations: the averaging times (t0) of the runs compared with the reference, comma separated.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/output.h"
#include "runs/ensemble.h"
#include "runs/result_json.h"

using namespace knudsen;

namespace {

struct Profile {
  std::vector<double> n, T, n_err;
  double cpu = 0;
};

Profile run(const engine::System& sys, const std::string& init, double snapshot_t0,
            double duration_t0, int replicas, std::uint64_t seed) {
  runs::EnsembleConfig e;
  e.md.system = sys;
  e.md.init = init;
  e.md.transient = 200 * sys.t0();
  e.md.duration = duration_t0 * sys.t0();
  e.md.seed = seed;
  e.md.bin = sys.d;
  e.md.snapshot_every = snapshot_t0 * sys.t0();
  e.replicas = replicas;
  e.threads = 2;
  const auto res = runs::run_ensemble(e);
  nlohmann::json j;
  runs::write_results(j, res.records, sys, sys.d);
  Profile p;
  for (const auto& x : j["profile"]["n"]) p.n.push_back(x.get<double>());
  for (const auto& x : j["profile"]["n_err"]) p.n_err.push_back(x.get<double>());
  for (const auto& x : j["profile"]["T"]) p.T.push_back(x.is_null() ? 0.0 : x.get<double>());
  p.cpu = j["meta"]["cpu_seconds"].get<double>();
  return p;
}

// Relative L2 error of n, and the density-weighted rms error of T (in T0), over bins [0, K).
std::pair<double, double> errors(const Profile& p, const Profile& ref, std::size_t K) {
  double dn = 0, nn = 0, dT = 0, w = 0;
  for (std::size_t k = 0; k < K; ++k) {
    dn += (p.n[k] - ref.n[k]) * (p.n[k] - ref.n[k]);
    nn += ref.n[k] * ref.n[k];
    dT += ref.n[k] * (p.T[k] - ref.T[k]) * (p.T[k] - ref.T[k]);
    w += ref.n[k];
  }
  return {std::sqrt(dn / nn), std::sqrt(dT / w)};
}

}  // namespace

int main(int argc, char** argv) {
  int N = 20;
  double e = 0.99, reference = 4e6;
  std::string out;
  std::vector<double> durations{1e3, 3e3, 1e4, 3e4, 1e5, 3e5};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--N"))
      N = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--e"))
      e = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reference"))
      reference = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--out"))
      out = argv[i + 1];
    else if (!std::strcmp(argv[i], "--durations")) {
      durations.clear();
      for (const char* p = argv[i + 1]; *p;) {
        char* end = nullptr;
        const double v = std::strtod(p, &end);
        if (end == p || !(v > 0)) {
          std::fprintf(stderr, "--durations: positive numbers separated by commas (got '%s')\n",
                       argv[i + 1]);
          return 2;
        }
        durations.push_back(v);
        p = (*end == ',') ? end + 1 : end;
      }
    } else {
      std::fprintf(stderr, "unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  const engine::System sys{N, 1000.0, 1.0, e, 1.0};
  std::printf(
      "MD work-precision, N = %d, e = %g, L = 1000 d; reference: exact averages over %g t0\n", N, e,
      reference);
  const Profile ref = run(sys, "cluster", 0, reference / 2, 2, 1000);
  double ref_floor = 0, nn = 0;
  for (std::size_t k = 0; k < ref.n.size(); ++k)
    ref_floor += ref.n_err[k] * ref.n_err[k], nn += ref.n[k] * ref.n[k];
  ref_floor = std::sqrt(ref_floor / nn);
  std::printf("reference: %.1f CPU s, its own relative L2 error of n about %.2g\n", ref.cpu,
              ref_floor);
  // The dilute region, as the md target observables define it: the first quarter of the free
  // length L - (N - 1) d.
  const std::size_t dilute = static_cast<std::size_t>(0.25 * (sys.L - (N - 1) * sys.d));
  double ref_floor_dilute = 0, nn_dilute = 0;
  for (std::size_t k = 0; k < dilute; ++k)
    ref_floor_dilute += ref.n_err[k] * ref.n_err[k], nn_dilute += ref.n[k] * ref.n[k];
  ref_floor_dilute = std::sqrt(ref_floor_dilute / nn_dilute);
  std::printf("%-28s %11s %8s %10s %10s %10s %10s\n", "protocol", "duration/t0", "CPU s", "error n",
              "error T", "dilute n", "dilute T");
  nlohmann::json series = nlohmann::json::array();
  struct Protocol {
    const char* name;
    const char* init;
    double snapshot_t0;
  };
  // A discarded warm-up run: the first short run of a process pays one-off costs (allocation,
  // first touch of the batch arrays) that would otherwise dominate its CPU time.
  run(sys, "cluster", 0, durations.front(), 1, 7);
  for (const Protocol& pr :
       {Protocol{"exact averages, cluster start", "cluster", 0.0},
        Protocol{"snapshots every 0.1 t0, homogeneous start", "homogeneous", 0.1}}) {
    for (double d : durations) {
      const Profile p = run(sys, pr.init, pr.snapshot_t0, d, 1, 7);
      const auto [en, eT] = errors(p, ref, ref.n.size());
      const auto [dn, dT] = errors(p, ref, dilute);
      std::printf("%-28.28s %11.3g %8.3f %10.3g %10.3g %10.3g %10.3g\n", pr.name, d, p.cpu, en, eT,
                  dn, dT);
      series.push_back({{"protocol", pr.name},
                        {"snapshot_every_t0", pr.snapshot_t0},
                        {"duration_t0", d},
                        {"cpu_seconds", p.cpu},
                        {"error_n", en},
                        {"error_T", eT},
                        {"error_n_dilute", dn},
                        {"error_T_dilute", dT}});
    }
  }
  if (!out.empty()) {
    nlohmann::json j = {{"meta",
                         {{"command", "bench md_work_precision"},
                          {"version", version()},
                          {"N", N},
                          {"e", e},
                          {"L", 1000.0},
                          {"d", 1.0},
                          {"transient_t0", 200},
                          {"reference_t0", reference},
                          {"reference_cpu_seconds", ref.cpu},
                          {"reference_error_n", ref_floor},
                          {"reference_error_n_dilute", ref_floor_dilute},
                          {"dilute_bins", dilute}}},
                        {"series", series}};
    write_file_atomically(out, dump_json(j));
  }
}
