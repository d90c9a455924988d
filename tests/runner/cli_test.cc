// The mvdc command: exit status 2 and file:line:col on bad input, nothing written.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "run_cli.h"
#include "test_paths.h"

namespace test = mvdc::test;

namespace {

using Result = mvdc::test::CliResult;

Result run(const std::string& arguments, const std::string& redirect = "2>&1") {
  return mvdc::test::run_cli(arguments, redirect);
}

TEST(Cli, ValidateAcceptsEveryShippedGraphAndScenario) {
  for (const char* file :
       {"graphs/mvdfc.yaml", "graphs/series_admittance_impedance.yaml", "graphs/mvdfc_proximity.yaml",
        "graphs/paper/paper_scenario.yaml", "graphs/paper/damping_sweep.yaml"}) {
    const Result r = run(std::string("validate ") + file);
    EXPECT_EQ(r.status, 0) << file << ": " << r.output;
  }
}

TEST(Cli, BadInputExitsTwoWithPositions) {
  const Result r = run("validate tests/runner/bad_scenarios/negative_duration.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output,
            "tests/runner/bad_scenarios/negative_duration.yaml:1:11: error: duration: must be positive, found -1\n");
}

TEST(Cli, TraceEveryMustBePositive) {
  mvdc::test::TempDir dir;
  const Result r = run("run graphs/paper/paper_scenario.yaml --set outputs.trace_every=0 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("outputs.trace_every: must be positive, found 0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, RunWithABadSetWritesNothing) {
  mvdc::test::TempDir dir;
  const Result r =
      run("run graphs/paper/paper_scenario.yaml --set controller.nodes.impedance.stiffness=-1 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nodes.impedance.stiffness: must be non-negative, found -1"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, RunWritesEveryOutput) {
  mvdc::test::TempDir dir;
  const Result r = run("run graphs/paper/paper_scenario.yaml --set duration=0.3 --no-plot --out " + (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"out/effective.yaml", "out/summary.csv", "out/default/trace.csv", "out/default/summary.json",
                        "out/default/effective.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
}

// A rerun into the folder of an earlier run clears what that run wrote: its plots (this run draws
// none) and the folder of a case it no longer has; a file of the user's own stays.
TEST(Cli, RerunClearsTheEarlierRunsOutputs) {
  namespace fs = std::filesystem;
  mvdc::test::TempDir dir;
  Result r =
      run("run graphs/paper/damping_sweep.yaml --case zeta_1 --case zeta_2 --set duration=0.05 --no-plot --out " +
          (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"out/comparison.png", "out/zeta_1/trace.png", "out/zeta_1/path.png", "out/zeta_2/trace.png",
                        "out/summary.partial.csv", "out/notes.txt", "out/zeta_2/notes.txt"})
    std::fclose(std::fopen((dir / f).c_str(), "w"));
  fs::create_directories(dir / "out/old_case");
  for (const char* f : {"out/old_case/effective.yaml", "out/old_case/summary.json", "out/old_case/trace.csv"})
    std::fclose(std::fopen((dir / f).c_str(), "w"));
  fs::create_directories(dir / "out/mine");  // no effective.yaml: not a case folder
  std::fclose(std::fopen((dir / "out/mine/trace.csv").c_str(), "w"));

  r = run("run graphs/paper/damping_sweep.yaml --case zeta_1 --set duration=0.05 --no-plot --out " + (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* gone :
       {"out/comparison.png", "out/zeta_1/trace.png", "out/zeta_1/path.png", "out/summary.partial.csv", "out/old_case",
        "out/zeta_2/trace.png", "out/zeta_2/summary.json", "out/zeta_2/trace.csv", "out/zeta_2/effective.yaml"})
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  for (const char* kept : {"out/notes.txt", "out/zeta_2/notes.txt", "out/mine/trace.csv", "out/summary.csv",
                           "out/zeta_1/trace.csv", "out/zeta_1/summary.json", "out/zeta_1/effective.yaml"})
    EXPECT_TRUE(fs::exists(dir / kept)) << kept;
  const std::string summary = test::read_text(dir / "out/summary.csv");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 2);  // the header and zeta_1
}

TEST(Cli, UnwritableOutputFailsBeforeAnyRun) {
  const Result r = run("run graphs/paper/paper_scenario.yaml --out /proc/mvdc-cannot-write");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot create output directory '/proc/mvdc-cannot-write'"), std::string::npos) << r.output;
}

// --- one way of reporting every problem (issue 18) ---------------------------------------------

// stderr only, to check that warnings go there
Result run_stderr(const std::string& arguments) { return run(arguments, "2>&1 >/dev/null"); }
Result run_stdout(const std::string& arguments) { return run(arguments, "2>/dev/null"); }

TEST(Cli, MissingFileAndDirectoryAreReportedAlikeByEveryCommand) {
  for (const char* command : {"validate", "graph", "run", "analyze"}) {
    Result r = run(std::string(command) + " no/such.yaml");
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.output, "no/such.yaml: error: cannot open file\n") << command;
    r = run(std::string(command) + " graphs");
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.output, "graphs: error: is a directory, not a YAML file\n") << command;
  }
  mvdc::test::TempDir dir;
  const Result r = run("sweep graphs --param duration=1 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "graphs: error: is a directory, not a YAML file\n");
}

TEST(Cli, ControllerThatIsADirectoryGivesOneError) {
  const Result r = run("validate tests/runner/bad_scenarios/controller_is_directory.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, test::read_text("tests/runner/bad_scenarios/controller_is_directory.expected"));
}

TEST(Cli, MissingControllerFileGivesOneError) {
  const Result r = run("validate tests/runner/bad_scenarios/missing_controller_file.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, test::read_text("tests/runner/bad_scenarios/missing_controller_file.expected"));
}

TEST(Cli, SetControllerToAWrongPathGivesOneError) {
  mvdc::test::TempDir dir;
  const Result r = run("run graphs/paper/paper_scenario.yaml --set controller=../nope.yaml --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output,
            "--set controller=../nope.yaml:1:12: error: controller: graphs/paper/../nope.yaml: cannot open file\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, UnknownCaseSuggestsTheClosest) {
  mvdc::test::TempDir dir;
  const Result r = run("run graphs/paper/damping_sweep.yaml --case zeta2 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.output,
      "graphs/paper/damping_sweep.yaml: error: cases: unknown case 'zeta2' (did you mean 'zeta_2'?); cases: zeta_1, "
      "zeta_2, zeta_3, zeta_4\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, ParamErrorsAreReportedAsParam) {
  mvdc::test::TempDir dir;
  const Result r =
      run("sweep graphs/paper/paper_scenario.yaml --param sensors.force.dead_tim=0.01,0.02 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.output,
      "--param sensors.force.dead_tim=0.01,0.02:1:24: error: sensors.force.dead_tim: unknown key 'dead_tim' (did you "
      "mean 'dead_time'?); valid keys: cutoff_frequency, dead_time, noise_std, sample, seed, time_constant\n");
}

TEST(Cli, DelayStepMustBeAMultipleOfTheControlPeriod) {
  mvdc::test::TempDir dir;
  const Result r =
      run("stability-map graphs/paper/paper_scenario.yaml --param controller.nodes.admittance.damping_ratio=2,3 "
          "--delay 0:0.01:0.0015 --out " +
          (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.output,
      "--delay 0:0.01:0.0015:1:1: error: 0.0015 s is not a multiple of the control period 0.001 s: FROM and STEP must "
      "be multiples of it\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, AHugeStabilityMapIsRefusedUpFront) {
  mvdc::test::TempDir dir;
  const Result r = run(
      "stability-map graphs/paper/paper_scenario.yaml --param controller.nodes.admittance.damping_ratio=1,2,3,4,5,6,7,8,9,10,11 "
      "--delay 0:9.999:0.001 --out " +
      (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.output,
      "--param controller.nodes.admittance.damping_ratio=1,2,3,4,5,6,7,8,9,10,11:1:1: error: 11 values x 10000 dead times = "
      "1.1e+05 cells; a map has at most 100000 (each cell is loaded and validated before the first is simulated)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, GraphOnAScenarioSaysSo) {
  const Result r = run("graph graphs/paper/paper_scenario.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output,
            "graphs/paper/paper_scenario.yaml:31:1: error: a scenario, not a controller graph: its controller is "
            "../mvdfc.yaml (relative to the scenario's folder); give that graph file here\n");
}

// a file of the wrong kind gets one error naming what it is, not one per key the other kind misses
TEST(Cli, ACommandGivenTheWrongKindOfFileSaysWhichKindItIs) {
  const std::string graph_as_scenario =
      "graphs/mvdfc.yaml:11:1: error: a controller graph, not a scenario: a scenario names this graph as its "
      "`controller:` beside a `robot:` and an `environment:` (docs/scenarios.md); mvdc validate and mvdc graph read "
      "a graph file\n";
  const std::string out = (std::filesystem::temp_directory_path() / "mvdc_wrong_kind_run").string();
  const Result r = run("run graphs/mvdfc.yaml --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, graph_as_scenario);
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing written
  for (const char* command : {"test", "analyze"}) {
    const Result other = run(std::string(command) + " graphs/mvdfc.yaml");
    EXPECT_EQ(other.status, 2) << command;
    EXPECT_EQ(other.output, graph_as_scenario) << command;
  }
  const Result sweep = run("sweep graphs/mvdfc.yaml --param nodes.force_control.stiffness=1,2 --out /nonexistent/x");
  EXPECT_EQ(sweep.status, 2);
  EXPECT_EQ(sweep.output, graph_as_scenario);

  const Result rt = run("rt-check graphs/paper/paper_scenario.yaml --seconds 0.1");
  EXPECT_EQ(rt.status, 2);
  EXPECT_EQ(rt.output,
            "graphs/paper/paper_scenario.yaml:31:1: error: a scenario, not a controller graph: its controller is "
            "../mvdfc.yaml (relative to the scenario's folder); give that graph file here\n");

  const Result design_graph = run("design graphs/mvdfc.yaml");
  EXPECT_EQ(design_graph.status, 2);
  EXPECT_EQ(design_graph.output,
            "graphs/mvdfc.yaml:8:1: error: a controller graph, not a design spec: a spec names a scenario as "
            "`scenario:` beside its `parameters:`, `requirements:` and `objective:` (docs/design.md)\n");
  const Result design_scenario = run("design graphs/paper/paper_scenario.yaml");
  EXPECT_EQ(design_scenario.status, 2);
  EXPECT_EQ(design_scenario.output,
            "graphs/paper/paper_scenario.yaml:4:1: error: a scenario, not a design spec: a spec names its scenario "
            "as `scenario:` beside its `parameters:`, `requirements:` and `objective:` (docs/design.md)\n");
}

TEST(Cli, VersionPrintsTheVersionAndThePluginAbi) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, "mvdc 0.1.0 (plugin ABI 5)\n");
  // `--version` alone answers before the command line is set up; with more arguments CLI11 answers
  const Result parsed = run("--version validate graphs/mvdfc.yaml");
  EXPECT_EQ(parsed.status, 0);
  EXPECT_EQ(parsed.output, r.output);
}

TEST(Cli, ValidateRejectsWhatRunWouldReject) {
  for (const char* name :
       {"unreachable_tool_position", "safety_torque_size", "huge_duration", "unreachable_in_second_case"}) {
    const std::string file = std::string("tests/runner/bad_scenarios/") + name;
    Result r = run("validate " + file + ".yaml");
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(r.output, test::read_text(file + ".expected")) << name;
    mvdc::test::TempDir dir;
    r = run("run " + file + ".yaml --out " + (dir / "out"));
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(r.output, test::read_text(file + ".expected")) << name;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << name;
  }
}

TEST(Cli, WarningsGoToStderrAndWerrorMakesThemErrors) {
  const std::string file = "tests/runner/warning_scenarios/event_after_end.yaml";
  const std::string warning = test::read_text("tests/runner/warning_scenarios/event_after_end.expected");
  Result r = run_stderr("validate " + file);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, warning);
  r = run_stdout("validate " + file);
  EXPECT_EQ(r.output, file + ": ok (scenario, 1 case, 1 warning)\n");
  r = run("validate --werror " + file);
  EXPECT_EQ(r.status, 2);
  std::string as_error = warning;
  as_error.replace(as_error.find(": warning: "), 11, ": error: ");
  EXPECT_EQ(r.output, as_error);
  mvdc::test::TempDir dir;
  r = run("run --werror " + file + " --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, as_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  r = run("sweep --werror " + file + " --param duration=1,2.5 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, as_error);
}

// A graph file's warnings too (issue 32: a graph with sensor: but no safety:), on stderr, located.
TEST(Cli, ValidateWarnsOnAHardwareGraphWithoutSafety) {
  mvdc::test::TempDir dir;
  const std::string file = dir / "hw.yaml";
  std::ofstream(file) << "axes: [z]\ncontrol_period: 0.001\nsensor: {sign: environment_on_tool}\nnodes:\n"
                         "  t: {type: target, position: [0]}\n"
                         "  i: {type: impedance, reference: t, stiffness: 100, damping_ratio: 1}\n";
  const std::string warning = file +
                              ":3:9: warning: sensor: a graph for hardware (it reads a wrist sensor) without a safety: "
                              "section: no torque, torque-rate or force-age limit acts; add one (docs/hardware.md, "
                              "\"Safety values\")\n";
  Result r = run_stderr("validate " + file);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, warning);
  r = run_stdout("validate " + file);
  EXPECT_EQ(r.output, file + ": ok (graph, 2 nodes, 1 warning)\n");
  r = run("validate --werror " + file);
  EXPECT_EQ(r.status, 2);
  std::string as_error = warning;
  as_error.replace(as_error.find(": warning: "), 11, ": error: ");
  EXPECT_EQ(r.output, as_error);
}

TEST(Cli, AFailedCaseKeepsTheFinishedCases) {
  mvdc::test::TempDir dir;
  // zeta_2's folder cannot be created: a file is in its place
  std::filesystem::create_directories(dir / "out");
  {
    std::FILE* f = std::fopen((dir / "out/zeta_2").c_str(), "w");
    std::fputs("in the way\n", f);
    std::fclose(f);
  }
  const Result r = run(
      "run graphs/paper/damping_sweep.yaml --case zeta_1 --case zeta_2 --case zeta_3 --set duration=0.05 --no-plot --out " +
      (dir / "out"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("mvdc: error: case zeta_2: "), std::string::npos) << r.output;
  EXPECT_NE(
      r.output.find("mvdc: 1 of 3 cases failed; the 2 finished cases are in " + (dir / "out/summary.partial.csv")),
      std::string::npos)
      << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/zeta_1/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/zeta_3/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/summary.csv"));
  const std::string partial = test::read_text(dir / "out/summary.partial.csv");
  EXPECT_NE(partial.find("\n0,zeta_1,"), std::string::npos) << partial;
  EXPECT_NE(partial.find("\n1,zeta_3,"), std::string::npos) << partial;
}

// `mvdc run --jobs N`: the cases run concurrently, and nothing a user reads depends on N
TEST(Cli, RunGivesTheSameOutputsForAnyJobCount) {
  mvdc::test::TempDir dir;
  const std::string common = "run graphs/paper/damping_sweep.yaml --set duration=0.4 --no-plot --out ";
  const Result serial = run_stdout(common + (dir / "j1") + " --jobs 1");
  const Result parallel = run_stdout(common + (dir / "j3") + " -j 3");
  ASSERT_EQ(serial.status, 0) << serial.output;
  ASSERT_EQ(parallel.status, 0) << parallel.output;
  const auto table = [](const std::string& out) { return out.substr(0, out.find("outputs in ")); };
  EXPECT_EQ(table(parallel.output), table(serial.output));
  EXPECT_NE(table(serial.output).find("\nzeta_1 "), std::string::npos) << serial.output;
  EXPECT_LT(serial.output.find("\nzeta_1 "), serial.output.find("\nzeta_4 ")) << serial.output;
  for (const char* f : {"summary.csv", "zeta_1/trace.csv", "zeta_2/trace.csv", "zeta_3/trace.csv", "zeta_4/trace.csv",
                        "zeta_1/summary.json", "zeta_4/summary.json", "effective.yaml"}) {
    SCOPED_TRACE(f);
    const std::string a = test::read_text(dir / (std::string("j1/") + f));
    const std::string b = test::read_text(dir / (std::string("j3/") + f));
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == b);
  }
}

TEST(Cli, RunJobsMustBeAtLeastOne) {
  mvdc::test::TempDir dir;
  const Result r = run("run graphs/paper/paper_scenario.yaml --jobs 0 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--jobs: Value 0 not in range 1 to 256"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// `mvdc stability-map --simulate --jobs N`: the cells run on sim::run_ordered_jobs, each cell's
// verdict in its own row whatever thread ran it, the progress counted in cell order
TEST(Cli, StabilityMapGivesTheSameCellsForAnyJobCount) {
  mvdc::test::TempDir dir;
  const std::string common =
      "stability-map graphs/paper/contact_loss.yaml --param case=zeta2_1,zeta2_4 --delay 0:0.04:0.01 --simulate --out ";
  const Result serial = run(common + (dir / "j1") + " --jobs 1");
  const Result parallel = run(common + (dir / "j3") + " --jobs 3");
  ASSERT_EQ(serial.status, 0) << serial.output;
  ASSERT_EQ(parallel.status, 0) << parallel.output;
  const std::string csv = test::read_text(dir / "j1/stability_map.csv");
  EXPECT_TRUE(csv == test::read_text(dir / "j3/stability_map.csv"));
  // the simulated boundaries: zeta2_1 between 10 and 20 ms, zeta2_4 between 30 and 40 ms
  std::vector<std::string> verdicts;
  for (std::size_t at = csv.find('\n'); at != std::string::npos && at + 1 < csv.size(); at = csv.find('\n', at + 1)) {
    const std::string row = csv.substr(at + 1, csv.find('\n', at + 1) - at - 1);
    EXPECT_NE(row.find(",1,envelope_growth,"), std::string::npos) << row;
    const std::size_t v = row.find(",envelope_growth,") + 17;
    verdicts.push_back(row.substr(0, row.find(',')) + " " + row.substr(v, row.find(',', v) - v));
  }
  const std::vector<std::string> expected = {
      "zeta2_1 stable", "zeta2_1 stable", "zeta2_1 unstable", "zeta2_1 unstable", "zeta2_1 unstable",
      "zeta2_4 stable", "zeta2_4 stable", "zeta2_4 stable",   "zeta2_4 stable",   "zeta2_4 unstable"};
  EXPECT_EQ(verdicts, expected) << csv;
  for (int k = 1; k <= 10; ++k) {
    SCOPED_TRACE(k);
    const std::string line = fmt::format("simulated {}/10 cells", k);
    EXPECT_NE(parallel.output.find(line), std::string::npos) << parallel.output;
    if (k > 1) {
      EXPECT_LT(parallel.output.find(fmt::format("simulated {}/10 cells", k - 1)), parallel.output.find(line));
    }
  }
}

TEST(Cli, RunTableAlignsLongCaseNames) {
  mvdc::test::TempDir dir;
  {
    std::FILE* f = std::fopen((dir / "long.yaml").c_str(), "w");
    const std::string text = test::read_text("graphs/paper/paper_scenario.yaml");
    std::fputs(text.substr(0, text.find("controller:")).c_str(), f);
    std::fprintf(f, "controller: %s\ncases:\n  a_case_with_a_rather_long_name: {}\n  b: {}\n",
                 (std::string(MVDC_SOURCE_DIR) + "/graphs/mvdfc.yaml").c_str());
    std::fclose(f);
  }
  const Result r = run_stdout("run " + (dir / "long.yaml") + " --set duration=0.05 --no-plot --out " + (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < r.output.size();) {
    const std::size_t nl = r.output.find('\n', at);
    lines.push_back(r.output.substr(at, nl - at));
    at = nl + 1;
  }
  ASSERT_GE(lines.size(), 3u) << r.output;
  // every row as long as the header: the columns line up
  EXPECT_EQ(lines[1].size(), lines[0].size()) << r.output;
  EXPECT_EQ(lines[2].size(), lines[0].size()) << r.output;
  EXPECT_EQ(lines[0].find("peak [N]"), std::string("a_case_with_a_rather_long_name").size() + 3) << r.output;
}

TEST(Cli, OneRunIsOneRun) {
  mvdc::test::TempDir dir;
  const Result r = run_stdout("sweep graphs/paper/paper_scenario.yaml --param duration=0.05 --out " + (dir / "out"));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, "1 run; summary in " + (dir / "out/summary.csv") + "\n");
}

TEST(Cli, SetIntoAnAbsentOutputsSection) {
  mvdc::test::TempDir dir;
  const Result r = run(
      "run graphs/paper/contact_loss.yaml --case zeta2_4 --set duration=0.05 --set outputs.plot=false --set outputs.trace=false "
      "--out " +
      (dir / "out"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/zeta2_4/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/zeta2_4/trace.csv"));
}

}  // namespace

// `mvdc validate` and `mvdc graph` take --set on graph files too (framework/overrides.h).
TEST(Cli, ValidateAndGraphAcceptSetOnAGraph) {
  Result r = run("graph graphs/mvdfc.yaml --set nodes.admittance.mass=3 --set safety.max_force=50");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("mass: diag(3, 3) kg"), std::string::npos) << r.output;
  r = run("validate graphs/mvdfc.yaml --set nodes.admittance.mass=3");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "graphs/mvdfc.yaml: ok (graph, 4 nodes)\n");
  // scenarios take them as `mvdc run` does
  r = run("validate graphs/paper/paper_scenario.yaml --set duration=-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "--set duration=-1:1:10: error: duration: must be positive, found -1\n");
}

TEST(Cli, ValidateAndGraphReportABadSetWithItsPosition) {
  for (const char* command : {"validate", "graph"}) {
    SCOPED_TRACE(command);
    Result r = run(std::string(command) + " graphs/mvdfc.yaml --set nodes.admittance.mass=-1");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.output,
              "--set nodes.admittance.mass=-1:1:23: error: nodes.admittance.mass: must be positive, found -1\n");
    r = run(std::string(command) + " graphs/mvdfc.yaml --set nodes.admitance.mass=1");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(
        r.output,
        "--set nodes.admitance.mass=1:1:22: error: nodes.admitance.mass: no key 'nodes.admitance' to set (did you mean 'admittance'?)\n");
    r = run(std::string(command) + " graphs/mvdfc.yaml --set nodes.admittance.mass");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.output,
              "--set nodes.admittance.mass:1:1: error: expected PATH=VALUE, e.g. sensors.force.dead_time=0.02\n");
  }
}
