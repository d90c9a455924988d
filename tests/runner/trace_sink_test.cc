// RunOptions::trace_sink: the rows of trace.csv in memory, with or without files.
#include "runner/trace_sink.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "runner/runner.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

struct Collect : TraceSink {
  std::vector<std::string> columns;
  long expected_steps = -1;
  std::vector<std::vector<double>> rows;
  void begin(const std::vector<std::string>& c, long steps) override {
    columns = c;
    expected_steps = steps;
  }
  void row(const std::vector<double>& values) override { rows.push_back(values); }
};

ScenarioCase short_case() {
  return load_scenario(test::source_path("graphs/paper/paper_scenario.yaml"),
                       {parse_set_arguments({"duration=0.3"}), {}})
      .front();
}

// The sink sees exactly what trace.csv holds: the same header and, printed the way the writer
// prints (shortest round-trip text), the same lines.
TEST(TraceSink, RowsEqualTraceCsv) {
  test::TempDir dir;
  Collect sink;
  RunOptions o;
  o.case_dir = dir / "default";
  o.write_plot = false;
  o.trace_sink = &sink;
  const RunResult r = run_case(short_case(), o);
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(sink.expected_steps, 300);
  ASSERT_EQ(sink.rows.size(), 300u);
  std::ifstream trace(dir / "default/trace.csv");
  std::string line;
  std::getline(trace, line);
  EXPECT_EQ(line, fmt::format("{}", fmt::join(sink.columns, ",")));
  for (const auto& row : sink.rows) {
    ASSERT_TRUE(std::getline(trace, line));
    EXPECT_EQ(line, fmt::format("{}", fmt::join(row, ",")));
  }
  EXPECT_FALSE(std::getline(trace, line));
}

// Without case_dir nothing is written, and the sink still gets every row, bitwise equal to a run
// that writes.
TEST(TraceSink, WorksWithoutFiles) {
  Collect with_files, without;
  test::TempDir dir;
  RunOptions a;
  a.case_dir = dir / "a";
  a.write_plot = false;
  a.trace_sink = &with_files;
  RunOptions b;
  b.trace_sink = &without;
  run_case(short_case(), a);
  run_case(short_case(), b);
  EXPECT_EQ(without.columns, with_files.columns);
  EXPECT_EQ(without.rows, with_files.rows);
}

}  // namespace
}  // namespace mvdc::sim
