#include "framework/graph_printer.h"

#include <fmt/format.h>

namespace mvdc {

namespace {

void append_params(std::string& out, const ParamValues& params, const char* indent) {
  for (const ParamValue& v : params.all()) {
    const std::string unit = v.present && !v.decl->unit.empty() ? " " + v.decl->unit : "";
    out += fmt::format("{}{}: {}{}{}\n", indent, v.decl->name, format_value(v), unit,
                       v.present && !v.given ? "  (default)" : "");
  }
}

const char* role_name(NodeRole role) {
  switch (role) {
    case NodeRole::kSource: return "source";
    case NodeRole::kVirtual: return "virtual object";
    case NodeRole::kCommand: return "command";
  }
  return "";
}

}  // namespace

std::string graph_to_text(const Graph& graph) {
  std::string out;
  out += fmt::format("graph {}\n", graph.source().empty() ? std::string("<input>") : graph.source());
  out += fmt::format("axes: [{}]\ncontrol_period: {:g} s\n", join_names(graph.axis_names()), graph.control_period());
  out += "evaluation order:\n";
  const auto& nodes = graph.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& n = nodes[i];
    out += fmt::format("{}. {} ({}, {})", i + 1, n.name, n.type, role_name(n.role));
    if (n.reference >= 0) out += fmt::format(" <- reference {}", nodes[static_cast<std::size_t>(n.reference)].name);
    out += "\n";
    if (n.axis_names != graph.axis_names()) out += fmt::format("     axes: [{}]\n", join_names(n.axis_names));
    append_params(out, n.params, "     ");
    for (const auto& [key, value] : n.impl->derived_values()) out += fmt::format("     {} (resolved): {}\n", key, value);
    for (const GraphForce& f : n.forces) {
      out += fmt::format("     virtual force {} ({})\n", f.label, f.type);
      append_params(out, f.params, "       ");
    }
  }
  return out;
}

std::string graph_to_dot(const Graph& graph) {
  std::string out = "digraph mvdc {\n  rankdir=TB;\n  node [shape=box, fontname=\"Helvetica\"];\n";
  for (const GraphNode& n : graph.nodes()) {
    std::string label = fmt::format("{}\\n({})", n.name, n.type);
    // each force by its type, and by its name when it has one of its own
    for (const GraphForce& f : n.forces) {
      label += f.label == f.type ? fmt::format("\\n+ {}", f.type) : fmt::format("\\n+ {} ({})", f.label, f.type);
    }
    const char* shape = n.role == NodeRole::kSource ? "ellipse" : (n.role == NodeRole::kCommand ? "doubleoctagon" : "box");
    out += fmt::format("  \"{}\" [label=\"{}\", shape={}];\n", n.name, label, shape);
  }
  for (const GraphNode& n : graph.nodes()) {
    if (n.reference >= 0) out += fmt::format("  \"{}\" -> \"{}\";\n", graph.nodes()[static_cast<std::size_t>(n.reference)].name, n.name);
  }
  return out + "}\n";
}

}  // namespace mvdc
