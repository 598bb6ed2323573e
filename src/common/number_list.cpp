#include "common/number_list.h"

#include <cmath>
#include <cstdlib>

#include "common/error.h"

namespace knudsen {

std::vector<double> parse_number_list(const std::string& text, const std::string& name,
                                      const std::string& allowed) {
  std::vector<double> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    const bool whole = !item.empty() && end == item.c_str() + item.size();
    require(whole && std::isfinite(v), name, allowed, "'" + item + "' in '" + text + "'");
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace knudsen
