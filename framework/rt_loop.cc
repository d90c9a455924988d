#include "framework/rt_loop.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#if defined(__linux__)
#include <alloca.h>
#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>
#else
#include <chrono>
#include <thread>
#endif

// AddressSanitizer maps terabytes of shadow memory: mlockall would try to make them resident.
#if defined(__SANITIZE_ADDRESS__)
#define MVDC_RT_LOOP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MVDC_RT_LOOP_ASAN 1
#endif
#endif

namespace mvdc {

namespace {

constexpr std::int64_t kPage = 4096;  // bytes: the touch stride (a smaller real page only touches more often)

// The symbolic name of the errors the calls here return (the message says what to do about them).
const char* error_name(int e) {
  switch (e) {
    case EPERM: return "EPERM";
    case EINVAL: return "EINVAL";
    case ENOMEM: return "ENOMEM";
    case EAGAIN: return "EAGAIN";
    default: return "error";
  }
}

#if defined(__linux__)
timespec to_timespec(std::int64_t ns) {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  t.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return t;
}

// Touches `bytes` of stack below this frame, so that the loop's deeper frames find resident pages.
[[gnu::noinline]] void prefault_stack(std::int64_t bytes) {
  auto* p = static_cast<volatile unsigned char*>(alloca(static_cast<std::size_t>(bytes)));
  for (std::int64_t i = 0; i < bytes; i += kPage) p[i] = 0;
}

// Allocates, touches and frees `bytes` of heap after telling glibc to keep freed memory (no trim)
// and to serve every size from the heap (no mmap'ed chunk, which would be returned on free).
void prefault_heap(std::int64_t bytes) {
#if defined(__GLIBC__)
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_MAX, 0);
#endif
  auto* p = static_cast<volatile unsigned char*>(std::malloc(static_cast<std::size_t>(bytes)));
  if (!p) throw std::runtime_error(fmt::format("RtLoop: cannot allocate {} KiB to prefault the heap", bytes / 1024));
  for (std::int64_t i = 0; i < bytes; i += kPage) p[i] = 0;
  std::free(const_cast<unsigned char*>(p));
}
#endif

}  // namespace

RtLoop::RtLoop(RtLoopOptions options) : options_(options) {
  if (options_.period_ns <= 0)
    throw std::invalid_argument(fmt::format("RtLoop: period_ns {} must be > 0", options_.period_ns));
  if (options_.priority < 0 || options_.priority > 99) {
    throw std::invalid_argument(
        fmt::format("RtLoop: priority {} must be 0 (none) or a SCHED_FIFO priority 1..99", options_.priority));
  }
  if (options_.prefault_stack_kib < 0 || options_.prefault_heap_kib < 0 || options_.warmup_cycles < 0) {
    throw std::invalid_argument("RtLoop: prefault sizes and warmup_cycles must be >= 0");
  }
  if (options_.prefault_stack_kib > 4096) {
    throw std::invalid_argument(fmt::format("RtLoop: prefault_stack_kib {} is above 4096 (half the usual 8 MiB stack)",
                                            options_.prefault_stack_kib));
  }
}

std::int64_t RtLoop::now_ns() {
#if defined(__linux__)
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
#else
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
#endif
}

void RtLoop::refused(const std::string& what) {
  if (options_.fail_if_refused) throw std::runtime_error("RtLoop: " + what);
  notes_.push_back(what + "; continuing without it");
}

void RtLoop::prepare() {
  if (prepared_) return;
  prepared_ = true;
#if defined(__linux__)
  if (options_.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (options_.cpu >= CPU_SETSIZE) {
      refused(fmt::format("CPU {} is beyond CPU_SETSIZE", options_.cpu));
    } else {
      CPU_SET(options_.cpu, &set);
      if (sched_setaffinity(0, sizeof set, &set) == 0) {
        pinned_ = true;
        notes_.push_back(fmt::format("pinned to CPU {}", options_.cpu));
      } else {
        const int e = errno;
        refused(fmt::format(
            "pinning to CPU {} refused ({}): {}", options_.cpu, error_name(e),
            e == EINVAL ? "no such CPU in this process's allowed set (nproc, taskset -p)" : std::strerror(e)));
      }
    }
  }
  if (options_.priority > 0) {
    sched_param param{};
    param.sched_priority = options_.priority;
    const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (e == 0) {
      priority_applied_ = true;
      notes_.push_back(fmt::format("SCHED_FIFO priority {}", options_.priority));
    } else if (e == EPERM) {
      refused(fmt::format(
          "SCHED_FIFO priority {} not permitted (EPERM): run with CAP_SYS_NICE (e.g. as root, or "
          "setcap cap_sys_nice+ep) or an rtprio limit of at least {} (ulimit -r, /etc/security/limits.conf)",
          options_.priority, options_.priority));
    } else {
      refused(
          fmt::format("SCHED_FIFO priority {} refused ({}): {}", options_.priority, error_name(e), std::strerror(e)));
    }
  }
  if (options_.lock_memory) {
#if defined(MVDC_RT_LOOP_ASAN)
    refused("mlockall not attempted under AddressSanitizer (it would lock the sanitizer's shadow memory)");
#else
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      memory_locked_ = true;
      notes_.push_back("memory locked (mlockall MCL_CURRENT | MCL_FUTURE)");
    } else {
      const int e = errno;
      refused(
          fmt::format("mlockall refused ({}): run with CAP_IPC_LOCK (e.g. as root) or a memlock limit (ulimit -l, "
                      "/etc/security/limits.conf) above the process's size",
                      error_name(e)));
    }
#endif
  }
  if (options_.prefault_heap_kib > 0) {
    prefault_heap(options_.prefault_heap_kib * 1024);
    notes_.push_back(fmt::format("heap prefaulted: {} KiB", options_.prefault_heap_kib));
  }
  if (options_.prefault_stack_kib > 0) {
    prefault_stack(options_.prefault_stack_kib * 1024);
    notes_.push_back(fmt::format("stack prefaulted: {} KiB", options_.prefault_stack_kib));
  }
#else
  if (options_.priority > 0 || options_.cpu >= 0 || options_.lock_memory || options_.prefault_heap_kib > 0 ||
      options_.prefault_stack_kib > 0) {
    refused("priority, pinning, memory locking and prefault are implemented for Linux only");
  }
#endif
}

void RtLoop::clear_statistics() {
  cycles_ = missed_ = overruns_ = 0;
  stopped_by_overrun_ = false;
  wakeup_.clear();
  step_.clear();
}

std::int64_t RtLoop::run_impl(Callback callback, void* context, std::int64_t cycles) {
  prepare();
  const std::int64_t period = options_.period_ns;
  RtCycle cycle;
  std::int64_t deadline = now_ns() + period;
  std::int64_t pending_missed = 0;
  std::int64_t ran = 0;
  for (; cycles < 0 || ran < cycles; ++ran) {
#if defined(__linux__)
    const timespec t = to_timespec(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
    }
#else
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(deadline)));
#endif
    const std::int64_t woke = now_ns();
    cycle.index = cycles_;
    cycle.deadline_ns = deadline;
    cycle.wakeup_latency_ns = woke - deadline;
    cycle.missed = pending_missed;
    const std::int64_t periods = options_.overrun == OverrunPolicy::kHold ? pending_missed + 1 : 1;
    cycle.dt = static_cast<double>(periods * period) * 1e-9;
    const bool go_on = callback(context, cycle);
    const std::int64_t done = now_ns();
    if (cycles_ >= options_.warmup_cycles) {
      wakeup_.record(cycle.wakeup_latency_ns);
      step_.record(done - woke);
    }
    ++cycles_;
    // the next deadline on the grid; one already passed is an overrun of `missed` deadlines
    deadline += period;
    pending_missed = 0;
    if (done >= deadline) {
      pending_missed = (done - deadline) / period + 1;
      missed_ += pending_missed;
      ++overruns_;
      deadline += pending_missed * period;
      if (options_.overrun == OverrunPolicy::kStop) {
        stopped_by_overrun_ = true;
        ++ran;
        break;
      }
    }
    if (!go_on) {
      ++ran;
      break;
    }
  }
  return ran;
}

}  // namespace mvdc
