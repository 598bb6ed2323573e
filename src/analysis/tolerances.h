#pragma once
// The interval of values the paper allows for each quantity that a figure-data check and a claim
// both judge, defined once and read by both (docs/claims.md, "The tolerance rule"). Every
// interval has one named source:
//   (a) the paper's own number, with the precision its words give;
//   (b) what the paper's figure resolves, naming the figure and the scale;
//   (c) a physical scale of the system: d, the transition width, T0.
// An interval that the paper's own stated number fails, for its own claim, is wrong; the tests
// of tests/analysis/tolerances_test.cpp hold each interval to the paper's numbers.
#include <string>

#include "analysis/run_data.h"
#include "runs/observables.h"

namespace knudsen::analysis {

enum class ToleranceSource { PaperNumber, PaperFigure, PhysicalScale };
// "(a) the paper's number", "(b) the paper's figure", "(c) a physical scale"
const char* tolerance_source_name(ToleranceSource s);

struct Band {
  double lo = 0, hi = 0;
  ToleranceSource source = ToleranceSource::PaperNumber;
  std::string why;    // the rule: the paper's words quoted, or the scale (plain text)
  std::string value;  // the scale's or the numbers' value in this scene, "" if none
  bool contains(double v) const { return v >= lo && v <= hi; }
};

// The boundary region between the gas and the cluster: where the MD density rises from 10 % to
// 90 % of its rise (measures.h, rise_region). The continuum descriptions place the cluster's
// edge, and with it the free length of the gas, no more precisely than this region, so positions
// at the edge are judged against it, and the one-diameter offset between one rod over its free
// length and one rod over the range of its centre lies far inside it.
using runs::Window;

// Eq. (17): one rod over the free length L/d - (N - 1), whose end, the cluster's edge, lies
// somewhere in the boundary region: ñ in [1/x̃90, 1/x̃10] (c).
Band eq17_band(Window boundary);

// A position at the cluster's edge (the E_exch peak), relative to x̃1 = L/d - (N - 1): inside
// the boundary region (c).
Band edge_band(const System& s, Window boundary);
// The hybrid model's step at x̃1 relative to the MD's half-density point x̃½: the step inside the
// MD's boundary region, [x̃10 - x̃½, x̃90 - x̃½] (c).
Band step_band(Window boundary, double x_half);

// Footnote 27: the plateau T̃ ~ 1 - (N - 1)(1 - e), the leading order of
// [1 - (1 - e)/2]^{2(N-1)}; both forms and their leading-order ambiguity (a).
Band footnote27_band(const System& s);

// Footnote 27: "an energy loss of approximately 5 %" at N = 567, e = 0.9999 (a). The words give
// one significant digit, [4.5 %, 5.5 %], and the footnote rounds its own (N - 1)(1 - e) = 5.66 %
// to it, so the interval also holds every loss footnote27_band allows.
Band energy_loss_band(const System& s);

// "Always one rod in the gas" (Sec. II) (a): the fraction of the time with two or more, below 1 %.
Band one_rod_band();

}  // namespace knudsen::analysis
