#pragma once
// A number as a short text, for names and keys made of numbers and for data tables.
#include <string>

namespace knudsen {

// v as printf's %g writes it: six significant digits without trailing zeros ("187", "0.9995",
// "1e-05"): a sweep point's name, a criterion's constant, a value of a gnuplot table.
std::string number_text(double v);

}  // namespace knudsen
