#pragma once
// The machine around `mvdc rt-check`'s loop (docs in rt_check.h): its CPUs, kernel and clock, the
// processes it starts beside the loop (stress-ng, cyclictest) and the process's resource usage.

#include <sys/types.h>

#include <string>
#include <vector>

namespace mvdc::sim::rt_host {

/// The first executable `name` on $PATH (/usr/bin:/bin without one); empty if none.
std::string find_on_path(const std::string& name);

/// A file's text without trailing newlines and spaces; empty if it cannot be read.
std::string read_text(const std::string& path);

/// `s` as a JSON string literal.
std::string json_string(const std::string& s);

/// The CPUs this process may run on, ascending.
std::vector<int> allowed_cpus();

/// A child process in its own process group, its output to /dev/null; killed with its group.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv);
  ~Child() { stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool running();
  void stop();

 private:
  pid_t pid_ = -1;
};

/// cyclictest's summary (us), or why it did not run.
struct Cyclictest {
  bool ran = false;
  std::string error;  // why it did not run or failed
  double min_us = 0, avg_us = 0, max_us = 0;
  long cycles = 0;
  std::string command;
};

/// `cyclictest -q -D S -i P -a CPU -p PRIO -m -t 1`: one measuring thread on the loop's CPU at the
/// loop's priority and period.
Cyclictest run_cyclictest(const std::string& exe, double seconds, double period, int cpu, int priority);

/// The time the hypervisor ran something else on `cpu`'s vCPU (steal, /proc/stat), ms; 0 on bare metal.
double steal_ms(int cpu);

/// The process's page faults and context switches so far.
struct Usage {
  long minor = 0, major = 0, voluntary = 0, involuntary = 0;
};
Usage usage_now();

/// The kernel, CPU model, CPUs, hypervisor, clock source and load as a JSON object.
std::string machine_json(const std::vector<int>& cpus);

}  // namespace mvdc::sim::rt_host
