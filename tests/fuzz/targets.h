// The fuzz targets (docs/reliability.md, "Fuzzing and sanitizers"), shared by the libFuzzer
// harnesses (fuzz_*.cc, built with MVDC_FUZZ=ON and clang) and by the always-built regression
// test (regression_test.cc), so that a committed reproducer runs exactly the code that found it.
//
// Each check_* function feeds one input to a loader. Bad input must end in mvdc::ConfigError
// (or be accepted); anything else — another exception type, a crash, a sanitizer report, a hang —
// is a finding. The functions catch everything and return the finding as text.
#pragma once

#include <string>
#include <string_view>

namespace mvdc::fuzz {

enum class Outcome {
  kAccepted,  ///< loaded without error
  kRejected,  ///< ConfigError (the documented way to refuse input)
  kSkipped,   ///< outside what the harness feeds the loader (see check_* below); not a finding
  kFinding,   ///< anything else: `Result::what` says what escaped
};

struct Result {
  Outcome outcome = Outcome::kAccepted;
  std::string what;  ///< the ConfigError text, or the finding
};

/// The fixture directory (created once per process, removed at exit): a fixed layout under the
/// system temp dir with copies of graphs/mvdfc.yaml, graphs/panda_mvdfc.yaml and
/// models/panda/panda.urdf, so that the `controller:`/`urdf:` paths of the repository's scenarios
/// resolve from the scenario file the harness writes. `source_dir` is the repository.
void setup_fixture(const std::string& source_dir);
const std::string& fixture_dir();

/// `mvdc::load_graph_string(input)`, then, for an accepted graph, its text and dot listings and a
/// few controller steps. Skips inputs that mention `plugins`; setup_fixture() also makes every
/// graph of the process load no library (a PluginPolicy with `load = false`), so that no input
/// can make the harness dlopen a file.
Result check_graph(std::string_view input);

/// Writes the input to <fixture>/r/graphs/paper/scenario.yaml and calls
/// `mvdc::sim::load_scenario(path, {})`. Skips inputs that mention `plugins`, or `dev/`, `proc/`,
/// `sys/` (a `controller:` or `urdf:` path naming /dev/zero would be read forever).
Result check_scenario(std::string_view input);

/// The input as one command-line argument: `parse_set_argument`, `parse_sweep_param` and
/// `parse_shard`; a parsed `--set` is applied to a copy of the paper scenario's tree, and when it
/// applies cleanly, the paper scenario is loaded with it. The first ConfigError-free step's
/// outcome is reported; a finding anywhere wins.
Result check_arguments(std::string_view input);

}  // namespace mvdc::fuzz
