// One source for every verdict word: the report's prose takes each verdict from the claims
// table's macros (\kn{claims}{<key>}, src/analysis/claims.h), so a sentence cannot say
// "confirmed" where the table says "not settled". Only the paragraph that defines the rule, between
// the comments "% verdict-words-defined" and "% end-verdict-words-defined", spells them out.
#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The lines (1-based) of `tex` that spell out a verdict word outside the rule's own paragraph;
// LaTeX comments are left out.
std::vector<int> literal_verdicts(const std::string& tex) {
  static const std::regex word(R"(\b(confirmed|confirms|disagrees|not settled|refuted|refutes)\b)",
                               std::regex::icase);
  std::vector<int> lines;
  std::istringstream in(tex);
  std::string line;
  bool defining = false;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find("% verdict-words-defined") != std::string::npos) defining = true;
    if (line.find("% end-verdict-words-defined") != std::string::npos) defining = false;
    // Up to the first % that is not \%.
    for (std::size_t i = 0; i < line.size(); ++i)
      if (line[i] == '%' && (i == 0 || line[i - 1] != '\\')) {
        line.resize(i);
        break;
      }
    if (!defining && std::regex_search(line, word)) lines.push_back(n);
  }
  return lines;
}

}  // namespace

TEST_CASE("A sentence of the report that spells out a verdict is found", "[report][claims]") {
  const std::string old_sentence =
      "(Figure~\\ref{fig:width}.) The hydrodynamic widening at fixed $C$ is confirmed (and "
      "checked in CI).\n";
  CHECK(literal_verdicts(old_sentence) == std::vector<int>{1});
  CHECK(
      literal_verdicts("the verdict is \\kn{claims}{widens} % not settled in a comment\n").empty());
  CHECK(literal_verdicts("% verdict-words-defined\nconfirmed when\n% end-verdict-words-defined\n")
            .empty());
  CHECK(literal_verdicts("a 5\\,\\% change is not settled\n") == std::vector<int>{1});
}

TEST_CASE("The report takes every verdict from the claims table", "[report][claims]") {
  const std::string path = std::string(KNUDSEN_SOURCE_DIR) + "/paper/report.tex";
  std::ifstream f(path);
  REQUIRE(f);
  std::stringstream tex;
  tex << f.rdbuf();
  const auto lines = literal_verdicts(tex.str());
  CAPTURE(path, lines);
  CHECK(lines.empty());
}
