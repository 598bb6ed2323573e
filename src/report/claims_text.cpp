#include "report/claims_text.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

using namespace analysis;

namespace {

std::string scene(const std::string& stem) {
  return "\\texttt{" + latex_text(stem) + "}";
}

// The row's i-th scene (empty where a row made by hand names none).
std::string scene(const ClaimFacts& f, std::size_t i) {
  return scene(i < f.stems.size() ? f.stems[i] : std::string());
}

// "N = 187, e = 0.9999" of a scene, for the measured column.
std::string system_text(const ClaimFacts& f) {
  return "$N=" + std::to_string(f.N) + "$, $e=" + latex_exact(f.e) + "$";
}

// The interval [lo, hi] in the table's words, with the letter of its source.
std::string band_text(double lo, double hi, int digits, ToleranceSource src) {
  const char* letter = src == ToleranceSource::PaperNumber   ? "a"
                       : src == ToleranceSource::PaperFigure ? "b"
                                                             : "c";
  return "$[" + latex_bound(lo, digits) + ", " + latex_bound(hi, digits) + "]$ (" + letter + ")";
}

// The dilute window as the measured column says it.
std::string window_text(const ClaimFacts& f) {
  return "$2\\le\\tilde x\\le" + latex_number(f.window_hi, 3) + "$";
}

std::string boundary_latex(const ClaimFacts& f) {
  return "boundary region $[" + latex_number(f.boundary.lo, 4) + ", " +
         latex_number(f.boundary.hi, 4) + "]$";
}

std::string widths(const ClaimFacts& f) {
  return " (widths $" + latex_number(f.width_rough, 3) + "$ and $" +
         latex_number(f.width_sharp, 3) + "$)";
}

std::string interval(const CInterval& p) {
  return std::isnan(p.lo)
             ? std::string("none (least $\\chi^2_{\\mathrm{red}}=") +
                   latex_number(p.least_chi2, 3) + "$ at $C=" + latex_number(p.best_chi2, 2) + "$)"
             : "$[" + latex_number(p.lo, 3) + ", " + latex_number(p.hi, 3) + "]$";
}

// One C: the scenes' intervals of C and the fits' C.
std::string one_c_measured(const ClaimFacts& f) {
  const std::string sa = scene(f, 0), sb = scene(f, 1);
  std::string fits = latex_number(f.c_a.fitted, 3);
  for (double c : f.other_fits) fits += ", " + latex_number(c, 3);
  fits = sa + " $" + fits + "$, " + sb + " $" + latex_number(f.c_b.fitted, 3) + "$";
  if (std::isfinite(f.b_half.first))
    fits += "; on " + sb + " the model's $\\tilde x_{1/2}$ is $" + latex_number(f.b_half.first, 4) +
            "$ at its own $C$ and $" + latex_number(f.b_half.second, 4) + "$ at that of " + sa +
            ", the MD's $" + latex_number(f.b_half_md, 4) + "$";
  return "gap in $\\log_{10}C$ between the scenes' intervals of $C$ at which the model's density "
         "lies within the MD errors ($\\chi^2_{\\mathrm{red}}\\le" +
         latex_number(f.chi2_allowed, 3) + "$): " + sa + " " + interval(f.c_a) + ", " + sb + " " +
         interval(f.c_b) + "; the fits' $C$ (unweighted first): " + fits;
}

std::string unsettled_text(const Claim& c) {
  const ClaimFacts& f = c.facts;
  switch (c.unsettled) {
    case Unsettled::None:
      return "";
    case Unsettled::FitAtBound:
      return "the fit of $C$ ran to its bound, no $C$ fits the MD profile";
    case Unsettled::CNotConverged:
      return "$C$ of \\texttt{" + latex_text(f.fit_stem) +
             "} is not converged, nor is the $S$ of the profile it was fitted on";
    case Unsettled::NoCWithinErrors: {
      // The spread of C between the fit choices on the first scene.
      double fmin = f.c_a.fitted, fmax = f.c_a.fitted;
      for (double c : f.other_fits) {
        fmin = std::min(fmin, c);
        fmax = std::max(fmax, c);
      }
      return "at no $C$ does the model's density lie within the MD errors, so those "
             "errors single out no $C$ and the density does not determine it: the fit's "
             "objective sets it, and on " +
             scene(f, 0) + " the objectives tried put $C$ a factor $" +
             latex_number(fmax / fmin, 3) + "$ apart, the two scenes' unweighted fits a factor $" +
             latex_number(f.c_b.fitted / f.c_a.fitted, 3) + "$";
    }
    case Unsettled::CAtGridEnd:
      return "an interval reaches the end of the scanned $C$, so the density does not "
             "determine $C$ there";
  }
  return "";
}

// The statement and what is measured, by the row's group.
std::pair<std::string, std::string> statement_and_measured(const Claim& c) {
  const ClaimFacts& f = c.facts;
  const std::string& g = c.group;
  if (g == "eq17")
    return {"dilute density $1/(L/d-(N-1))$, Eq.~(17), at the model's resolution",
            "$\\tilde n$, " + window_text(f) + ", " + scene(f, 0) + "; " + boundary_latex(f)};
  if (g == "plateau")
    return {"plateau $\\tilde T\\approx1-(N-1)(1-e)$ (footnote 27)",
            "$\\tilde T$, " + window_text(f) + ", " + scene(f, 0) + ", " + system_text(f)};
  if (g == "loss")
    return {"about 5\\,\\% energy loss at $N=567$ (footnote 27)",
            "$1-\\tilde T$, " + window_text(f) + ", " + scene(f, 0)};
  if (g == "onerod")
    return {"the steady state is one rod in the gas (Sec.~II)",
            "fraction of the time with $k\\ge2$ rods in the gas, " + scene(f, 0)};
  if (g == "xcmbound")
    return {"$x_{\\mathrm{CM}}\\le L-d(N-1)/2$ (Fig.~3)",
            "largest $\\tilde x_{\\mathrm{CM}}-[L/d-(N-1)/2]$ over the trace, " + scene(f, 0)};
  if (g == "xcmcloser")
    return {"$x_{\\mathrm{CM}}$ closer to the bound at $e=" + latex_exact(f.e_sharp) +
                "$ than at $" + latex_exact(f.e_rough) + "$ (Fig.~3)",
            "mean distance below the bound, " + scene(f, 0) + " minus " + scene(f, 1) +
                " (blocking errors)"};
  if (g == "narrows") {
    const bool density = c.scene == "density";
    return {
        "MD transition narrows as $e\\to1$: ``very sharp density and temperature profiles'' "
        "(Fig.~4(a, b))",
        std::string(density ? "the density's rise, 10--90\\,\\% of it"
                            : "the temperature's fall, 90--10\\,\\% of it") +
            ": relative change of its width $e=" + latex_exact(f.e_sharp) + "$ over $e=" +
            latex_exact(f.e_rough) + "$, " + scene(f, 0) + " over " + scene(f, 1) + widths(f)};
  }
  if (g == "widens")
    return {"hydrodynamic transition widens as $e\\to1$ (Fig.~4(c, d))",
            "relative change of the width of the model's density rise (10--90\\,\\%) at one "
            "$C$, $e=" +
                latex_exact(f.e_sharp) + "$ over $e=" + latex_exact(f.e_rough) + "$" + widths(f)};
  if (g == "exchzero")
    return {"$E_{\\mathrm{exch}}=0$ in the dilute region (Fig.~6)",
            "largest $|E_{\\mathrm{exch}}|$ over the peak, " + window_text(f) + ", " + scene(f, 0)};
  if (g == "exchpeak")
    return {"$E_{\\mathrm{exch}}$ peaks at the cluster edge $\\tilde x_1$ (Fig.~6)",
            "position of the largest $E_{\\mathrm{exch}}$ minus $\\tilde x_1=L/d-(N-1)$, " +
                scene(f, 0) + "; " + boundary_latex(f)};
  if (g == "flat")
    return {"MD $\\tilde T$ constant across the dilute region (Sec.~III, Figs.~4, 5)",
            "relative change of $\\tilde T$ from " + window_text(f) + " to $[" +
                latex_number(f.far.lo, 3) + ", " + latex_number(f.far.hi, 3) +
                "]$, the dilute region ending where $\\tilde n$ first exceeds its wall value by " +
                latex_number(100 * kVisible, 2) + "\\,\\%, " + scene(f, 0)};
  if (g == "linear")
    return {"hydrodynamic $\\tilde T$ falls almost linearly over the dilute region (Figs.~4, 5)",
            "model $\\tilde T$ at $\\tilde x_{1/2}/2$ ($\\tilde x_{1/2}$: where the MD $\\tilde n$ "
            "reaches one half), " +
                scene(f, 0)};
  if (g == "hybrid")
    return {"localised-exchange model matches the MD density (Fig.~7)",
            "the model's step at $\\tilde x_1$ minus the MD's $\\tilde x_{1/2}$ ($" +
                latex_number(f.half_md, 4) + "$), " + scene(f, 0) + ", " + system_text(f) + "; " +
                boundary_latex(f)};
  if (g == "vanish")
    return {
        "$\\tilde\\Phi$, $\\tilde T$ vanish at a point $\\tilde x_1<L/d$ in the paper's "
        "numerical solution (Sec.~III)",
        "where the closed form's $\\tilde T$ falls below the double round-off $2^{-53}$, "
        "minus $L/d$, " +
            scene(f, 0) + " (the closed form itself: $\\log_{10}\\tilde T=" +
            latex_number(f.lnT_wall / std::log(10.0), 4) + "$ at the wall, never 0)"};
  if (g == "onec") return {"one constant $C$ serves every scene (Sec.~III)", one_c_measured(f)};
  throw UsageError("claim words: no words for the claim \"" + g + "\"");
}

}  // namespace

ClaimWords claim_words(const Claim& c) {
  auto [statement, measured] = statement_and_measured(c);
  return {std::move(statement), std::move(measured), band_text(c.lo, c.hi, c.digits, c.source),
          unsettled_text(c)};
}

}  // namespace knudsen::report
