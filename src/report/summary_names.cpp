#include "report/summary_names.h"

#include "report/latex_numbers.h"

namespace knudsen::report {

std::string summary_latex_name(const std::string& name) {
  if (name == "dilute_n") return "the window's $\\tilde n$";
  if (name == "plateau_T") return "the window's $\\tilde T$";
  if (name == "spread_S") return "$S$";
  if (name == "exch_peak_x") return "the position of the $E_{\\mathrm{exch}}$ peak";
  if (name == "x_cm") return "$x_{\\mathrm{CM}}$";
  return latex_text(name);
}

}  // namespace knudsen::report
