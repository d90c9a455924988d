// Recorder::record's time per call (framework/recorder.h) while a drain thread keeps up, and while
// it is stalled on purpose (the ring full: every row dropped): the control thread's cost must not
// grow when the drain falls behind. Each call is timed on its own (steady_clock around record()
// only; the clock's own ~20 ns are in every figure) into a histogram, and the counters give its
// percentiles and the largest in ns, with the share of rows dropped. A row is a 7-joint, 3-axis
// LoopRow's width (58 values); the producer offers one every 10 us or more (a 100 kHz loop: the
// drain every 1 ms keeps up with room to spare). The largest time is the machine's: a preemption
// of the control thread shows in it whatever the drain does; the percentiles are record()'s.
#include <benchmark/benchmark.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "framework/recorder.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kWidth = 58;
constexpr std::size_t kBuckets = 8192;  // 1 ns each; longer calls go to the last one (max is exact)

struct Histogram {
  std::array<std::uint64_t, kBuckets> count{};
  std::uint64_t n = 0, max = 0;
  void add(std::uint64_t ns) {
    ++count[ns < kBuckets ? ns : kBuckets - 1];
    ++n;
    if (ns > max) max = ns;
  }
  double percentile(double p) const {
    const auto rank = static_cast<std::uint64_t>(p * static_cast<double>(n));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBuckets; ++i) {
      seen += count[i];
      if (seen > rank) return static_cast<double>(i);
    }
    return static_cast<double>(max);
  }
};

// range(0): the drain thread's pause between drains, ms; range(1): the ring's rows. (1 ms, 4096):
// a normal drain, the ring never near full; (50 ms, 256): a stalled one, the ring full most of the time.
void record_call(benchmark::State& state) {
  const auto pause = std::chrono::milliseconds(state.range(0));
  const auto capacity = static_cast<std::size_t>(state.range(1));
  std::vector<std::string> columns;
  for (std::size_t i = 0; i < kWidth; ++i) columns.push_back("c" + std::to_string(i));
  mvdc::Recorder recorder(columns, capacity);
  std::FILE* sink = std::fopen("/dev/null", "wb");
  if (!sink) {
    state.SkipWithError("cannot open /dev/null");
    return;
  }
  std::atomic<bool> running{true};
  std::thread drain([&] {
    while (running.load(std::memory_order_relaxed)) {
      recorder.drain(sink);
      std::this_thread::sleep_for(pause);
    }
  });
  std::vector<double> row(kWidth, 0.0);
  auto histogram = std::make_unique<Histogram>();
  std::uint64_t k = 0;
  for (auto _ : state) {
    row[0] = static_cast<double>(k++);
    const auto t0 = Clock::now();
    const bool kept = recorder.record(row);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(kept);
    histogram->add(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count()));
    while (Clock::now() - t1 < std::chrono::microseconds(10)) {
    }  // the loop's period: 10 us
  }
  running = false;
  drain.join();
  std::fclose(sink);
  const double offered = static_cast<double>(recorder.recorded() + recorder.dropped());
  state.counters["p50_ns"] = histogram->percentile(0.5);
  state.counters["p99_ns"] = histogram->percentile(0.99);
  state.counters["p99.9_ns"] = histogram->percentile(0.999);
  state.counters["max_ns"] = static_cast<double>(histogram->max);
  state.counters["dropped_share"] = offered > 0 ? static_cast<double>(recorder.dropped()) / offered : 0.0;
}

BENCHMARK(record_call)->ArgNames({"drain_pause_ms", "rows"})->Args({1, 4096})->Args({50, 256})->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
