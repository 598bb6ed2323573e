#pragma once
// One scene file drives several commands (md, hydro, hybrid): each command accepts the scene keys
// the others declare, without using them, while a key no command knows is still an error. The
// foreign keys are derived from the other commands' own declarations (commands/scene_specs.h),
// kinds and choices included, so a wrong value is refused by every command that reads the scene.
#include <string>
#include <vector>

#include "common/params.h"

namespace knudsen {

struct CommandSpecs {
  std::string command;
  std::vector<ParamSpec> specs;
};

// `own` plus, as foreign keys, every scene key of `others` that `own` does not declare.
std::vector<ParamSpec> with_foreign_scene_keys(std::vector<ParamSpec> own,
                                               const std::vector<CommandSpecs>& others);

}  // namespace knudsen
