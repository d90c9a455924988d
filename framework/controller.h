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
#include <string_view>

#include "framework/graph.h"
#include "framework/graph_state.h"
#include "framework/robot_state.h"
#include "framework/sensor_signals.h"

namespace mvdc {

class ExecutionPlan;

class Controller {
 public:
  /// `joints`: the robot's joint count (sizes the torque). Throws std::invalid_argument when out of
  /// range.
  Controller(std::shared_ptr<const Graph> graph, int joints);

  /// Starts a task: every virtual object at the tool position with zero velocity (unless its
  /// node says otherwise), every virtual force's state cleared; with `sensor:`, the bias of the
  /// section, the low-pass at 0 and, with `sensor.tare`, a tare started. Not real-time (may throw
  /// std::invalid_argument for a robot state of the wrong size, without orientation for a graph
  /// with `sensor:`, or with a joint outside a `joint_position_command`'s limits).
  void reset(const RobotState& robot);

  /// One control step of `dt` seconds (a positive multiple of the graph's control period; a
  /// missed cycle of 2 ms at 1 kHz advances the virtual objects twice with the same inputs).
  /// Stages: check inputs -> the wrist reading conditioned (a graph with `sensor:`) -> robot
  /// state and force into the task frame (a graph with a
  /// task_frame:) -> the run-time inputs due (set_input) -> every virtual force into its own
  /// buffer -> nodes advance in evaluation order -> command nodes -> output (task force back to
  /// the world). Non-finite values are caught between stages and reported in
  /// ControlOutput::faults.
  const ControlOutput& step(const RobotState& robot, const SensorSignals& sensors, double dt);

  /// Wrist force/torque sensor (`sensor:`, docs/realtime-api.md). Starts a new tare: the next
  /// `sensor.tare.samples` steps average the compensated reading into the bias while the virtual
  /// objects hold. Call it in the air, at rest, never in contact. Nothing without `sensor.tare`.
  /// Real-time: no allocation.
  void tare() { state_.conditioner.start_tare(); }
  /// Whether a tare is running (the virtual objects hold meanwhile).
  bool taring() const { return state_.conditioner.taring(); }
  /// The force the last step read, N, world frame, graph axes: the conditioned wrist reading with
  /// `sensor:` (0 while taring, NaN for a non-finite reading), SensorSignals::force without.
  const AxisVector& force() const { return state_.world_force; }
  /// The bias in use, sensor frame, N and N*m (zero without `sensor:`).
  const Wrench& bias() const { return state_.conditioner.bias(); }

  /// The id of the run-time input `name` ("NODE.INPUT" or "NODE.FORCE.INPUT", Graph::inputs()).
  /// Not real-time: resolve every input once, before the loop. Throws std::invalid_argument
  /// naming the graph's inputs when there is none of that name.
  InputId input_id(std::string_view name) const;
  /// Hands a new value of input `id` over: from the start of the next advanced control period it
  /// is written to its node or force at once (`ramp_time` = 0), or reached linearly over
  /// round(ramp_time / period) periods from the value it has then. A new value replaces one still
  /// pending or ramping (the new ramp starts from wherever the old one got to). Real-time: no
  /// allocation, lock or I/O; call it from the thread that calls step(), between steps
  /// (docs/realtime-api.md: a command thread hands values over through an InputChannel).
  /// Returns false and changes nothing when `id` is not an input of this graph, `values` has not
  /// the input's size, is not finite or is beyond the input's bound (InputDecl::bound: a negative
  /// stiffness), or `ramp_time` is negative, not finite, longer than 2^53 periods, or not 0 for an
  /// input that cannot be ramped; a refusal (other than an unknown id) is counted
  /// (rejected_inputs()) and the next step reports kLimitInputRejected. reset() returns every input to its YAML
  /// value and drops what is pending. While the virtual objects hold (a bad force or period) a
  /// pending value or ramp waits. An owner whose read_input or write_input throws (a plugin's) loses
  /// the value and the step reports kFaultPluginError.
  bool set_input(InputId id, std::span<const double> values, double ramp_time = 0.0);

  /// Values set_input refused since reset (not counting unknown ids).
  std::uint64_t rejected_inputs() const { return state_.inputs_rejected; }

  /// The current phase of the graph's `phases:` (an index into Graph::phases().phases), -1
  /// without phases.
  int phase() const { return state_.phase.current; }
  /// Phases entered since reset (the first one, entered by reset, not counted): a loop that reads
  /// it after every step sees each transition.
  std::uint64_t phase_transitions() const { return state_.phase.transitions; }

  /// sqrt(det(J J^T)) of the last step's task Jacobian (or reset's), m^n for n translational axes
  /// (framework/singularity.h); below safety.min_manipulability the step faults (kFaultSingularPose).
  double manipulability() const { return state_.singularity.manipulability(); }

  const Graph& graph() const { return *graph_; }
  const GraphState& state() const { return state_; }
  /// Motion of node `index` (Graph::nodes() order) after the last step.
  const NodeMotion& motion(int index) const { return state_.motion[static_cast<std::size_t>(index)]; }

 private:
  bool check_robot(const RobotState& robot) const;
  void gather_tool(const RobotState& robot);
  // node `i`'s view of the tool and the force, node axes: `robot`'s / `sensors`' own for a node on
  // the graph's axes, the rows gather_tool / advance_virtual copied for the others
  const AxisVector& tool_position(std::size_t i, const RobotState& robot) const {
    return state_.on_graph_axes[i] ? robot.x : state_.tool_position[i];
  }
  const AxisVector& tool_velocity(std::size_t i, const RobotState& robot) const {
    return state_.on_graph_axes[i] ? robot.dx : state_.tool_velocity[i];
  }
  const TaskJacobian& jacobian(std::size_t i, const RobotState& robot) const {
    return state_.on_graph_axes[i] ? robot.J : state_.jacobian[i];
  }
  const AxisVector& sensed_force(std::size_t i, const SensorSignals& sensors) const {
    return state_.on_graph_axes[i] ? sensors.force : state_.sensed_force[i];
  }
  const RobotState& in_task_frame(const RobotState& robot);
  void command_to_world();
  void advance_virtual(const RobotState& robot, const SensorSignals& sensors, double dt);
  bool check_force(const SensorSignals& sensors);
  void compute_command(const RobotState& robot, double dt, bool held);
  void joint_command(const GraphNode& node, const CommandContext& context, std::span<double> node_state);
  void check_delivery(const RobotState& robot, bool force_valid);
  // framework/contact_force_cap.cc, framework/wrong_sign_detector.cc
  bool cap_contact_force(const RobotState& robot, const SensorSignals& sensors, long periods);
  bool guard_force_sign(const RobotState& robot, const SensorSignals& sensors, long periods);
  void update_observables();
  void apply_inputs();
  // framework/phase_machine.cc
  void enter_phase(int index, const RobotState& robot);
  void update_phases(const RobotState& robot, const SensorSignals& sensors, long periods);

  std::shared_ptr<const Graph> graph_;
  GraphState state_;
  /// the graph compiled for the step (framework/execution_plan.h); immutable, offsets into state_
  /// only, so copies of the controller share it
  std::shared_ptr<const ExecutionPlan> plan_;
};

}  // namespace mvdc
