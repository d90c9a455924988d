// LoopRow: one Recorder row (framework/recorder.h) of what a control step read and returned, with
// fixed columns named like the trace's (both from framework/log_schema.h), so that a log of a real
// loop can be replayed by `mvdc replay` (docs/replay.md lists the columns it reads):
//
//   t, q.<j>, dq.<j>, ee.<axis>, ee_velocity.<axis>, J.<axis>.<j>,
//   [orientation.w .x .y .z, angular_velocity.x .y .z, J_angular.<x|y|z>.<j>]   (options.orientation)
//   f_sensed.<axis>, force_sample, [wrench.fx .fy .fz .tx .ty .tz]              (options.wrench)
//   f_cmd.<axis>, tau.<j>, [q_cmd.<j>, dq_cmd.<j>]                            (options.position_command)
//   faults, limits
//
// j = 1..joints, <axis> the graph's axis names (options.world_names: ee_world, ee_velocity_world,
// f_sensed_world, for a graph with a rotated task_frame). Every task quantity as it was handed to / returned
// by Controller::step: world frame, graph axes; the wrench raw, sensor frame. fill() writes into
// storage allocated at construction: no allocation in the loop.
//
//   LoopRow row(graph->axis_names(), 7, {.wrench = true});
//   Recorder recorder(row.columns(), 4096);
//   // every step:  recorder.record(row.fill(t, robot, sensors, out));
#pragma once

#include <span>
#include <string>
#include <vector>

#include "framework/control_output.h"
#include "framework/robot_state.h"
#include "framework/sensor_signals.h"

namespace mvdc {

struct LoopRowOptions {
  bool orientation = false;       ///< the orientation columns (a robot with has_orientation)
  bool wrench = false;            ///< the raw wrist F/T reading (a graph with `sensor:`)
  bool position_command = false;  ///< q_cmd.<j>, dq_cmd.<j> (a position-interface graph)
  /// ee_world.*, ee_velocity_world.*, f_sensed_world.* instead of ee.*, ee_velocity.*, f_sensed.*:
  /// the names `mvdc replay` reads for a graph with a rotated task_frame (the values are the same:
  /// world frame either way).
  bool world_names = false;
};

class LoopRow {
 public:
  /// Throws std::invalid_argument for no axis or joints outside 1..kMaxJoints.
  LoopRow(std::vector<std::string> axis_names, int joints, LoopRowOptions options = {});

  const std::vector<std::string>& columns() const { return columns_; }

  /// The row of one step at time `t` (s). A vector shorter than the layout (a wrong robot state)
  /// leaves NaN in its missing columns. No allocation; the span stays valid until the next fill().
  std::span<const double> fill(double t, const RobotState& robot, const SensorSignals& sensors,
                               const ControlOutput& out);

 private:
  std::vector<std::string> axis_names_;
  int joints_;
  LoopRowOptions options_;
  std::vector<std::string> columns_;
  std::vector<double> values_;
};

}  // namespace mvdc
