// A console reporter that also keeps every result, so that a benchmark program can print the
// summary table of docs/performance.md after the runs. With --benchmark_repetitions it keeps the
// median.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace mvdc::bench {

class TableReporter : public benchmark::ConsoleReporter {
 public:
  struct Result {
    double real_ns = 0.0;  ///< per iteration
    double cpu_ns = 0.0;
    std::map<std::string, double> counters;
  };

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const std::string name = run.run_name.str();
      if (run.error_occurred) {
        errors_.push_back(name + ": " + run.error_message);
        continue;
      }
      const bool aggregate = run.run_type == Run::RT_Aggregate;
      if (aggregate && run.aggregate_name != "median") continue;
      if (!aggregate && medians_.count(name)) continue;
      const double to_ns = 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      Result r;
      r.real_ns = run.GetAdjustedRealTime() * to_ns;
      r.cpu_ns = run.GetAdjustedCPUTime() * to_ns;
      for (const auto& [key, counter] : run.counters) r.counters[key] = counter.value;
      results_[name] = r;
      if (aggregate) medians_[name] = true;
    }
  }

  /// By benchmark name, ignoring suffixes such as "/real_time" or "/repeats:5".
  const Result* find(const std::string& name) const {
    for (const auto& [key, result] : results_) {
      if (key == name ||
          (key.size() > name.size() && key.compare(0, name.size(), name) == 0 && key[name.size()] == '/')) {
        return &result;
      }
    }
    return nullptr;
  }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::map<std::string, Result> results_;
  std::map<std::string, bool> medians_;
  std::vector<std::string> errors_;
};

inline const char* verdict(bool met) { return met ? "met" : "MISSED"; }

}  // namespace mvdc::bench
