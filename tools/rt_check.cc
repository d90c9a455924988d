#include "tools/rt_check.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "framework/atomic_file.h"
#include "framework/cartesian_robot.h"
#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "framework/rt_loop.h"
#include "layers/builtins.h"
#include "runner/plot.h"
#include "tools/rt_host.h"

namespace mvdc::sim {

namespace {

namespace fs = std::filesystem;

constexpr double kQuantiles[] = {0.5, 0.9, 0.99, 0.999, 0.9999};
constexpr const char* kQuantileNames[] = {"p50", "p90", "p99", "p99.9", "p99.99"};

using namespace rt_host;

std::string percentiles_json(const LatencyHistogram& h) {
  std::string s = "{";
  for (std::size_t i = 0; i < std::size(kQuantiles); ++i) {
    s += fmt::format("\"{}\": {:.3f}, ", kQuantileNames[i], h.percentile(kQuantiles[i]) * 1e-3);
  }
  return s + fmt::format("\"max\": {:.3f}, \"mean\": {:.3f}, \"count\": {}}}", static_cast<double>(h.max()) * 1e-3,
                         h.mean() * 1e-3, h.count());
}

std::string percentiles_line(const char* what, const LatencyHistogram& h) {
  std::string s = fmt::format("{:<18}", what);
  for (std::size_t i = 0; i < std::size(kQuantiles); ++i) {
    s += fmt::format(" {} {:.1f}", kQuantileNames[i], h.percentile(kQuantiles[i]) * 1e-3);
  }
  return s + fmt::format(" max {:.1f} us\n", static_cast<double>(h.max()) * 1e-3);
}

// The log-scale histogram of both: bins with a count, lower edge (us), upper edge (us), counts.
bool plot_histograms(const RtLoop& loop, double period_us, const std::string& title, const std::string& png,
                     std::string& error) {
  const std::string data_path = fmt::format("{}.dat.tmp-{}", png, ::getpid());
  std::string data;
  const LatencyHistogram& w = loop.wakeup_latency();
  const LatencyHistogram& s = loop.step_time();
  for (int b = 1; b <= LatencyHistogram::kBins + 1; ++b) {
    if (w.bin_count(b) == 0 && s.bin_count(b) == 0) continue;
    const double lo = LatencyHistogram::lower_edge(b) * 1e-3;
    const double hi = b <= LatencyHistogram::kBins ? LatencyHistogram::lower_edge(b + 1) * 1e-3 : lo * 1.0233;
    data += fmt::format("{:.6g} {:.6g} {} {}\n", lo, hi, w.bin_count(b), s.bin_count(b));
  }
  write_file_atomically(data_path, data);
  const std::string script = fmt::format(
      "set terminal pngcairo noenhanced size 1100,600 font 'Sans,10'\nset output out\n"
      "set logscale xy\nset grid\nset key top right\nset title '{}'\n"
      "set xlabel 'duration (us), {} bins per decade'\nset ylabel 'cycles'\nset yrange [0.5:*]\n"
      "set style fill transparent solid 0.5 noborder\n"
      "set arrow from {}, graph 0 to {}, graph 1 nohead dt 2 lc 'black'\n"
      "set label 'period' at {}, graph 0.95 left offset 0.5,0\n"
      "plot '{}' using (sqrt($1*$2)):($3 > 0 ? $3 : 1/0):($2-$1) with boxes lc rgb '#1f77b4' title "
      "'wake-up latency (max {:.1f} us)', '' using (sqrt($1*$2)):($4 > 0 ? $4 : 1/0):($2-$1) with boxes lc rgb "
      "'#d62728' title 'step time (max {:.1f} us)'\n",
      title, LatencyHistogram::kBinsPerDecade, period_us, period_us, period_us, data_path,
      static_cast<double>(w.max()) * 1e-3, static_cast<double>(s.max()) * 1e-3);
  const bool ok = plot_with_gnuplot(script, png, error, {data_path});
  std::error_code ec;
  fs::remove(data_path, ec);
  return ok;
}

// Everything that can be wrong with the options, before anything runs or is written; returns the
// loop's period (s): --period, or the graph's control period.
double checked_period(const RtCheckOptions& o, const Graph& graph) {
  const double graph_period = graph.control_period();
  const double period = o.period > 0.0 ? o.period : graph_period;
  if (!std::isfinite(o.period) || o.period < 0.0) {
    throw RtCheckError(fmt::format("mvdc rt-check: error: --period: {} must be > 0 (s)", o.period));
  }
  const double multiple = period / graph_period;
  if (std::abs(multiple - std::round(multiple)) > 1e-9 * multiple || std::round(multiple) < 1.0) {
    throw RtCheckError(
        fmt::format("mvdc rt-check: error: --period: {} s is not a whole multiple of the graph's control_period {} s",
                    period, graph_period));
  }
  return period;
}

// The controller and the plant (section in rt_check.h), sized before the loop: a 1 kg point per
// axis that starts just above a wall across the last axis.
struct WallPlant {
  explicit WallPlant(const std::shared_ptr<const Graph>& graph)
      : axes(graph->axes()), controller(graph, axes), robot(cartesian_robot(axes)), sensors(axes) {
    controller.reset(robot);
    AxisVector source = AxisVector::Zero(axes);
    for (std::size_t i = 0; i < graph->nodes().size(); ++i) {
      const GraphNode& node = graph->nodes()[i];
      if (node.role == NodeRole::kSource && node.axes() == axes) {
        source = controller.motion(static_cast<int>(i)).x;
        break;
      }
    }
    wall_axis = axes - 1;
    wall = source[wall_axis] + kWallOffset;
    robot.x = source;
    robot.x[wall_axis] = wall + kStartOffset;
    robot.q = robot.x;
    if (graph->axis_names()[static_cast<std::size_t>(wall_axis)].size() == 1) {
      const auto p = std::string("xyz").find(graph->axis_names()[static_cast<std::size_t>(wall_axis)][0]);
      if (p != std::string::npos) wrench_row = static_cast<int>(p);
    }
    controller.reset(robot);
  }
  int axes;
  Controller controller;
  RobotState robot;
  SensorSignals sensors;
  int wall_axis = 0;
  double wall = 0.0;    // m: contact below it
  int wrench_row = -1;  // the wall axis's row in a wrist reading (sensor frame = world here), if x, y or z
};

// The CPUs: the loop on the last allowed CPU, the load on the others.
struct CpuPlan {
  std::vector<int> cpus;
  int cpu = 0;
  std::string others;  // comma-separated
  int load_workers = 1;
};
CpuPlan plan_cpus() {
  CpuPlan plan;
  plan.cpus = allowed_cpus();
  plan.cpu = plan.cpus.back();
  for (std::size_t i = 0; i + 1 < plan.cpus.size(); ++i)
    plan.others += (plan.others.empty() ? "" : ",") + std::to_string(plan.cpus[i]);
  if (plan.others.empty()) plan.others = std::to_string(plan.cpu);
  plan.load_workers = std::max<int>(1, static_cast<int>(plan.cpus.size()) - 1);
  return plan;
}

// stress-ng on the other CPUs for the whole run (with a margin), checked to be running.
std::unique_ptr<Child> start_load(const RtCheckOptions& o, const std::string& stress_ng, const CpuPlan& plan,
                                  std::ostream& out) {
  const long timeout = std::lround(o.seconds + o.warmup_seconds + o.cyclictest_seconds + 30.0);
  auto stress = std::make_unique<Child>(std::vector<std::string>{stress_ng, "--cpu", std::to_string(plan.load_workers),
                                                                 "--taskset", plan.others, "--timeout",
                                                                 std::to_string(timeout) + "s", "-q"});
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  if (!stress->running()) throw std::runtime_error("stress-ng ended at once (try it by hand: stress-ng --cpu 1 -t 2s)");
  out << fmt::format("load: stress-ng --cpu {} --taskset {}\n", plan.load_workers, plan.others);
  return stress;
}

// What the measured cycles leave besides the loop's histograms.
struct LoopOutcome {
  Usage usage;         // page faults and context switches after the warm-up
  double steal = 0.0;  // ms
  std::uint32_t faults = 0;
  double wall_force = 0.0;  // N, at the end
};

// The loop: warm-up cycles, then the measured ones, the controller against the wall.
LoopOutcome run_loop(RtLoop& loop, WallPlant& plant, std::int64_t warmup, std::int64_t measured, int cpu) {
  Controller& controller = plant.controller;
  RobotState& robot = plant.robot;
  SensorSignals& sensors = plant.sensors;
  const int wall_axis = plant.wall_axis;
  const double wall = plant.wall;
  const int wrench_row = plant.wrench_row;
  Usage before;
  const double steal_before = steal_ms(cpu);  // warm-up included: a file read has no place in the loop
  std::uint32_t faults = 0;
  AxisVector force = AxisVector::Zero(plant.axes);
  loop.run(
      [&](const RtCycle& c) {
        if (c.index == warmup) before = usage_now();
        const double depth = wall - robot.x[wall_axis];
        force.setZero();
        force[wall_axis] = depth > 0.0 ? kWallStiffness * depth : 0.0;  // N, the wall on the tool
        sensors.force = force;
        if (wrench_row >= 0) sensors.wrench[wrench_row] = force[wall_axis];
        ++sensors.force_sample;
        const ControlOutput& u = controller.step(robot, sensors, c.dt);
        faults |= u.faults;
        if (u.position_command()) {  // an ideal servo
          robot.dx = u.joint_velocity;
          robot.x = u.joint_position;
        } else {  // 1 kg per axis, semi-implicit Euler
          robot.dx += (u.torque + force) * c.dt;
          robot.x += robot.dx * c.dt;
        }
        robot.q = robot.x;
        robot.dq = robot.dx;
        return true;
      },
      warmup + measured);
  const Usage after = usage_now();
  const double steal = steal_ms(cpu) - steal_before;
  const Usage d{after.minor - before.minor, after.major - before.major, after.voluntary - before.voluntary,
                after.involuntary - before.involuntary};
  return {d, steal, faults, force[wall_axis]};
}

// The cyclictest baseline beside ours: a report line, and its JSON object ("null" if not run).
std::string cyclictest_report(const Cyclictest& baseline, const RtCheckOptions& o, const LatencyHistogram& w,
                              std::ostream& out) {
  std::string cyclictest_json = "null";
  if (baseline.ran) {
    const double ratio_max = baseline.max_us > 0 ? static_cast<double>(w.max()) * 1e-3 / baseline.max_us : 0.0;
    const double ratio_avg = baseline.avg_us > 0 ? w.mean() * 1e-3 / baseline.avg_us : 0.0;
    out << fmt::format(
        "cyclictest ({} s, same CPU and priority): min {} avg {} max {} us; ours / cyclictest: mean "
        "{:.2f}x, max {:.2f}x\n",
        std::lround(o.cyclictest_seconds), baseline.min_us, baseline.avg_us, baseline.max_us, ratio_avg, ratio_max);
    cyclictest_json = fmt::format(
        "{{\"command\": {}, \"cycles\": {}, \"min_us\": {}, \"avg_us\": {}, \"max_us\": {}, \"ratio_mean\": {:.3f}, "
        "\"ratio_max\": {:.3f}}}",
        json_string(baseline.command), baseline.cycles, baseline.min_us, baseline.avg_us, baseline.max_us, ratio_avg,
        ratio_max);
  } else if (!baseline.error.empty()) {
    cyclictest_json = fmt::format("{{\"error\": {}}}", json_string(baseline.error));
  }
  return cyclictest_json;
}

// The report's text lines.
void report_text(const RtCheckOptions& o, const RtLoop& loop, const LoopOutcome& r, double period, int cpu,
                 std::int64_t warmup, std::ostream& out) {
  const LatencyHistogram& w = loop.wakeup_latency();
  const LatencyHistogram& s = loop.step_time();
  out << fmt::format("rt-check {}: {} cycles of {} us on CPU {} after {} warm-up cycles{}\n", o.graph_file, w.count(),
                     period * 1e6, cpu, warmup, o.load ? ", under load" : "");
  out << percentiles_line("wake-up latency:", w) << percentiles_line("step time:", s);
  out << fmt::format("missed deadlines: {} ({} overruns)\n", loop.missed_deadlines(), loop.overruns());
  out << fmt::format("page faults after warm-up: minor {}, major {}\n", r.usage.minor, r.usage.major);
  out << fmt::format("context switches: voluntary {}, involuntary {}\n", r.usage.voluntary, r.usage.involuntary);
  out << fmt::format("steal time on CPU {} during the run (the hypervisor running others on its vCPU): {:.0f} ms\n",
                     cpu, r.steal);
  out << fmt::format("controller: faults 0x{:x}, final wall force {:.3f} N\n", r.faults, r.wall_force);
}

// rt_check.json.
std::string report_json(const RtCheckOptions& o, const RtLoop& loop, const LoopOutcome& r, double period,
                        const CpuPlan& plan, std::int64_t warmup, const std::string& machine,
                        const std::string& cyclictest_json) {
  const Usage& d = r.usage;
  std::string notes = "[";
  for (const auto& n : loop.notes()) notes += (notes.size() > 1 ? ", " : "") + json_string(n);
  notes += "]";
  return fmt::format(
      "{{\n  \"graph\": {},\n  \"wakeup_latency_us\": {},\n  \"step_time_us\": {},\n  \"missed_deadlines\": {},\n"
      "  \"overruns\": {},\n  \"page_faults_after_warmup\": {{\"minor\": {}, \"major\": {}}},\n"
      "  \"context_switches\": {{\"voluntary\": {}, \"involuntary\": {}}},\n  \"steal_time_ms\": {:.0f},\n"
      "  \"controller\": {{\"faults\": {}, \"final_wall_force_n\": {:.6g}}},\n  \"machine\": {},\n"
      "  \"options\": {{\"seconds\": {}, \"period_s\": {}, \"load\": {}, \"load_workers\": {}, \"load_cpus\": {}, "
      "\"cpu\": {}, \"priority\": {}, \"priority_applied\": {}, \"memory_locked\": {}, \"pinned\": {}, "
      "\"warmup_cycles\": {}, \"overrun\": \"skip\", \"notes\": {}}},\n  \"cyclictest\": {}\n}}\n",
      json_string(o.graph_file), percentiles_json(loop.wakeup_latency()), percentiles_json(loop.step_time()),
      loop.missed_deadlines(), loop.overruns(), d.minor, d.major, d.voluntary, d.involuntary, r.steal, r.faults,
      r.wall_force, machine, o.seconds, period, o.load, o.load ? plan.load_workers : 0,
      json_string(o.load ? plan.others : ""), plan.cpu, o.priority, loop.priority_applied(), loop.memory_locked(),
      loop.pinned(), warmup, notes, cyclictest_json);
}

// rt_check.json and the latency plot into --out.
void write_outputs(const RtCheckOptions& o, const RtLoop& loop, double period, const std::string& json,
                   std::ostream& out) {
  fs::create_directories(o.out_dir);
  write_file_atomically((fs::path(o.out_dir) / "rt_check.json").string(), json);
  out << "wrote " << (fs::path(o.out_dir) / "rt_check.json").string() << '\n';
  std::string error;
  const std::string png = (fs::path(o.out_dir) / "rt_check_latency.png").string();
  if (plot_histograms(loop, period * 1e6,
                      fmt::format("mvdc rt-check {}: {} cycles{}", o.graph_file, loop.wakeup_latency().count(),
                                  o.load ? ", load" : ""),
                      png, error)) {
    out << "wrote " << png << '\n';
  } else {
    out << "rt-check: warning: no plot: " << error << '\n';
  }
}

}  // namespace

int rt_check(const RtCheckOptions& o, std::ostream& out) {
  // 1. Everything that can be wrong with the input, before anything runs or is written.
  if (!std::isfinite(o.seconds) || o.seconds <= 0.0 || o.seconds > 86400.0) {
    throw RtCheckError(fmt::format("mvdc rt-check: error: --seconds: {} must be in (0, 86400]", o.seconds));
  }
  const auto graph = load_graph_file(o.graph_file, builtin_registry());
  const double period = checked_period(o, *graph);
  const std::string stress_ng = o.load ? find_on_path("stress-ng") : std::string();
  if (o.load && stress_ng.empty()) {
    throw RtCheckError("mvdc rt-check: error: --load: stress-ng is not installed (apt-get install stress-ng)");
  }
  const std::string cyclictest = o.cyclictest_seconds > 0.0 ? find_on_path("cyclictest") : std::string();

  // 2. The controller and the plant; 3. the CPUs, the load and the cyclictest baseline.
  WallPlant plant(graph);
  const CpuPlan plan = plan_cpus();
  const std::string machine = machine_json(plan.cpus);
  std::unique_ptr<Child> stress;
  if (o.load) stress = start_load(o, stress_ng, plan, out);
  Cyclictest baseline;
  if (!cyclictest.empty()) {
    baseline = run_cyclictest(cyclictest, o.cyclictest_seconds, period, plan.cpu, o.priority);
    if (!baseline.ran) out << "cyclictest: " << baseline.error << '\n';
  }

  // 4. The loop.
  const auto period_ns = std::llround(period * 1e9);
  const std::int64_t warmup = std::max<std::int64_t>(1, std::llround(o.warmup_seconds / period));
  const std::int64_t measured = std::max<std::int64_t>(1, std::llround(o.seconds / period));
  RtLoop loop({.period_ns = period_ns,
               .priority = o.priority,
               .cpu = plan.cpu,
               .lock_memory = true,
               .prefault_stack_kib = 512,
               .prefault_heap_kib = 16 * 1024,
               .overrun = OverrunPolicy::kSkip,
               .warmup_cycles = warmup});
  loop.prepare();
  for (const auto& note : loop.notes()) out << "rt-loop: " << note << '\n';
  const LoopOutcome r = run_loop(loop, plant, warmup, measured, plan.cpu);
  if (stress) stress->stop();

  // 5. The report.
  report_text(o, loop, r, period, plan.cpu, warmup, out);
  const std::string cyclictest_json = cyclictest_report(baseline, o, loop.wakeup_latency(), out);
  write_outputs(o, loop, period, report_json(o, loop, r, period, plan, warmup, machine, cyclictest_json), out);
  return 0;
}

}  // namespace mvdc::sim
