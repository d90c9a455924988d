// The hardware-neutral real-time API: one graph, one preallocated state, one step per period.
//
//   auto graph = mvdc::load_graph_file("graphs/mvdfc.yaml", mvdc::builtin_registry());  // layers/builtins.h; not real-time
//   mvdc::Controller controller(graph, /*joints=*/7);           // allocates everything
//   controller.reset(robot);                                    // at the start of a task
//   // in the 1 kHz torque callback:
//   const mvdc::ControlOutput& out = controller.step(robot, sensors, 0.001);
//
// step() performs no heap allocation, takes no lock and does no I/O; two runs on the same inputs
// are bitwise identical. docs/realtime-api.md shows it inside a torque callback.
#pragma once

#include <memory>
#include <span>

#include "framework/graph.h"
#include "framework/graph_state.h"
#include "framework/robot_state.h"
#include "framework/sensor_signals.h"

namespace mvdc {

class Controller {
 public:
  /// `joints`: the robot's joint count (sizes the torque). Throws std::invalid_argument when out of
  /// range.
  Controller(std::shared_ptr<const Graph> graph, int joints);

  /// Starts a task: every virtual object at the tool position with zero velocity (unless its
  /// node says otherwise), every virtual force's state cleared. Not real-time (may throw
  /// std::invalid_argument for a robot state of the wrong size).
  void reset(const RobotState& robot);

  /// One control step of `dt` seconds (a positive multiple of the graph's control period; a
  /// missed cycle of 2 ms at 1 kHz advances the virtual objects twice with the same inputs).
  /// Stages: check inputs -> every virtual force into its own buffer -> nodes advance in
  /// evaluation order -> command nodes -> output. Non-finite values are caught between stages
  /// and reported in ControlOutput::faults.
  const ControlOutput& step(const RobotState& robot, const SensorSignals& sensors, double dt);

  const Graph& graph() const { return *graph_; }
  const GraphState& state() const { return state_; }
  /// Motion of node `index` (Graph::nodes() order) after the last step.
  const NodeMotion& motion(int index) const { return state_.motion[static_cast<std::size_t>(index)]; }

 private:
  bool check_robot(const RobotState& robot) const;
  void gather_tool(const RobotState& robot);
  void advance_virtual(const RobotState& robot, const SensorSignals& sensors, double dt);
  bool check_force(const SensorSignals& sensors);
  void compute_command(const RobotState& robot, double dt, bool held);
  void apply_torque_limits(double dt);
  void update_observables();

  std::shared_ptr<const Graph> graph_;
  GraphState state_;
};

}  // namespace mvdc
