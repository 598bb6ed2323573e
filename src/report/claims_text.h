#pragma once
// A claim's row in the report's words (LaTeX): the paper's statement, what is measured on which
// scene, the interval it allows and why nothing decides it, made from the row's group and facts
// (analysis/claims.h).
#include <string>

#include "analysis/claims.h"

namespace knudsen::report {

struct ClaimWords {
  std::string statement;  // the paper's statement
  std::string measured;   // what is measured, on which scene
  std::string allowed;    // the interval the statement allows, with the letter of its source
  std::string unsettled;  // why the error route cannot decide, "" when nothing is to say
};

// A UsageError for a group it has no words for.
ClaimWords claim_words(const analysis::Claim& c);

}  // namespace knudsen::report
