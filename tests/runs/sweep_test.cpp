// Sweeps expand into point scenes; a point's files change only where its physics or runs do, so
// that editing a sweep re-runs exactly the points it changed.
#include "runs/sweep.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "../approx.h"
#include "common/error.h"
#include "common/json_file.h"

using namespace knudsen;
using namespace knudsen::runs;
using knudsen::test::approx;

namespace {
namespace fs = std::filesystem;

struct Dir {
  fs::path path = fs::temp_directory_path() / ("knudsen-sweep-" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path / "scenes");
    std::ofstream(path / "scenes" / "base.json")
        << R"({"N": 187, "L": 1000, "d": 1, "e": 0.9999, "T0": 1, "duration": 10, "bin": 1})";
  }
  ~Dir() { fs::remove_all(path); }
  std::string sweep(const std::string& body) const {
    const auto f = path / "s.json";
    std::ofstream(f) << body;
    return f.string();
  }
  std::string scenes() const { return (path / "scenes").string(); }
};

const std::string kRuns =
    R"("passage": {"cluster": {"duration": 10, "max-duration": 100, "max-collisions": 1e6},
                   "homogeneous": {"duration": 10, "max-duration": 100, "max-collisions": 2e6,
                                   "after-clustering": 50}})";

std::string sweep_text(const std::string& axes) {
  return R"({"base": "base", "starts": ["cluster", "homogeneous"], "replicas": 4, )" + axes + ", " +
         kRuns + "}";
}

// The message of the UsageError `f` throws ("" if none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("A sweep over N epsilon expands into one point per valid combination", "[runs][sweep]") {
  const Dir d;
  const Sweep s =
      read_sweep(d.sweep(sweep_text(R"("N": [2, 20], "N_epsilon": [0.01, 1, 3])")), d.scenes());
  SECTION("epsilon = N epsilon / N >= 1 is left out, saying why") {
    REQUIRE(s.points.size() == 5);
    REQUIRE(s.left_out.size() == 1);
    CHECK(s.left_out[0].find("N2-Ne3") == 0);
  }
  SECTION("each point's e gives back its N epsilon, N (1 - e^2)") {
    const double ne[] = {0.01, 1, 0.01, 1, 3};
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      CAPTURE(s.points[i].name);
      const double N = static_cast<double>(s.points[i].N), e = s.points[i].e;
      CHECK(s.points[i].N_epsilon() == ne[i]);
      CHECK(N * (1 - e * e) == approx(ne[i], 1e-12));
      CHECK(s.points[i].e > 0);
      CHECK(s.points[i].e < 1);
    }
    CHECK(s.points[0].name == "N2-Ne0.01");
    CHECK(s.points[4].name == "N20-Ne3");
  }
  SECTION("a point's scene is the base with N, e, L and replicas replaced") {
    const auto j = point_scene(s, s.points[4]);
    CHECK(j["N"] == 20);
    CHECK(j["e"].get<double>() == s.points[4].e);
    CHECK(j["L"].get<double>() == 1000);
    CHECK(j["replicas"] == 4);
    CHECK(j["bin"] == 1);
  }
}

TEST_CASE("Points beside the grid are added after it, by e or by N epsilon", "[runs][sweep]") {
  const Dir d;
  const Sweep s = read_sweep(d.sweep(sweep_text(R"("N": [20], "N_epsilon": [0.1],
                            "points": [{"N": 187, "e": 0.999}, {"N": 5, "N_epsilon": 2}])")),
                             d.scenes());
  REQUIRE(s.points.size() == 3);
  CHECK(s.points[1].name == "N187-e0.999");
  CHECK(s.points[1].e == 0.999);
  CHECK(s.points[1].N_epsilon() == approx(187 * (1 - 0.999 * 0.999), 1e-12));
  CHECK(s.points[2].name == "N5-Ne2");
  const Dir d2;
  CHECK(refusal([&] {
          read_sweep(d2.sweep(sweep_text(R"("N": [20], "N_epsilon": [0.1],
                                           "points": [{"N": 20, "N_epsilon": 0.1}])")),
                     d2.scenes());
        }).find("appears twice") != std::string::npos);
  CHECK(refusal([&] {
          read_sweep(d2.sweep(sweep_text(R"("N": [20], "N_epsilon": [0.1],
                                           "points": [{"N": 20}])")),
                     d2.scenes());
        }).find("key points must be") != std::string::npos);
}

TEST_CASE("A bad sweep file is refused with a message naming the key", "[runs][sweep]") {
  const Dir d;
  auto msg = [&](const std::string& body) {
    return refusal([&] { read_sweep(d.sweep(body), d.scenes()); });
  };
  CHECK(msg(sweep_text(R"("N": [20], "N_epsilon": [0.1], "Nn": [1])")).find("unknown key Nn") !=
        std::string::npos);
  CHECK(msg(sweep_text(R"("N": [20], "N_epsilon": [0.1], "e": [0.9])")).find("exactly one") !=
        std::string::npos);
  CHECK(msg(sweep_text(R"("N": [20.5], "N_epsilon": [0.1])")).find("key N must be") !=
        std::string::npos);
  CHECK(msg(sweep_text(R"("N": [20], "e": [1.5])")).find("key e must be") != std::string::npos);
  CHECK(msg(sweep_text(R"("N": [20], "N_epsilon": [0.1, 0.1])")).find("appears twice") !=
        std::string::npos);
  CHECK(msg(R"({"base": "nothere", "N": [20], "N_epsilon": [0.1], "starts": ["cluster"],
                "replicas": 4, )" +
            kRuns + "}")
            .find("nothere") != std::string::npos);
  const std::string bad_start = R"({"base": "base", "N": [20], "N_epsilon": [0.1],
      "starts": ["cluster", "cluster"], "replicas": 4, )" +
                                kRuns + "}";
  CHECK(msg(bad_start).find("key starts must be") != std::string::npos);
}

TEST_CASE("Editing a sweep rewrites only the points it changes", "[runs][sweep]") {
  const Dir d;
  const std::string out = (d.path / "out").string();
  const Sweep a =
      read_sweep(d.sweep(sweep_text(R"("N": [5, 20], "N_epsilon": [0.1])")), d.scenes());
  write_expansion(a, out);
  const auto kept = out + "/points/N5-Ne0.1.json", key20 = out + "/keys/N20-Ne0.1.txt";
  const auto t_kept = fs::last_write_time(kept);
  const auto key_before = point_key(a, a.points[1]);
  // A new N leaves both old points alone; a new target error changes every key.
  const Sweep b =
      read_sweep(d.sweep(sweep_text(R"("N": [5, 20, 50], "N_epsilon": [0.1])")), d.scenes());
  write_expansion(b, out);
  CHECK(fs::last_write_time(kept) == t_kept);
  CHECK(fs::exists(out + "/points/N50-Ne0.1.json"));
  CHECK(point_key(b, b.points[1]) == key_before);
  Sweep c = b;
  c.passage["homogeneous"].after_clustering = 60;
  CHECK(point_key(c, c.points[1]) != key_before);

  SECTION("and a published map's points of the same key are taken, the others run") {
    nlohmann::json published = {{"points",
                                 {{{"name", "N5-Ne0.1"}, {"key", point_key(a, a.points[0])}},
                                  {{"name", "N20-Ne0.1"}, {"key", "0000000000000000"}}}}};
    const auto taken = published_points(b, published);
    REQUIRE(taken.size() == 1);
    CHECK(taken[0] == "N5-Ne0.1");
    write_expansion(b, out, published);
    std::ifstream mk(out + "/points.mk");
    const std::string text((std::istreambuf_iterator<char>(mk)), {});
    CHECK(text.find("SWEEP_POINTS := N20-Ne0.1 N50-Ne0.1\n") != std::string::npos);
    CHECK(text.find("SWEEP_TAKEN := N5-Ne0.1\n") != std::string::npos);
  }
  CHECK(fs::exists(key20));
}

TEST_CASE("A budget changes the runs of the points it names, with its reason", "[runs][sweep]") {
  const Dir d;
  const Sweep s = read_sweep(d.sweep(sweep_text(R"("N": [20, 50], "N_epsilon": [0.01, 0.1],
      "budgets": [{"N": 20, "why": "cheap", "max-duration": 500},
                  {"N": 20, "start": "homogeneous", "N_epsilon": [0.01], "max-collisions": 5e6,
                   "why": "at the edge"}])")),
                             d.scenes());
  REQUIRE(s.points.size() == 4);
  const auto h = runs_for(s, s.points[0], "homogeneous");  // N20-Ne0.01
  CHECK(h.max_duration == 500);
  CHECK(h.max_collisions == 5e6);
  CHECK(h.after_clustering == 50);
  CHECK(h.why == "at the edge");
  CHECK(h.flags().find("--after-clustering 50") != std::string::npos);
  const auto c = runs_for(s, s.points[0], "cluster");
  CHECK(c.max_duration == 500);
  CHECK(c.max_collisions == 1e6);
  CHECK(c.flags().find("after-clustering") == std::string::npos);
  CHECK(runs_for(s, s.points[1], "homogeneous").max_collisions == 2e6);  // N20-Ne0.1
  CHECK(runs_for(s, s.points[2], "homogeneous").max_duration == 100);    // N50: the default
  CHECK(point_key(s, s.points[0]) != point_key(s, s.points[1]));
}
