#include "tools/replay.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "framework/controller.h"
#include "runner/trace_writer.h"

namespace mvdc::sim {

namespace {

// replay.csv's columns: trace.csv's names (runner/runner.cc, make_layout) for what a graph computes
std::vector<std::string> replay_columns(const Graph& graph, int joints, bool position) {
  std::vector<std::string> columns{"t"};
  if (position) {
    for (int j = 0; j < joints; ++j) columns.push_back(fmt::format("q_cmd.{}", j + 1));
    for (int j = 0; j < joints; ++j) columns.push_back(fmt::format("dq_cmd.{}", j + 1));
  } else {
    for (int j = 0; j < joints; ++j) columns.push_back(fmt::format("tau.{}", j + 1));
  }
  for (const auto& a : graph.axis_names()) columns.push_back("f_sensed." + a);
  for (const GraphNode& n : graph.nodes()) {
    if (n.role == NodeRole::kCommand) continue;
    for (const auto& a : n.axis_names) columns.push_back(n.name + "." + a);
  }
  for (const GraphNode& n : graph.nodes()) {
    for (const GraphForce& f : n.forces) {
      for (const auto& a : n.axis_names) columns.push_back(n.name + "." + f.label + "." + a);
    }
  }
  for (const std::string& name : graph.observable_names()) columns.push_back(name);
  for (const auto& a : graph.axis_names()) columns.push_back("f_cmd." + a);
  columns.push_back("faults");
  columns.push_back("limits");
  return columns;
}

}  // namespace

ReplayResult replay(const ReplayLog& log, std::shared_ptr<const Graph> graph_ptr, const std::string& out_dir) {
  const Graph& graph = *graph_ptr;
  const int axes = graph.axes();
  const int joints = log.joints();
  Controller controller(graph_ptr, joints);
  RobotState robot;
  robot.resize(axes, joints);
  SensorSignals sensors(axes);
  log.fill(0, robot, sensors);
  try {
    controller.reset(robot);
  } catch (const std::invalid_argument& e) {
    throw LogError(
        fmt::format("{}:{}: error: the controller cannot start at the first row: {} (docs/replay.md: what a "
                    "log carries)",
                    log.path(), log.line(0), e.what()));
  }

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output directory '{}': {}", out_dir, ec.message()));
  const std::string out_csv = (std::filesystem::path(out_dir) / "replay.csv").string();

  ReplayResult result;
  result.time = log.time(0);
  std::unique_ptr<TraceWriter> writer;  // made at the first step, which tells torque from position
  std::vector<double> row;
  bool compare = false;
  const double dt = graph.control_period();
  const TaskFrame& frame = graph.task_frame();
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (r > 0) log.fill(r, robot, sensors);
    const ControlOutput& out = controller.step(robot, sensors, dt);
    if (!writer) {
      result.position = out.position_command();
      compare = result.position ? log.has_position() : log.has_torque();
      if (compare) result.compared = result.position ? "q_cmd" : "tau";
      writer = std::make_unique<TraceWriter>(out_csv, replay_columns(graph, joints, result.position), log.rows());
      row.resize(writer->columns().size());
    }
    if (!out.ok()) ++result.fault_steps;
    std::size_t col = 0;
    row[col++] = log.time(r);
    if (result.position) {
      for (int j = 0; j < joints; ++j) row[col++] = out.joint_position[j];
      for (int j = 0; j < joints; ++j) row[col++] = out.joint_velocity[j];
    } else {
      for (int j = 0; j < joints; ++j) row[col++] = out.torque[j];
    }
    const AxisVector f_sensed = frame.to_task(controller.force());  // the force the step used, task frame
    for (int a = 0; a < axes; ++a) row[col++] = f_sensed[a];
    for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
      if (graph.nodes()[i].role == NodeRole::kCommand) continue;
      const NodeMotion& m = controller.motion(static_cast<int>(i));
      for (int a = 0; a < m.x.size(); ++a) row[col++] = m.x[a];
    }
    for (const AxisVector& v : controller.state().force_value) {
      for (int a = 0; a < v.size(); ++a) row[col++] = v[a];
    }
    for (double v : controller.state().observables) row[col++] = v;
    const AxisVector f_cmd = frame.to_task(out.task_force);  // in the task frame, like trace.csv's
    for (int a = 0; a < axes; ++a) row[col++] = f_cmd[a];
    row[col++] = static_cast<double>(out.faults);
    row[col++] = static_cast<double>(out.limits);
    writer->row(row);
    if (compare) {
      for (int j = 0; j < joints; ++j) {
        const double d = result.position ? std::abs(out.joint_position[j] - log.position(r, j))
                                         : std::abs(out.torque[j] - log.torque(r, j));
        if (d > result.largest_difference) {
          result.largest_difference = d;
          result.joint = j + 1;
          result.time = log.time(r);
        }
      }
    }
    ++result.steps;
  }
  writer->finish();
  return result;
}

std::string replay_summary(const ReplayResult& r) {
  std::string out = fmt::format("replay: {} steps", r.steps);
  if (r.fault_steps > 0) out += fmt::format(" ({} with faults)", r.fault_steps);
  const char* command = r.position ? "q_cmd" : "tau";
  if (r.compared.empty()) return out + fmt::format("; the log has no {}.<j> columns: nothing to compare", command);
  return out + fmt::format("; largest |{0} - {0}_log| = {1:.3g} {2} (joint {3}, t = {4:.3f} s)", command,
                           r.largest_difference, r.position ? "rad" : "N*m", r.joint, r.time);
}

}  // namespace mvdc::sim
