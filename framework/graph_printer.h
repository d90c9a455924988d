// Human-readable listings of a built graph: `mvdc graph` (text) and `mvdc graph --dot`.
#pragma once

#include <string>
#include <vector>

#include "framework/graph.h"

namespace mvdc {

/// Every node in evaluation order with every parameter after defaults, derived values and
/// virtual forces, then the graph's run-time inputs (input_list).
std::string graph_to_text(const Graph& graph);
/// The file of every plugin that added a type to `registry` (a graph's), once each, in the order
/// of their types; `mvdc graph` prints them as `plugin: FILE` after the control period.
std::vector<std::string> plugin_files(const Registry& registry);
/// Graphviz: an edge from each reference to the node that follows it.
std::string graph_to_dot(const Graph& graph);

/// The graph's run-time inputs, one line each: full name, size, unit, rampable or at once only,
/// description ("run-time inputs: none" without any).
std::string input_list(const Graph& graph);
/// The capabilities a built node declares (framework/linear_model.h), one line.
std::string node_capabilities(const Node& node);
/// The capabilities a built virtual force declares, one line (its linear model probed at rest,
/// without contact or proximity readings).
std::string force_capabilities(const VirtualForce& force, const std::vector<std::string>& axis_names,
                               double control_period);

}  // namespace mvdc
