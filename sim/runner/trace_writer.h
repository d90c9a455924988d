// trace.csv: one row per control step, a fixed set of columns chosen before the run
// (docs/scenarios.md lists them). Rows are buffered and written atomically on finish().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/runner/atomic_file.h"

namespace mvdc::sim {

class TraceWriter {
 public:
  TraceWriter(const std::string& path, std::vector<std::string> columns);
  const std::vector<std::string>& columns() const { return columns_; }
  /// One row; `values` has one entry per column.
  void row(const std::vector<double>& values);
  void finish();  ///< writes what is buffered and renames the file into place

 private:
  std::vector<std::string> columns_;
  std::unique_ptr<AtomicFile> file_;
  std::string buffer_;
};

}  // namespace mvdc::sim
