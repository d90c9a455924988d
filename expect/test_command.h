// `mvdc test SCENARIO... [--case NAME]... [--set PATH=VALUE]... [--junit FILE] [--jobs N]`:
// runs every selected case that has expectations, prints one PASS/FAIL line per expectation with
// what it measured, then `N passed, M failed` (docs/testing.md).
#pragma once

#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

namespace mvdc::expect {

struct TestCommand {
  std::vector<std::string> scenarios;
  std::vector<std::string> sets;   ///< applied to every scenario
  std::vector<std::string> cases;  ///< only these cases (of every scenario that has them); empty: all
  std::string junit;               ///< JUnit XML file to write (atomically); empty: none
  int jobs = 1;                    ///< cases run on this many threads
};

/// Exit status: 0 every expectation holds, 1 one fails (or a run fails), 130 interrupted.
/// Bad input (any scenario, an unknown --case, no expectation at all) throws ConfigError before
/// anything runs. Lines go to `out` as cases finish, in scenario and case order.
int run_test_command(const TestCommand& command, const std::atomic<bool>* cancel, std::FILE* out = stdout);

}  // namespace mvdc::expect
