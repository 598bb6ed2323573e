#include "analysis/tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/measures.h"

namespace knudsen::analysis {
namespace {

// printf of one or two numbers, for the words of a band's source.
std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

constexpr const char* kBoundary =
    "the boundary region, where the MD density rises from 10 % to 90 % of its rise";

std::string boundary_value(Window b) {
  return fmt("the boundary region x/d in [%.4g, %.4g]", b.lo, b.hi);
}

}  // namespace

const char* tolerance_source_name(ToleranceSource s) {
  switch (s) {
    case ToleranceSource::PaperNumber:
      return "(a) the paper's number";
    case ToleranceSource::PaperFigure:
      return "(b) the paper's figure";
    case ToleranceSource::PhysicalScale:
      return "(c) a physical scale";
  }
  return "";
}

Band eq17_band(Window boundary) {
  return {1.0 / boundary.hi, 1.0 / boundary.lo, ToleranceSource::PhysicalScale,
          std::string("Eq. (17)'s free length L/d - (N - 1) ends at the cluster's edge, which "
                      "lies in ") +
              kBoundary + "; one rod over a free length ending there",
          boundary_value(boundary)};
}

Band edge_band(const System& s, Window boundary) {
  const double x1 = s.x1_packed();
  return {boundary.lo - x1, boundary.hi - x1, ToleranceSource::PhysicalScale,
          std::string("\"at the boundary of the cluster\": inside ") + kBoundary,
          boundary_value(boundary)};
}

Band step_band(Window boundary, double x_half) {
  return {boundary.lo - x_half, boundary.hi - x_half, ToleranceSource::PhysicalScale,
          std::string("\"not only the density profiles match well\" (Fig. 7): the model's step "
                      "inside ") +
              kBoundary,
          boundary_value(boundary)};
}

Band footnote27_band(const System& s) {
  const double lin = 1 - (s.N - 1) * (1 - s.e), fn = footnote27_temperature(s);
  const double amb = footnote27_ambiguity(s);
  return {std::min(lin, fn) - amb, std::max(lin, fn) + amb, ToleranceSource::PaperNumber,
          "\"the average temperature in the dilute region thus approximately is equal to "
          "[1 - (N - 1)(1 - e)] T0\", the leading order of [1 - (1 - e)/2]^(2(N - 1)): both "
          "forms, widened by their leading-order ambiguity |a - (1 + a^2)/2|",
          fmt("ambiguity %.3g, exponential form %.6g", amb, fn)};
}

Band energy_loss_band(const System& s) {
  const Band T = footnote27_band(s);
  return {std::min(0.045, 1 - T.hi), std::max(0.055, 1 - T.lo), ToleranceSource::PaperNumber,
          "\"this amounts to an energy loss of approximately 5%\": one significant digit, "
          "[4.5 %, 5.5 %], joined with the footnote's own numbers that it rounds: (N - 1)(1 - e) "
          "and 1 - T over the plateau's interval",
          fmt("(N - 1)(1 - e) = %.3g %%, 1 - T from %.4g %%", 100 * (s.N - 1) * (1 - s.e),
              100 * (1 - T.hi)) +
              fmt(" to %.4g %%", 100 * (1 - T.lo))};
}

Band one_rod_band() {
  return {0.0, 0.01, ToleranceSource::PaperNumber,
          "\"our system always shows a coexistence of 1 traveling particle and N - 1 cluster "
          "particles as a steady state\" (Sec. II): \"always\" read as at least 99 % of the time",
          ""};
}

}  // namespace knudsen::analysis
