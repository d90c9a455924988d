// One case of a scenario file run in-process (run_case: no files written, the whole trace kept in
// memory), for the tests of the task scenarios; and a number as text for RecordProperty.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "runner/trace_sink.h"
#include "scenario/scenario.h"

namespace mvdc::test {

struct CaseRun {
  sim::Metrics metrics;
  sim::TraceColumns trace;  ///< every trace column, every step
};

/// Runs a loaded case into `out`; a test failure when it stops early or a step reports a fault.
inline void run_loaded_case(const sim::ScenarioCase& c, CaseRun& out) {
  sim::RunOptions options;
  options.trace_sink = &out.trace;
  const sim::RunResult r = sim::run_case(c, options);
  EXPECT_TRUE(r.completed) << c.name;
  EXPECT_EQ(r.fault_steps, 0) << c.name;
  out.metrics = r.metrics;
}

/// Case `case_name` of scenario `file` with the overrides `sets` ("PATH=VALUE"), run.
inline CaseRun run_scenario_case(const std::string& file, const std::string& case_name,
                                 const std::vector<std::string>& sets = {}) {
  sim::ScenarioOptions options;
  options.cases = {case_name};
  options.sets = mvdc::parse_set_arguments(sets);
  const std::vector<sim::ScenarioCase> cases = sim::load_scenario(file, options);
  EXPECT_EQ(cases.size(), 1u);
  CaseRun out;
  run_loaded_case(cases.front(), out);
  return out;
}

/// v with the stream's default precision (6 significant digits), for RecordProperty.
inline std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace mvdc::test
