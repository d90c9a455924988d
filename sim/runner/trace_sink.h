// A trace in memory: receives the rows of trace.csv as the closed loop produces them, whether or
// not files are written (the Python module's mvdc.run keeps traces this way).
#pragma once

#include <string>
#include <vector>

namespace mvdc::sim {

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  /// Called once before the first step: the trace.csv column names and the number of steps.
  virtual void begin(const std::vector<std::string>& columns, long steps) = 0;
  /// One row per control step, one value per column (the values trace.csv prints).
  virtual void row(const std::vector<double>& values) = 0;
};

}  // namespace mvdc::sim
