// A scenario's `environment:`: its objects (each shape's keys: scenario/shapes/), their contact and presence.
#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "scenario/scenario_keys.h"
#include "scenario/scenario_sections.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim::scenario_sections {

namespace {

void read_object(const std::string& name, const ConfigNode& node, ObjectSpec& o, Diagnostics& d) {
  o.name = name;
  o.mark = node.mark();
  MappingReader r(node, d);
  if (!r.ok()) return;
  r.declare_keys(scenario_keys::object().names());
  const std::vector<const ShapeType*>& types = shape_types();
  std::vector<std::string> type_names;
  for (const ShapeType* t : types) type_names.push_back(t->name);
  const ShapeType* type = types.front();
  bool type_known = false;
  if (auto t = r.require("type", join_names(type_names))) {
    if (auto s = read_string(*t, d)) {
      const auto it = std::find_if(types.begin(), types.end(), [&](const ShapeType* x) { return *s == x->name; });
      if (it != types.end()) {
        type = *it;
        type_known = true;
      } else {
        d.error(t->mark(), t->path(),
                fmt::format("unknown object type '{}'{}; valid types: {}", *s, did_you_mean(*s, type_names),
                            join_names(type_names)));
      }
    }
  }
  if (!type_known) {
    // reported above: the shape keys cannot be judged without a type
    for (const ShapeType* t : types)
      for (const std::string& k : t->keys) r.allow(k);
  } else {
    // a shape key of another type: say whose it is
    for (const auto& entry : node.entries()) {
      const ConfigNode& key = entry.first;
      const std::string k = key.text();
      if (std::find(type->keys.begin(), type->keys.end(), k) != type->keys.end()) continue;
      std::vector<std::string> owners;
      for (const ShapeType* t : types)
        if (std::find(t->keys.begin(), t->keys.end(), k) != t->keys.end()) owners.push_back(t->name);
      if (owners.empty()) continue;  // a common key, or an unknown one (finish() reports it)
      r.allow(k);
      d.error(key.mark(), key.path(),
              fmt::format("'{}' is a key of {} objects, not of a {}; a {} takes {}", k, join_names(owners), type->name,
                          type->name, join_names(type->keys)));
    }
  }
  if (type_known) type->read(r, o, d);
  if (auto n = r.require("stiffness", "contact stiffness in N/m")) {
    if (auto v = read_positive(*n, d)) o.contact.stiffness = *v;
  }
  read_into(r, "damping", o.contact.damping, [&](const ConfigNode& n) { return read_non_negative(n, d); });
  read_into(r, "friction", o.contact.friction, [&](const ConfigNode& n) { return read_non_negative(n, d); });
  if (auto n = r.take("static_friction")) {
    if (auto v = read_non_negative(*n, d)) {
      if (*v < o.contact.friction) {
        d.error(n->mark(), n->path(),
                fmt::format("must be >= friction ({:g}): sticking holds at least the sliding force, found {:g}",
                            o.contact.friction, *v));
      } else {
        o.contact.static_friction = *v;
      }
    }
  }
  read_into(r, "present", o.present, [&](const ConfigNode& n) { return read_bool(n, d); });
  r.finish();
}

}  // namespace

void read_environment(const ConfigNode& node, std::vector<ObjectSpec>& objects, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  r.declare_keys(scenario_keys::environment().names());
  if (auto list = r.require("objects", "a mapping from object name to object")) {
    MappingReader objects_reader(*list, d);
    if (objects_reader.ok()) {
      for (const auto& [key, value] : list->entries()) {
        const std::string name = key.text();
        objects_reader.allow(name);
        if (std::any_of(objects.begin(), objects.end(), [&](const ObjectSpec& o) { return o.name == name; })) continue;
        ObjectSpec o;
        read_object(name, value, o, d);
        objects.push_back(o);
      }
    }
  }
  r.finish();
}

}  // namespace mvdc::sim::scenario_sections
