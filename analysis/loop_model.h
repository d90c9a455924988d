// The controller graph in the analysis' terms, read only through the capabilities its types
// declare (framework/linear_model.h): nodes as linear mass-spring-dampers, forces as affine
// state-space models at the operating point, the impedance's gains, and the robot and
// environment at that point (docs/analysis.md).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/arm_model.h"
#include "analysis/servo_model.h"
#include "framework/graph.h"
#include "framework/linear_model.h"

namespace mvdc::analysis {

struct ForceSlot {
  const GraphForce* force = nullptr;
  ForceLinearModel model;  ///< at the current estimate of the operating point
};

struct LinearNode {
  int graph_index = -1;
  int ref = -1;  ///< index into LoopModel::nodes, -1 for the target
  AxisMatrix M, D, K;
  Integrator integrator = Integrator::kSemiImplicitEuler;
  std::vector<ForceSlot> forces;
};

struct LoopModel {
  int n = 0;         ///< task axes
  double dt = 0.0;   ///< control period, s
  int substeps = 1;  ///< physics steps per period
  AxisVector X0;     ///< the target at the root of the impedance's chain, m
  int target_graph_index = -1;
  std::vector<LinearNode> nodes;  ///< evaluation order
  int leaf = -1;                  ///< the impedance's reference, index into nodes (-1: the target)
  AxisMatrix Kdi, Ddi;            ///< impedance gains
  JointSpaceGains joint_gains;    ///< the impedance's posture and orientation terms
  Eigen::MatrixXd Linv;           ///< J M^-1 J^T at the operating point, 1/kg
  Eigen::MatrixXd Drobot;         ///< the robot's own task-space damping (joint friction), N*s/m
  /// URDF arms: the arm in joint space (its states are the joints; Linv, Drobot are not used)
  std::optional<ArmModel> arm;
  AxisMatrix Kenv, Denv;                                    ///< contact normal stiffness / damping on the task axes
  double sensor_tau = 0.0, sensor_alpha = 1.0;              ///< the sensor's low-pass (s; per control period)
  double conditioning_tau = 0.0, conditioning_alpha = 1.0;  ///< the `sensor:` section's low_pass, after it
  double sensor_tool_mass = 0.0;   ///< kg: a wrist sensor's tool, whose inertial force -m a it reads
  AxisMatrix sensor_gain;          ///< the conditioning's sign and deadband slope on the task axes; empty: identity
  bool sample_at_instant = false;  ///< sensors.force.sample: control_instant (else previous_step)
  std::vector<std::string> notes;  ///< from the node models

  /// A joint_position_command node instead of the impedance: the command and the arm's position
  /// servo (the arm is then in joint space, `arm`).
  std::optional<ServoCommand> servo;
  /// The command's stiffness at the tool in the statics: the impedance's K_di, or the servo's K_s.
  const AxisMatrix& command_stiffness() const { return servo ? servo->task_stiffness : Kdi; }
};

/// Reads the graph through its types' linear models; a node or force without one is a
/// ConfigError "cannot linearise TYPE (node NAME)" at its position. The force models are those at
/// rest without contact (update_force_models sets them at the operating point).
LoopModel read_loop_model(const Graph& graph, double dt);

/// Re-evaluates every force's model at the operating point (sensed force, proximity readings),
/// each with its previous model; returns whether any model changed.
bool update_force_models(LoopModel& m, const AxisVector& sensed_force, std::span<const double> proximity);

/// The position of a graph force for messages: its first given key, else its node's.
SourceMark force_mark(const GraphForce& f, const GraphNode& node);

/// The key path of a graph node as its file spells it, for messages: "controller.nodes.NAME" in a
/// scenario's own `controller:`, "nodes.NAME" in a graph file (from its parameters' key paths).
std::string node_path(const GraphNode& node);
/// The key path of one of the node's virtual forces: node_path + ".virtual_forces[i]".
std::string force_path(const GraphForce& f, const GraphNode& node);
/// The key path of the graph's `nodes` mapping ("controller.nodes" or "nodes").
std::string nodes_path(const Graph& graph);

}  // namespace mvdc::analysis
