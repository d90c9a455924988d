#include "framework/safety_limits.h"

#include <fmt/format.h>

#include "framework/graph_keys.h"
#include "framework/param_decl.h"

namespace mvdc {

void read_safety_limits(const ConfigNode& node, const std::vector<std::string>& axis_names, SafetyLimits& limits,
                        Diagnostics& d) {
  const KeySection& keys = safety_keys();
  MappingReader r(node, d);
  if (!r.ok()) return;
  r.declare_keys(keys.names());
  if (auto n = r.take("max_torque")) {
    limits.max_torque_mark = n->mark();
    std::vector<ConfigNode> items;
    if (n->is_sequence())
      for (std::size_t i = 0; i < n->size(); ++i) items.push_back(n->at(i));
    else items.push_back(*n);
    if (items.empty()) d.error(n->mark(), n->path(), "expected a number or a list with one number per joint");
    for (const ConfigNode& item : items) {
      if (auto v = read_positive(item, d)) limits.max_torque.push_back(*v);
    }
  }
  if (auto n = r.take("max_contact_force")) {
    if (!axis_names.empty()) read_contact_force_cap(*n, axis_names, limits.max_contact_force, d);
  }
  // an absent limit is none (0)
  const ParamValues values = read_params(keys.keys, r, 0, d);
  auto number = [&](const char* key) { return values.has(key) ? values.number(key) : 0.0; };
  limits.max_torque_rate = number("max_torque_rate");
  limits.max_virtual_speed = number("max_virtual_speed");
  limits.max_offset = number("max_offset");
  limits.max_force = number("max_force");
  limits.max_force_age = values.has("max_force_age") ? values.integer("max_force_age") : 0;
  limits.wrong_sign_window = values.number("wrong_sign_window");  // defaulted
  limits.min_manipulability = number("min_manipulability");
  r.finish();
}

}  // namespace mvdc
