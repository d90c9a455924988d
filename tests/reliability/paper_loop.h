// The paper scenario's closed loop (graphs/paper/paper_scenario.yaml: the 2-link arm pressing a
// 50 kN/m workpiece, the force 10 ms late), stepped by hand so that a test can change the graph or
// the force the controller reads. Records the true contact force, the tool and the faults.
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "layers/builtins.h"
#include "runner/closed_loop.h"
#include "runner/runner.h"
#include "scenario/robot_spec.h"
#include "sim/simulation.h"

namespace mvdc::sim {

struct PaperStep {
  double t = 0.0;       ///< s
  double force = 0.0;   ///< N, the true contact force |F_z|
  double sensed = 0.0;  ///< N, the force the controller read, z
  double z = 0.0;       ///< m, the tool
  std::uint32_t faults = 0;
  double torque = 0.0;  ///< N*m, largest |tau_j| commanded
};

/// graphs/mvdfc.yaml with `extra` (top-level YAML lines, e.g. a `safety:` section) appended.
inline std::shared_ptr<const Graph> paper_graph(const std::string& extra) {
  const std::string path = std::string(MVDC_SOURCE_DIR) + "/graphs/mvdfc.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return load_graph_string(text.str() + "\n" + extra + "\n", builtin_registry(), path);
}

/// Runs the paper scenario for `duration` s with `graph` (null: the scenario's own), the force
/// the controller reads times `sign`, the sensor's dead time `dead_time` (s; < 0: the scenario's).
inline std::vector<PaperStep> run_paper(std::shared_ptr<const Graph> graph, double sign, double duration,
                                        double dead_time = -1.0) {
  ScenarioOptions options;
  options.sets = mvdc::parse_set_arguments({"duration=" + std::to_string(duration)});
  const ScenarioCase c =
      load_scenario(std::string(MVDC_SOURCE_DIR) + "/graphs/paper/paper_scenario.yaml", options).front();
  if (!graph) graph = c.graph;
  SimulationConfig config;
  config.control_dt = c.control_period;
  config.substeps = c.physics_substeps;
  config.gravity = c.gravity;
  config.force_sensor = c.force_sensor;
  if (dead_time >= 0.0) config.force_sensor.dead_time = dead_time;
  Simulation sim(config, robot_factory(c.robot));
  for (const ObjectSpec& o : c.objects) {
    const BoxGeometry& box = std::get<BoxGeometry>(o.geometry);
    sim.environment().add_box(box.center, box.half_extents, o.contact, Eigen::Quaterniond(box.rotation));
  }
  const int joints = sim.robot().dof();
  sim.set_joint_state(initial_joint_positions(sim.robot(), c.robot), JointVector::Zero(joints));
  Controller controller(graph, joints);
  RobotState robot;
  robot.resize(graph->axes(), joints);
  sim.fill_state(robot);
  controller.reset(robot);
  SensorSignals seen(graph->axes());
  std::vector<PaperStep> run;
  const long steps = std::lround(duration / c.control_period);
  for (long k = 0; k < steps; ++k) {
    sim.fill_state(robot);
    seen = sim.sensed();
    seen.force *= sign;
    const ControlOutput& out = controller.step(robot, seen, c.control_period);
    run.push_back({static_cast<double>(k) * c.control_period, std::abs(sim.true_force()[1]), seen.force[1], robot.x[1],
                   out.faults, out.torque.cwiseAbs().maxCoeff()});
    sim.advance(out.torque);
  }
  return run;
}

/// The first step reporting `bit`, or -1.
inline long first_with(const std::vector<PaperStep>& run, std::uint32_t bit) {
  for (std::size_t k = 0; k < run.size(); ++k) {
    if (run[k].faults & bit) return static_cast<long>(k);
  }
  return -1;
}

}  // namespace mvdc::sim
