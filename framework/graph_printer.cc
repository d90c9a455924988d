#include "framework/graph_printer.h"

#include <algorithm>
#include <limits>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "framework/registry.h"

namespace mvdc {

namespace {

void append_params(std::string& out, const ParamValues& params, const char* indent) {
  for (const ParamValue& v : params.all()) {
    const std::string unit = v.present && !v.decl->unit.empty() ? " " + v.decl->unit : "";
    out += fmt::format("{}{}: {}{}{}\n", indent, v.decl->name, format_value(v), unit,
                       v.present && !v.given ? "  (default)" : "");
  }
}

const char* model_kind_name(NodeLinearModel::Kind kind) {
  switch (kind) {
    case NodeLinearModel::Kind::kFixedPoint: return "fixed point";
    case NodeLinearModel::Kind::kMassSpringDamper: return "mass-spring-damper";
    case NodeLinearModel::Kind::kTaskImpedance: return "task impedance";
    case NodeLinearModel::Kind::kJointPositionCommand: return "joint position command";
  }
  return "";
}

// The `sensor:` section, one line per stage in the order the step applies them.
std::string sensor_text(const SensorConditioning& s) {
  auto vec3 = [](const Eigen::Vector3d& v) { return fmt::format("[{:g}, {:g}, {:g}]", v[0], v[1], v[2]); };
  std::string out = "sensor (wrist force/torque conditioning, in this order):\n";
  out += fmt::format("  sign: {}\n", s.sign_name);
  out += fmt::format("  frame: {}\n", s.frame_given ? s.frame_description + " (sensor in tool)" : "the tool frame");
  out += fmt::format("  bias: [{:g}, {:g}, {:g}, {:g}, {:g}, {:g}] N, N*m{}\n", s.bias[0], s.bias[1], s.bias[2],
                     s.bias[3], s.bias[4], s.bias[5], s.tare_samples > 0 ? " (until the first tare)" : "");
  out += s.tare_samples > 0 ? fmt::format("  tare: {} samples, at reset and on Controller::tare()\n", s.tare_samples)
                            : std::string("  tare: none\n");
  out += s.has_tool ? fmt::format("  tool: mass {:g} kg, center_of_mass {} m; gravity {} m/s^2\n", s.tool_mass,
                                  vec3(s.tool_center_of_mass), vec3(s.gravity))
                    : std::string("  tool: none\n");
  out += fmt::format("  tool_point: {} m\n", vec3(s.tool_point));
  out += s.has_low_pass ? fmt::format("  low_pass: cutoff_frequency {:g} Hz (alpha {:.6g} per period)\n",
                                      s.cutoff_frequency, s.alpha)
                        : std::string("  low_pass: none\n");
  out += s.has_deadband
             ? fmt::format("  deadband: force {:g} N, moment {:g} N*m\n", s.deadband_force, s.deadband_moment)
             : std::string("  deadband: none\n");
  return out;
}

}  // namespace

std::string node_capabilities(const Node& node) {
  const auto model = node.linear_model();
  return model ? fmt::format("linear model ({})", model_kind_name(model->kind))
               : std::string("none (opaque to the analysis)");
}

std::string force_capabilities(const VirtualForce& force, const std::vector<std::string>& axis_names,
                               double control_period) {
  // probed at rest without contact and without proximity readings
  const std::vector<double> no_reading(kMaxProximityChannels, std::numeric_limits<double>::infinity());
  ForceOperatingPoint at{AxisVector::Zero(static_cast<Eigen::Index>(axis_names.size())), no_reading, control_period,
                         nullptr};
  std::vector<std::string> parts;
  if (force.linear_model(at)) parts.emplace_back("linear model");
  if (const auto r = force.regulation()) {
    std::string axes;
    for (Eigen::Index a = 0; a < r->desired_force.size(); ++a) {
      if (r->desired_force[a] != 0.0)
        axes += fmt::format("{}{} to {:g} N", axes.empty() ? "" : ", ", axis_names[static_cast<std::size_t>(a)],
                            r->desired_force[a]);
    }
    parts.push_back("regulates the force" + (axes.empty() ? std::string() : " on " + axes));
  }
  if (parts.empty()) return "none (opaque to the analysis)";
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

std::string input_list(const Graph& graph) {
  if (graph.inputs().empty()) return "run-time inputs: none\n";
  std::string out = "run-time inputs (Controller::set_input, scenario set: events):\n";
  for (const GraphInput& input : graph.inputs()) {
    const InputDecl& d = input.decl;
    out += fmt::format("  {}: {} value{}{}, {}; {}\n", input.name, d.size, d.size == 1 ? "" : "s",
                       d.unit.empty() ? "" : ", " + d.unit, d.rampable ? "rampable" : "at once only", d.description);
  }
  return out;
}

// a type's origin is "plugin FILE", FILE resolved (framework/plugin_policy.h)
std::vector<std::string> plugin_files(const Registry& registry) {
  std::vector<std::string> files;
  auto add = [&](const std::string& origin) {
    constexpr std::string_view kPrefix = "plugin ";
    if (!origin.starts_with(kPrefix)) return;
    std::string file = origin.substr(kPrefix.size());
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(std::move(file));
  };
  for (const auto& t : registry.node_types()) add(t->origin);
  for (const auto& t : registry.virtual_force_types()) add(t->origin);
  return files;
}

std::string graph_to_text(const Graph& graph) {
  std::string out;
  out += fmt::format("graph {}\n", graph.source().empty() ? std::string("<input>") : graph.source());
  out += fmt::format("axes: [{}]\ncontrol_period: {:g} s\n", join_names(graph.axis_names()), graph.control_period());
  for (const std::string& file : plugin_files(graph.registry())) out += fmt::format("plugin: {}\n", file);
  if (const TaskFrame& frame = graph.task_frame(); frame.rotated) {
    out += fmt::format("task_frame: {}; task axes in world coordinates (columns): {}\n", frame.description,
                       format_matrix(frame.on_axes));
  }
  if (graph.has_sensor()) out += sensor_text(graph.sensor());
  out += "evaluation order:\n";
  const auto& nodes = graph.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& n = nodes[i];
    out += fmt::format("{}. {} ({}, {})", i + 1, n.name, n.type, node_role_name(n.role));
    if (n.reference >= 0) out += fmt::format(" <- reference {}", nodes[static_cast<std::size_t>(n.reference)].name);
    out += "\n";
    if (n.axis_names != graph.axis_names()) out += fmt::format("     axes: [{}]\n", join_names(n.axis_names));
    append_params(out, n.params, "     ");
    for (const auto& [key, value] : n.impl->derived_values())
      out += fmt::format("     {} (resolved): {}\n", key, value);
    out += fmt::format("     capabilities: {}\n", node_capabilities(*n.impl));
    for (const GraphForce& f : n.forces) {
      out += fmt::format("     virtual force {} ({})\n", f.label, f.type);
      append_params(out, f.params, "       ");
      for (const auto& [key, value] : f.impl->derived_values()) out += fmt::format("       {}: {}\n", key, value);
      out +=
          fmt::format("       capabilities: {}\n", force_capabilities(*f.impl, n.axis_names, graph.control_period()));
    }
  }
  out += input_list(graph);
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
    const char* shape =
        n.role == NodeRole::kSource ? "ellipse" : (n.role == NodeRole::kCommand ? "doubleoctagon" : "box");
    out += fmt::format("  \"{}\" [label=\"{}\", shape={}];\n", n.name, label, shape);
  }
  for (const GraphNode& n : graph.nodes()) {
    if (n.reference >= 0)
      out += fmt::format("  \"{}\" -> \"{}\";\n", graph.nodes()[static_cast<std::size_t>(n.reference)].name, n.name);
  }
  return out + "}\n";
}

}  // namespace mvdc
