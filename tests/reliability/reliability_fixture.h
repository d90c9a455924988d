// A 2-axis, 2-joint controller fixture fed with scripted inputs.
#pragma once

#include <string>

#include <fmt/format.h>

#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "layers/builtins.h"

namespace mvdc::test {

/// The paper's MVDFC stack with one extra virtual force `extra` (YAML lines) on the admittance,
/// and a `safety:` block.
inline std::string graph_yaml(const std::string& extra_force = "", const std::string& safety = "",
                              const std::string& plugins = "") {
  return fmt::format(R"(axes: [x, z]
control_period: 0.001
{}
{}
nodes:
  target: {{type: target, position: [0.5, -0.505]}}
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - {{type: force_error_integral, gain: [0, 20], desired_force: [0, 10]}}
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - {{type: delayed_external_force, dead_time: 0.002, cutoff_frequency: 50}}
{}
  impedance: {{type: impedance, reference: admittance, stiffness: 5000, damping_ratio: 1}}
)",
                     plugins, safety, extra_force);
}

struct Loop {
  std::shared_ptr<const Graph> graph;
  Controller controller;
  RobotState robot;
  SensorSignals sensors;

  explicit Loop(const std::string& yaml)
      : graph(load_graph_string(yaml, builtin_registry(), "<test>")), controller(graph, 2), sensors(2) {
    robot.resize(2, 2);
    robot.x << 0.5, -0.5;
    robot.J << -0.05, -0.5, -0.5, 0.0;  // a well-conditioned planar Jacobian
    controller.reset(robot);
  }
  /// One step with the tool still; force along z and proximity 0.
  const ControlOutput& step(double fz, double proximity = 0.02, double dt = 0.001) {
    sensors.force << 0.0, fz;
    sensors.proximity[0] = proximity;
    ++sensors.force_sample;
    return controller.step(robot, sensors, dt);
  }
};

}  // namespace mvdc::test
