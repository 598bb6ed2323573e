#pragma once
// Every number the report quotes, measured on the data files the check plan names: per MD run
// the system, cost, dilute-region density and temperature against their predictions, the
// spread of the cluster and where E_exch peaks; per model run C, ñ(0), p̃ and the spread; the
// MD transition width from independent replicas; the outcome of every check.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/checks.h"
#include "analysis/run_data.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

struct WidthRow {
  double e = 0;
  double md = 0, md_err = 0, hydro = 0;  // md: the scene's summary spread_S and its error
  bool md_converged = false;
  int replicas = 0;
  std::vector<double> md_replicas;                 // each replica's own S
  std::optional<analysis::ModelData> hydro_model;  // the hydro run (for the model at other Cs)
};

struct ReportNumbers {
  LatexNumbers numbers;
  std::vector<WidthRow> widths;
  std::vector<std::string> md_scenes;  // the MD scenes of the checks
};

// Every data file is named by the plan (paper/checks.json): the MD scenes of its checks, and its
// "report" (model runs, transition-width runs) and "benchmarks" sections.
ReportNumbers collect_report_numbers(const nlohmann::json& plan,
                                     const analysis::DataLocation& where);

// The table behind the transition-width figure: e, S_md, S_md_err, S_hydro, replicas, converged.
std::string width_table(const std::vector<WidthRow>& rows);

}  // namespace knudsen::report
