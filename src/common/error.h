#pragma once
// Errors a user can cause. main() turns a UsageError into one line on stderr and exit status 2;
// anything else that escapes is a bug and exits with status 1.
#include <stdexcept>
#include <string>

namespace knudsen {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// An input file that does not exist (a UsageError, told apart where absence is an answer: the
// checks of a partial release).
struct MissingFile : UsageError {
  using UsageError::UsageError;
};

// A number as an error message shows it: every digit that matters.
std::string to_text(double v);

// Throws UsageError("parameter NAME must be ALLOWED (got GOT)") unless ok.
void require(bool ok, const std::string& name, const std::string& allowed, const std::string& got);

}  // namespace knudsen
