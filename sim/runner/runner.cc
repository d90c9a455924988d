#include "sim/runner/runner.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "framework/controller.h"
#include "sim/runner/plot.h"
#include "sim/runner/trace_writer.h"
#include "sim/simulation.h"

namespace mvdc::sim {

namespace {

// Where each quantity of a row comes from, decided once before the run.
struct TraceLayout {
  std::vector<std::string> columns;
  std::vector<int> motion_nodes;            // node indices whose positions are traced
  int force_values = 0;                     // virtual-force values (per force, per axis)
  int active_column = -1;                   // index into observables of the metrics integral's on/off
};

TraceLayout make_layout(const Graph& graph, const ScenarioCase& c, int joints) {
  TraceLayout l;
  const auto& axes = graph.axis_names();
  l.columns.push_back("t");
  for (const auto& a : axes) l.columns.push_back("ee." + a);
  for (const auto& a : axes) l.columns.push_back("ee_velocity." + a);
  for (const auto& a : axes) l.columns.push_back("f_ext." + a);
  for (const auto& a : axes) l.columns.push_back("f_sensed." + a);
  for (std::size_t i = 0; i < graph.nodes().size(); ++i) {
    const GraphNode& n = graph.nodes()[i];
    if (n.role == NodeRole::kCommand) continue;
    l.motion_nodes.push_back(static_cast<int>(i));
    for (const auto& a : n.axis_names) l.columns.push_back(n.name + "." + a);
  }
  for (const GraphNode& n : graph.nodes()) {
    for (const GraphForce& f : n.forces) {
      for (const auto& a : n.axis_names) {
        l.columns.push_back(n.name + "." + f.label + "." + a);
        ++l.force_values;
      }
    }
  }
  for (std::size_t k = 0; k < graph.observable_names().size(); ++k) {
    l.columns.push_back(graph.observable_names()[k]);
    const std::string suffix = ".active." + (c.metrics.axis >= 0 ? axes[static_cast<std::size_t>(c.metrics.axis)] : std::string("?"));
    const std::string& name = graph.observable_names()[k];
    if (l.active_column < 0 && name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      l.active_column = static_cast<int>(k);
    }
  }
  for (const auto& a : axes) l.columns.push_back("f_cmd." + a);
  for (int j = 0; j < joints; ++j) l.columns.push_back(fmt::format("tau.{}", j + 1));
  for (std::size_t p = 0; p < c.proximity.size(); ++p) l.columns.push_back(fmt::format("proximity.{}", p));
  l.columns.push_back("contact");
  l.columns.push_back("faults");
  l.columns.push_back("limits");
  return l;
}

// What the controller sees: the sensors' output with the active injected faults applied.
class FaultInjector {
 public:
  explicit FaultInjector(const std::vector<EventSpec>& events) {
    for (const EventSpec& e : events) if (e.action == EventSpec::Action::kFault) faults_.push_back({e, false, {}});
  }
  void apply(double t, const SensorSignals& real, SensorSignals& seen) {
    seen = real;
    for (Active& a : faults_) {
      const EventSpec& e = a.event;
      const bool on = t + 1e-9 >= e.time && t + 1e-9 < e.time + e.duration;
      if (!on) { a.started = false; continue; }
      if (!a.started) { a.held = real; a.started = true; }  // the last value before the fault
      const bool force = e.sensor == EventSpec::Sensor::kForce;
      const int count = force ? static_cast<int>(real.force.size()) : kMaxProximityChannels;
      for (int k = 0; k < count; ++k) {
        if (e.channel >= 0 && k != e.channel) continue;
        double& value = force ? seen.force[k] : seen.proximity[static_cast<std::size_t>(k)];
        const double held = force ? a.held.force[k] : a.held.proximity[static_cast<std::size_t>(k)];
        switch (e.fault) {
          case EventSpec::Fault::kNaN: value = std::numeric_limits<double>::quiet_NaN(); break;
          case EventSpec::Fault::kFreeze:
          case EventSpec::Fault::kDropout: value = held; break;
          case EventSpec::Fault::kSpike: value += e.magnitude; break;
        }
      }
      // a dropout delivers no new samples: the counter stops
      if (force && e.fault == EventSpec::Fault::kDropout) seen.force_sample = a.held.force_sample;
    }
  }

 private:
  struct Active {
    EventSpec event;
    bool started;
    SensorSignals held;
  };
  std::vector<Active> faults_;
};

}  // namespace

std::vector<std::string> trace_columns(const ScenarioCase& c) {
  const int joints = c.robot.type == "urdf" && c.robot.urdf.chain ? c.robot.urdf.chain->dof() : 2;
  return make_layout(*c.graph, c, joints).columns;
}

RunResult run_case(const ScenarioCase& c, const RunOptions& options) {
  namespace fs = std::filesystem;
  const Graph& graph = *c.graph;
  const int axes = graph.axes();

  // the world: robot, objects, sensors
  SimulationConfig config;
  config.control_dt = c.control_period;
  config.substeps = c.physics_substeps;
  config.gravity = c.gravity;
  config.force_sensor = c.force_sensor;
  Simulation sim(config, robot_factory(c.robot));
  const int joints = sim.robot().dof();
  std::vector<Environment::ObjectId> ids;
  for (const ObjectSpec& o : c.objects) {
    const Environment::ObjectId id = o.kind == ObjectSpec::Kind::kBox
                                         ? sim.environment().add_box(o.center, o.half_extents, o.contact)
                                         : sim.environment().add_plane(o.normal, o.offset, o.contact);
    if (!o.present) sim.environment().remove(id);
    ids.push_back(id);
  }
  for (const ProximitySpec& p : c.proximity) sim.add_proximity_sensor(p.direction, p.range);
  JointVector q0;
  try {
    q0 = initial_joint_positions(sim.robot(), c.robot);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: robot: initial configuration: {}", c.source, e.what()));  // checked at load
  }
  sim.set_joint_state(q0, JointVector::Zero(joints));

  RobotState robot;
  robot.resize(axes, joints);
  sim.fill_state(robot);
  Controller controller(c.graph, joints);
  controller.reset(robot);

  // outputs
  const bool write = !options.case_dir.empty();
  if (write) fs::create_directories(options.case_dir);
  const TraceLayout layout = make_layout(graph, c, joints);
  const long steps = std::lround(c.duration / c.control_period);
  const int trace_every = std::max(1, c.outputs.trace_every);
  std::unique_ptr<TraceWriter> trace;
  if (write && options.write_trace && c.outputs.trace) {
    trace = std::make_unique<TraceWriter>((fs::path(options.case_dir) / "trace.csv").string(), layout.columns,
                                          static_cast<std::size_t>(steps / trace_every + 1));
  }
  TraceSink* const sink = options.trace_sink;

  if (sink) sink->begin(layout.columns, steps);
  MetricSeries series;
  series.t.reserve(static_cast<std::size_t>(steps));
  series.force.reserve(static_cast<std::size_t>(steps));
  series.position.reserve(static_cast<std::size_t>(steps));
  const int m_axis = c.metrics.axis >= 0 ? c.metrics.axis : axes - 1;
  double loss_time = -1.0;
  for (const EventSpec& e : c.events) {
    if (e.action == EventSpec::Action::kRemove && c.objects[static_cast<std::size_t>(e.object_index)].present) {
      loss_time = e.time;
      break;
    }
  }

  // the plot is fed only the columns it draws, kept by the trace writer
  const bool plotting = trace && options.write_plot && c.outputs.plot;
  PlotRequest plot;
  if (plotting) {
    plot.trace_csv = (fs::path(options.case_dir) / "trace.csv").string();
    plot.png = (fs::path(options.case_dir) / "trace.png").string();
    plot.title = fmt::format("{} — {}", fs::path(c.source).filename().string(), c.name);
    if (!options.title_note.empty()) plot.title += " — " + options.title_note;
    plot.axis = graph.axis_names()[static_cast<std::size_t>(m_axis)];
    plot.desired_force = c.metrics.desired_force;
    for (int i : layout.motion_nodes) {
      const GraphNode& n = graph.nodes()[static_cast<std::size_t>(i)];
      if (n.role == NodeRole::kVirtual) plot.node_columns.push_back(n.name + "." + plot.axis);
    }
    plot.loss_time = loss_time;
    trace->keep_columns(plot_data_columns(plot));
  }

  RunResult result;
  result.case_name = c.name;
  std::vector<double> row(layout.columns.size());
  std::size_t next_event = 0;
  FaultInjector injector(c.events);
  SensorSignals seen(axes);
  const auto wall_start = std::chrono::steady_clock::now();
  const bool tty = options.progress && ::isatty(STDERR_FILENO);
  long last_percent = -1;
  int until_traced = 0;  // control steps until the next trace.csv row (outputs.trace_every)
  for (long k = 0; k < steps; ++k) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) return result;
    const double t = static_cast<double>(k) * c.control_period;
    // scheduled events at or before this control instant
    while (next_event < c.events.size() && c.events[next_event].time <= t + 1e-9) {
      const EventSpec& e = c.events[next_event++];
      if (e.action == EventSpec::Action::kFault) continue;  // applied by the injector
      const auto id = ids[static_cast<std::size_t>(e.object_index)];
      if (e.action == EventSpec::Action::kRemove) sim.environment().remove(id);
      else sim.environment().insert(id);
    }
    sim.fill_state(robot);
    injector.apply(t, sim.sensed(), seen);
    const SensorSignals& sensed = seen;
    const ControlOutput& out = controller.step(robot, sensed, c.control_period);
    if (!out.ok()) ++result.fault_steps;
    const AxisVector& true_force = sim.true_force();

    series.t.push_back(t);
    series.force.push_back(true_force[m_axis]);
    series.position.push_back(robot.x[m_axis]);
    if (layout.active_column >= 0) series.active.push_back(controller.state().observables[static_cast<std::size_t>(layout.active_column)]);
    const bool traced = trace && until_traced == 0;
    until_traced = until_traced + 1 == trace_every ? 0 : until_traced + 1;
    if (traced || sink) {
      std::size_t col = 0;
      row[col++] = t;
      for (int a = 0; a < axes; ++a) row[col++] = robot.x[a];
      for (int a = 0; a < axes; ++a) row[col++] = robot.dx[a];
      for (int a = 0; a < axes; ++a) row[col++] = true_force[a];
      for (int a = 0; a < axes; ++a) row[col++] = sensed.force[a];
      for (int i : layout.motion_nodes) {
        const NodeMotion& m = controller.motion(i);
        for (int a = 0; a < m.x.size(); ++a) row[col++] = m.x[a];
      }
      for (const AxisVector& v : controller.state().force_value) {
        for (int a = 0; a < v.size(); ++a) row[col++] = v[a];
      }
      for (double v : controller.state().observables) row[col++] = v;
      for (int a = 0; a < axes; ++a) row[col++] = out.task_force[a];
      for (int j = 0; j < joints; ++j) row[col++] = out.torque[j];
      for (std::size_t p = 0; p < c.proximity.size(); ++p) row[col++] = sensed.proximity[p];
      row[col++] = sim.environment().in_contact() ? 1.0 : 0.0;
      row[col++] = static_cast<double>(out.faults);
      row[col++] = static_cast<double>(out.limits);
      if (traced) trace->row(row);
      if (sink) sink->row(row);
    }
    sim.advance(out.torque);
    if (tty) {
      const long percent = (k + 1) * 100 / steps;
      if (percent != last_percent) {
        std::fprintf(stderr, "\r  %s: %3ld%% (%.2f / %.2f s simulated)", c.name.c_str(), percent, t + c.control_period, c.duration);
        last_percent = percent;
      }
    }
  }
  result.steps = steps;
  if (tty) std::fprintf(stderr, "\n");

  MetricsInput in;
  in.desired_force = c.metrics.desired_force;
  in.settle_band = c.metrics.settle_band;
  in.loss_time = loss_time;
  result.metrics = compute_metrics(series, in);
  result.completed = true;
  if (!write) return result;

  if (trace) trace->finish();
  write_file_atomically((fs::path(options.case_dir) / "summary.json").string(), metrics_to_json(result.metrics, c.name));
  write_file_atomically((fs::path(options.case_dir) / "effective.yaml").string(), c.effective_yaml);
  if (plotting) {
    plot.data = trace->take_kept();
    if (options.plots) {
      options.plots->submit(c.name, [p = std::move(plot)] {
        std::string note;
        plot_trace(p, note);
        return note;
      });
    } else {
      plot_trace(plot, result.plot_note);
    }
  }
  if (options.progress) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    std::fprintf(stderr, "  %s: %.2f s simulated in %.2f s\n", c.name.c_str(), c.duration, wall);
  }
  return result;
}

}  // namespace mvdc::sim
