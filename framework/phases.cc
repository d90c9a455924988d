#include "framework/phases.h"

#include <cmath>

#include <fmt/format.h>

#include "framework/graph.h"
#include "framework/graph_keys.h"
#include "framework/param_decl.h"

namespace mvdc {

int PhasePlan::find(std::string_view name) const {
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (phases[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> phase_signal_names(const Graph& graph) {
  std::vector<std::string> names{"phase_time", "moved", "force_norm", "proximity", "manipulability"};
  for (const std::string& axis : graph.axis_names()) {
    names.push_back("force." + axis);
    names.push_back("x." + axis);
    names.push_back("dx." + axis);
  }
  for (const GraphNode& node : graph.nodes()) {
    if (node.role != NodeRole::kVirtual) continue;
    for (const std::string& axis : node.axis_names) {
      names.push_back(node.name + ".x." + axis);
      names.push_back(node.name + ".dx." + axis);
    }
  }
  // sources with an end (trajectories): each one's N.done, and trajectory_done, all of them
  bool ends = false;
  for (const GraphNode& node : graph.nodes()) {
    if (!node.impl->has_end()) continue;
    names.push_back(node.name + ".done");
    ends = true;
  }
  if (ends) names.push_back("trajectory_done");
  return names;
}

namespace {

// s -> whole control periods (a duration is a number of steps, so that runs are deterministic)
long periods_of(double seconds, double period) { return std::lround(seconds / period); }

void read_set(const ConfigNode& node, const Graph& graph, Phase& phase, Diagnostics& d) {
  if (!node.is_map()) {
    d.error(node.mark(), node.path(),
            fmt::format("expected a mapping from input name to value, found {}", node.describe()));
    return;
  }
  std::vector<std::string> names;
  for (const GraphInput& input : graph.inputs()) names.push_back(input.name);
  for (const auto& [key, value] : node.entries()) {
    const std::string name = key.text();
    const int index = graph.find_input(name);
    if (index < 0) {
      d.error(key.mark(), value.path(),
              fmt::format("the graph has no input '{}'{} (its inputs: {})", name, did_you_mean(name, names),
                          names.empty() ? "none" : join_names(names)));
      continue;
    }
    const GraphInput& input = graph.inputs()[static_cast<std::size_t>(index)];
    std::vector<ConfigNode> items;
    if (value.is_sequence())
      for (std::size_t i = 0; i < value.size(); ++i) items.push_back(value.at(i));
    else items.push_back(value);
    if (!value.is_sequence()) items.assign(static_cast<std::size_t>(input.decl.size), value);  // one for every entry
    if (static_cast<int>(items.size()) != input.decl.size) {
      d.error(value.mark(), value.path(),
              fmt::format("{} value{} for input '{}', which has {}", items.size(), items.size() == 1 ? "" : "s", name,
                          input.decl.size));
      continue;
    }
    PhaseInputValue set{index, {}};
    for (const ConfigNode& item : items) {
      if (auto v = read_number(item, d)) set.values.push_back(*v);
    }
    if (set.values.size() == items.size()) phase.set.push_back(std::move(set));
  }
}

// `until:` parsed by the expression language (the one of `expect:`), checked against the signals
// and compiled to its slots
void read_until(const ConfigNode& node, const std::vector<std::string>& signals, Phase& phase, Diagnostics& d) {
  if (!node.is_scalar()) {
    d.error(node.mark(), node.path(),
            fmt::format("expected a condition such as 'force.z > 2', found {}", node.describe()));
    return;
  }
  try {
    const Expression e = Expression::parse(node.text(), ExpressionSource::yaml_scalar(node));
    const std::size_t before = d.size();
    e.check_is_condition(d);
    e.check_names(ExpressionNames{signals, "signal", std::nullopt}, d);
    if (d.size() != before) return;
    phase.until = e.compile(signals);
    phase.until_text = e.text();
    phase.has_until = true;
  } catch (const ConfigError& error) {
    for (const auto& diag : error.diagnostics()) d.error(diag.mark, diag.path, diag.message);
  } catch (const ExpressionError& error) {
    d.error(node.mark(), node.path(), error.what());
  }
}

}  // namespace

PhasePlan read_phases(const ConfigNode& node, const Graph& graph, Diagnostics& d) {
  PhasePlan plan;
  if (!node.is_sequence()) {
    d.error(node.mark(), node.path(), fmt::format("expected a list of phases, found {}", node.describe()));
    return plan;
  }
  if (node.size() == 0) {
    d.error(node.mark(), node.path(), "an empty list; give at least one phase");
    return plan;
  }
  plan.signal_names = phase_signal_names(graph);
  const double period = graph.control_period();
  const KeySection& keys = phase_keys();
  // next and on_fault name phases that may come later: resolved after every name is known
  struct Links {
    std::optional<ConfigNode> next, on_fault, timeout, until;
  };
  std::vector<Links> links;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const ConfigNode item = node.at(i);
    MappingReader r(item, d);
    if (!r.ok()) continue;
    r.declare_keys(keys.names());
    Phase phase;
    phase.mark = item.mark();
    if (auto name = r.require("name", "the phase's name")) {
      if (auto text = read_string(*name, d)) {
        if (plan.find(*text) >= 0) d.error(name->mark(), name->path(), fmt::format("a second phase named '{}'", *text));
        phase.name = *text;
      }
    }
    if (auto set = r.take("set")) read_set(*set, graph, phase, d);
    Links link{r.take("next"), r.take("on_fault"), std::nullopt, r.take("until")};
    if (link.until) read_until(*link.until, plan.signal_names, phase, d);
    const ParamValues values = read_params(keys.keys, r, 0, d);
    phase.ramp = values.has("ramp") ? values.number("ramp") : 0.0;
    if (values.has("for")) phase.for_periods = periods_of(values.number("for"), period);
    if (values.has("timeout")) {
      phase.timeout_periods = std::max(1L, periods_of(values.number("timeout"), period));
      link.timeout = item.find("timeout");
    }
    if (values.has("for") && !phase.has_until) {
      const ConfigNode f = *item.find("for");
      d.error(f.mark(), f.path(), "`for:` debounces `until:`, and the phase has none");
    }
    r.finish();
    plan.phases.push_back(std::move(phase));
    links.push_back(std::move(link));
  }
  auto phase_named = [&](const ConfigNode& n) -> int {
    const auto text = read_string(n, d);
    if (!text) return -1;
    const int index = plan.find(*text);
    if (index < 0) {
      std::vector<std::string> names;
      for (const Phase& p : plan.phases) names.push_back(p.name);
      d.error(
          n.mark(), n.path(),
          fmt::format("no phase named '{}'{} (the phases: {})", *text, did_you_mean(*text, names), join_names(names)));
    }
    return index;
  };
  for (std::size_t i = 0; i < plan.phases.size(); ++i) {
    Phase& phase = plan.phases[i];
    const Links& link = links[i];
    if (link.next) {
      phase.next = phase_named(*link.next);
      if (!phase.has_until)
        d.error(link.next->mark(), link.next->path(), "`next:` is entered when `until:` holds, and the phase has none");
    } else if (phase.has_until) {
      if (i + 1 < plan.phases.size()) phase.next = static_cast<int>(i + 1);
      else
        d.error(link.until->mark(), link.until->path(),
                "the last phase has no phase to go to when its condition holds; give `next:` or add a phase after it");
    }
    if (link.on_fault) phase.on_fault = phase_named(*link.on_fault);
    if (link.timeout && !link.on_fault)
      d.error(link.timeout->mark(), link.timeout->path(),
              "a timeout needs `on_fault:`, the phase to enter when it expires");
  }
  return plan;
}

}  // namespace mvdc
