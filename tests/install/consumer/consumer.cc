// An outside program on an installed mvdc (tests/install): loads a graph, steps a Controller and
// checks the numbers; with a second graph that loads the example plugin, checks that the plugin's
// virtual force is in effect.
//
//   mvdc_consumer GRAPH [PLUGIN_GRAPH]       exit status 0 when every check holds
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "framework/registry.h"
#include "layers/builtins.h"

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  if (!ok) ++failures;
}

// A 2-joint robot whose task Jacobian is the identity, at rest at `x`.
mvdc::RobotState robot_at(double x, double z) {
  mvdc::RobotState robot;
  robot.resize(2, 2);
  robot.x << x, z;
  robot.J.setIdentity();
  return robot;
}

int index_of(const mvdc::Graph& graph, const std::string& name) {
  const int i = graph.find(name);
  if (i < 0) throw std::runtime_error("graph has no node '" + name + "'");
  return i;
}

// graphs/mvdfc.yaml: the tool at rest 5 mm above the workpiece, target 5 mm below it, no contact.
void check_mvdfc(const std::string& file) {
  auto graph = mvdc::load_graph_file(file, mvdc::builtin_registry());
  check(graph->axes() == 2 && graph->nodes().size() == 4, file + ": 2 axes, 4 nodes");
  const mvdc::RobotState robot = robot_at(0.5, -0.45);
  const mvdc::SensorSignals sensors(2);
  mvdc::Controller a(graph, 2), b(graph, 2);
  a.reset(robot);
  b.reset(robot);
  mvdc::AxisVector fa, fb;
  for (int k = 0; k < 20; ++k) {
    fa = a.step(robot, sensors, 0.001).task_force;
    fb = b.step(robot, sensors, 0.001).task_force;
    if (!a.state().output.ok()) break;
  }
  std::printf("mvdfc after 20 steps: task force = (%.9g, %.9g) N\n", fa[0], fa[1]);
  check(a.state().output.ok(), "no faults");
  check(a.state().steps == 20, "20 control periods advanced");
  check(fa[0] == 0.0, "no force along x (tool and target share x)");
  // the virtual objects head for the target below: the impedance pulls the tool down
  check(fa[1] < -0.1 && fa[1] > -1000.0, "task force z pulls down toward the target");
  check(fa == fb, "two controllers on the same inputs agree bitwise");
  const int fc = index_of(*graph, "force_control");
  check(a.motion(fc).x[1] < -0.45 && a.motion(fc).dx[1] < 0.0, "force_control moves down");
}

// The example plugin's graph: an admittance driven by deadband_external_force (width 2 N).
void check_plugin(const std::string& file) {
  auto graph = mvdc::load_graph_file(file, mvdc::builtin_registry());
  const mvdc::VirtualForceType* type = graph->registry().find_virtual_force_type("deadband_external_force");
  check(type != nullptr, "the plugin registered deadband_external_force");
  if (!type) return;
  check(type->origin.rfind("plugin ", 0) == 0, "its origin is the plugin (" + type->origin + ")");
  const mvdc::RobotState robot = robot_at(0.5, -0.505);  // at the target: no spring force
  mvdc::Controller controller(graph, 2);
  const int adm = index_of(*graph, "admittance");
  std::size_t first = 0;  // index of the admittance's first force among all forces
  for (int i = 0; i < adm; ++i) first += graph->nodes()[static_cast<std::size_t>(i)].forces.size();

  mvdc::SensorSignals sensors(2);
  sensors.force << 0.0, 1.5;  // inside the deadband
  controller.reset(robot);
  const mvdc::AxisVector inside = controller.step(robot, sensors, 0.001).task_force;
  const mvdc::AxisVector f_inside = controller.state().force_value[first];
  std::printf("F_ext z = 1.5 N: virtual force %.9g N, task force z %.9g N\n", f_inside[1], inside[1]);
  check(f_inside[1] == 0.0 && inside[1] == 0.0, "1.5 N inside the 2 N deadband: no force, no motion");

  sensors.force << 0.0, 5.0;
  controller.reset(robot);
  const mvdc::AxisVector outside = controller.step(robot, sensors, 0.001).task_force;
  const mvdc::AxisVector f_outside = controller.state().force_value[first];
  std::printf("F_ext z = 5 N: virtual force %.9g N, task force z %.9g N\n", f_outside[1], outside[1]);
  check(std::abs(f_outside[1] - 3.0) < 1e-12 && f_outside[0] == 0.0, "5 N gives 5 - 2 = 3 N");
  check(outside[1] > 0.0, "the admittance yields: the tool is pulled up");
  const auto& names = graph->observable_names();
  bool seen = false;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "admittance.deadband_external_force.filtered.z") {
      seen = true;
      check(controller.state().observables[i] == 5.0, "observable filtered.z = 5 N");
    }
  }
  check(seen, "observable admittance.deadband_external_force.filtered.z exists");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s GRAPH [PLUGIN_GRAPH]\n", argv[0]);
    return 2;
  }
  try {
    check_mvdfc(argv[1]);
    if (argc == 3) check_plugin(argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mvdc_consumer: error: %s\n", e.what());
    return 1;
  }
  std::printf("%s\n", failures == 0 ? "all checks passed" : "some checks FAILED");
  return failures == 0 ? 0 : 1;
}
