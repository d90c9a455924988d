// Human-readable listings of a built graph: `mvdc graph` (text) and `mvdc graph --dot`.
#pragma once

#include <string>

#include "framework/graph.h"

namespace mvdc {

/// Every node in evaluation order with every parameter after defaults, derived values and
/// virtual forces.
std::string graph_to_text(const Graph& graph);
/// Graphviz: an edge from each reference to the node that follows it.
std::string graph_to_dot(const Graph& graph);

}  // namespace mvdc
