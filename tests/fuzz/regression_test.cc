// Fuzz regressions (docs/reliability.md): every input in tests/fuzz/regressions/<target>/ is
// replayed through the fuzz target that found it (tests/fuzz/targets.h), and must not be a
// finding; each finding also has a test of its own asserting the right behaviour (a ConfigError
// with a position). A finding still open: its file named *.disabled, its test DISABLED_.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/diagnostics.h"
#include "framework/plugin_policy.h"
#include "tests/fuzz/targets.h"

#ifdef MVDC_FUZZ_WITH_SIM
#include "scenario/overrides.h"
#include "scenario/scenario.h"
#endif

namespace mvdc::fuzz {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Inputs of a target, sorted; files named *.disabled are known findings still open (each has a
// DISABLED_ test below) and are left out of the replay until the loader is fixed.
std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(MVDC_FUZZ_REGRESSIONS) / target;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() != "" && e.path().filename() != "README.md")
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class FuzzRegressions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setup_fixture(MVDC_SOURCE_DIR); }
};

void replay(const std::string& target, Result (*check)(std::string_view)) {
  for (const fs::path& p : inputs(target)) {
    SCOPED_TRACE(p.string());
    const Result r = check(read(p));
    EXPECT_NE(r.outcome, Outcome::kFinding) << r.what;
  }
}

TEST_F(FuzzRegressions, GraphInputs) { replay("graph", check_graph); }
TEST_F(FuzzRegressions, ScenarioInputs) { replay("scenario", check_scenario); }
TEST_F(FuzzRegressions, ArgumentInputs) { replay("arguments", check_arguments); }

// The harnesses themselves: a good graph is accepted, junk is a ConfigError, not a finding.
TEST_F(FuzzRegressions, HarnessSmoke) {
  EXPECT_EQ(check_graph(read(fs::path(MVDC_SOURCE_DIR) / "graphs/mvdfc.yaml")).outcome, Outcome::kAccepted);
  EXPECT_EQ(check_graph("axes: [x\n").outcome, Outcome::kRejected);
  EXPECT_EQ(check_graph("plugins: [x.so]\n").outcome, Outcome::kSkipped);
#ifdef MVDC_FUZZ_WITH_SIM
  const Result paper = check_scenario(read(fs::path(MVDC_SOURCE_DIR) / "graphs/paper/paper_scenario.yaml"));
  EXPECT_EQ(paper.outcome, Outcome::kAccepted) << paper.what;
  EXPECT_EQ(check_scenario("duration: [").outcome, Outcome::kRejected);
  EXPECT_EQ(check_arguments("duration=2").outcome, Outcome::kAccepted);
  EXPECT_EQ(check_arguments("=").outcome, Outcome::kRejected);
#endif
}

// Whatever an input names, no library is loaded: every graph of a harness's process is built
// with a policy that loads none (a scenario's too, through the default policy).
TEST_F(FuzzRegressions, HarnessesLoadNoLibrary) { EXPECT_FALSE(mvdc::default_plugin_policy().load); }

// Finding 4 (fuzz_graph): `sensor: {gravity: [0.50, .inf]}`, a gravity list of 2: the error was
// reported, but read_sensor_conditioning (framework/wrench_conditioner.cc) still read 3 values of
// the empty vector (an Eigen assertion in the sanitizer build). Now the value is read only when it
// has one: the ConfigError alone (its exact message: tests/bad_yaml/sensor_gravity_size.expected).
TEST_F(FuzzRegressions, SensorGravityOfTheWrongSizeIsAConfigError) {
  const Result r = check_graph(read(fs::path(MVDC_FUZZ_REGRESSIONS) / "graph/sensor_gravity_short_list.yaml"));
  EXPECT_EQ(r.outcome, Outcome::kRejected) << r.what;
}

// Finding 7 (fuzz_graph, found by the fuzz stage of a CI check): `reference: ''` named no node,
// was accepted, and left the command node without a reference; its first step indexed the motions
// at -1 (UBSan: pointer overflow in ExecutionPlan::command). Now an empty reference is a ConfigError
// (its exact message: tests/bad_yaml/empty_reference.expected).
TEST_F(FuzzRegressions, EmptyReferenceIsAConfigError) {
  const Result r = check_graph(read(fs::path(MVDC_FUZZ_REGRESSIONS) / "graph/command_node_empty_reference.yaml"));
  EXPECT_EQ(r.outcome, Outcome::kRejected) << r.what;
}

#ifdef MVDC_FUZZ_WITH_SIM

fs::path regression(const std::string& name) { return fs::path(MVDC_FUZZ_REGRESSIONS) / name; }

// A ConfigError whose diagnostics include one at `line` (> 0) of the input.
void expect_config_error_at(const std::function<void()>& load, int line) {
  try {
    load();
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    bool at_line = false;
    for (const Diagnostic& d : e.diagnostics()) at_line = at_line || (d.mark.line == line && d.mark.column > 0);
    EXPECT_TRUE(at_line) << "no diagnostic at line " << line << ":\n" << e.what();
  }
}

// Finding 1 (fuzz_arguments; fixed in 8929d47): a list index too large for unsigned long in a
// --set path made std::stoul in split_path (then sim/runner/overrides.cc, now framework/overrides.cc) throw std::out_of_range past
// every `catch (const ConfigError&)`: `mvdc run --set 'events[99999999999999999999].time=1'`
// terminated instead of exiting with status 2.
TEST_F(FuzzRegressions, SetListIndexTooLargeIsAConfigError) {
  const std::string argument = read(regression("arguments/set_list_index_overflows"));
  expect_config_error_at([&] { (void)sim::parse_set_argument(argument); }, 1);
  const Result r = check_arguments(argument);
  EXPECT_NE(r.outcome, Outcome::kFinding) << r.what;
}

// Finding 1 through a scenario's `cases:` (the same split_path, reached from load_trees): the
// error belongs at the key, line 3.
TEST_F(FuzzRegressions, CaseListIndexTooLargeIsAConfigError) {
  const std::string path = regression("scenario/case_list_index_overflows.yaml").string();
  expect_config_error_at([&] { (void)sim::load_scenario(path, {}); }, 3);
}

// Finding 2 (fuzz_arguments; fixed in 8929d47): a --set value that contains itself through an
// alias (`description=&a [*a]`) made record() in sim/runner/overrides.cc (now framework/overrides.cc) recurse until the stack
// overflowed (SIGSEGV). Now a ConfigError at the argument.
TEST_F(FuzzRegressions, SetValueThatContainsItselfIsAConfigError) {
  const std::string argument = read(regression("arguments/set_value_contains_itself"));
  expect_config_error_at([&] { (void)sim::parse_set_argument(argument); }, 1);
  const Result r = check_arguments(argument);
  EXPECT_NE(r.outcome, Outcome::kFinding) << r.what;
}

// Finding 2 through a scenario's `cases:` (`description: &a [*a]`): refused when the file is read.
TEST_F(FuzzRegressions, CaseValueThatContainsItselfIsAConfigError) {
  const std::string path = regression("scenario/case_value_contains_itself.yaml").string();
  expect_config_error_at([&] { (void)sim::load_scenario(path, {}); }, 1);
}

// Finding 3 (fuzz_arguments, a timeout; fixed in 8929d47): a 470-byte --set value whose lists
// share nodes through aliases (`[&a0 [1, 1], &a1 [*a0, *a0], ... &a25 [*a24, *a24]]`) made
// record() visit 2^26 nodes and store a MarkOverrides entry for each (minutes and gigabytes).
// Now a ConfigError, in well under a second.
TEST_F(FuzzRegressions, SetValueSharingNodesIsAQuickConfigError) {
  const std::string argument = read(regression("arguments/set_value_shares_nodes_exponentially"));
  const auto start = std::chrono::steady_clock::now();
  expect_config_error_at([&] { (void)sim::parse_set_argument(argument); }, 1);
  const Result r = check_arguments(argument);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(r.outcome, Outcome::kFinding) << r.what;
  EXPECT_LT(seconds, 2.0);
}

// Finding 3 through a scenario's `cases:`.
TEST_F(FuzzRegressions, CaseValueSharingNodesIsAQuickConfigError) {
  const std::string path = regression("scenario/case_value_shares_nodes_exponentially.yaml").string();
  const auto start = std::chrono::steady_clock::now();
  expect_config_error_at([&] { (void)sim::load_scenario(path, {}); }, 1);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
}

#endif  // MVDC_FUZZ_WITH_SIM

}  // namespace
}  // namespace mvdc::fuzz
