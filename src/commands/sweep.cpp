// knudsen sweep: a sweep file expanded into its points (runs/sweep.h), for paper/sweep.mk;
// knudsen map: the map of a sweep's runs (analysis/limits_map.h), its tables and the report's
// numbers (report/limits_numbers.h).
#include "runs/sweep.h"

#include <cstdio>
#include <filesystem>

#include "analysis/limits_map.h"
#include "common/command.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/output.h"
#include "common/params.h"
#include "report/latex_numbers.h"
#include "report/limits_numbers.h"

namespace knudsen {
namespace {

// The published map, where one is named and exists (a sweep not yet published has none).
nlohmann::json published_map(const Params& p) {
  if (!p.has("published") || !std::filesystem::exists(p.text("published"))) return nullptr;
  return read_json_file(p.text("published"), "published map");
}

int run_sweep(const Params& p, int, char**) {
  const runs::Sweep s = runs::read_sweep(p.text("sweep"), p.text("scenes"));
  const nlohmann::json published = published_map(p);
  runs::write_expansion(s, p.text("dir"), published);
  const auto taken = runs::published_points(s, published);
  if (!taken.empty())
    std::printf("sweep %s: %zu of its points taken from %s, %zu to run\n", s.name.c_str(),
                taken.size(), p.text("published").c_str(), s.points.size() - taken.size());
  std::printf("sweep %s: %zu points from %zu start(s), %zu combinations left out%s\n",
              s.name.c_str(), s.points.size(), s.starts.size(), s.left_out.size(),
              s.left_out.empty() ? "" : " (epsilon >= 1; listed in left-out.txt)");
  return 0;
}

int run_map(const Params& p, int argc, char** argv) {
  const runs::Sweep s = runs::read_sweep(p.text("sweep"), p.text("scenes"));
  const std::string out = p.text("out");
  check_writable(out, "--out");
  nlohmann::json map = analysis::limits_map(s, p.text("dir"), published_map(p));
  map["meta"] = provenance("map", p, argc, argv);
  write_file_atomically(out, dump_json(map));
  if (p.has("table")) write_file_atomically(p.text("table"), report::map_table(map));
  if (p.has("boundaries")) write_file_atomically(p.text("boundaries"), report::boundary_table(map));
  if (p.has("numbers")) {
    report::LatexNumbers n;
    report::map_numbers(map, report::latex_key(s.name), n);
    write_file_atomically(p.text("numbers"), n.text());
  }
  return 0;
}

using K = ParamKind;
const std::vector<ParamSpec> common = {
    {"sweep", K::Text, nullptr, "the sweep file (paper/sweeps/NAME.json)", {}, false, false},
    {"scenes", K::Text, "paper/scenes", "the directory of its base scene", {}, false, false},
    {"dir", K::Text, nullptr, "the sweep's data directory (data/sweeps/NAME)", {}, false, false},
    {"published",
     K::Text,
     nullptr,
     "a published map (results/NAME/map.json): its points of the same key are taken, not run",
     {},
     true,
     false}};

std::vector<ParamSpec> map_specs() {
  auto s = common;
  s.push_back({"out", K::Text, nullptr, "the map (JSON)", {}, false, false});
  s.push_back({"table", K::Text, nullptr, "the points' table for gnuplot", {}, true, false});
  s.push_back({"boundaries", K::Text, nullptr, "the boundaries' table", {}, true, false});
  s.push_back({"numbers", K::Text, nullptr, "the report's numbers (LaTeX)", {}, true, false});
  return s;
}

const CommandRegistration sweep_reg{
    "sweep", "a sweep file expanded into point scenes and make variables", common, &run_sweep};
const CommandRegistration map_reg{
    "map", "the map of a sweep's runs: states, boundaries, model misses", map_specs(), &run_map};

}  // namespace
}  // namespace knudsen
