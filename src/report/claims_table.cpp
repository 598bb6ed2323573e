#include "report/claims_table.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "report/claims_text.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

using namespace analysis;

std::string settling_time(const Claim& c) {
  const Settling s = settling(c);
  const auto t0s = [](double t) { return "$" + latex_number(t, 1) + "\\,t_0$"; };
  switch (s.kind) {
    case Settling::Kind::NeedsError:
      return "its error needs " + t0s(s.t0) + " in all";
    case Settling::Kind::AtEnd:
      return "at an end of the interval: no run length settles it";
    case Settling::Kind::SettledBy:
      return "settled by about " + t0s(s.t0) + " in all (error $\\propto t^{-" +
             latex_number(c.beta, 2) + "}$" + (c.beta_measured ? ", measured" : "") + ")";
    case Settling::Kind::None:
      break;
  }
  return "";
}

namespace {

std::string verdict_word(Verdict v) {
  return v == Verdict::Confirmed   ? "confirmed"
         : v == Verdict::Disagrees ? "\\textbf{disagrees}"
                                   : "\\emph{not settled}";
}

// "3 are confirmed, none disagrees and 13 are not settled".
std::string counts_clause(const int counts[3]) {
  auto some = [](int n) { return n == 0 ? std::string("none") : std::to_string(n); };
  return some(counts[0]) + " " + plural(counts[0], "is", "are") + " confirmed, " + some(counts[1]) +
         " " + plural(counts[1] == 0 ? 1 : counts[1], "disagrees", "disagree") + " and " +
         some(counts[2]) + " " + plural(counts[2], "is", "are") + " not settled";
}

std::string value_cell(const Claim& c) {
  std::string value = "$" + latex_bound(c.value, c.digits) + "$";
  if (c.error > 0 && std::isfinite(c.error) && std::isfinite(c.value))
    value = "$" + latex_pm(c.value, c.error) + "$";
  return value + (c.converged ? "" : "\\,(n.c.)");
}

std::string names(const std::vector<std::string>& v) {
  std::vector<std::string> t;
  for (const auto& s : v) t.push_back("\\texttt{" + latex_text(s) + "}");
  return latex_join(t);
}

}  // namespace

void claims_numbers(LatexNumbers& out, const std::vector<Claim>& claims) {
  const auto verdicts = claim_verdicts(claims);
  std::string table;
  int rows[3] = {0, 0, 0}, groups[3] = {0, 0, 0};
  std::string group;
  for (const auto& c : claims) {
    const Decision d = decide(c);
    const ClaimWords w = claim_words(c);
    ++rows[static_cast<int>(d.verdict)];
    std::string why;
    if (d.verdict == Verdict::NotSettled) {
      why = settling_time(c);
      if (!w.unsettled.empty()) why = w.unsettled + (why.empty() ? "" : "; " + why);
    }
    // The statement and its verdict over every row once, on its first row.
    std::string head;
    if (c.group != group) {
      group = c.group;
      const auto& v = *std::find_if(verdicts.begin(), verdicts.end(),
                                    [&](const ClaimVerdict& x) { return x.group == c.group; });
      head = w.statement;
      if (v.rows > 1) {
        head += "\\newline claim: " + verdict_word(v.verdict);
        if (!v.disagreeing.empty()) head += " (" + names(v.disagreeing) + ")";
      }
      if (!table.empty()) table += "\\midrule\n";
    }
    table += head + " & " + w.measured + " & " + value_cell(c) + " & " + w.allowed + " & " +
             verdict_word(d.verdict) +
             (d.route == Route::None ? "" : std::string(" (") + route_name(d.route) + ")") +
             (why.empty() ? "" : ": " + why) + "\\\\\n";
    out.set("claims", c.key, verdict_name(d.verdict));
    out.set("claims", c.key + "route", route_name(d.route));
    // Why no route decides ("" for a row that is decided), for the report's prose.
    out.set("claims", c.key + "why", d.verdict == Verdict::NotSettled ? w.unsettled : "");
    out.set("claims", c.key + "v",
            c.error > 0 && std::isfinite(c.error) ? latex_pm(c.value, c.error)
                                                  : latex_number(c.value, c.digits));
    // The range of the sign test's values ("--" without any), defined for every claim so
    // that the report builds at every fidelity.
    const auto [a, b] = std::minmax_element(c.replicas.begin(), c.replicas.end());
    const bool any = !c.replicas.empty();
    out.set("claims", c.key + "lo", any ? latex_number(*a, c.digits) : "--");
    out.set("claims", c.key + "hi", any ? latex_number(*b, c.digits) : "--");
  }
  // Each claim's verdict over its rows, \kn{claims}{<group>} (a claim of one row: its row's),
  // and the claims that disagree, as \item lines naming the rows that do.
  std::string disagree;
  for (const auto& v : verdicts) {
    ++groups[static_cast<int>(v.verdict)];
    out.set("claims", v.group, verdict_name(v.verdict));
    out.set("claims", v.group + "where", names(v.disagreeing));
    if (v.verdict != Verdict::Disagrees) continue;
    std::string items, statement;
    for (const auto& c : claims) {
      if (c.group != v.group) continue;
      const ClaimWords w = claim_words(c);
      if (statement.empty()) statement = w.statement;
      if (verdict(c) == Verdict::Disagrees)
        items += (items.empty() ? "" : "; ") + w.measured + ", " + value_cell(c) + " against " +
                 w.allowed + " (" + route_name(decide(c).route) + ")";
    }
    disagree += "\\item " + statement + ": " + items + ".\n";
  }
  out.set("claims", "disagreeitems", disagree.empty() ? "\\item none." : disagree);
  out.set("claims", "table", table);
  out.set("claims", "n", std::to_string(verdicts.size()));
  out.set("claims", "rows", std::to_string(claims.size()));
  out.set("claims", "confirmed", std::to_string(groups[0]));
  out.set("claims", "disagrees", std::to_string(groups[1]));
  out.set("claims", "notsettled", std::to_string(groups[2]));
  out.set("claims", "counts", counts_clause(groups));
  out.set("claims", "rowcounts", counts_clause(rows));
  out.number("claims", "sigmas", kClaimSigmas, 1);
  out.number("claims", "level", kSignLevel, 2);
  out.set("claims", "minreplicas", std::to_string(kMinReplicas));
  out.number("claims", "visible", 100 * kVisible, 2);
  out.number("claims", "logclow", kLogCLow, 2);
  out.number("claims", "logchigh", kLogCHigh, 2);
  out.number("claims", "logcstep", kLogCStep, 2);
}

void one_commuter_numbers(LatexNumbers& out, const std::vector<OneCommuterScene>& scenes) {
  std::string table;
  for (const auto& s : scenes) {
    const std::string& stem = s.stem;
    const runs::OneCommuter& one = s.one;
    const runs::HighFraction& high = s.high;
    const Observed &n = s.n, &T = s.T;
    const double K = s.eq17_free_length, Cc = s.centre_range, fn = s.footnote27;
    out.pm(stem, "ndilone", one.n.value, one.n.error);
    out.pm(stem, "Tdilone", one.T.value, one.T.error);
    out.pm(stem, "highfrac", high.value, high.error);
    out.pm(stem, "highfracpct", 100 * high.value, 100 * high.error);
    out.number(stem, "ndiloneKsig", (one.n.value - K) / one.n.error, 2);
    out.number(stem, "ndilCrel", 100 * (n.value / Cc - 1), 2);
    out.number(stem, "Tdilonefn", (one.T.value - fn) / one.T.error, 2);
    out.set(stem, "Tdilonewhere", one.T.value > fn ? "above" : "below");
    if (s.has_replicas) {
      out.number(stem, "ndilrepmin", 100 * (s.dilute_n_least / Cc - 1), 2);
      out.number(stem, "ndilrepmax", 100 * (s.dilute_n_largest / Cc - 1), 2);
    }
    out.number(stem, "ndiloneCsig", (one.n.value - Cc) / one.n.error, 2);
    const auto pm = [](double v, double e) {
      return std::isfinite(e) && e > 0 ? "$" + latex_pm(v, e) + "$"
                                       : "$" + latex_number(v, 4) + "$";
    };
    const auto conv = [](bool c) { return std::string(c ? "" : "\\,(n.c.)"); };
    table += "\\texttt{" + latex_text(stem) + "} & " + pm(high.value, high.error) + " & " +
             latex_number(100 * one.time, 3) + "\\,\\% & " + pm(n.value, n.error) +
             conv(n.converged) + " & " + pm(one.n.value, one.n.error) + conv(one.n.converged) +
             " & $" + latex_number((one.n.value - K) / one.n.error, 2) + "$ & $" +
             latex_number((one.n.value - Cc) / one.n.error, 2) + "$ & " + pm(T.value, T.error) +
             conv(T.converged) + " & " + pm(one.T.value, one.T.error) + conv(one.T.converged) +
             " & $" + latex_number(fn, 4) + "$\\\\\n";
  }
  out.set("onecommuter", "table", table);
}

}  // namespace knudsen::report
