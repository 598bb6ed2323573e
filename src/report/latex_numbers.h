#pragma once
// Numbers for the report as LaTeX macros. Each value is stored under (stem, key) and read in the
// text by \kn{stem}{key} (defined in paper/report.tex, which stops on an undefined one), so no
// result is ever typed into the report. Values are math-mode fragments: "1.23\times10^{-3}".
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace knudsen::report {

// v with `digits` significant digits; large and small magnitudes, and integers of more digits
// than kept from 1000 on, in scientific notation (534043 with one digit: 5\times10^{5}).
std::string latex_number(double v, int digits = 3);
// latex_number with an infinite value as such (\infty, -\infty): an end of an interval.
std::string latex_bound(double v, int digits = 3);
// An exactly known value (a parameter, a count, a bound) with up to `digits` significant
// digits and no trailing zeros: 0.9999, not 0.999900; 87, not 87.0.
std::string latex_exact(double v, int digits = 6);
// Words for prose. plural: `one` or `many` by the count n; counted: "8 replicas", "1 replica";
// number_word: "three" for 0..10 ("zero"), digits beyond; latex_join: "a", "a and b", "a, b and c".
std::string plural(long long n, const std::string& one, const std::string& many);
std::string counted(long long n, const std::string& one, const std::string& many);
std::string number_word(long long n);
std::string latex_join(const std::vector<std::string>& items);
// Plain text made safe for LaTeX text mode (_ & % # | < > and "->").
std::string latex_text(const std::string& s);
// A key for \kn of a data stem: its letters and digits only (\csname tolerates the rest, but a
// user of \kn would mistype it).
std::string latex_key(const std::string& s);
// v ± err, the error to two significant digits and v to the same decimal place.
std::string latex_pm(double v, double err);

class LatexNumbers {
 public:
  void set(const std::string& stem, const std::string& key, const std::string& latex);
  void number(const std::string& stem, const std::string& key, double v, int digits = 3) {
    set(stem, key, latex_number(v, digits));
  }
  void exact(const std::string& stem, const std::string& key, double v, int digits = 6) {
    set(stem, key, latex_exact(v, digits));
  }
  void pm(const std::string& stem, const std::string& key, double v, double err) {
    set(stem, key, latex_pm(v, err));
  }
  // The file: one \expandafter\def\csname kn@STEM@KEY\endcsname{...} per value.
  std::string text() const;

 private:
  std::map<std::pair<std::string, std::string>, std::string> values_;
};

}  // namespace knudsen::report
