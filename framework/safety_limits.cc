#include "framework/safety_limits.h"

#include <fmt/format.h>

namespace mvdc {

namespace {
void read_positive(MappingReader& r, std::string_view key, double& out, Diagnostics& d) {
  if (auto n = r.take(key)) {
    if (auto v = read_number(*n, d)) {
      if (*v > 0.0) out = *v;
      else d.error(n->mark(), n->path(), fmt::format("must be positive, found {:g}", *v));
    }
  }
}
}  // namespace

void read_safety_limits(const ConfigNode& node, SafetyLimits& limits, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  if (auto n = r.take("max_torque")) {
    limits.max_torque_mark = n->mark();
    std::vector<ConfigNode> items;
    if (n->is_sequence()) for (std::size_t i = 0; i < n->size(); ++i) items.push_back(n->at(i));
    else items.push_back(*n);
    if (items.empty()) d.error(n->mark(), n->path(), "expected a number or a list with one number per joint");
    for (const ConfigNode& item : items) {
      if (auto v = read_number(item, d)) {
        if (*v > 0.0) limits.max_torque.push_back(*v);
        else d.error(item.mark(), item.path(), fmt::format("must be positive, found {:g}", *v));
      }
    }
  }
  read_positive(r, "max_torque_rate", limits.max_torque_rate, d);
  read_positive(r, "max_virtual_speed", limits.max_virtual_speed, d);
  read_positive(r, "max_offset", limits.max_offset, d);
  read_positive(r, "max_force", limits.max_force, d);
  if (auto n = r.take("max_force_age")) {
    if (auto v = read_integer(*n, d)) {
      if (*v > 0) limits.max_force_age = *v;
      else d.error(n->mark(), n->path(), fmt::format("must be a positive number of control periods, found {}", *v));
    }
  }
  r.finish();
}

}  // namespace mvdc
