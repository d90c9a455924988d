// A TraceSink that keeps a run's trace in memory, for mvdc.run's result.trace.
#pragma once

#include <string>
#include <vector>

#include "sim/runner/trace_sink.h"

namespace mvdc::python {

class TraceColumns : public sim::TraceSink {
 public:
  void begin(const std::vector<std::string>& columns, long steps) override {
    columns_ = columns;
    values_.clear();
    values_.reserve(columns.size() * static_cast<std::size_t>(steps > 0 ? steps : 0));
  }
  void row(const std::vector<double>& values) override { values_.insert(values_.end(), values.begin(), values.end()); }

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  /// Value of column `c` at row `r`.
  double at(std::size_t r, std::size_t c) const { return values_[r * columns_.size() + c]; }

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;  // row-major, as trace.csv
};

}  // namespace mvdc::python
