// The closed loop of one scenario case: the controller graph driving the Bullet simulation, with
// the case's scheduled events (objects removed and inserted, sensor faults injected, graph inputs
// set through Controller::set_input), the sensors
// and the metric series, stepped in one place. Every user of a simulated run goes through it:
// run_case (`mvdc run`, `sweep`, `mvdc test`, Python) and `stability-map --simulate`. It writes
// nothing; a StepObserver sees each step (run_case writes the trace rows from one).
//
//   ClosedLoop loop(scenario_case);
//   while (!loop.finished()) loop.step();
//   const Metrics m = loop.metrics();
#pragma once

#include <atomic>
#include <optional>
#include <vector>

#include "framework/controller.h"
#include "runner/metrics.h"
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

  /// One control step at time(): the events due at or before it, sensing (with the active
  /// faults), the controller, the metric series, `observer`, then the world advances one period.
  /// No heap allocation (the series are reserved for the whole run).
  void step(StepObserver* observer = nullptr);
  /// Steps to the end; false when `cancel` was set first.
  bool run(const std::atomic<bool>* cancel = nullptr, StepObserver* observer = nullptr);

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
  /// N, its tangential (friction) part on the task axes, world frame like true_force() (no allocation)
  AxisVector true_friction_force() const { return sim_.robot().task_force(sim_.true_friction_force_world()); }
  bool in_contact() const { return in_contact_; }  ///< the tool touches an object
  const Controller& controller() const { return controller_; }
  int joints() const { return joints_; }
  /// A position graph's arm servo (robot.position_servo; null for a torque graph): it turns the
  /// controller's joint commands into the torque the world gets, its torque() this step's.
  const PositionServo* position_servo() const { return servo_ ? &*servo_ : nullptr; }

  const ScenarioCase& scenario() const { return case_; }
  int metrics_axis() const { return metrics_axis_; }
  /// The graph observable that is the force integral's on/off on the metrics axis (-1: none).
  int active_observable() const { return active_observable_; }
  /// s, the first scheduled removal of an object present at the start (< 0: none).
  double loss_time() const { return loss_time_; }
  /// s, the loss the metrics judge from the steps so far: loss_time(), or without one the first
  /// fall of the force to 0 at or after `metrics.loss_after` (< 0: none; docs/scenarios.md).
  double judged_loss_time() const;
  const MetricSeries& series() const { return series_; }
  /// The node whose position the tracking error is measured from (first_source_node; -1: none).
  int tracked_node() const { return tracked_node_; }
  /// Whether the tracked node has an axis besides the metrics axis (the path error's axes).
  bool has_path_axes() const { return path_axes_; }
  /// The summary metrics of the steps so far (docs/scenarios.md).
  Metrics metrics() const;

 private:
  MetricsInput metrics_input() const;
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
  MetricSeries series_;
  int metrics_axis_ = 0;
  int active_observable_ = -1;
  int desired_observable_ = -1;  // NODE.FORCE.desired.AXIS: the commanded force on the metrics axis
  int tracked_node_ = -1;
  bool path_axes_ = false;
  double loss_time_ = -1.0;
  long steps_ = 0;
  long step_ = 0;
  double t_ = 0.0;
  std::size_t next_event_ = 0;
  long fault_steps_ = 0;
  bool in_contact_ = false;
};

/// The index of the observable NODE.FORCE.active.AXIS of the metrics axis (the first such), -1 if
/// the graph has none.
int active_observable_index(const Graph& graph, const ScenarioCase& scenario);

/// The index of the observable NODE.FORCE.desired.AXIS (a force_error_integral's commanded force)
/// of the metrics axis (given, or the last axis; the first such), -1 if the graph has none.
int desired_observable_index(const Graph& graph, const ScenarioCase& scenario);

/// The graph's first source node (target or trajectory) in evaluation order, -1 if none: the
/// reference of the tracking-error metrics (docs/scenarios.md).
int first_source_node(const Graph& graph);

}  // namespace mvdc::sim
