#include "common/number_text.h"

#include <cstdio>

namespace knudsen {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace knudsen
