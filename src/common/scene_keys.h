#pragma once
// One scene file drives every command (md, hydro, hybrid): each command accepts the keys the
// others read, without using them, while a key no command knows is still an error. The table of
// those keys lives in scene_keys.cpp; a command adds the ones it does not declare itself.
#include <vector>

#include "common/params.h"

namespace knudsen {

std::vector<ParamSpec> with_foreign_scene_keys(std::vector<ParamSpec> own);

}  // namespace knudsen
