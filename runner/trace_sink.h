// A trace in memory: receives the rows of trace.csv as the closed loop produces them, whether or
// not files are written (mvdc.run in Python and the trace windows of `expect:` use it).
#pragma once

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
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

/// A TraceSink that keeps the whole trace, one vector of samples per column (reserved in begin()).
class TraceColumns : public TraceSink {
 public:
  void begin(const std::vector<std::string>& columns, long steps) override {
    columns_ = columns;
    values_.assign(columns.size(), {});
    for (auto& v : values_) v.reserve(static_cast<std::size_t>(steps > 0 ? steps : 0));
  }
  void row(const std::vector<double>& values) override {
    for (std::size_t c = 0; c < values_.size() && c < values.size(); ++c) values_[c].push_back(values[c]);
  }

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return values_.empty() ? 0 : values_.front().size(); }
  /// Value of column `c` at row `r`.
  double at(std::size_t r, std::size_t c) const { return values_[c][r]; }
  /// The samples of the column called `name` (empty: no such column).
  std::span<const double> column(std::string_view name) const {
    const auto it = std::find(columns_.begin(), columns_.end(), name);
    if (it == columns_.end()) return {};
    return values_[static_cast<std::size_t>(it - columns_.begin())];
  }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> values_;  // values_[column][step]
};

}  // namespace mvdc::sim
