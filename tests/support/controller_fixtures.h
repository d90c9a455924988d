// Controller fixtures shared by the tests (framework, layers, virtual_forces, reliability): a fake
// robot and sensors, graphs of the built-in types from inline YAML, and lookups of node state,
// virtual-force values and observables by name.
#pragma once

#include <cstring>
#include <initializer_list>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "layers/builtins.h"

namespace mvdc::test {

inline AxisVector vec(std::initializer_list<double> values) {
  AxisVector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

/// A robot whose first min(axes, joints) joints move the task axes one to one (J = [I 0]), at
/// task position `x`, at rest.
inline RobotState fake_robot(const AxisVector& x, int joints = -1) {
  RobotState r;
  const int axes = static_cast<int>(x.size());
  const int n = joints < 0 ? axes : joints;
  r.resize(axes, n);
  r.x = x;
  for (int i = 0; i < std::min(axes, n); ++i) r.J(i, i) = 1.0;
  return r;
}

/// A robot on the axes [x, y, z] with 6 joints that reports its orientation: J = [I 0] (the first
/// three joints move the tool point), J_w = [0 I] (the last three turn it), at (0.5, 0, 0.3) m, at rest.
inline RobotState spatial_robot(const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity()) {
  RobotState r = fake_robot(vec({0.5, 0.0, 0.3}), 6);
  r.has_orientation = true;
  r.orientation = orientation;
  r.J_angular.setZero(3, 6);
  r.J_angular.rightCols(3).setIdentity();
  return r;
}

inline SensorSignals sensors_with_force(const AxisVector& force) {
  SensorSignals s(static_cast<int>(force.size()));
  s.force = force;
  return s;
}

/// The paper's three-layer MVDFC graph on axes (x, z) (graphs/mvdfc.yaml without the integral's
/// switching thresholds): target 5 mm below the surface at z = -0.5 m, force integral k_i = 20 and
/// F_d = 10 N on z, admittance delaying the measured force by 10 ms, impedance K = 5000 N/m.
inline constexpr const char* kMvdfcGraph = R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 10]
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
        dead_time: 0.01
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
)";

/// The tool where kMvdfcGraph's runs start: (0.5, -0.45) m, 5 cm above the surface, at rest.
inline RobotState mvdfc_start_robot() { return fake_robot(vec({0.5, -0.45})); }

/// A graph from inline YAML; errors throw ConfigError naming "<test>".
inline std::shared_ptr<const Graph> graph_from(const std::string& yaml) {
  return load_graph_string(yaml, builtin_registry(), "<test>");
}

inline int node_index(const Graph& graph, std::string_view name) {
  const int i = graph.find(name);
  if (i < 0) throw std::invalid_argument("no node " + std::string(name));
  return i;
}

/// The state doubles of a node (a virtual_dynamics node: e then e').
inline std::span<const double> node_state(const Controller& c, std::string_view name) {
  const GraphNode& node = c.graph().nodes()[static_cast<std::size_t>(node_index(c.graph(), name))];
  return {c.state().pool.data() + node.state_offset, node.state_size};
}

/// The value of virtual force number `k` of node `name` after the last step, N.
inline const AxisVector& force_value(const Controller& c, std::string_view name, std::size_t k = 0) {
  std::size_t flat = 0;
  for (const GraphNode& node : c.graph().nodes()) {
    if (node.name == name) return c.state().force_value[flat + k];
    flat += node.forces.size();
  }
  throw std::invalid_argument("no node " + std::string(name));
}

inline std::size_t observable_index(const Graph& graph, std::string_view name) {
  const auto& names = graph.observable_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  throw std::invalid_argument("no observable " + std::string(name));
}

inline double observable(const Controller& c, std::string_view name) {
  return c.state().observables[observable_index(c.graph(), name)];
}

/// Bitwise equality of two Eigen vectors (sizes and every bit of every entry).
template <typename A, typename B>
bool bitwise_equal(const A& a, const B& b) {
  return a.size() == b.size() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

}  // namespace mvdc::test
