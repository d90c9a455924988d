#include "sim/runner/rt_check.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "framework/atomic_file.h"
#include "framework/cartesian_robot.h"
#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "framework/rt_loop.h"
#include "layers/builtins.h"
#include "sim/runner/plot.h"

extern char** environ;

namespace mvdc::sim {

namespace {

namespace fs = std::filesystem;

constexpr double kQuantiles[] = {0.5, 0.9, 0.99, 0.999, 0.9999};
constexpr const char* kQuantileNames[] = {"p50", "p90", "p99", "p99.9", "p99.99"};

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// The CPUs this process may run on, ascending.
std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    for (int c = 0; c < CPU_SETSIZE; ++c) {
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
    }
  }
  if (cpus.empty()) cpus.push_back(0);
  return cpus;
}

// A child process in its own process group, its output to /dev/null; killed with its group.
class Child {
 public:
  Child(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    const int e = posix_spawn(&pid_, argv[0].c_str(), &files, &attr, args.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attr);
    if (e != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", argv[0], std::strerror(e)));
  }
  ~Child() { stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    return ::waitpid(pid_, &status, WNOHANG) == 0;
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

struct Cyclictest {
  bool ran = false;
  std::string error;  // why it did not run or failed
  double min_us = 0, avg_us = 0, max_us = 0;
  long cycles = 0;
  std::string command;
};

// `cyclictest -q -D S -i P -a CPU -p PRIO -m -t 1`: one measuring thread on the loop's CPU at the
// loop's priority and period; its summary line "T: 0 (...) P:80 I:1000 C: 4999 Min: 3 Act: 5 Avg: 6 Max: 74" (us).
Cyclictest run_cyclictest(const std::string& exe, double seconds, double period, int cpu, int priority) {
  Cyclictest c;
  c.command = fmt::format("{} -q -D {} -i {} -a {} -p {} -m -t 1", exe, std::max(1L, std::lround(seconds)),
                          std::max(1L, std::lround(period * 1e6)), cpu, priority);
  std::FILE* pipe = ::popen((c.command + " 2>&1").c_str(), "r");
  if (!pipe) {
    c.error = "cannot start cyclictest";
    return c;
  }
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = ::pclose(pipe);
  const std::regex line(R"(C:\s*(\d+)\s+Min:\s*(\d+)\s+Act:\s*\d+\s+Avg:\s*(\d+)\s+Max:\s*(\d+))");
  std::smatch m;
  if (status != 0 || !std::regex_search(output, m, line)) {
    c.error = fmt::format("cyclictest failed (status {}): {}", status, output.substr(0, 400));
    return c;
  }
  c.ran = true;
  c.cycles = std::stol(m[1]);
  c.min_us = std::stod(m[2]);
  c.avg_us = std::stod(m[3]);
  c.max_us = std::stod(m[4]);
  return c;
}

// The time the hypervisor ran something else on `cpu`'s vCPU (steal, /proc/stat), ms; 0 on bare metal.
double steal_ms(int cpu) {
  std::ifstream in("/proc/stat");
  std::string name = "cpu" + std::to_string(cpu), l;
  while (std::getline(in, l)) {
    std::istringstream fields(l);
    std::string first;
    fields >> first;
    if (first != name) continue;
    long long v[8] = {};
    for (auto& x : v) fields >> x;
    return static_cast<double>(v[7]) * 1000.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
  }
  return 0.0;
}

struct Usage {
  long minor = 0, major = 0, voluntary = 0, involuntary = 0;
};
Usage usage_now() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return {r.ru_minflt, r.ru_majflt, r.ru_nvcsw, r.ru_nivcsw};
}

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

std::string machine_json(const std::vector<int>& cpus) {
  utsname u{};
  uname(&u);
  std::string model;
  bool hypervisor = false;
  {
    std::ifstream in("/proc/cpuinfo");
    std::string l;
    while (std::getline(in, l)) {
      if (model.empty() && l.rfind("model name", 0) == 0) model = l.substr(l.find(':') + 2);
      if (l.rfind("flags", 0) == 0 && l.find(" hypervisor") != std::string::npos) hypervisor = true;
    }
  }
  const std::string version = u.version;
  const bool preempt_rt = read_text("/sys/kernel/realtime") == "1" || version.find("PREEMPT_RT") != std::string::npos;
  return fmt::format(
      "{{\"kernel\": {}, \"kernel_version\": {}, \"preempt_rt\": {}, \"cpu_model\": {}, \"online_cpus\": {}, "
      "\"allowed_cpus\": {}, \"hypervisor\": {}, \"isolated_cpus\": {}, \"clocksource\": {}, \"loadavg\": {}, "
      "\"sched_rt_runtime_us\": {}}}",
      json_string(u.release), json_string(version), preempt_rt, json_string(model), sysconf(_SC_NPROCESSORS_ONLN),
      cpus.size(), hypervisor, json_string(read_text("/sys/devices/system/cpu/isolated")),
      json_string(read_text("/sys/devices/system/clocksource/clocksource0/current_clocksource")),
      json_string(read_text("/proc/loadavg")), json_string(read_text("/proc/sys/kernel/sched_rt_runtime_us")));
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

}  // namespace

int rt_check(const RtCheckOptions& o, std::ostream& out) {
  // 1. Everything that can be wrong with the input, before anything runs or is written.
  if (!std::isfinite(o.seconds) || o.seconds <= 0.0 || o.seconds > 86400.0) {
    throw RtCheckError(fmt::format("mvdc rt-check: error: --seconds: {} must be in (0, 86400]", o.seconds));
  }
  const auto graph = load_graph_file(o.graph_file, builtin_registry());
  const double graph_period = graph->control_period();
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
  const std::string stress_ng = o.load ? find_on_path("stress-ng") : std::string();
  if (o.load && stress_ng.empty()) {
    throw RtCheckError("mvdc rt-check: error: --load: stress-ng is not installed (apt-get install stress-ng)");
  }
  const std::string cyclictest = o.cyclictest_seconds > 0.0 ? find_on_path("cyclictest") : std::string();

  // 2. The controller and the plant (section in rt_check.h), sized before the loop.
  const int axes = graph->axes();
  Controller controller(graph, axes);
  RobotState robot = cartesian_robot(axes);
  SensorSignals sensors(axes);
  controller.reset(robot);
  AxisVector source = AxisVector::Zero(axes);
  for (std::size_t i = 0; i < graph->nodes().size(); ++i) {
    const GraphNode& node = graph->nodes()[i];
    if (node.role == NodeRole::kSource && node.axes() == axes) {
      source = controller.motion(static_cast<int>(i)).x;
      break;
    }
  }
  const int wall_axis = axes - 1;
  const double wall = source[wall_axis] + kWallOffset;  // m: contact below it
  robot.x = source;
  robot.x[wall_axis] = wall + kStartOffset;
  robot.q = robot.x;
  int wrench_row = -1;  // the wall axis's row in a wrist reading (sensor frame = world here), if x, y or z
  if (graph->axis_names()[static_cast<std::size_t>(wall_axis)].size() == 1) {
    const auto p = std::string("xyz").find(graph->axis_names()[static_cast<std::size_t>(wall_axis)][0]);
    if (p != std::string::npos) wrench_row = static_cast<int>(p);
  }
  controller.reset(robot);

  // 3. CPUs: the loop on the last allowed CPU, the load on the others.
  const std::vector<int> cpus = allowed_cpus();
  const int cpu = cpus.back();
  std::string others;
  for (std::size_t i = 0; i + 1 < cpus.size(); ++i) others += (others.empty() ? "" : ",") + std::to_string(cpus[i]);
  if (others.empty()) others = std::to_string(cpu);
  const int load_workers = std::max<int>(1, static_cast<int>(cpus.size()) - 1);
  const std::string machine = machine_json(cpus);

  std::unique_ptr<Child> stress;
  if (o.load) {
    const long timeout = std::lround(o.seconds + o.warmup_seconds + o.cyclictest_seconds + 30.0);
    stress =
        std::make_unique<Child>(std::vector<std::string>{stress_ng, "--cpu", std::to_string(load_workers), "--taskset",
                                                         others, "--timeout", std::to_string(timeout) + "s", "-q"});
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    if (!stress->running())
      throw std::runtime_error("stress-ng ended at once (try it by hand: stress-ng --cpu 1 -t 2s)");
    out << fmt::format("load: stress-ng --cpu {} --taskset {}\n", load_workers, others);
  }
  Cyclictest baseline;
  if (!cyclictest.empty()) {
    baseline = run_cyclictest(cyclictest, o.cyclictest_seconds, period, cpu, o.priority);
    if (!baseline.ran) out << "cyclictest: " << baseline.error << '\n';
  }

  // 4. The loop.
  const auto period_ns = std::llround(period * 1e9);
  const std::int64_t warmup = std::max<std::int64_t>(1, std::llround(o.warmup_seconds / period));
  const std::int64_t measured = std::max<std::int64_t>(1, std::llround(o.seconds / period));
  RtLoop loop({.period_ns = period_ns,
               .priority = o.priority,
               .cpu = cpu,
               .lock_memory = true,
               .prefault_stack_kib = 512,
               .prefault_heap_kib = 16 * 1024,
               .overrun = OverrunPolicy::kSkip,
               .warmup_cycles = warmup});
  loop.prepare();
  for (const auto& note : loop.notes()) out << "rt-loop: " << note << '\n';
  Usage before;
  const double steal_before = steal_ms(cpu);  // warm-up included: a file read has no place in the loop
  std::uint32_t faults = 0;
  AxisVector force = AxisVector::Zero(axes);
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
  if (stress) stress->stop();

  // 5. The report.
  const LatencyHistogram& w = loop.wakeup_latency();
  const LatencyHistogram& s = loop.step_time();
  const Usage d{after.minor - before.minor, after.major - before.major, after.voluntary - before.voluntary,
                after.involuntary - before.involuntary};
  out << fmt::format("rt-check {}: {} cycles of {} us on CPU {} after {} warm-up cycles{}\n", o.graph_file, w.count(),
                     period * 1e6, cpu, warmup, o.load ? ", under load" : "");
  out << percentiles_line("wake-up latency:", w) << percentiles_line("step time:", s);
  out << fmt::format("missed deadlines: {} ({} overruns)\n", loop.missed_deadlines(), loop.overruns());
  out << fmt::format("page faults after warm-up: minor {}, major {}\n", d.minor, d.major);
  out << fmt::format("context switches: voluntary {}, involuntary {}\n", d.voluntary, d.involuntary);
  out << fmt::format("steal time on CPU {} during the run (the hypervisor running others on its vCPU): {:.0f} ms\n",
                     cpu, steal);
  out << fmt::format("controller: faults 0x{:x}, final wall force {:.3f} N\n", faults, force[wall_axis]);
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
  std::string notes = "[";
  for (const auto& n : loop.notes()) notes += (notes.size() > 1 ? ", " : "") + json_string(n);
  notes += "]";
  const std::string json = fmt::format(
      "{{\n  \"graph\": {},\n  \"wakeup_latency_us\": {},\n  \"step_time_us\": {},\n  \"missed_deadlines\": {},\n"
      "  \"overruns\": {},\n  \"page_faults_after_warmup\": {{\"minor\": {}, \"major\": {}}},\n"
      "  \"context_switches\": {{\"voluntary\": {}, \"involuntary\": {}}},\n  \"steal_time_ms\": {:.0f},\n"
      "  \"controller\": {{\"faults\": {}, \"final_wall_force_n\": {:.6g}}},\n  \"machine\": {},\n"
      "  \"options\": {{\"seconds\": {}, \"period_s\": {}, \"load\": {}, \"load_workers\": {}, \"load_cpus\": {}, "
      "\"cpu\": {}, \"priority\": {}, \"priority_applied\": {}, \"memory_locked\": {}, \"pinned\": {}, "
      "\"warmup_cycles\": {}, \"overrun\": \"skip\", \"notes\": {}}},\n  \"cyclictest\": {}\n}}\n",
      json_string(o.graph_file), percentiles_json(w), percentiles_json(s), loop.missed_deadlines(), loop.overruns(),
      d.minor, d.major, d.voluntary, d.involuntary, steal, faults, force[wall_axis], machine, o.seconds, period, o.load,
      o.load ? load_workers : 0, json_string(o.load ? others : ""), cpu, o.priority, loop.priority_applied(),
      loop.memory_locked(), loop.pinned(), warmup, notes, cyclictest_json);

  fs::create_directories(o.out_dir);
  write_file_atomically((fs::path(o.out_dir) / "rt_check.json").string(), json);
  out << "wrote " << (fs::path(o.out_dir) / "rt_check.json").string() << '\n';
  std::string error;
  const std::string png = (fs::path(o.out_dir) / "rt_check_latency.png").string();
  if (plot_histograms(loop, period * 1e6,
                      fmt::format("mvdc rt-check {}: {} cycles{}", o.graph_file, w.count(), o.load ? ", load" : ""),
                      png, error)) {
    out << "wrote " << png << '\n';
  } else {
    out << "rt-check: warning: no plot: " << error << '\n';
  }
  return 0;
}

}  // namespace mvdc::sim
