// A scenario's `events:`: objects removed and inserted, faults injected, graph inputs set.
#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "scenario/scenario_keys.h"
#include "scenario/scenario_sections.h"

namespace mvdc::sim::scenario_sections {

namespace {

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

}  // namespace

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

}  // namespace mvdc::sim::scenario_sections
