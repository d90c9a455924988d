// A scenario's `environment:`: its objects (box, plane, sphere, cylinder), their contact and presence.
#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "sim/runner/scenario_keys.h"
#include "sim/runner/scenario_sections.h"

namespace mvdc::sim::scenario_sections {

namespace {

// The shape keys of each object type, and which types a shape key belongs to.
struct ObjectType {
  const char* name;
  ObjectSpec::Kind kind;
  std::vector<std::string> keys;
};

const std::vector<ObjectType>& object_types() {
  static const std::vector<ObjectType> types{
      {"box", ObjectSpec::Kind::kBox, {"center", "size", "orientation"}},
      {"plane", ObjectSpec::Kind::kPlane, {"normal", "offset"}},
      {"sphere", ObjectSpec::Kind::kSphere, {"center", "radius"}},
      {"cylinder", ObjectSpec::Kind::kCylinder, {"center", "radius", "length", "axis"}},
  };
  return types;
}

// The shape keys of an object of known type o.kind.
void read_shape(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  auto read_center = [&]() {
    if (auto n = r.require("center")) {
      if (auto v = read_fixed<3>(*n, d)) o.center = *v;
    }
  };
  switch (o.kind) {
    case ObjectSpec::Kind::kPlane:
      if (auto n = r.require("normal")) {
        if (auto v = read_fixed<3>(*n, d)) {
          if (v->norm() > 0.0) o.normal = v->normalized();
          else d.error(n->mark(), n->path(), "must not be zero");
        }
      }
      read_into(r, "offset", o.offset, [&](const ConfigNode& n) { return read_number(n, d); });
      break;
    case ObjectSpec::Kind::kBox:
      read_center();
      if (auto n = r.require("size", "full extents along x, y, z in m")) {
        if (auto v = read_fixed<3>(*n, d)) {
          // the simulator works with half the extents: each must stay a positive, finite number
          const Eigen::Vector3d half = 0.5 * *v;
          if (!(v->array() > 0.0).all()) d.error(n->mark(), n->path(), "every extent must be positive");
          else if (!(half.array() > 0.0).all() || !half.allFinite())
            d.error(n->mark(), n->path(),
                    fmt::format("half extents ({:g}, {:g}, {:g}) m: every half extent must be a positive finite number",
                                half.x(), half.y(), half.z()));
          else o.half_extents = half;
        }
      }
      if (auto n = r.take("orientation")) {
        // the forms and convention of a graph's task_frame (framework/task_frame.h); on every axis,
        // so that no rotation is refused for mixing axes
        o.rotation = read_task_frame(*n, task_frame_axis_names(), d).rotation;
      }
      break;
    case ObjectSpec::Kind::kSphere:
      read_center();
      if (auto n = r.require("radius", "in m")) {
        if (auto v = read_positive(*n, d)) o.radius = *v;
      }
      break;
    case ObjectSpec::Kind::kCylinder:
      read_center();
      if (auto n = r.require("radius", "in m")) {
        if (auto v = read_positive(*n, d)) o.radius = *v;
      }
      if (auto n = r.require("length", "end cap to end cap, in m")) {
        if (auto v = read_positive(*n, d)) {
          // the simulator works with half the length
          if (0.5 * *v > 0.0) o.length = *v;
          else d.error(n->mark(), n->path(), fmt::format("half of {:g} m is 0 in double precision", *v));
        }
      }
      if (auto n = r.require("axis", "the world direction of the cylinder's axis")) {
        if (auto v = read_fixed<3>(*n, d)) {
          if (v->norm() > 0.0) o.axis = v->normalized();
          else d.error(n->mark(), n->path(), "must not be zero");
        }
      }
      break;
  }
}

void read_object(const std::string& name, const ConfigNode& node, ObjectSpec& o, Diagnostics& d) {
  o.name = name;
  o.mark = node.mark();
  MappingReader r(node, d);
  if (!r.ok()) return;
  r.declare_keys(scenario_keys::object().names());
  const std::vector<ObjectType>& types = object_types();
  std::vector<std::string> type_names;
  for (const ObjectType& t : types) type_names.push_back(t.name);
  const ObjectType* type = &types.front();
  bool type_known = false;
  if (auto t = r.require("type", join_names(type_names))) {
    if (auto s = read_string(*t, d)) {
      const auto it = std::find_if(types.begin(), types.end(), [&](const ObjectType& x) { return *s == x.name; });
      if (it != types.end()) {
        type = &*it;
        type_known = true;
      } else {
        d.error(t->mark(), t->path(),
                fmt::format("unknown object type '{}'{}; valid types: {}", *s, did_you_mean(*s, type_names),
                            join_names(type_names)));
      }
    }
  }
  o.kind = type->kind;
  if (!type_known) {
    // reported above: the shape keys cannot be judged without a type
    for (const ObjectType& t : types)
      for (const std::string& k : t.keys) r.allow(k);
  } else {
    // a shape key of another type: say whose it is
    for (const auto& entry : node.entries()) {
      const ConfigNode& key = entry.first;
      const std::string k = key.text();
      if (std::find(type->keys.begin(), type->keys.end(), k) != type->keys.end()) continue;
      std::vector<std::string> owners;
      for (const ObjectType& t : types)
        if (std::find(t.keys.begin(), t.keys.end(), k) != t.keys.end()) owners.push_back(t.name);
      if (owners.empty()) continue;  // a common key, or an unknown one (finish() reports it)
      r.allow(k);
      d.error(key.mark(), key.path(),
              fmt::format("'{}' is a key of {} objects, not of a {}; a {} takes {}", k, join_names(owners), type->name,
                          type->name, join_names(type->keys)));
    }
  }
  if (type_known) read_shape(r, o, d);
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
