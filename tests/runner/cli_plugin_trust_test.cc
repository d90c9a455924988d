// The mvdc command and plugins: the shipped example graph from an untrusted copy is refused with a
// located error, --no-plugins checks it without loading anything, and the documented trusted ways
// (MVDC_PLUGIN_PATH, --trust, MVDC_TRUSTED_DIRS, --trust-graph-dir) load it.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using Result = mvdc::test::CliResult;

const fs::path kPlugin = fs::canonical(EXAMPLE_PLUGIN_PATH);
const std::string kExample = "examples/plugins/deadband_admittance.yaml";

// Every test starts from an environment that trusts nothing.
class CliPluginTrust : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("MVDC_PLUGIN_PATH");
    unsetenv("MVDC_TRUSTED_DIRS");
  }
  void TearDown() override { SetUp(); }
};

Result run(const std::string& arguments) { return mvdc::test::run_cli(arguments); }

// The example graph, its `plugins:` line (line 10; the entry at column 11) replaced by `entry`.
std::string copy_of_the_example(const mvdc::test::TempDir& dir, const std::string& entry) {
  std::ifstream in(mvdc::test::source_path(kExample));
  std::ofstream out(dir / "deadband.yaml");
  for (std::string line; std::getline(in, line);)
    out << (line.starts_with("plugins:") ? "plugins: [" + entry + "]" : line) << '\n';
  return dir / "deadband.yaml";
}

std::string how_to_trust(const fs::path& dir) {
  return "; to load it, trust its directory: --trust " + dir.string() + " or MVDC_TRUSTED_DIRS=" + dir.string() +
         " (the graph's own directory: --trust-graph-dir)";
}

TEST_F(CliPluginTrust, AnUntrustedCopyIsRefusedWithALocatedError) {
  mvdc::test::TempDir dir;
  const std::string copy = copy_of_the_example(dir, kPlugin.string());
  for (const char* command : {"validate", "graph"}) {
    const Result r = run(std::string(command) + " " + copy);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.output, copy + ":10:11: error: plugins[0]: plugin '" + kPlugin.string() +
                            "' is not in a trusted directory" + how_to_trust(kPlugin.parent_path()) + "\n" + copy +
                            ":24:15: error: nodes.admittance.virtual_forces[0].type: unknown virtual force type "
                            "'deadband_external_force'; valid types: delayed_external_force, force_error_integral, "
                            "proximity\n")
        << command;
  }
}

// A trusted plugin whose factory makes nothing and says nothing: a located error at the force's
// `type`, exit status 2, for the commands that build the graph (no force silently left out).
TEST_F(CliPluginTrust, AFactoryThatMakesNothingIsALocatedError) {
  mvdc::test::TempDir dir;
  const fs::path plugin = fs::canonical(NULL_FACTORY_PLUGIN_PATH);
  const std::string graph = dir / "g.yaml";
  std::ofstream(graph) << "axes: [z]\nplugins: [" << plugin.string() << "]\nnodes:\n"
                       << "  target: {type: target, position: [0]}\n"
                       << "  layer:\n    type: virtual_dynamics\n    reference: target\n    mass: 1\n"
                       << "    stiffness: 100\n    damping_ratio: 1\n    virtual_forces:\n"
                       << "      - {type: null_force}\n"
                       << "  impedance: {type: impedance, reference: layer, stiffness: 100, damping: 20}\n";
  for (const char* command : {"validate", "graph"}) {
    const Result r = run(std::string(command) + " --trust " + plugin.parent_path().string() + " " + graph);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.output, graph +
                            ":12:16: error: nodes.layer.virtual_forces[0].type: the virtual force type 'null_force' "
                            "made nothing and reported no error (a defect of its factory)\n")
        << command;
  }
}

TEST_F(CliPluginTrust, TheShippedExampleNamesItsPlugin) {
  const Result unfound = run("validate " + kExample);
  EXPECT_EQ(unfound.status, 2);
  EXPECT_NE(unfound.output.find(kExample + ":10:11: error: plugins[0]: plugin 'deadband_external_force' not found: no "
                                           "deadband_external_force.so in the plugin search path ("),
            std::string::npos)
      << unfound.output;
  setenv("MVDC_PLUGIN_PATH", kPlugin.parent_path().c_str(), 1);
  const Result r = run("validate " + kExample);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, kExample + ": ok (graph, 3 nodes)\n");
}

TEST_F(CliPluginTrust, NoPluginsChecksTheRestAndWarnsOfThePluginTypes) {
  mvdc::test::TempDir dir;
  const std::string copy = copy_of_the_example(dir, kPlugin.string());
  const std::string note = copy +
                           ":24:15: warning: nodes.admittance.virtual_forces[0].type: virtual force type "
                           "'deadband_external_force' is provided by plugin " +
                           kPlugin.string() + ", not loaded\n";
  const Result v = run("validate --no-plugins " + copy);
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_EQ(v.output, note + copy + ": ok without its plugins (graph; 1 type of plugins not loaded, not checked)\n");
  const Result g = run("graph --no-plugins " + copy);
  EXPECT_EQ(g.status, 0) << g.output;
  EXPECT_EQ(g.output, note + copy + ": not built: 1 type of plugins not loaded\n");
  // an error elsewhere is still found
  const Result bad = run("validate --no-plugins --set nodes.admittance.mass=-1 " + copy);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("nodes.admittance.mass: must be positive, found -1"), std::string::npos) << bad.output;
  // reference never loads a library: the same text with the flag
  EXPECT_EQ(run("reference --no-plugins").output, run("reference").output);
}

TEST_F(CliPluginTrust, TheTrustedWaysLoadIt) {
  mvdc::test::TempDir dir;
  const std::string copy = copy_of_the_example(dir, kPlugin.string());
  const std::string ok = copy + ": ok (graph, 3 nodes)\n";
  EXPECT_EQ(run("validate --trust " + kPlugin.parent_path().string() + " " + copy).output, ok);
  setenv("MVDC_TRUSTED_DIRS", ("/nonexistent:" + kPlugin.parent_path().string()).c_str(), 1);
  EXPECT_EQ(run("validate " + copy).output, ok);
  unsetenv("MVDC_TRUSTED_DIRS");
  // the graph's own directory, only with --trust-graph-dir
  fs::copy_file(kPlugin, dir.path / "deadband_external_force.so");
  const std::string beside = copy_of_the_example(dir, "deadband_external_force.so");
  EXPECT_EQ(run("validate " + beside).status, 2);
  EXPECT_EQ(run("validate --trust-graph-dir " + beside).output, beside + ": ok (graph, 3 nodes)\n");
}

TEST_F(CliPluginTrust, GraphPrintsTheFileOfEachPlugin) {
  setenv("MVDC_PLUGIN_PATH", kPlugin.parent_path().c_str(), 1);
  const Result r = run("graph " + kExample);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.substr(0, r.output.find("evaluation order:")),
            "graph " + kExample + "\naxes: [x, z]\ncontrol_period: 0.001 s\nplugin: " + kPlugin.string() + "\n");
}

}  // namespace

// A run's effective.yaml names the plugin a graph gives by a relative path (relative to the graph
// file) by its absolute path, so that it loads from the run's folder: the same trust is needed, and
// the case runs again bit for bit.
TEST_F(CliPluginTrust, ARunsEffectiveYamlLoadsThePluginFromItsOwnFolder) {
  mvdc::test::TempDir dir;
  fs::create_directories(dir.path / "graph" / "lib");
  fs::copy_file(kPlugin, dir.path / "graph" / "lib" / "deadband_external_force.so");
  {
    mvdc::test::TempDir scratch;
    fs::copy_file(copy_of_the_example(scratch, "lib/deadband_external_force.so"), dir.path / "graph" / "deadband.yaml");
  }
  std::ifstream paper(mvdc::test::source_path("graphs/paper/paper_scenario.yaml"));
  std::ofstream scenario(dir / "scenario.yaml");
  for (std::string line; std::getline(paper, line);) {
    if (line.starts_with("controller:")) line = "controller: graph/deadband.yaml";
    if (line.starts_with("duration:")) line = "duration: 0.3";
    if (line.starts_with("expect:")) break;
    scenario << line << '\n';
  }
  scenario.close();
  const std::string trust = " --trust " + (dir.path / "graph" / "lib").string();
  const std::string out = (dir.path / "out").string(), again = (dir.path / "again").string();
  const Result first = run("run --no-plot " + (dir / "scenario.yaml") + " --out " + out + trust);
  ASSERT_EQ(first.status, 0) << first.output;
  const std::string effective = mvdc::test::read_text(fs::path(out) / "effective.yaml");
  const std::string absolute = (fs::canonical(dir.path) / "graph" / "lib" / "deadband_external_force.so").string();
  EXPECT_NE(effective.find("\n  plugins: [" + absolute + "]\n"), std::string::npos) << effective;
  // from the run's folder: refused without the trust, the same trace with it
  EXPECT_EQ(run("run --no-plot " + (fs::path(out) / "effective.yaml").string() + " --out " + again).status, 2);
  const Result rerun = run("run --no-plot " + (fs::path(out) / "effective.yaml").string() + " --out " + again + trust);
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  const std::string trace = mvdc::test::read_text(fs::path(out) / "default" / "trace.csv");
  EXPECT_GT(trace.size(), 10000u);  // 300 rows
  EXPECT_EQ(mvdc::test::read_text(fs::path(again) / "default" / "trace.csv"), trace);
  // and the case's own effective.yaml, from a third folder
  const Result case_rerun = run("run --no-plot " + (fs::path(out) / "default" / "effective.yaml").string() + " --out " +
                                (dir.path / "third").string() + trust);
  ASSERT_EQ(case_rerun.status, 0) << case_rerun.output;
  EXPECT_EQ(mvdc::test::read_text(dir.path / "third" / "default" / "trace.csv"), trace);
}
