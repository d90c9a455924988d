// trace.csv: one row per traced control step, a fixed set of columns chosen before the run
// (docs/scenarios.md lists them). Rows are kept as numbers during the run (a copy of the doubles,
// no formatting in the control loop) and formatted and written atomically on finish().
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "runner/atomic_file.h"

namespace mvdc::sim {

class TraceWriter {
 public:
  /// `expected_rows`: reserved up front so the buffer does not grow during the run (0: grow as needed).
  TraceWriter(const std::string& path, std::vector<std::string> columns, std::size_t expected_rows = 0);
  const std::vector<std::string>& columns() const { return columns_; }
  /// One row; `values` has one entry per column.
  void row(const std::vector<double>& values);
  void finish();  ///< formats and writes what is buffered, then renames the file into place
  /// Also keeps the values of these columns (by name; throws for an unknown one), row-major in this
  /// order, for a plot that is fed only what it draws.
  void keep_columns(const std::vector<std::string>& names);
  /// The kept values (after finish()); moved out.
  std::vector<double> take_kept() { return std::move(kept_); }

 private:
  void flush_rows();  // formats the buffered rows into the file

  std::vector<std::string> columns_;
  std::unique_ptr<AtomicFile> file_;
  std::vector<double> values_;  // buffered rows, row-major
  std::vector<std::size_t> kept_columns_;
  std::vector<double> kept_;
};

}  // namespace mvdc::sim
