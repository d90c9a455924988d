// A periodic real-time loop for a Controller (or anything else stepped once per period), Linux.
// Every part is optional (RtLoopOptions): SCHED_FIFO priority, mlockall, stack and heap prefault,
// CPU pinning; the loop sleeps to absolute deadlines (clock_nanosleep(CLOCK_MONOTONIC,
// TIMER_ABSTIME)), detects an overrun (a step that ends after the next deadline) and applies a
// policy, and records each cycle's wake-up latency (the wake-up minus the deadline) and step
// time (the callback's duration) into preallocated LatencyHistograms: run() allocates nothing.
//
//   mvdc::RtLoop loop({.period_ns = 1'000'000, .priority = 80, .lock_memory = true, .cpu = 1});
//   loop.prepare();                 // before the loop: scheduling, memory; notes() says what was refused
//   loop.run([&](const mvdc::RtCycle& c) { controller.step(robot, sensors, c.dt); return true; }, 60000);
//   loop.wakeup_latency().percentile(0.999);
//
// prepare() and run() act on the calling thread (priority, pinning) and on the whole process
// (mlockall, prefault). Not permitted (EPERM: no CAP_SYS_NICE / rtprio limit, no CAP_IPC_LOCK /
// memlock limit): prepare() notes it and goes on, or throws std::runtime_error with
// `.fail_if_refused`. On another OS prepare() notes that nothing was done; the loop still runs.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "framework/latency_histogram.h"

namespace mvdc {

/// What happens after a step that ended after the next deadline (`missed` deadlines passed).
enum class OverrunPolicy {
  kSkip,  ///< drop the missed periods: wake at the next deadline still ahead, the next step's dt is one period
  kHold,  ///< the same wake-up, but the next step's dt covers the missed periods too ((missed + 1) periods:
          ///< Controller::step advances that many periods with the same inputs)
  kStop,  ///< end the loop after this step (RtLoop::stopped_by_overrun())
};

struct RtLoopOptions {
  std::int64_t period_ns = 1'000'000;   ///< the loop period, ns (> 0)
  int priority = 0;                     ///< SCHED_FIFO priority 1..99 of the loop's thread; 0: leave the scheduler
  int cpu = -1;                         ///< pin the loop's thread to this CPU (sched_setaffinity); -1: no pinning
  bool lock_memory = false;             ///< mlockall(MCL_CURRENT | MCL_FUTURE): no page of the process is paged out
  std::int64_t prefault_stack_kib = 0;  ///< KiB of stack touched once, so that the loop's stack never faults
  /// KiB of heap allocated, touched and freed once, with glibc told to keep it (no trim, no mmap'ed
  /// chunks): later allocations of the process reuse resident pages
  std::int64_t prefault_heap_kib = 0;
  OverrunPolicy overrun = OverrunPolicy::kSkip;
  std::int64_t warmup_cycles = 0;  ///< the first cycles run but are not recorded in the histograms
  bool fail_if_refused = false;    ///< prepare() throws when a priority, pinning or lock is refused
};

/// What the callback is given each cycle.
struct RtCycle {
  std::int64_t index = 0;              ///< 0, 1, ...: cycles run before this one
  double dt = 0.0;                     ///< s: the period, or (missed + 1) periods after an overrun under kHold
  std::int64_t missed = 0;             ///< deadlines missed just before this cycle (0 normally)
  std::int64_t deadline_ns = 0;        ///< CLOCK_MONOTONIC, ns: the deadline this cycle woke for
  std::int64_t wakeup_latency_ns = 0;  ///< the wake-up minus the deadline, ns
};

class RtLoop {
 public:
  explicit RtLoop(RtLoopOptions options);

  /// Applies the options (priority, pinning, mlockall, prefault); idempotent. Throws
  /// std::invalid_argument for bad options (period <= 0, priority outside 0..99, negative sizes)
  /// and, with fail_if_refused, std::runtime_error for a refusal. Called by run() if not called.
  void prepare();
  /// One line per option not applied and why (e.g. "SCHED_FIFO priority 80 not permitted (EPERM):
  /// run with CAP_SYS_NICE or an rtprio limit (ulimit -r / limits.conf) of at least 80"); and
  /// what was applied.
  const std::vector<std::string>& notes() const { return notes_; }
  bool priority_applied() const { return priority_applied_; }
  bool memory_locked() const { return memory_locked_; }
  bool pinned() const { return pinned_; }

  /// Runs up to `cycles` cycles (< 0: until the callback returns false), each: sleep to the
  /// deadline, `callback(const RtCycle&) -> bool` (false ends the loop after it), record,
  /// overrun check. The first deadline is one period after the call. No allocation in the loop.
  template <typename F>
  std::int64_t run(F&& callback, std::int64_t cycles) {
    auto trampoline = [](void* f, const RtCycle& c) -> bool {
      return (*static_cast<std::remove_reference_t<F>*>(f))(c);
    };
    return run_impl(trampoline, &callback, cycles);
  }

  std::int64_t cycles() const { return cycles_; }            ///< cycles run (warm-up included)
  std::int64_t missed_deadlines() const { return missed_; }  ///< deadlines missed in all
  std::int64_t overruns() const { return overruns_; }        ///< cycles that missed at least one
  bool stopped_by_overrun() const { return stopped_by_overrun_; }
  const LatencyHistogram& wakeup_latency() const { return wakeup_; }  ///< ns, after the warm-up
  const LatencyHistogram& step_time() const { return step_; }         ///< ns, after the warm-up
  const RtLoopOptions& options() const { return options_; }
  void clear_statistics();

  static std::int64_t now_ns();  ///< CLOCK_MONOTONIC, ns

 private:
  using Callback = bool (*)(void*, const RtCycle&);
  std::int64_t run_impl(Callback callback, void* context, std::int64_t cycles);
  void refused(const std::string& what);

  RtLoopOptions options_;
  std::vector<std::string> notes_;
  bool prepared_ = false, priority_applied_ = false, memory_locked_ = false, pinned_ = false;
  std::int64_t cycles_ = 0, missed_ = 0, overruns_ = 0;
  bool stopped_by_overrun_ = false;
  LatencyHistogram wakeup_, step_;
};

}  // namespace mvdc
