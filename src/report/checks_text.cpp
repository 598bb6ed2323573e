#include "report/checks_text.h"

#include <map>

#include "report/latex_numbers.h"
#include "report/summary_names.h"

namespace knudsen::report {

using analysis::CheckResult;
using analysis::Quantity;

std::string check_quantity_latex(const CheckResult& r) {
  // The quantities whose words name nothing of their check.
  static const std::map<Quantity, const char*> fixed = {
      {Quantity::Mass, "$\\int n\\,dx$ against $N$"},
      {Quantity::Eq17Density,
       "dilute $\\tilde n$ against Eq.~(17), free length to the boundary region"},
      {Quantity::CentreDensity, "dilute $\\tilde n$ against $1/(L/d-N)$"},
      {Quantity::CentreDensityBound, "dilute $\\tilde n$ at least $1/(L/d-N)$"},
      {Quantity::OneCommuterDensity, "dilute $\\tilde n$ at $k=1$ against $1/(L/d-N)$"},
      {Quantity::PlateauT, "dilute $\\tilde T$ against footnote 27"},
      {Quantity::ExchangeDilute, "largest $|E_{\\mathrm{exch}}|$ in the dilute region"},
      {Quantity::ExchangePeak,
       "position of the largest $E_{\\mathrm{exch}}$ minus $\\tilde x_1$, against the boundary "
       "region"},
      {Quantity::ExchangeWall,
       "largest $E_{\\mathrm{exch}}$ minus $E_{\\mathrm{exch}}$ at the right wall"},
      {Quantity::XcmBound, "largest $\\tilde x_{\\mathrm{CM}}$ against $L/d-(N-1)/2$"},
      {Quantity::FitInBracket, "fit of $C$ inside its bracket (before the widening with $e$)"},
      {Quantity::ShootingN0, "shooting $n(0)$ over the exact solution's"},
      {Quantity::ShootingT, "shooting $T(x)$ against the exact solution, largest difference"},
      {Quantity::Momentum, "momentum $v_1'+v_2'$ against $v_1+v_2$"},
      {Quantity::RelativeVelocity, "$v_2'-v_1'$ against $-e(v_2-v_1)$"},
      {Quantity::ClosestApproach, "closest approach of the centres against $d$"},
  };
  if (r.quantity_name == Quantity::Transient)
    return "transient ($t_0$) against the relaxation from the " + r.start +
           " start (slowest: " + summary_latex_name(r.slowest) + ")";
  if (r.quantity_name == Quantity::RiseWidening)
    return "hydro rise width at $e=" + latex_exact(r.e) +
           "$ minus at $e=" + latex_exact(r.e_before) + "$ (widening as $e\\to1$)";
  const auto it = fixed.find(r.quantity_name);
  return it != fixed.end() ? it->second : latex_text(r.quantity);
}

}  // namespace knudsen::report
