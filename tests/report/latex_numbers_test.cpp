// The report's numbers and words as LaTeX.
#include "report/latex_numbers.h"

#include <catch2/catch.hpp>

namespace pl = knudsen::report;

TEST_CASE("Report numbers are written as LaTeX", "[report]") {
  SECTION("an error keeps two significant digits and the value the same decimals") {
    CHECK(pl::latex_pm(0.97211, 0.012684) == "0.972 \\pm 0.013");
  }
  SECTION("small numbers use powers of ten") {
    CHECK(pl::latex_number(1.23e-5, 3) == "1.23\\times10^{-5}");
  }
  SECTION("a number keeps only the digits asked for, rounded") {
    CHECK(pl::latex_number(534043, 1) == "5\\times10^{5}");
    CHECK(pl::latex_number(53.4, 1) == "50");
    CHECK(pl::latex_number(534043, 6) == "534043");
  }
  SECTION("a value much smaller than its error takes the error's scale") {
    CHECK(pl::latex_pm(0.0002, 0.0269) == "0.000 \\pm 0.027");
    CHECK(pl::latex_pm(2.0e-6, 3.1e-5) == "(0.2 \\pm 3.1)\\times10^{-5}");
  }
  SECTION("text loses its LaTeX specials") {
    CHECK(pl::latex_text("E_exch -> 0") == "E\\_exch $\\to$ 0");
  }
  SECTION("an exact value drops its trailing zeros") {
    CHECK(pl::latex_exact(0.9999) == "0.9999");
    CHECK(pl::latex_exact(87.0, 3) == "87");
    CHECK(pl::latex_exact(990.5) == "990.5");
    CHECK(pl::latex_exact(1e-10) == "10^{-10}");
    CHECK(pl::latex_exact(2e-6) == "2\\times10^{-6}");
  }
  SECTION("prose agrees with its counts") {
    CHECK(pl::counted(1, "replica", "replicas") == "1 replica");
    CHECK(pl::counted(8, "replica", "replicas") == "8 replicas");
    CHECK(pl::plural(2, "lies", "lie") == "lie");
    CHECK(pl::number_word(3) == "three");
    CHECK(pl::latex_join({"a", "b", "c"}) == "a, b and c");
    CHECK(pl::latex_join({"a", "b"}) == "a and b");
  }
}
