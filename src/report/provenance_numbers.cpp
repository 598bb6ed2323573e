#include "report/provenance_numbers.h"

#include <map>
#include <string>
#include <vector>

namespace knudsen::report {

using namespace analysis;

void provenance_numbers(LatexNumbers& out, const std::map<std::string, Source>& sources,
                        const std::string& fidelity) {
  std::vector<std::string> released, run, stale;
  std::map<std::string, std::vector<std::string>> run_at;
  std::string version;
  for (const auto& [stem, s] : sources) {
    const std::string name = "\\texttt{" + latex_text(stem) + "}";
    if (s.from_release) {
      released.push_back(name);
      if (s.stale) stale.push_back(name);
      version = s.release_version;
      out.set(stem, "source",
              "taken from the release, run by \\texttt{" + latex_text(s.release_version) + "}" +
                  (s.stale ? " (whose bits this build no longer makes)" : ""));
    } else {
      run.push_back(name);
      run_at[s.fidelity].push_back(name);
      out.set(stem, "source", "run by this build at " + s.fidelity + " fidelity");
    }
  }
  out.set("build", "fidelity",
          run.empty()        ? "paper (the release)"
          : released.empty() ? fidelity
                             : "mixed (per scene: the title page)");
  std::string text;
  if (!released.empty())
    text += "Taken from the paper-fidelity release (\\texttt{results/paper/}, run by \\texttt{" +
            latex_text(version) + "}), each with its relaxation runs: " + latex_join(released) +
            ".";
  for (const auto& [f, names] : run_at)
    text += std::string(text.empty() ? "" : " ") + "Run by this build at " + f +
            " fidelity: " + latex_join(names) + ".";
  if (!stale.empty())
    text += " This build no longer makes the release's bits (its state fingerprint differs), so " +
            latex_join(stale) + " are results of \\texttt{" + latex_text(version) +
            "}, not of this build.";
  out.set("build", "sources", text);
}

}  // namespace knudsen::report
