#include "report/checks_text.h"

#include "report/latex_numbers.h"
#include "report/summary_names.h"

namespace knudsen::report {

using namespace analysis;

std::string check_quantity_latex(const CheckResult& r) {
  switch (r.quantity_name) {
    case Quantity::Unnamed:
      break;
    case Quantity::Mass:
      return "$\\int n\\,dx$ against $N$";
    case Quantity::Transient:
      return "transient ($t_0$) against the relaxation from the " + r.start +
             " start (slowest: " + summary_latex_name(r.slowest) + ")";
    case Quantity::Eq17Density:
      return "dilute $\\tilde n$ against Eq.~(17), free length to the boundary region";
    case Quantity::CentreDensity:
      return "dilute $\\tilde n$ against $1/(L/d-N)$";
    case Quantity::CentreDensityBound:
      return "dilute $\\tilde n$ at least $1/(L/d-N)$";
    case Quantity::OneCommuterDensity:
      return "dilute $\\tilde n$ at $k=1$ against $1/(L/d-N)$";
    case Quantity::PlateauT:
      return "dilute $\\tilde T$ against footnote 27";
    case Quantity::ExchangeDilute:
      return "largest $|E_{\\mathrm{exch}}|$ in the dilute region";
    case Quantity::ExchangePeak:
      return "position of the largest $E_{\\mathrm{exch}}$ minus $\\tilde x_1$, against the "
             "boundary region";
    case Quantity::ExchangeWall:
      return "largest $E_{\\mathrm{exch}}$ minus $E_{\\mathrm{exch}}$ at the right wall";
    case Quantity::XcmBound:
      return "largest $\\tilde x_{\\mathrm{CM}}$ against $L/d-(N-1)/2$";
    case Quantity::FitInBracket:
      return "fit of $C$ inside its bracket (before the widening with $e$)";
    case Quantity::RiseWidening:
      return "hydro rise width at $e=" + latex_exact(r.e) +
             "$ minus at $e=" + latex_exact(r.e_before) + "$ (widening as $e\\to1$)";
    case Quantity::ShootingN0:
      return "shooting $n(0)$ over the exact solution's";
    case Quantity::ShootingT:
      return "shooting $T(x)$ against the exact solution, largest difference";
    case Quantity::Momentum:
      return "momentum $v_1'+v_2'$ against $v_1+v_2$";
    case Quantity::RelativeVelocity:
      return "$v_2'-v_1'$ against $-e(v_2-v_1)$";
    case Quantity::ClosestApproach:
      return "closest approach of the centres against $d$";
  }
  return latex_text(r.quantity);
}

}  // namespace knudsen::report
