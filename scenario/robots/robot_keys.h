// The Bullet-free part of a robot type: its `type:` and its `robot:` keys, for the reader and
// `mvdc reference` (built without the simulator too). Each type declares its own in its header
// (scenario/robots/<type>.h); scenario_keys.cc makes its reference section from them.
#pragma once

#include <vector>

#include "framework/param_decl.h"

namespace mvdc::sim {

struct RobotKeys {
  const char* name;             ///< its `type:` under robot
  const char* description;      ///< the reference's paragraph
  std::vector<ParamDecl> keys;  ///< its keys after `type` (a choice of every type, which the section puts first)
};

}  // namespace mvdc::sim
