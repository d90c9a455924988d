#include "tools/rt_host.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

extern char** environ;

namespace mvdc::sim::rt_host {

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

Child::Child(const std::vector<std::string>& argv) {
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

bool Child::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  return ::waitpid(pid_, &status, WNOHANG) == 0;
}

void Child::stop() {
  if (pid_ <= 0) return;
  ::kill(-pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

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

Usage usage_now() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return {r.ru_minflt, r.ru_majflt, r.ru_nvcsw, r.ru_nivcsw};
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

}  // namespace mvdc::sim::rt_host
