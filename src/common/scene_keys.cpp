#include "common/scene_keys.h"

#include <algorithm>
#include <string>

namespace knudsen {

std::vector<ParamSpec> with_foreign_scene_keys(std::vector<ParamSpec> own) {
  struct Key {
    const char* name;
    ParamKind kind;
    const char* reader;
  };
  static const Key keys[] = {
      {"N", ParamKind::Integer, "md, hydro, hybrid"},
      {"L", ParamKind::Real, "md, hydro, hybrid"},
      {"d", ParamKind::Real, "md, hydro, hybrid"},
      {"e", ParamKind::Real, "md, hydro, hybrid"},
      {"T0", ParamKind::Real, "md, hydro, hybrid"},
      {"init", ParamKind::Text, "md"},
      {"transient", ParamKind::Real, "md"},
      {"duration", ParamKind::Real, "md"},
      {"seed", ParamKind::Integer, "md"},
      {"bin", ParamKind::Real, "md"},
      {"trace-every", ParamKind::Real, "md"},
      {"C", ParamKind::Real, "hydro"},
      {"fit", ParamKind::Text, "hydro"},
      {"model", ParamKind::Text, "hydro"},
      {"method", ParamKind::Text, "hydro"},
      {"rtol", ParamKind::Real, "hydro"},
      {"points", ParamKind::Integer, "hydro, hybrid"},
      {"plateau", ParamKind::Text, "hybrid"},
      {"replicas", ParamKind::Integer, "md"},
      {"target-error", ParamKind::Real, "md"},
      {"observable", ParamKind::Text, "md"},
      {"max-duration", ParamKind::Real, "md"},
      {"snapshot-every", ParamKind::Real, "md"},
      {"snapshot-at", ParamKind::Text, "md"},
      {"fit-weights", ParamKind::Text, "hydro"},
      {"tc", ParamKind::Real, "md"},
  };
  for (const Key& k : keys) {
    const bool declared =
        std::any_of(own.begin(), own.end(), [&](const ParamSpec& s) { return s.name == k.name; });
    if (!declared)
      own.push_back({k.name,
                     k.kind,
                     nullptr,
                     std::string("read by knudsen ") + k.reader + " only",
                     {},
                     true,
                     true,
                     true});
  }
  return own;
}

}  // namespace knudsen
