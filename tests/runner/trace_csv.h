// A scenario written as text, run with run_case into a directory (no plot), and the trace.csv it
// wrote read back: for the runner tests that judge the written files of a whole run row by row
// (tests/support/scenario_run.h runs a shipped case in memory instead).
#pragma once

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "tests/runner/test_paths.h"

namespace mvdc::test {

/// trace.csv: the header and every row as numbers.
struct TraceCsv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  /// The index of column `name` (a test failure when there is none).
  std::size_t column(const std::string& name) const {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << "no trace column " << name;
    return static_cast<std::size_t>(at - header.begin());
  }
};

inline std::vector<std::string> csv_fields(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

inline TraceCsv read_trace_csv(const std::string& path) {
  TraceCsv trace;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return trace;
  trace.header = csv_fields(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& field : csv_fields(line)) row.push_back(std::stod(field));
    trace.rows.push_back(std::move(row));
  }
  return trace;
}

/// `yaml` as DIR/NAME.yaml, its first case run into DIR/NAME/ without a plot.
inline sim::RunResult run_scenario_text(const TempDir& dir, const std::string& name, const std::string& yaml) {
  std::ofstream(dir / (name + ".yaml")) << yaml;
  const auto cases = sim::load_scenario(dir / (name + ".yaml"), {});
  sim::RunOptions options;
  options.case_dir = dir / name;
  options.write_plot = false;
  return sim::run_case(cases.front(), options);
}

}  // namespace mvdc::test
