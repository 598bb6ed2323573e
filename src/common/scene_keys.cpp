#include "common/scene_keys.h"

#include <algorithm>
#include <map>
#include <string>

namespace knudsen {

std::vector<ParamSpec> with_foreign_scene_keys(std::vector<ParamSpec> own,
                                               const std::vector<CommandSpecs>& others) {
  const std::size_t first_foreign = own.size();
  std::map<std::string, std::string> readers;
  for (const auto& other : others)
    for (const ParamSpec& s : other.specs) {
      if (!s.scene_key || s.foreign) continue;
      const auto same = [&](const ParamSpec& o) { return o.name == s.name; };
      if (std::any_of(own.begin(), own.begin() + first_foreign, same)) continue;
      std::string& r = readers[s.name];
      if (r.empty()) {
        ParamSpec f = s;
        f.default_value = nullptr;
        f.optional = true;
        f.foreign = true;
        own.push_back(f);
      }
      r += (r.empty() ? "" : ", ") + other.command;
    }
  for (std::size_t i = first_foreign; i < own.size(); ++i)
    own[i].help = "read by knudsen " + readers[own[i].name] + " only";
  return own;
}

}  // namespace knudsen
