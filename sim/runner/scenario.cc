#include "sim/runner/scenario.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "framework/graph_builder.h"
#include "framework/task_frame.h"
#include "layers/builtins.h"
#include "sim/runner/overrides.h"
#include "sim/runner/robot_spec.h"
#include "sim/runner/runner.h"
#include "sim/runner/scenario_checks.h"
#include "sim/runner/scenario_keys.h"

namespace mvdc::sim {

namespace {

namespace fs = std::filesystem;

// --- small typed readers on top of framework/config_node.h -------------------------------------

template <int N>
std::optional<Eigen::Matrix<double, N, 1>> read_fixed(const ConfigNode& node, Diagnostics& d) {
  if (!node.is_sequence() || static_cast<int>(node.size()) != N) {
    d.error(node.mark(), node.path(), fmt::format("expected a list of {} numbers, found {}", N, node.describe()));
    return std::nullopt;
  }
  Eigen::Matrix<double, N, 1> out;
  bool ok = true;
  for (int i = 0; i < N; ++i) {
    auto v = read_number(node.at(static_cast<std::size_t>(i)), d);
    if (v) out[i] = *v;
    else ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

template <typename T, typename Read>
void read_into(MappingReader& r, std::string_view key, T& target, Read read) {
  if (auto node = r.take(key)) {
    if (auto v = read(*node)) target = *v;
  }
}

// --- sections ------------------------------------------------------------------------------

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

// `sensors.wrist`; adds the tool to the arm's model (robot read before).
void read_wrist_sensor(const ConfigNode& node, ScenarioCase& c, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  const KeySection& keys = scenario_keys::wrist_sensor();
  r.declare_keys(keys.names());
  WristSensorParams p;
  if (auto n = r.take("frame")) {
    if (auto rotation = read_rotation(*n, scenario_keys::wrist_sensor_frame(), d)) p.rotation = rotation->matrix;
  }
  const ParamValues v = read_params(keys.keys, r, 0, d);
  auto vec3 = [&](const char* key) {
    const AxisVector& x = v.vector(key);
    return Eigen::Vector3d(x[0], x[1], x[2]);
  };
  auto wrench = [&](const char* key) {
    const AxisVector& x = v.vector(key);
    Wrench w;
    for (int i = 0; i < 6; ++i) w[i] = x[i];
    return w;
  };
  if (v.has("position")) p.position = vec3("position");
  if (v.has("tool_mass")) p.tool_mass = v.number("tool_mass");
  if (v.has("tool_center_of_mass")) p.tool_center_of_mass = vec3("tool_center_of_mass");
  if (v.has("bias")) p.bias = wrench("bias");
  if (v.has("drift")) p.drift = wrench("drift");
  if (v.has("noise_std")) p.noise_std = v.number("noise_std");
  if (v.has("moment_noise_std")) p.moment_noise_std = v.number("moment_noise_std");
  if (v.has("seed")) p.seed = static_cast<std::uint64_t>(v.integer("seed"));
  if (v.has("dead_time")) p.dead_time = v.number("dead_time");
  if (v.has("time_constant")) p.time_constant = v.number("time_constant");
  r.finish();
  if (c.robot.type != "urdf") {
    d.error(node.mark(), node.path(),
            fmt::format("a wrist force/torque sensor needs a robot with an orientation (type: urdf); the robot is {}",
                        c.robot.type));
    return;
  }
  if (!c.robot.urdf.chain) return;  // the robot's error is reported
  // the tool on the tool link: its CoM in the tool-link frame
  const Eigen::Vector3d com = p.position + p.rotation * p.tool_center_of_mass;
  c.robot.urdf.chain = c.robot.urdf.chain->with_payload(p.tool_mass, com);
  c.wrist = p;
}

void read_sensors(const ConfigNode& node, ScenarioCase& c, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  r.declare_keys(scenario_keys::sensors().names());
  if (auto force = r.take("force")) {
    MappingReader f(*force, d);
    if (f.ok()) {
      const KeySection& keys = scenario_keys::force_sensor();
      f.declare_keys(keys.names());
      const ParamValues v = read_params(keys.keys, f, 0, d);
      ForceSensorParams& p = c.force_sensor;
      if (v.has("dead_time")) p.dead_time = v.number("dead_time");
      if (v.has("cutoff_frequency")) p.cutoff_hz = v.number("cutoff_frequency");
      if (v.has("time_constant")) p.time_constant = v.number("time_constant");
      if (v.has("noise_std")) p.noise_std = v.number("noise_std");
      if (v.has("seed")) p.seed = static_cast<std::uint64_t>(v.integer("seed"));
      if (v.has("sample")) {
        p.sample =
            v.choice("sample") == "control_instant" ? ForceSampling::kControlInstant : ForceSampling::kPreviousStep;
      }
      if (p.cutoff_hz > 0.0 && p.time_constant > 0.0) {
        d.error(force->mark(), force->child_path("time_constant"),
                "give either cutoff_frequency or time_constant, not both");
      }
      f.finish();
    }
  }
  if (auto list = r.take("proximity")) {
    if (!list->is_sequence()) {
      d.error(list->mark(), list->path(),
              fmt::format("expected a list of proximity sensors, found {}", list->describe()));
    } else {
      for (std::size_t i = 0; i < list->size(); ++i) {
        MappingReader p(list->at(i), d);
        if (!p.ok()) continue;
        p.declare_keys(scenario_keys::proximity_sensor().names());
        ProximitySpec spec;
        if (auto n = p.require("direction", "a world-frame direction from the tool")) {
          if (auto v = read_fixed<3>(*n, d)) {
            if (v->norm() > 0.0) spec.direction = v->normalized();
            else d.error(n->mark(), n->path(), "must not be zero");
          }
        }
        if (auto n = p.require("range", "m")) {
          if (auto v = read_positive(*n, d)) spec.range = *v;
        }
        p.finish();
        c.proximity.push_back(spec);
      }
      if (c.proximity.size() > static_cast<std::size_t>(kMaxProximityChannels)) {
        d.error(list->mark(), list->path(), fmt::format("at most {} proximity sensors", kMaxProximityChannels));
      }
    }
  }
  if (auto wrist = r.take("wrist")) read_wrist_sensor(*wrist, c, d);
  r.finish();
}

void read_fault(MappingReader& r, const ConfigNode& kind, EventSpec& e, const ScenarioCase& c, Diagnostics& d) {
  e.action = EventSpec::Action::kFault;
  if (auto name = read_string(kind, d)) {
    const std::vector<std::string> kinds{"nan", "freeze", "dropout", "spike"};
    const auto it = std::find(kinds.begin(), kinds.end(), *name);
    if (it == kinds.end())
      d.error(kind.mark(), kind.path(), fmt::format("unknown fault '{}'; valid faults: {}", *name, join_names(kinds)));
    else e.fault = static_cast<EventSpec::Fault>(it - kinds.begin());
  }
  if (auto n = r.require("sensor", "force or proximity")) {
    if (auto name = read_string(*n, d)) {
      if (*name == "force") e.sensor = EventSpec::Sensor::kForce;
      else if (*name == "proximity") e.sensor = EventSpec::Sensor::kProximity;
      else d.error(n->mark(), n->path(), fmt::format("unknown sensor '{}'; valid sensors: force, proximity", *name));
    }
  }
  if (auto n = r.require("duration", "s")) {
    if (auto v = read_positive(*n, d)) e.duration = *v;
  }
  if (auto n = r.take("magnitude")) {
    if (auto v = read_number(*n, d)) e.magnitude = *v;
  } else if (e.fault == EventSpec::Fault::kSpike) {
    d.error(r.node().mark(), r.node().child_path("magnitude"),
            "missing required key (a spike adds this to the signal)");
  }
  if (auto n = r.take("channel")) {
    // a force axis by name, or a proximity channel by index
    if (e.sensor == EventSpec::Sensor::kForce) {
      if (auto name = read_string(*n, d); name && c.graph) {
        const auto& axes = c.graph->axis_names();
        const auto it = std::find(axes.begin(), axes.end(), *name);
        if (it == axes.end())
          d.error(n->mark(), n->path(), fmt::format("unknown axis '{}'; axes: {}", *name, join_names(axes)));
        else e.channel = static_cast<int>(it - axes.begin());
      }
    } else if (auto v = read_integer(*n, d)) {
      if (*v < 0 || *v >= static_cast<long>(c.proximity.size())) {
        d.error(n->mark(), n->path(), fmt::format("no proximity channel {} ({} configured)", *v, c.proximity.size()));
      } else {
        e.channel = static_cast<int>(*v);
      }
    }
  }
}

// `set:` of an event: graph input -> a list of its size, or one number for every entry
void read_set(const ConfigNode& node, EventSpec& e, const ScenarioCase& c, Diagnostics& d) {
  e.action = EventSpec::Action::kSet;
  if (!node.is_map()) {
    d.error(node.mark(), node.path(),
            fmt::format("expected a mapping of input name -> value, found {}", node.describe()));
    return;
  }
  MappingReader r(node, d);  // reports duplicate input names
  if (!r.ok()) return;
  if (node.entries().empty()) {
    d.error(node.mark(), node.path(), "no inputs to set (give one or more NODE.INPUT: value; `mvdc graph` lists them)");
    return;
  }
  std::vector<std::string> names;
  if (c.graph) {
    for (const GraphInput& input : c.graph->inputs()) names.push_back(input.name);
  }
  for (const auto& [key, value] : node.entries()) {
    r.allow(key.text());
    InputSetting setting;
    setting.name = key.text();
    int size = -1;
    Bound bound = Bound::kAny;
    if (c.graph) {
      setting.input = c.graph->find_input(setting.name);
      if (setting.input < 0) {
        d.error(key.mark(), value.path(),
                names.empty() ? fmt::format("unknown input '{}'; the controller has no run-time inputs", setting.name)
                : !closest_name(setting.name, names).empty()
                    ? fmt::format("unknown input '{}'{}", setting.name, did_you_mean(setting.name, names))
                    : fmt::format("unknown input '{}'; inputs: {}", setting.name, join_names(names)));
        continue;
      }
      size = c.graph->inputs()[static_cast<std::size_t>(setting.input)].decl.size;
      bound = c.graph->inputs()[static_cast<std::size_t>(setting.input)].decl.bound;
    }
    // a value Controller::set_input would refuse is an error here, at the number
    auto within = [&](const ConfigNode& at, double v) {
      if (within_bound(v, bound)) return true;
      d.error(at.mark(), at.path(),
              fmt::format("must be {}, found {:g} (the bound of input {})", bound_text(bound), v, setting.name));
      return false;
    };
    if (value.is_scalar()) {
      if (auto v = read_number(value, d); v && size >= 0 && within(value, *v))
        setting.values.assign(static_cast<std::size_t>(size), *v);
    } else if (value.is_sequence()) {
      if (size >= 0 && static_cast<int>(value.size()) != size) {
        d.error(value.mark(), value.path(),
                fmt::format("{} takes {} number{} (or one for every entry), found {}", setting.name, size,
                            size == 1 ? "" : "s", value.describe()));
        continue;
      }
      for (std::size_t k = 0; k < value.size(); ++k) {
        if (auto v = read_number(value.at(k), d); v && within(value.at(k), *v)) setting.values.push_back(*v);
      }
    } else {
      d.error(value.mark(), value.path(),
              fmt::format("expected a number or a list of numbers, found {}", value.describe()));
    }
    e.inputs.push_back(std::move(setting));
  }
  r.finish();
}

void read_events(const ConfigNode& list, ScenarioCase& c, Diagnostics& d) {
  if (!list.is_sequence()) {
    d.error(list.mark(), list.path(), fmt::format("expected a list of events, found {}", list.describe()));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    MappingReader r(list.at(i), d);
    if (!r.ok()) continue;
    r.declare_keys(scenario_keys::event().names());
    EventSpec e;
    if (auto t = r.require("time", "s")) {
      if (auto v = read_non_negative(*t, d)) e.time = *v;
    }
    auto remove = r.take("remove");
    auto insert = r.take("insert");
    auto fault = r.take("fault");
    auto set = r.take("set");
    auto ramp = r.take("ramp");
    const int kinds = (remove ? 1 : 0) + (insert ? 1 : 0) + (fault ? 1 : 0) + (set ? 1 : 0);
    if (kinds > 1) {
      d.error(list.at(i).mark(), list.at(i).path(),
              "an event either removes or inserts one object, injects one fault, or sets inputs");
    } else if (kinds == 0) {
      d.error(list.at(i).mark(), list.at(i).child_path("remove"),
              "missing required key (remove: OBJECT, insert: OBJECT, fault: KIND or set: INPUTS)");
    } else if (set) {
      read_set(*set, e, c, d);
    } else if (fault) {
      read_fault(r, *fault, e, c, d);
    } else {
      const ConfigNode& which = remove ? *remove : *insert;
      if (auto name = read_string(which, d)) {
        e.action = remove ? EventSpec::Action::kRemove : EventSpec::Action::kInsert;
        e.object = *name;
        for (std::size_t k = 0; k < c.objects.size(); ++k)
          if (c.objects[k].name == *name) e.object_index = static_cast<int>(k);
        if (e.object_index < 0) {
          std::vector<std::string> names;
          for (const auto& o : c.objects) names.push_back(o.name);
          d.error(which.mark(), which.path(),
                  fmt::format("unknown object '{}'; objects: {}", *name, join_names(names)));
        }
      }
    }
    if (ramp && !set) {
      d.error(ramp->mark(), ramp->path(), "only a set: event ramps (its inputs)");
    } else if (ramp) {
      if (auto v = read_non_negative(*ramp, d)) {
        e.ramp = *v;
        for (const InputSetting& setting : e.inputs) {
          if (setting.input < 0 || !c.graph || e.ramp == 0.0) continue;
          if (!c.graph->inputs()[static_cast<std::size_t>(setting.input)].decl.rampable)
            d.error(ramp->mark(), ramp->path(),
                    fmt::format("{} cannot be ramped (it is applied at once): set it in an event without ramp:",
                                setting.name));
        }
      }
    }
    r.finish();
    c.events.push_back(e);
  }
  std::stable_sort(c.events.begin(), c.events.end(),
                   [](const EventSpec& a, const EventSpec& b) { return a.time < b.time; });
}

void read_outputs(const ConfigNode& node, OutputSpec& o, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  const KeySection& keys = scenario_keys::outputs();
  r.declare_keys(keys.names());
  const ParamValues v = read_params(keys.keys, r, 0, d);
  if (v.has("trace")) o.trace = v.boolean("trace");
  if (v.has("plot")) o.plot = v.boolean("plot");
  if (v.has("trace_every")) o.trace_every = static_cast<int>(v.integer("trace_every"));
  if (v.has("robot_state")) o.robot_state = v.boolean("robot_state");
  if (v.has("manipulability")) o.manipulability = v.boolean("manipulability");
  r.finish();
}

// The force axis and desired force from the graph's first force that regulates one.
void default_metrics(const Graph& graph, MetricsSpec& m) {
  for (const GraphNode& node : graph.nodes()) {
    for (const GraphForce& force : node.forces) {
      const auto regulation = force.impl->regulation();
      if (!regulation) continue;
      const AxisVector& fd = regulation->desired_force;
      Eigen::Index best = 0;
      fd.cwiseAbs().maxCoeff(&best);
      m.axis = node.axis_index[static_cast<std::size_t>(best)];
      m.desired_force = fd[best];
      return;
    }
  }
}

void read_metrics(const ConfigNode& node, const Graph* graph, MetricsSpec& m, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  const KeySection& keys = scenario_keys::metrics();
  r.declare_keys(keys.names());
  if (auto a = r.take("axis")) {
    if (auto name = read_string(*a, d); name && graph) {
      const auto& axes = graph->axis_names();
      auto it = std::find(axes.begin(), axes.end(), *name);
      if (it == axes.end())
        d.error(a->mark(), a->path(), fmt::format("unknown axis '{}'; axes: {}", *name, join_names(axes)));
      else m.axis = static_cast<int>(it - axes.begin());
    }
  }
  const ParamValues v = read_params(keys.keys, r, 0, d);
  if (v.given("desired_force") && v.has("desired_force")) m.desired_force = v.number("desired_force");
  if (v.has("settle_band")) m.settle_band = v.number("settle_band");
  if (v.given("loss_after") && v.has("loss_after")) m.loss_after = v.number("loss_after");
  r.finish();
}

// `expect:` of every case, then `cases.NAME.expect:` of this one
void read_case_expectations(const std::optional<ConfigNode>& all, const ConfigNode& root, const std::string& case_name,
                            ScenarioCase& c, Diagnostics& d) {
  std::optional<ConfigNode> own;
  if (auto cases = root.find("cases"); cases && !case_name.empty()) {
    if (auto entry = cases->find(case_name); entry && entry->is_map()) own = entry->find("expect");
  }
  if (!all && !own) return;
  ExpressionNames names;
  names.values = summary_metric_names();
  for (const auto& n : analysis_metric_names()) names.values.push_back(n);
  // with errors in the graph no column is known: check the syntax only
  const ExpressionNames* known = nullptr;
  if (c.graph) {
    names.columns = expectable_trace_columns(c);
    known = &names;
  }
  // windows past the duration are `mvdc test`'s error: a shorter `run` or `sweep` still runs
  if (all) read_expectations(*all, known, 0.0, c.expectations, d);
  if (own) read_expectations(*own, known, 0.0, c.expectations, d);
}

// --- one case ------------------------------------------------------------------------------

struct LoadedTrees {
  ConfigNode root;
  std::optional<ConfigNode> controller_file;  // when `controller:` names a file
  std::shared_ptr<MarkOverrides> marks = std::make_shared<MarkOverrides>();
};

std::string base_dir_of(const std::string& path) {
  const std::string dir = fs::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

}  // namespace

// A scenario file and the controller files its cases name, each parsed once (ScenarioSource);
// every case with overrides works on a copy of the trees (clone_keeping_marks).
struct ParsedScenario {
  std::string path;
  ConfigNode root;
  struct ControllerFile {
    std::optional<ConfigNode> tree;
    std::vector<Diagnostic> errors;  // of loading it
  };
  std::map<std::string, ControllerFile> controllers;  // by resolved path

  const ControllerFile& controller(const std::string& file) {
    auto it = controllers.find(file);
    if (it != controllers.end()) return it->second;
    ControllerFile c;
    try {
      c.tree = load_yaml_file(file);
    } catch (const ConfigError& e) {
      c.errors = e.diagnostics();
    }
    return controllers.emplace(file, std::move(c)).first->second;
  }
};

namespace {

ConfigNode copy_of(const ConfigNode& tree, const std::shared_ptr<MarkOverrides>& marks) {
  return ConfigNode(clone_keeping_marks(tree, *marks), tree.file(), tree.path(), {}, marks);
}

// The case's trees: the scenario and the controller file it names, with the overrides applied.
LoadedTrees load_trees(ParsedScenario& parsed, const std::string& case_name, const std::vector<std::string>& sets,
                       const std::vector<std::pair<std::string, std::string>>& params, Diagnostics& d) {
  const std::string& path = parsed.path;
  LoadedTrees t;
  std::optional<ConfigNode> case_entry;
  if (!case_name.empty()) {
    if (auto cases = parsed.root.find("cases")) {
      if (auto entry = cases->find(case_name); entry && entry->is_map() && entry->size() > 0) case_entry = entry;
    }
  }
  // without overrides the parsed trees are used as they are; with some, a copy takes them
  const bool copy = case_entry || !sets.empty() || !params.empty();
  t.root = copy ? copy_of(parsed.root, t.marks) : parsed.root;
  // the case's overrides first, then the command line's
  std::vector<Override> overrides;
  if (case_entry) {
    if (auto entry = t.root.find("cases")->find(case_name)) {
      for (const auto& [key, value] : entry->entries()) {
        if (key.text() == "expect") continue;  // the case's expectations, read by read_case
        overrides.push_back(Override{key.text(), value.yaml(), key.mark(), t.root.file(), {}});
      }
    }
  }
  auto parse = [&](const std::string& assignment, const std::string& shown_as) {
    try {
      overrides.push_back(parse_set_argument(assignment, shown_as));
    } catch (const ConfigError& e) {
      for (const auto& diag : e.diagnostics()) d.error(diag.mark, diag.path, diag.message);
    }
  };
  for (const std::string& s : sets) parse(s, std::string());
  for (const auto& [given, assignment] : params) parse(assignment, given);
  // `controller:` itself first: it names the file that `controller.` paths reach into
  for (const Override& o : overrides) {
    if (o.path == "controller") apply_override(t.root.yaml(), o, *t.marks, d);
  }
  if (auto c = t.root.with_overrides(t.marks).find("controller"); c && c->is_scalar()) {
    fs::path p(c->text());
    if (p.is_relative()) p = fs::path(base_dir_of(path)) / p;
    const auto& file = parsed.controller(p.lexically_normal().string());
    if (file.tree) t.controller_file = copy ? copy_of(*file.tree, t.marks) : *file.tree;
    for (const auto& diag : file.errors) {
      d.error(diag.mark.line > 0 ? diag.mark : c->mark(), diag.path.empty() ? c->path() : diag.path,
              diag.mark.line > 0 ? diag.message : fmt::format("{}: {}", p.string(), diag.message));
    }
  }
  const std::string prefix = "controller.";
  for (const Override& o : overrides) {
    if (o.path == "controller") continue;
    if (t.controller_file && o.path.rfind(prefix, 0) == 0) {
      Override inner = o;
      inner.path = o.path.substr(prefix.size());
      inner.display_prefix = prefix;
      apply_override(t.controller_file->yaml(), inner, *t.marks, d);
    } else {
      apply_override(t.root.yaml(), o, *t.marks, d);
    }
  }
  t.root = t.root.with_overrides(t.marks);
  if (t.controller_file) t.controller_file = t.controller_file->with_overrides(t.marks);
  return t;
}

// A wrist sensor and a graph's `sensor:` section come together: the section reads the sensor's
// wrench, and without the section the graph would read SensorSignals::force, which nothing fills.
void check_wrist_sensor(const ScenarioCase& c, const LoadedTrees& t, Diagnostics& d) {
  const ConfigNode& graph_root = t.controller_file ? *t.controller_file : *t.root.find("controller");
  if (c.wrist && !c.graph->has_sensor()) {
    const ConfigNode wrist = *t.root.find("sensors")->find("wrist");
    d.error(wrist.mark(), wrist.path(),
            "the controller has no `sensor:` section, so nothing reads this sensor (its force would be "
            "SensorSignals::force, which no sensor fills); add one (docs/realtime-api.md)");
  }
  if (!c.wrist && c.graph->has_sensor()) {
    const auto section = graph_root.find("sensor");
    d.error(section ? section->mark() : graph_root.mark(), section ? section->path() : graph_root.path(),
            "the scenario has no wrist force/torque sensor (sensors.wrist) for this section to read");
  }
}

// keep_cases false: one case's configuration, which names the case (`name:`) so that running
// the file again gives the same case name.
std::string emit_effective(const LoadedTrees& t, bool keep_cases, const std::string& case_name) {
  YAML::Node out(YAML::NodeType::Map);
  if (!keep_cases && !case_name.empty()) out["name"] = case_name;
  for (auto it = t.root.yaml().begin(); it != t.root.yaml().end(); ++it) {
    const std::string key = it->first.Scalar();
    if (key == "cases" && !keep_cases) continue;
    if (key == "name" && !keep_cases && !case_name.empty()) continue;
    if (key == "controller" && t.controller_file) out[key] = t.controller_file->yaml();
    else out[key] = it->second;
  }
  YAML::Emitter e;
  e << out;
  return std::string(e.c_str()) + "\n";
}

ScenarioCase read_case(const std::string& path, const std::string& name, const LoadedTrees& t, Diagnostics& d) {
  ScenarioCase c;
  c.name = name.empty() ? "default" : name;
  c.source = path;
  const std::size_t errors_at_start = d.size();
  MappingReader r(t.root, d);
  if (!r.ok()) return c;
  r.declare_keys(scenario_keys::top_level().names());
  r.allow("description");
  r.allow("cases");  // read by the loader
  if (auto n = r.take("name")) {
    // the case name of a file without cases: (an effective.yaml written for one case has it)
    if (auto s = read_string(*n, d)) {
      if (t.root.find("cases"))
        d.error(n->mark(), n->path(), "a scenario with cases: names each case by its key; remove name:");
      else if (s->empty() || *s == "." || *s == ".." || s->find('/') != std::string::npos)
        d.error(n->mark(), n->path(),
                fmt::format("'{}' is not a case name (it names a folder: no '/', not '.' or '..')", *s));
      else if (name.empty()) c.name = *s;
    }
  }
  if (auto n = r.require("duration", "s")) {
    if (auto v = read_positive(*n, d)) c.duration = *v;
  }
  auto period_node = r.take("control_period");
  if (auto n = r.take("physics_substeps")) {
    const ParamDecl& decl = scenario_keys::top_level().key("physics_substeps");
    if (auto v = read_integer(*n, d)) {
      if (static_cast<double>(*v) < *decl.min || static_cast<double>(*v) > *decl.max)
        d.error(n->mark(), n->path(), fmt::format("must be {:g} to {:g}, found {}", *decl.min, *decl.max, *v));
      else c.physics_substeps = static_cast<int>(*v);
    }
  }
  if (auto n = r.take("gravity")) {
    if (auto v = read_fixed<3>(*n, d)) c.gravity = *v;
  }
  if (auto n = r.require("robot")) read_robot(*n, base_dir_of(path), c.robot, d);
  if (auto n = r.take("environment")) read_environment(*n, c.objects, d);
  if (auto n = r.take("sensors")) read_sensors(*n, c, d);
  // controller: a file path or an inline graph
  if (auto n = r.require("controller", "a graph file path or an inline graph")) {
    if (n->is_scalar()) {
      if (t.controller_file) {
        c.graph = build_graph(*t.controller_file, base_dir_of(*t.controller_file->file()), builtin_registry(), d);
      }
    } else {
      c.graph = build_graph(*n, base_dir_of(path), builtin_registry(), d);
    }
  }
  if (c.graph) {
    c.control_period = c.graph->control_period();
    default_metrics(*c.graph, c.metrics);
    const std::vector<std::string> robot_axes = robot_task_axes(c.robot);
    if (!robot_axes.empty() && c.graph->axis_names() != robot_axes) {
      const ConfigNode& graph_root = t.controller_file ? *t.controller_file : *t.root.find("controller");
      const auto axes_node = graph_root.find("axes");
      d.error(axes_node ? axes_node->mark() : graph_root.mark(), axes_node ? axes_node->path() : "controller.axes",
              fmt::format("the robot has task axes [{}], the controller has [{}]", join_names(robot_axes),
                          join_names(c.graph->axis_names())));
    }
    if (const auto robot = t.root.find("robot"); robot && robot->is_map())
      check_position_servo(c.robot, *c.graph, *robot, d);
  }
  if (c.graph) check_wrist_sensor(c, t, d);
  if (period_node) {
    if (auto v = read_positive(*period_node, d); v && c.graph && std::abs(*v - c.graph->control_period()) > 1e-12) {
      d.error(period_node->mark(), period_node->path(),
              fmt::format("{:g} s differs from the controller's control_period {:g} s", *v, c.graph->control_period()));
    }
  }
  if (auto n = r.take("events")) read_events(*n, c, d);
  if (auto n = r.take("outputs")) read_outputs(*n, c.outputs, d);
  if (auto n = r.take("metrics")) read_metrics(*n, c.graph.get(), c.metrics, d);
  read_case_expectations(r.take("expect"), t.root, name, c, d);
  r.finish();
  // the force sensor's dead time must be a whole number of control periods
  const double samples = c.force_sensor.dead_time / c.control_period;
  if (std::abs(samples - std::round(samples)) > 1e-9 * std::max(1.0, samples)) {
    auto s = t.root.find("sensors");
    auto f = s ? s->find("force") : std::nullopt;
    auto dt = f ? f->find("dead_time") : std::nullopt;
    d.error(dt ? dt->mark() : t.root.mark(), "sensors.force.dead_time",
            fmt::format("{:g} s is not a multiple of the control period {:g} s", c.force_sensor.dead_time,
                        c.control_period));
  }
  if (c.wrist) {
    const double wrist_samples = c.wrist->dead_time / c.control_period;
    if (std::abs(wrist_samples - std::round(wrist_samples)) > 1e-9 * std::max(1.0, wrist_samples)) {
      auto dt = t.root.find("sensors")->find("wrist")->find("dead_time");
      d.error(
          dt->mark(), dt->path(),
          fmt::format("{:g} s is not a multiple of the control period {:g} s", c.wrist->dead_time, c.control_period));
    }
  }
  if (d.size() == errors_at_start) {
    const ConfigNode& graph_root = t.controller_file ? *t.controller_file : *t.root.find("controller");
    check_scenario_case(c, t.root, graph_root, d);
  }
  c.effective_yaml = emit_effective(t, false, name.empty() ? (c.name == "default" ? std::string() : c.name) : name);
  return c;
}

// Every warning once, in order, appended to `out` (when given).
void collect_warnings(const Diagnostics& d, std::vector<Diagnostic>* out) {
  if (!out) return;
  for (const auto& w : d.warnings()) {
    const std::string text = w.to_string();
    if (std::none_of(out->begin(), out->end(), [&](const Diagnostic& o) { return o.to_string() == text; }))
      out->push_back(w);
  }
}

void dedupe_and_throw(const Diagnostics& d) {
  std::vector<Diagnostic> unique;
  std::set<std::string> seen;
  for (const auto& diag : d.list()) {
    if (seen.insert(diag.to_string()).second) unique.push_back(diag);
  }
  if (!unique.empty()) throw ConfigError(std::move(unique));
}

}  // namespace

namespace {

std::vector<std::string> case_names_of(const ConfigNode& root) {
  std::vector<std::string> names;
  Diagnostics d;
  if (auto cases = root.find("cases")) {
    MappingReader r(*cases, d);
    if (r.ok()) {
      for (const auto& [key, value] : cases->entries()) {
        r.allow(key.text());
        if (!value.is_map())
          d.error(value.mark(), value.path(),
                  fmt::format("expected a mapping of PATH: value overrides, found {}", value.describe()));
        if (std::find(names.begin(), names.end(), key.text()) == names.end()) names.push_back(key.text());
      }
      if (names.empty()) d.error(cases->mark(), cases->path(), "no cases");
    }
  }
  d.throw_if_any();
  if (names.empty()) names.push_back("default");
  return names;
}

}  // namespace

ScenarioSource::ScenarioSource(const std::string& path)
    : parsed_(std::make_unique<ParsedScenario>(ParsedScenario{path, load_yaml_file(path), {}})) {}

ScenarioSource::~ScenarioSource() = default;
ScenarioSource::ScenarioSource(ScenarioSource&&) noexcept = default;
ScenarioSource& ScenarioSource::operator=(ScenarioSource&&) noexcept = default;

const std::string& ScenarioSource::path() const { return parsed_->path; }

std::vector<std::string> ScenarioSource::case_names() const { return case_names_of(parsed_->root); }

std::vector<std::string> scenario_case_names(const std::string& path) { return ScenarioSource(path).case_names(); }

bool is_scenario_root(const ConfigNode& root) { return root.find("controller") || root.find("robot"); }

std::vector<ScenarioCase> ScenarioSource::load(const ScenarioOptions& options) {
  ParsedScenario& parsed = *parsed_;
  const std::string& path = parsed.path;
  std::vector<std::string> names = case_names_of(parsed.root);
  const bool has_cases = static_cast<bool>(parsed.root.find("cases"));
  if (!options.cases.empty()) {
    Diagnostics d;
    for (const auto& wanted : options.cases) {
      if (std::find(names.begin(), names.end(), wanted) == names.end()) {
        d.error(SourceMark{std::make_shared<const std::string>(path), 0, 0}, "cases",
                fmt::format("unknown case '{}'{}; cases: {}", wanted, did_you_mean(wanted, names), join_names(names)));
      }
    }
    d.throw_if_any();
    names = options.cases;
  }
  Diagnostics d;
  std::vector<ScenarioCase> out;
  for (const auto& name : names) {
    LoadedTrees trees = load_trees(parsed, has_cases ? name : std::string(), options.sets, options.params, d);
    out.push_back(read_case(path, has_cases ? name : std::string(), trees, d));
  }
  if (options.effective_yaml) {
    LoadedTrees trees = load_trees(parsed, std::string(), options.sets, {}, d);
    *options.effective_yaml = emit_effective(trees, true, std::string());
  }
  dedupe_and_throw(d);
  collect_warnings(d, options.warnings);
  return out;
}

std::string ScenarioSource::effective_yaml(const std::vector<std::string>& sets) {
  Diagnostics d;
  LoadedTrees trees = load_trees(*parsed_, std::string(), sets, {}, d);
  dedupe_and_throw(d);
  return emit_effective(trees, true, std::string());
}

std::vector<ScenarioCase> load_scenario(const std::string& path, const ScenarioOptions& options) {
  return ScenarioSource(path).load(options);
}

std::string effective_scenario_yaml(const std::string& path, const std::vector<std::string>& sets) {
  return ScenarioSource(path).effective_yaml(sets);
}

}  // namespace mvdc::sim
