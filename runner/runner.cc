#include "runner/runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "framework/log_schema.h"
#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "runner/plot.h"
#include "runner/trace_writer.h"
#include "scenario/robots/robot_type.h"
#include "scenario/shapes/shape_type.h"
#include "studies/progress.h"

namespace mvdc::sim {

namespace {

// Where each quantity of a row comes from, decided once before the run.
struct TraceLayout {
  std::vector<std::string> columns;
  std::vector<int> motion_nodes;       // node indices whose positions are traced
  bool world_columns = false;          // ee_world.*, f_ext_world.* (a graph with a task frame)
  bool moment_columns = false;         // f_ext.rx, .ry, .rz (a disc tool)
  bool friction_columns = false;       // f_friction.* (some object has friction)
  bool robot_state = false;            // q.*, dq.*, J.*.*, ... (outputs.robot_state: what mvdc replay reads)
  bool orientation = false;            // with robot_state: orientation.*, angular_velocity.*, J_angular.*.*
  bool wrench_columns = false;         // wrench.* (the scenario has a wrist sensor)
  bool joint_command_columns = false;  // q_cmd.*, dq_cmd.* (a position graph on a position-servoed arm)
  bool phase_column = false;           // phase (a graph with `phases:`)
  bool manipulability_column = false;  // manipulability (outputs.manipulability)
};

// The robot state columns (docs/replay.md): everything the controller read that the columns
// before them do not give exactly, in the world frame: the joints, the task Jacobian, with a
// rotated task frame the tool velocity and sensed force (ee_world.* is already there), the
// orientation of an arm that reports it, and the force sample counter.
void add_robot_state_columns(TraceLayout& l, const log_schema::Shape& shape) {
  namespace ls = log_schema;
  for (const ls::Family* f : {&ls::kQ, &ls::kDq, &ls::kJ}) ls::append(l.columns, *f, shape);
  if (l.world_columns) {
    for (const ls::Family* f : {&ls::kEeVelocityWorld, &ls::kFSensedWorld}) ls::append(l.columns, *f, shape);
  }
  if (l.orientation) {
    for (const ls::Family* f : {&ls::kOrientation, &ls::kAngularVelocity, &ls::kJAngular})
      ls::append(l.columns, *f, shape);
  }
  ls::append(l.columns, ls::kForceSample, shape);
}

// The graph's own columns: each target's and virtual object's position, each force's value, the observables.
void add_graph_columns(TraceLayout& l, const Graph& graph) {
  for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
    const GraphNode& n = graph.nodes()[i];
    if (n.role == NodeRole::kCommand) continue;
    l.motion_nodes.push_back(static_cast<int>(i));
    for (const auto& a : n.axis_names) l.columns.push_back(n.name + "." + a);
  }
  for (const GraphNode& n : graph.nodes()) {
    for (const GraphForce& f : n.forces) {
      for (const auto& a : n.axis_names) l.columns.push_back(n.name + "." + f.label + "." + a);
    }
  }
  for (const std::string& name : graph.observable_names()) l.columns.push_back(name);
}

TraceLayout make_layout(const Graph& graph, const ScenarioCase& c, int joints) {
  namespace ls = log_schema;
  TraceLayout l;
  const ls::Shape shape{
      .axes = &graph.axis_names(), .joints = joints, .channels = static_cast<int>(c.proximity.size())};
  const auto add = [&](const ls::Family& f) { ls::append(l.columns, f, shape); };
  for (const ls::Family* f : {&ls::kT, &ls::kEe, &ls::kEeVelocity, &ls::kFExt}) add(*f);
  // only with a disc, so that every point tool's trace keeps its columns (a graph's axes are
  // translational, robot.task_axes: these never repeat an f_ext.<axis> column)
  l.moment_columns = !c.robot.tool.point();
  if (l.moment_columns) add(ls::kFExtMoment);
  add(ls::kFSensed);
  // only with friction, so that every frictionless trace keeps its columns
  l.friction_columns = has_friction(c);
  if (l.friction_columns) add(ls::kFFriction);
  // with a task frame the columns above are in it (as the controller sees them); these are the world's
  l.world_columns = graph.task_frame().rotated;
  if (l.world_columns) {
    add(ls::kEeWorld);
    add(ls::kFExtWorld);
  }
  // the wrist sensor's raw reading, sensor frame
  l.wrench_columns = c.wrist.has_value();
  if (l.wrench_columns) add(ls::kWrench);
  add_graph_columns(l, graph);
  add(ls::kFCmd);
  add(ls::kTau);
  // a position graph's joint commands (its tau.* stay 0: the servo makes the torque)
  l.joint_command_columns = c.robot.position_servo.has_value();
  if (l.joint_command_columns) {
    add(ls::kQCmd);
    add(ls::kDqCmd);
  }
  for (const ls::Family* f : {&ls::kProximity, &ls::kContact, &ls::kFaults, &ls::kLimits}) add(*f);
  // the current phase's index, only with phases, so that every other trace keeps its columns
  l.phase_column = !graph.phases().empty();
  if (l.phase_column) add(ls::kPhase);
  // asked for only, so that every other trace keeps its columns
  l.manipulability_column = c.outputs.manipulability;
  if (l.manipulability_column) add(ls::kManipulability);
  l.robot_state = c.outputs.robot_state;
  l.orientation = robot_type(c.robot).orientation;  // a URDF arm reports its tool orientation, the planar arm none
  if (l.robot_state) add_robot_state_columns(l, shape);
  return l;
}

// One trace row per control step to the sink, and every `trace_every`-th to the trace file.
class TraceRecorder : public StepObserver {
 public:
  TraceRecorder(const TraceLayout& layout, TraceWriter* trace, TraceSink* sink, int trace_every)
      : layout_(layout), trace_(trace), sink_(sink), trace_every_(trace_every), row_(layout.columns.size()) {}

  void on_step(const ClosedLoop& loop) override {
    const bool traced = trace_ && until_traced_ == 0;
    until_traced_ = until_traced_ + 1 == trace_every_ ? 0 : until_traced_ + 1;
    if (!traced && !sink_) return;
    const int axes = loop.scenario().graph->axes();
    const RobotState& robot = loop.robot();
    const SensorSignals& sensed = loop.sensed();
    const ControlOutput& out = loop.output();
    const AxisVector& true_force = loop.true_force();
    const Controller& controller = loop.controller();
    // task quantities in the graph's task frame (copies of the world's without one)
    const TaskFrame& frame = loop.scenario().graph->task_frame();
    const AxisVector x = frame.to_task(robot.x), dx = frame.to_task(robot.dx);
    const AxisVector f_ext = frame.to_task(true_force), f_sensed = frame.to_task(loop.sensed_force());
    const AxisVector f_cmd = frame.to_task(out.task_force);
    std::size_t col = 0;
    row_[col++] = loop.time();
    for (int a = 0; a < axes; ++a) row_[col++] = x[a];
    for (int a = 0; a < axes; ++a) row_[col++] = dx[a];
    for (int a = 0; a < axes; ++a) row_[col++] = f_ext[a];
    if (layout_.moment_columns) {
      const Eigen::Vector3d& m = loop.true_moment_world();
      const Eigen::Vector3d m_task = frame.rotated ? Eigen::Vector3d(frame.rotation.transpose() * m) : m;
      for (int k = 0; k < 3; ++k) row_[col++] = m_task[k];
    }
    for (int a = 0; a < axes; ++a) row_[col++] = f_sensed[a];
    if (layout_.friction_columns) {
      const AxisVector f_friction = frame.to_task(loop.true_friction_force());
      for (int a = 0; a < axes; ++a) row_[col++] = f_friction[a];
    }
    if (layout_.world_columns) {
      for (int a = 0; a < axes; ++a) row_[col++] = robot.x[a];
      for (int a = 0; a < axes; ++a) row_[col++] = true_force[a];
    }
    if (layout_.wrench_columns) {
      for (int a = 0; a < 6; ++a) row_[col++] = sensed.wrench[a];
    }
    for (int i : layout_.motion_nodes) {
      const NodeMotion& m = controller.motion(i);
      for (int a = 0; a < m.x.size(); ++a) row_[col++] = m.x[a];
    }
    for (const AxisVector& v : controller.state().force_value) {
      for (int a = 0; a < v.size(); ++a) row_[col++] = v[a];
    }
    for (double v : controller.state().observables) row_[col++] = v;
    for (int a = 0; a < axes; ++a) row_[col++] = f_cmd[a];
    for (int j = 0; j < loop.joints(); ++j) row_[col++] = out.torque[j];
    if (layout_.joint_command_columns) {
      for (int j = 0; j < loop.joints(); ++j) row_[col++] = out.joint_position[j];
      for (int j = 0; j < loop.joints(); ++j) row_[col++] = out.joint_velocity[j];
    }
    for (std::size_t p = 0; p < loop.scenario().proximity.size(); ++p) row_[col++] = sensed.proximity[p];
    row_[col++] = loop.in_contact() ? 1.0 : 0.0;
    row_[col++] = static_cast<double>(out.faults);
    row_[col++] = static_cast<double>(out.limits);
    if (layout_.phase_column) row_[col++] = static_cast<double>(controller.phase());
    if (layout_.manipulability_column) row_[col++] = controller.manipulability();
    if (layout_.robot_state) {
      for (int j = 0; j < loop.joints(); ++j) row_[col++] = robot.q[j];
      for (int j = 0; j < loop.joints(); ++j) row_[col++] = robot.dq[j];
      for (int a = 0; a < axes; ++a) {
        for (int j = 0; j < loop.joints(); ++j) row_[col++] = robot.J(a, j);
      }
      if (layout_.world_columns) {
        for (int a = 0; a < axes; ++a) row_[col++] = robot.dx[a];
        for (int a = 0; a < axes; ++a) row_[col++] = sensed.force[a];
      }
      if (layout_.orientation) {
        const Eigen::Quaterniond& o = robot.orientation;
        for (double v : {o.w(), o.x(), o.y(), o.z()}) row_[col++] = v;
        for (int k = 0; k < 3; ++k) row_[col++] = robot.angular_velocity[k];
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < loop.joints(); ++j) row_[col++] = robot.J_angular(k, j);
        }
      }
      row_[col++] = static_cast<double>(sensed.force_sample);
    }
    if (traced) trace_->row(row_);
    if (sink_) sink_->row(row_);
  }

 private:
  const TraceLayout& layout_;
  TraceWriter* trace_;
  TraceSink* sink_;
  int trace_every_;
  int until_traced_ = 0;  // control steps until the next trace.csv row (outputs.trace_every)
  std::vector<double> row_;
};

// Row-major values of `width` columns per row: the `count` columns from `first` of each row.
std::vector<double> column_block(const std::vector<double>& values, std::size_t width, std::size_t first,
                                 std::size_t count) {
  std::vector<double> out;
  if (width == 0) return out;
  out.reserve(values.size() / width * count);
  for (std::size_t start = 0; start + width <= values.size(); start += width)
    out.insert(out.end(), values.begin() + static_cast<std::ptrdiff_t>(start + first),
               values.begin() + static_cast<std::ptrdiff_t>(start + first + count));
  return out;
}

}  // namespace

bool has_friction(const ScenarioCase& c) {
  for (const ObjectSpec& o : c.objects)
    if (o.contact.friction > 0.0) return true;
  return false;
}

std::optional<PathPlotRequest> path_plot(const ScenarioCase& c) {
  const Graph& graph = *c.graph;
  const int source = first_source_node(graph);
  if (source < 0) return std::nullopt;
  const GraphNode& node = graph.nodes()[static_cast<std::size_t>(source)];
  if (!node.impl->waypoints()) return std::nullopt;  // a path: a node that declares its waypoints
  const int metrics_axis = sim::metrics_axis(c);
  // the node's translation axes; with three or more, those off the metrics axis
  std::vector<int> plane;
  for (int a : node.axis_index) {
    const std::string& name = graph.axis_names()[static_cast<std::size_t>(a)];
    if (name == "x" || name == "y" || name == "z") plane.push_back(a);
  }
  if (graph.axes() >= 3) plane.erase(std::remove(plane.begin(), plane.end(), metrics_axis), plane.end());
  if (plane.size() < 2) return std::nullopt;
  PathPlotRequest r;
  r.horizontal = graph.axis_names()[static_cast<std::size_t>(plane[0])];
  r.vertical = graph.axis_names()[static_cast<std::size_t>(plane[1])];
  r.reference = node.name;
  r.equal_scale = plane[0] != metrics_axis && plane[1] != metrics_axis;
  r.metrics_axis = graph.axis_names()[static_cast<std::size_t>(metrics_axis)];
  // the objects' outlines, where the plane's axes are world axes (no rotated task frame)
  if (!graph.task_frame().rotated) {
    const auto world = [](const std::string& axis) { return axis == "x" ? 0 : axis == "y" ? 1 : 2; };
    const int h = world(r.horizontal), v = world(r.vertical);
    for (const ObjectSpec& o : c.objects) {
      Outline outline = shape_type(o).outline(o, h, v);
      if (!outline.empty()) r.outlines.push_back(std::move(outline));
    }
  }
  return r;
}

std::vector<std::string> trace_columns(const ScenarioCase& c) {
  const int joints = robot_type(c.robot).joints(c.robot);
  return make_layout(*c.graph, c, joints).columns;
}

std::vector<std::string> expectable_trace_columns(const ScenarioCase& c) {
  std::vector<std::string> columns = trace_columns(c);
  if (!has_friction(c)) {
    log_schema::append(columns, log_schema::kFFriction, {.axes = &c.graph->axis_names()});
  }
  return columns;
}

bool is_friction_column(std::string_view column) {
  return column.starts_with(log_schema::prefix(log_schema::kFFriction));
}

std::string summary_json(const RunResult& result) {
  std::string out = metrics_to_json(result.metrics, result.case_name);
  // the counts of a run that went wrong, after the metrics; a clean run's summary has neither
  std::string counts;
  if (result.fault_steps > 0) counts += fmt::format(",\n  \"fault_steps\": {}", result.fault_steps);
  if (result.rejected_inputs > 0) counts += fmt::format(",\n  \"rejected_inputs\": {}", result.rejected_inputs);
  if (!counts.empty()) out.insert(out.size() - 3, counts);  // before "\n}\n"
  return out;
}

namespace {

namespace fs = std::filesystem;

// trace.png's request: what it draws of the run, and where; its data comes after the run.
PlotRequest trace_plot_request(const ScenarioCase& c, const RunOptions& options, const MetricRecorder& metrics,
                               const TraceLayout& layout) {
  const Graph& graph = *c.graph;
  PlotRequest plot;
  plot.trace_csv = (fs::path(options.case_dir) / "trace.csv").string();
  plot.png = (fs::path(options.case_dir) / "trace.png").string();
  plot.title = fmt::format("{} — {}", fs::path(c.source).filename().string(), c.name);
  if (!options.title_note.empty()) plot.title += " — " + options.title_note;
  plot.axis = graph.axis_names()[static_cast<std::size_t>(metrics.axis())];
  plot.desired_force = c.metrics.desired_force;
  for (int i : layout.motion_nodes) {
    const GraphNode& n = graph.nodes()[static_cast<std::size_t>(i)];
    if (n.role == NodeRole::kVirtual) plot.node_columns.push_back(n.name + "." + plot.axis);
  }
  plot.loss_time = metrics.loss_time();
  // F_d as commanded: a force_error_integral's desired.<axis> column (its schedule and ramps)
  if (const int desired = desired_observable_index(graph, c); desired >= 0)
    plot.desired_column = graph.observable_names()[static_cast<std::size_t>(desired)];
  for (const EventSpec& e : c.events) plot.event_times.push_back(e.time);
  plot.frame = graph.task_frame().rotated ? "task" : "world";
  return plot;
}

// Steps the loop to its end, its percentage on a terminal's stderr; false when cancelled.
bool run_to_end(ClosedLoop& loop, const ScenarioCase& c, const RunOptions& options, long steps,
                studies::Progress& progress) {
  const bool tty = options.progress && progress.tty();
  progress.begin(
      100,
      [&](long percent, long) {
        return fmt::format("  {}: {:3d}% ({:.2f} / {:.2f} s simulated)", c.name, percent,
                           loop.time() + c.control_period, c.duration);
      },
      true);
  long last_percent = 0;
  while (!loop.finished()) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) return false;
    loop.step();
    if (tty) {
      const long percent = loop.steps_done() * 100 / steps;
      if (percent != last_percent) progress.set(percent);
      last_percent = percent;
    }
  }
  return true;
}

// trace.png and path.png from the trace's kept columns (the first `trace_width` are trace.png's):
// queued on options.plots, or drawn now (their note in result.plot_note).
void draw_plots(PlotRequest plot, std::optional<PathPlotRequest> path, TraceWriter& trace, std::size_t trace_width,
                const MetricRecorder& metrics, const ScenarioCase& c, const RunOptions& options, RunResult& result) {
  // a loss found after metrics.loss_after is known now
  plot.loss_time = metrics.judged_loss_time();
  std::vector<double> kept = trace.take_kept();
  if (path) {
    const std::size_t path_width = path_data_columns(*path).size();
    path->data = column_block(kept, trace_width + path_width, trace_width, path_width);
    plot.data = column_block(kept, trace_width + path_width, 0, trace_width);
  } else {
    plot.data = std::move(kept);
  }
  if (options.plots) {
    options.plots->submit(c.name, [p = std::move(plot)] {
      std::string note;
      plot_trace(p, note);
      return note;
    });
    // a missing gnuplot is said once, by trace.png's note
    if (path) {
      options.plots->submit(c.name + " (path.png)", [p = std::move(*path)] {
        std::string note;
        if (!plot_path(p, note) && !gnuplot_available()) note.clear();
        return note;
      });
    }
  } else {
    plot_trace(plot, result.plot_note);
    std::string note;
    if (path && !plot_path(*path, note) && result.plot_note.empty()) result.plot_note = "path.png: " + note;
  }
}

}  // namespace

RunResult run_case(const ScenarioCase& c, const RunOptions& options) {
  const Graph& graph = *c.graph;
  ClosedLoop loop(c);

  // outputs
  const bool write = !options.case_dir.empty();
  if (write) fs::create_directories(options.case_dir);
  const TraceLayout layout = make_layout(graph, c, loop.joints());
  const long steps = loop.steps();
  const int trace_every = std::max(1, c.outputs.trace_every);
  std::unique_ptr<TraceWriter> trace;
  if (write && options.write_trace && c.outputs.trace) {
    trace = std::make_unique<TraceWriter>((fs::path(options.case_dir) / "trace.csv").string(), layout.columns,
                                          static_cast<std::size_t>(steps / trace_every + 1));
  }
  TraceSink* const sink = options.trace_sink;
  if (sink) sink->begin(layout.columns, steps);
  // the loop's observers: the metrics, and the trace rows when something takes them
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  TraceRecorder recorder(layout, trace.get(), sink, trace_every);
  if (trace || sink) loop.add_observer(recorder);

  // the plot is fed only the columns it draws, kept by the trace writer
  const bool plotting = trace && options.write_plot && c.outputs.plot;
  PlotRequest plot;
  if (plotting) plot = trace_plot_request(c, options, metrics, layout);
  // path.png beside it, from the same kept columns (after trace.png's)
  std::optional<PathPlotRequest> path = plotting ? path_plot(c) : std::nullopt;
  if (path) {
    path->trace_csv = plot.trace_csv;
    path->png = (fs::path(options.case_dir) / "path.png").string();
    path->title = plot.title;
  }
  const std::size_t trace_width = plot_data_columns(plot).size();
  if (plotting) {
    std::vector<std::string> kept = plot_data_columns(plot);
    if (path) {
      for (const std::string& column : path_data_columns(*path)) kept.push_back(column);
    }
    trace->keep_columns(kept);
  }

  RunResult result;
  result.case_name = c.name;
  const auto wall_start = std::chrono::steady_clock::now();
  studies::Progress progress(options.progress);
  if (!run_to_end(loop, c, options, steps, progress)) return result;
  result.steps = steps;
  result.fault_steps = loop.fault_steps();
  result.rejected_inputs = static_cast<long>(loop.controller().rejected_inputs());
  progress.end();

  result.metrics = metrics.metrics();
  result.completed = true;
  if (!write) return result;

  if (trace) trace->finish();
  write_file_atomically((fs::path(options.case_dir) / "summary.json").string(), summary_json(result));
  write_file_atomically((fs::path(options.case_dir) / "effective.yaml").string(), c.effective_yaml);
  if (plotting) draw_plots(std::move(plot), std::move(path), *trace, trace_width, metrics, c, options, result);
  if (options.progress) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    progress.note(fmt::format("{}: {:.2f} s simulated in {:.2f} s", c.name, c.duration, wall));
  }
  return result;
}

}  // namespace mvdc::sim
