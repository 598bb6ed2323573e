#include "report/claims_json.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "report/claims_table.h"
#include "report/claims_text.h"

namespace knudsen::report {

using namespace analysis;

namespace {
// Seven significant digits: what the table shows and more, and the same text on every build of
// the same data (claims.json is compared as text by make release-check). Infinite ends as
// "inf"/"-inf" strings, NaN as null.
nlohmann::json rounded(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.7g", v);
  return std::stod(b);
}

// The starts of a row's MD runs as claims.json names them (null for a row on models alone).
nlohmann::json start_names(const std::vector<std::string>& starts) {
  if (starts.empty()) return nullptr;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : starts)
    out.push_back(s == "cluster"       ? "packed (the release's start)"
                  : s == "homogeneous" ? "homogeneous (the paper's start)"
                                       : s);
  return out;
}

}  // namespace

nlohmann::json claims_json(const std::vector<Claim>& claims, nlohmann::json one_commuter) {
  nlohmann::json out_claims = nlohmann::json::array();
  nlohmann::json counts = {{"claims", {{"confirmed", 0}, {"disagrees", 0}, {"not settled", 0}}},
                           {"rows", {{"confirmed", 0}, {"disagrees", 0}, {"not settled", 0}}}};
  for (const auto& v : claim_verdicts(claims)) {
    counts["claims"][verdict_name(v.verdict)] =
        counts["claims"][verdict_name(v.verdict)].get<int>() + 1;
    nlohmann::json rows = nlohmann::json::array();
    const Claim* first = nullptr;
    for (const auto& c : claims) {
      if (c.group != v.group) continue;
      if (!first) first = &c;
      const Decision d = decide(c);
      const ClaimWords w = claim_words(c);
      counts["rows"][verdict_name(d.verdict)] =
          counts["rows"][verdict_name(d.verdict)].get<int>() + 1;
      nlohmann::json values = nlohmann::json::array();
      for (double x : c.replicas) values.push_back(rounded(x));
      rows.push_back(
          {{"key", c.key},
           {"scene", c.scene},
           {"measured", w.measured},
           {"value", rounded(c.value)},
           {"error", rounded(c.error)},
           {"converged", c.converged},
           {"allowed", {rounded(c.lo), rounded(c.hi)}},
           {"allowed_text", w.allowed},
           {"tolerance_source",
            c.source_text + (c.source_value.empty() ? "" : " (here " + c.source_value + ")")},
           {"verdict", verdict_name(d.verdict)},
           {"route", route_name(d.route)},
           {"holds_for_start", start_names(c.starts)},
           {"sign_test_values", values},
           {"sign_test_values_are",
            c.through_c ? "the model at each replica's C" : "each replica's own value"},
           {"time_to_settle", d.verdict == Verdict::NotSettled ? nlohmann::json(settling_time(c))
                                                               : nlohmann::json(nullptr)},
           {"not_settled_because", w.unsettled.empty() || d.verdict != Verdict::NotSettled
                                       ? nlohmann::json(nullptr)
                                       : nlohmann::json(w.unsettled)}});
    }
    out_claims.push_back(
        {{"key", v.group},
         {"claim", claim_words(*first).statement},
         {"tolerance_source",
          {{"kind", tolerance_source_name(first->source)}, {"text", first->source_text}}},
         {"verdict", verdict_name(v.verdict)},
         {"disagrees_in", v.disagreeing},
         {"not_settled_in", v.unsettled},
         {"rows", rows}});
  }
  return {{"rule",
           {{"sigmas", kClaimSigmas},
            {"sign_test_level", kSignLevel},
            {"sign_test_min_replicas", kMinReplicas},
            {"visible_change", kVisible},
            {"claim_verdict",
             "confirmed when every row is, disagrees when any row does, else not settled"},
            {"definition", "docs/claims.md"}}},
          {"counts", counts},
          {"claims", out_claims},
          {"one_commuter", std::move(one_commuter)}};
}

nlohmann::json one_commuter_json(const std::vector<OneCommuterScene>& scenes) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& s : scenes) {
    const runs::OneCommuter& one = s.one;
    const runs::HighFraction& high = s.high;
    const auto summary = [](const runs::Summary& x, const std::vector<double>& reps) {
      nlohmann::json r = nlohmann::json::array();
      for (double v : reps) r.push_back(rounded(v));
      return nlohmann::json{{"value", rounded(x.value)},
                            {"error", rounded(x.error)},
                            {"converged", x.converged},
                            {"not_converged_because", x.reason()},
                            {"replicas", r}};
    };
    j[s.stem] = {
        {"time_kept", rounded(one.time)},
        {"fraction_k_ge_2", {{"value", rounded(high.value)}, {"error", rounded(high.error)}}},
        {"dilute_n", summary(one.n, one.n_replicas)},
        {"plateau_T", summary(one.T, one.T_replicas)},
        {"eq17_free_length", rounded(s.eq17_free_length)},
        {"centre_range", rounded(s.centre_range)},
        {"footnote27", rounded(s.footnote27)}};
  }
  return j;
}

}  // namespace knudsen::report
