// All mutable state of one running graph, allocated once from its Graph (Model/Data split).
#pragma once

#include <cstdint>
#include <vector>

#include "framework/contact_force_cap.h"
#include "framework/control_output.h"
#include "framework/graph.h"
#include "framework/robot_state.h"
#include "framework/sensor_signals.h"
#include "framework/singularity_guard.h"
#include "framework/wrong_sign_detector.h"

namespace mvdc {

struct GraphState {
  explicit GraphState(const Graph& graph, int joints);

  std::vector<NodeMotion> motion;       ///< per node, evaluation order
  std::vector<double> pool;             ///< node and virtual-force state (Graph offsets)
  std::vector<AxisVector> force_sum;    ///< per node: summed virtual force of the last step, N
  std::vector<AxisVector> force_value;  ///< per node, per force (flattened in graph order), N
  std::vector<double> observables;      ///< Graph::observable_names() values after the last step

  // scratch, sized once
  /// per node: its axes are the graph's, in order (the usual case); such a node reads the robot
  /// state and the force as they are, and the four per-node copies below stay unused
  std::vector<char> on_graph_axes;
  std::vector<AxisVector> sensed_force;   ///< per node: sensors.force on the node's axes
  std::vector<AxisVector> tool_position;  ///< per node: tool position on its axes
  std::vector<AxisVector> tool_velocity;
  std::vector<TaskJacobian> jacobian;  ///< per node: Jacobian rows of its axes
  AxisVector node_task_force;
  JointVector node_torque;
  SensorSignals sensors;      ///< the step's inputs after sanitizing (proximity)
  NodeMotion held_reference;  ///< a reference at rest, while virtual objects hold
  RobotState task_robot;      ///< the step's robot state in the graph's task frame (only with one)
  /// The force the last step read, N, world frame, graph axes: the conditioned wrist reading with
  /// `sensor:` (0 while taring, NaN for a non-finite reading), SensorSignals::force without.
  AxisVector world_force;
  WrenchConditioner conditioner;  ///< `sensor:`: bias, tare and low-pass state (unused without)

  // safety state
  JointVector max_torque;   ///< per joint, N*m (+inf = none)
  JointVector last_torque;  ///< the previous step's output, for the rate limit
  std::uint64_t last_force_sample = 0;
  long force_age = 0;                ///< periods since the force sample counter last changed
  long undelivered_steps = 0;        ///< consecutive steps the command went undelivered (kFaultCommandNotDelivered)
  bool command_undelivered = false;  ///< kFaultCommandNotDelivered latched: zero torque until reset
  ContactForceCapState contact_cap;  ///< safety.max_contact_force: the trip and its reaction
  WrongSignDetector wrong_sign;      ///< kFaultWrongForceSign: the current run and the latch
  SingularityGuard singularity;      ///< manipulability and kFaultSingularPose (safety.min_manipulability)

  // run-time inputs (Graph::inputs() order): a value handed over by Controller::set_input waits
  // here and is written to its owner at the start of the next advanced period, or moved there
  // linearly over ramp_periods periods
  struct InputSlot {
    std::size_t offset = 0;  ///< into input_values: [start][target], each `size` doubles
    int size = 0;
    long ramp_periods = 0;  ///< periods of the ramp (1: at once)
    long ramp_done = 0;     ///< periods of it applied so far
    bool pending = false;
  };
  std::vector<InputSlot> inputs;
  bool inputs_pending = false;             ///< some slot is pending (the step skips the slots otherwise)
  std::uint64_t inputs_rejected = 0;       ///< values set_input refused since reset
  bool input_rejected_since_step = false;  ///< one was refused since the last step (its kLimitInputRejected)
  std::vector<double> input_values;
  std::vector<double> input_scratch;  ///< one value of the largest input

  // phases (Graph::phases(); unused without): the current one and its clocks
  struct PhaseState {
    int current = -1;               ///< index into Graph::phases().phases, -1 without phases
    long periods = 0;               ///< control periods since it was entered
    long held = 0;                  ///< control periods its `until` has held in a row
    std::uint64_t transitions = 0;  ///< phases entered since reset, the first one not counted
    AxisVector entry_position;      ///< the tool on entry, task frame, m
    std::vector<double> signals;    ///< PhasePlan::signal_names() values of the step
  };
  PhaseState phase;

  ControlOutput output;
  std::uint64_t steps = 0;  ///< control periods advanced since reset
  int joints = 0;
};

}  // namespace mvdc
