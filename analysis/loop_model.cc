#include "analysis/loop_model.h"

#include <limits>
#include <optional>

#include <fmt/format.h>

#include "framework/diagnostics.h"

namespace mvdc::analysis {

namespace {

[[noreturn]] void fail(const SourceMark& mark, const std::string& path, const std::string& message) {
  throw ConfigError({Diagnostic{mark, path, message}});
}

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || (a - b).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + a.cwiseAbs().maxCoeff()));
}

bool same(const ForceLinearModel& a, const ForceLinearModel& b) {
  return a.dead_time_samples == b.dead_time_samples && a.state_axis == b.state_axis && same(a.A, b.A) &&
         same(a.Bs, b.Bs) && same(a.Bv, b.Bv) && same(a.C, b.C) && same(a.Ds, b.Ds) && same(a.Dv, b.Dv) &&
         same(a.Ad, b.Ad) && same(a.Bsd, b.Bsd) && same(a.Bvd, b.Bvd) && same(a.c, b.c) && same(a.cd, b.cd) &&
         same(a.f0, b.f0);
}

std::string cannot_linearise(const std::string& what, const std::string& type, const std::string& node) {
  return fmt::format(
      "cannot linearise {} (node {}): {} declares no linear model, so the stability analysis cannot see into it "
      "(a type declares one through linear_model(), docs/analysis.md)",
      type, node, what);
}

}  // namespace

SourceMark force_mark(const GraphForce& f, const GraphNode& node) {
  for (const ParamValue& v : f.params.all()) {
    if (v.given && v.mark.line > 0) return v.mark;
  }
  return node.mark;
}

namespace {

// The key path of the mapping that holds `values` (each value's path is the mapping's + ".NAME").
std::optional<std::string> owner_path(const ParamValues& values) {
  for (const ParamValue& v : values.all()) {
    if (!v.decl) continue;
    const std::string suffix = "." + v.decl->name;
    if (v.path.size() > suffix.size() && v.path.ends_with(suffix))
      return v.path.substr(0, v.path.size() - suffix.size());
  }
  return std::nullopt;
}

}  // namespace

std::string node_path(const GraphNode& node) {
  if (auto path = owner_path(node.params)) return *path;
  for (std::size_t i = 0; i < node.forces.size(); ++i) {
    const std::string own = fmt::format(".virtual_forces[{}]", i);
    if (auto path = owner_path(node.forces[i].params); path && path->ends_with(own))
      return path->substr(0, path->size() - own.size());
  }
  return "nodes." + node.name;
}

std::string force_path(const GraphForce& f, const GraphNode& node) {
  return fmt::format("{}.virtual_forces[{}]", node_path(node), &f - node.forces.data());
}

std::string nodes_path(const Graph& graph) {
  for (const GraphNode& node : graph.nodes()) {
    const std::string path = node_path(node), own = "." + node.name;
    if (path.ends_with(own)) return path.substr(0, path.size() - own.size());
  }
  return "nodes";
}

LoopModel read_loop_model(const Graph& graph, double dt) {
  LoopModel m;
  m.n = graph.axes();
  m.dt = dt;
  std::vector<int> model_index(graph.nodes().size(), -2);
  int command_nodes = 0;
  const std::vector<double> no_reading(kMaxProximityChannels, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
    const GraphNode& g = graph.nodes()[i];
    const std::string path = node_path(g);
    const auto model = g.impl->linear_model();
    if (!model) fail(g.mark, path + ".type", cannot_linearise("its type", g.type, g.name));
    if (g.axes() != m.n) {
      fail(
          g.mark, path + ".axes",
          fmt::format(
              "node '{}' acts on a subset of the graph's axes; the stability analysis linearizes nodes on all axes only",
              g.name));
    }
    for (const auto& note : model->notes) m.notes.push_back(fmt::format("node {}: {}", g.name, note));
    switch (model->kind) {
      case NodeLinearModel::Kind::kFixedPoint:
        if (!g.forces.empty())
          fail(g.mark, path, fmt::format("node '{}' is a fixed point with virtual forces", g.name));
        model_index[i] = -1;
        continue;
      case NodeLinearModel::Kind::kTaskImpedance:
        if (++command_nodes > 1) fail(g.mark, path, "the stability analysis supports one impedance node");
        m.Kdi = model->stiffness;
        m.Ddi = model->damping;
        m.joint_gains = {model->posture_stiffness, model->posture_damping, model->orientation_stiffness,
                         model->orientation_damping};
        m.leaf = model_index[static_cast<std::size_t>(g.reference)];
        continue;
      case NodeLinearModel::Kind::kJointPositionCommand: {
        if (++command_nodes > 1) fail(g.mark, path, "the stability analysis supports one impedance node");
        ServoCommand servo;
        servo.node = g.name;
        servo.gain = model->command_gain;
        servo.dls_damping = model->dls_damping;
        servo.task_stiffness = AxisMatrix::Identity(m.n, m.n);  // until the arm's pose is known
        m.servo = servo;
        m.leaf = model_index[static_cast<std::size_t>(g.reference)];
        continue;
      }
      case NodeLinearModel::Kind::kMassSpringDamper: break;
    }
    LinearNode v;
    v.graph_index = static_cast<int>(i);
    v.ref = g.reference >= 0 ? model_index[static_cast<std::size_t>(g.reference)] : -1;
    v.M = model->mass;
    v.D = model->damping;
    v.K = model->stiffness;
    v.integrator = model->integrator;
    for (const GraphForce& f : g.forces) {
      const ForceOperatingPoint at{AxisVector::Zero(m.n), no_reading, dt, nullptr};
      auto fm = f.impl->linear_model(at);
      if (!fm)
        fail(force_mark(f, g), force_path(f, g), cannot_linearise("virtual force '" + f.label + "'", f.type, g.name));
      v.forces.push_back(ForceSlot{&f, std::move(*fm)});
    }
    model_index[i] = static_cast<int>(m.nodes.size());
    m.nodes.push_back(std::move(v));
  }
  if (command_nodes == 0) {
    fail(SourceMark{std::make_shared<const std::string>(graph.source()), 0, 0}, nodes_path(graph),
         "the graph has no impedance node (nor a joint_position_command): no loop to analyse");
  }
  // the target at the root of the impedance's chain
  int g = m.leaf >= 0 ? m.nodes[static_cast<std::size_t>(m.leaf)].graph_index : -1;
  if (g < 0) {
    for (std::size_t i = 0; i < graph.nodes().size(); ++i)
      if (graph.nodes()[i].role == NodeRole::kCommand) g = graph.nodes()[i].reference;
  }
  while (graph.nodes()[static_cast<std::size_t>(g)].reference >= 0)
    g = graph.nodes()[static_cast<std::size_t>(g)].reference;
  m.target_graph_index = g;
  m.X0 = graph.nodes()[static_cast<std::size_t>(g)].impl->linear_model()->position;
  return m;
}

bool update_force_models(LoopModel& m, const AxisVector& sensed_force, std::span<const double> proximity) {
  bool changed = false;
  for (LinearNode& v : m.nodes) {
    for (ForceSlot& slot : v.forces) {
      const ForceOperatingPoint at{sensed_force, proximity, m.dt, &slot.model};
      auto fm = slot.force->impl->linear_model(at);
      if (!fm) continue;  // declared one at rest; keep it
      if (!same(*fm, slot.model)) changed = true;
      slot.model = std::move(*fm);
    }
  }
  return changed;
}

}  // namespace mvdc::analysis
