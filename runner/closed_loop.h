// The closed loop of one scenario case: the controller graph driving the Bullet simulation, with
// the case's scheduled events (objects removed and inserted, sensor faults injected, graph inputs
// set through Controller::set_input) and the sensors, stepped in one place. Every user of a
// simulated run goes through it: run_case (`mvdc run`, `sweep`, `mvdc test`, Python) and
// `stability-map --simulate`. It writes nothing and knows no metric; its observers see each step
// (run_case writes the trace rows from one, the metrics are another: runner/metric_recorder.h).
//
//   ClosedLoop loop(scenario_case);
//   MetricRecorder recorder(loop);
//   loop.add_observer(recorder);
//   while (!loop.finished()) loop.step();
//   const Metrics m = recorder.metrics();
#pragma once

#include <array>
#include <atomic>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "framework/controller.h"
#include "scenario/scenario.h"
#include "sim/position_servo.h"
#include "sim/simulation.h"

namespace mvdc::sim {

class ClosedLoop;

/// Sees every control step after the controller ran and before the world advances.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const ClosedLoop& loop) = 0;
};

class ClosedLoop {
 public:
  /// Builds the world and resets the controller at the initial pose; `scenario` must outlive the
  /// loop. Throws std::runtime_error for a start that cannot be reached (checked at load, so only
  /// for hand-made cases).
  explicit ClosedLoop(const ScenarioCase& scenario);
  /// The loop keeps a reference to its case: a temporary would dangle.
  explicit ClosedLoop(ScenarioCase&&) = delete;
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// The most observers one loop calls (the trace, the metrics and a caller's own).
  static constexpr int kMaxObservers = 4;
  /// Adds `observer` to the ones every step() calls, in the order they were added; it must outlive
  /// the loop's stepping. Throws std::logic_error beyond kMaxObservers. No allocation.
  void add_observer(StepObserver& observer);

  /// One control step at time(): the events due at or before it, sensing (with the active
  /// faults), the controller, the observers, then the world advances one period. The loop's own
  /// bookkeeping allocates nothing.
  void step();
  /// Steps to the end; false when `cancel` was set first.
  bool run(const std::atomic<bool>* cancel = nullptr);

  bool finished() const { return step_ >= steps_; }
  long steps() const { return steps_; }  ///< control steps of the whole run
  long steps_done() const { return step_; }
  double time() const { return t_; }                 ///< s, the control instant of the current (last) step
  long fault_steps() const { return fault_steps_; }  ///< steps whose output reported a fault

  // what the current step saw and commanded (valid in StepObserver::on_step and after step())
  const RobotState& robot() const { return robot_; }
  const SensorSignals& sensed() const { return seen_; }  ///< as the controller saw it: faults applied
  /// N, world frame, graph axes: the force the controller used (Controller::force(), derived from
  /// the wrist reading for a graph with `sensor:`), sensed().force without `sensor:`.
  const AxisVector& sensed_force() const { return case_.graph->has_sensor() ? controller_.force() : seen_.force; }
  const ControlOutput& output() const { return *out_; }
  const AxisVector& true_force() const { return sim_.true_force(); }  ///< N, environment on the tool
  /// N*m, its moment about the tool point, world frame (0 for a point tool)
  const Eigen::Vector3d& true_moment_world() const { return sim_.true_moment_world(); }
  /// N, its tangential (friction) part on the task axes, world frame like true_force() (no allocation)
  AxisVector true_friction_force() const { return sim_.robot().task_force(sim_.true_friction_force_world()); }
  /// N, that friction force as the 3-D world vector (0 without friction)
  const Eigen::Vector3d& true_friction_force_world() const { return sim_.true_friction_force_world(); }
  /// m, the tool position robot().x in the graph's task frame (a copy of it without one)
  const AxisVector& tool_position() const { return x_task_; }
  bool in_contact() const { return in_contact_; }  ///< the tool touches an object
  const Controller& controller() const { return controller_; }
  int joints() const { return joints_; }
  /// A position graph's arm servo (robot.position_servo; null for a torque graph): it turns the
  /// controller's joint commands into the torque the world gets, its torque() this step's.
  const PositionServo* position_servo() const { return servo_ ? &*servo_ : nullptr; }

  const ScenarioCase& scenario() const { return case_; }
  /// The node the tool is measured against, its reference (first_source_node; -1: none).
  int tracked_node() const { return tracked_node_; }
  /// m, tool_position() minus the tracked node's position on that node's axes (entry a for its
  /// a-th axis), both at time(), before the controller advanced the node one period; empty: none.
  const AxisVector& reference_offset() const { return reference_offset_; }
  /// m/s, the tracked node's velocity on its axes at time() (same instant and order); empty: none.
  const AxisVector& reference_velocity() const { return reference_velocity_; }
  /// rad, the angle between the tool orientation and the tracked node's (a trajectory that turns
  /// the tool: NodeMotion::has_orientation), at the same instant; NaN: the node carries none.
  double reference_orientation_error() const { return reference_orientation_error_; }

 private:
  // what the controller sees: the sensors' output with the active injected faults applied
  void apply_faults(const SensorSignals& real);

  struct ActiveFault {
    const EventSpec* event;
    bool started;
    SensorSignals held;  // the last value before the fault
    // a force fault on a graph with `sensor:` acts on the wrist reading: its component (0..5:
    // fx, fy, fz, tx, ty, tz, sensor frame) the fault's channel names, -1 for all six
    int wrench_component;
  };

  const ScenarioCase& case_;
  Simulation sim_;
  int joints_;
  Controller controller_;
  std::vector<Environment::ObjectId> ids_;
  std::vector<ActiveFault> faults_;
  // the inputs of every set: event, resolved before the loop: event_inputs_[k] for the k-th
  // setting of the events in time order
  std::vector<InputId> event_inputs_;
  std::size_t next_event_input_ = 0;
  RobotState robot_;
  SensorSignals seen_;
  const ControlOutput* out_ = nullptr;
  std::optional<PositionServo> servo_;
  std::array<StepObserver*, kMaxObservers> observers_{};
  int observer_count_ = 0;
  AxisVector x_task_;
  int tracked_node_ = -1;
  AxisVector reference_offset_;
  double reference_orientation_error_ = std::numeric_limits<double>::quiet_NaN();
  AxisVector reference_velocity_;
  long steps_ = 0;
  long step_ = 0;
  double t_ = 0.0;
  std::size_t next_event_ = 0;
  long fault_steps_ = 0;
  bool in_contact_ = false;
};

/// The graph's first source node (target or trajectory) in evaluation order, -1 if none: the
/// reference of the tracking-error metrics (docs/scenarios.md).
int first_source_node(const Graph& graph);

}  // namespace mvdc::sim
