#include "common/error.h"

#include <cstdio>

namespace knudsen {

std::string to_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void require(bool ok, const std::string& name, const std::string& allowed, const std::string& got) {
  if (!ok) throw UsageError("parameter " + name + " must be " + allowed + " (got " + got + ")");
}

}  // namespace knudsen
