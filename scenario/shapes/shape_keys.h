// The Bullet-free part of a shape: its `type:` and its YAML keys, for the object reader and
// `mvdc reference` (built without the simulator too). Each shape declares its own in its header
// (scenario/shapes/<shape>.h); scenario_keys.cc assembles the object section from them.
#pragma once

#include <string>
#include <vector>

#include "framework/param_decl.h"

namespace mvdc::sim {

struct ShapeKeys {
  const char* name;  ///< its `type:` under environment.objects
  const char* noun;  ///< how the reference's paragraph names it: "a box", "a half-space"
  /// Its own shape keys in reference order; each description without the shapes that take it
  /// (the reference puts them first: "box, sphere, cylinder: ...").
  std::vector<ParamDecl> keys;

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const ParamDecl& k : keys) out.push_back(k.name);
    return out;
  }
};

// The keys several shapes take, declared once.
inline ParamDecl shape_center_key() { return fixed_list_param("center", 3, "m", "centre, world (required for these)"); }
inline ParamDecl shape_radius_key() { return custom_param("radius", "number", "m", "positive (required for these)"); }

}  // namespace mvdc::sim
