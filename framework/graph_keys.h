// The declared keys of a graph file's top level and of its `safety:` section (the node and
// virtual-force keys are declared by their types, framework/registry.h).
#pragma once

#include "framework/param_decl.h"

namespace mvdc {

/// axes, control_period, plugins, nodes, description, safety, task_frame, sensor
const KeySection& graph_top_level_keys();
/// safety: the limits enforced inside every control step (framework/safety_limits.h)
const KeySection& safety_keys();
/// safety.max_contact_force (framework/contact_force_cap.h)
const KeySection& contact_force_cap_keys();
/// task_frame: a fixed rotation of the task axes against the world (framework/task_frame.h)
const KeySection& task_frame_keys();
/// sensor: wrist force/torque sensor conditioning (framework/wrench_conditioner.h), and its mappings
const KeySection& sensor_keys();
const KeySection& sensor_frame_keys();
const KeySection& sensor_tare_keys();
const KeySection& sensor_tool_keys();
const KeySection& sensor_low_pass_keys();
const KeySection& sensor_deadband_keys();
/// A trajectory waypoint's `orientation` (layers/trajectory.h): the tool frame in the task frame
const KeySection& waypoint_orientation_keys();
/// One entry of `phases:` (framework/phases.h).
const KeySection& phase_keys();

}  // namespace mvdc
