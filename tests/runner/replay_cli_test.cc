// mvdc replay on the command line: every bad or truncated log of tests/runner/replay_logs/ is one
// located error (FILE:LINE), exit status 2 and nothing written; a good log replays, prints its
// comparison and honours --tolerance (docs/replay.md).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "test_paths.h"

namespace test = mvdc::test;

namespace {

const std::string kLogs = "tests/runner/replay_logs/";

test::CliResult replay(const std::string& log, const std::string& out, const std::string& more = "") {
  return test::run_cli("replay " + log + " --graph graphs/mvdfc.yaml --out " + out + more);
}

struct BadLog {
  const char* file;
  const char* message;  // after "tests/runner/replay_logs/FILE"
};

TEST(ReplayCli, EveryBadLogIsOneLocatedErrorAndWritesNothing) {
  const std::string needs =
      "replay needs t, q.<j>, dq.<j>, ee.<axis>, ee_velocity.<axis>, J.<axis>.<j> and f_sensed.<axis> or the raw "
      "wrench.fx .. wrench.tz (axes x, z) (docs/replay.md)";
  const BadLog cases[] = {
      {"empty.csv", ":1: error: empty file: the first line must name the columns"},
      {"header_only.csv", ":2: error: no rows after the header"},
      {"missing_column.csv", ":1: error: missing column 'ee_velocity.z'; "},
      {"missing_force.csv", ":1: error: missing column 'f_sensed.x'; "},
      {"no_robot_state.csv",
       ":1: error: no robot state columns (q.<j>, dq.<j>, J.<axis>.<j>): a trace.csv has them when its scenario runs "
       "with `outputs.robot_state: true` (mvdc run --set outputs.robot_state=true); "},
      {"truncated_row.csv", ":4: error: 9 fields, but the header names 17 columns (a truncated row?)"},
      {"too_many_fields.csv", ":3: error: 18 fields, but the header names 17 columns"},
      {"empty_line.csv", ":3: error: empty line (the header names 17 columns)"},
      {"not_a_number.csv", ":3: error: column 'q.1': 'abc' is not a number"},
      {"nonfinite_t.csv",
       ":3: error: column 't': 'nan' is not finite (t, the robot state and the recorded commands must be)"},
      {"nonfinite_state.csv",
       ":4: error: column 'q.1': 'inf' is not finite (t, the robot state and the recorded commands must be)"},
      {"t_not_increasing.csv", ":4: error: t = 0.001 s does not increase (the row before has t = 0.001 s)"},
      {"t_off_period.csv",
       ":4: error: t = 0.0025 s, expected 0.002 s: the rows must be one control period (0.001 s, the graph's) apart"},
      {"joint_count.csv", ":1: error: the joint columns disagree: 2 q.<j> columns, but 3 dq.<j> columns"},
      {"repeated_name.csv", ":1: error: column 'ee.x' is named twice (columns 6 and 8)"},
  };
  for (const BadLog& c : cases) {
    test::TempDir dir;
    const test::CliResult r = replay(kLogs + c.file, dir / "out");
    std::string expected = kLogs + c.file + c.message;
    if (expected.back() == ' ') expected += needs;
    EXPECT_EQ(r.status, 2) << c.file << ": " << r.output;
    EXPECT_EQ(r.output, expected + "\n") << c.file;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.file;
  }
}

TEST(ReplayCli, MissingLogAndDirectory) {
  test::TempDir dir;
  test::CliResult r = replay("no/such.csv", dir / "out");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "no/such.csv: error: cannot open file\n");
  r = replay("tests/runner/replay_logs", dir / "out");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "tests/runner/replay_logs: error: is a directory, not a CSV file\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(ReplayCli, AGoodLogReplaysAndIsCompared) {
  test::TempDir dir;
  const test::CliResult r = replay(kLogs + "good.csv", dir / "out");
  ASSERT_EQ(r.status, 0) << r.output;
  // the hand-written log records zero torque; the graph commands the impedance's J^T F at the log's state
  EXPECT_NE(r.output.find("replay: 3 steps; largest |tau - tau_log| = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("replay.csv in " + (dir / "out") + "\n"), std::string::npos) << r.output;
  const std::string csv = test::read_text(dir / "out/replay.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "t,tau.1,tau.2,f_sensed.x,f_sensed.z,target.x,target.z,force_control.x,force_control.z,admittance.x,admittance.z,"
      "force_control.force_error_integral.x,force_control.force_error_integral.z,"
      "admittance.delayed_external_force.x,admittance.delayed_external_force.z,"
      "force_control.force_error_integral.integral.x,force_control.force_error_integral.integral.z,"
      "force_control.force_error_integral.active.x,force_control.force_error_integral.active.z,"
      "force_control.force_error_integral.desired.x,force_control.force_error_integral.desired.z,f_cmd.x,f_cmd.z,"
      "faults,limits");
}

TEST(ReplayCli, ByteOrderMarkCrlfSpacesAndPlusSignsReadAlike) {
  // good_crlf_bom.csv is good.csv with a UTF-8 BOM, CRLF line ends, spaces around row 1's fields, +0.5
  test::TempDir dir;
  ASSERT_EQ(replay(kLogs + "good.csv", dir / "a").status, 0);
  const test::CliResult r = replay(kLogs + "good_crlf_bom.csv", dir / "b");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(test::read_text(dir / "b/replay.csv"), test::read_text(dir / "a/replay.csv"));
}

TEST(ReplayCli, ForceFieldsMayBeInfiniteOrNaN) {
  // they are data: the controller reports a bad force signal (fault bit 4) and holds
  test::TempDir dir;
  const test::CliResult r = replay(kLogs + "nan_force.csv", dir / "out");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("replay: 3 steps (2 with faults); "), std::string::npos) << r.output;
}

TEST(ReplayCli, ToleranceExitsOneWhenExceeded) {
  test::TempDir dir;
  test::CliResult r = replay(kLogs + "good.csv", dir / "a", " --tolerance 0");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("exceeds --tolerance 0"), std::string::npos) << r.output;
  r = replay(kLogs + "good.csv", dir / "b", " --tolerance 1e6");
  EXPECT_EQ(r.status, 0) << r.output;
  // without recorded commands there is nothing to compare: bad input
  r = replay(kLogs + "no_tau.csv", dir / "c", " --tolerance 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, kLogs +
                          "no_tau.csv:1: error: --tolerance needs the recorded commands, tau.<j> or q_cmd.<j>: the "
                          "log has neither\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

TEST(ReplayCli, DefaultOutputIsReplayBesideTheLog) {
  test::TempDir dir;
  std::filesystem::copy_file(kLogs + "good.csv", dir / "log.csv");
  const test::CliResult r = test::run_cli("replay " + (dir / "log.csv") + " --graph graphs/mvdfc.yaml");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "replay/replay.csv"));
}

TEST(ReplayCli, AScenarioWithSeveralCasesNeedsCase) {
  test::TempDir dir;
  test::CliResult r =
      test::run_cli("replay " + kLogs + "good.csv --graph graphs/paper/damping_sweep.yaml --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.output,
      "graphs/paper/damping_sweep.yaml: error: 4 cases (zeta_1, zeta_2, zeta_3, zeta_4): choose one with --case\n");
  r = test::run_cli("replay " + kLogs + "good.csv --graph graphs/paper/damping_sweep.yaml --case zeta_3 --out " +
                    (dir / "out"));
  EXPECT_EQ(r.status, 0) << r.output;
  r = test::run_cli("replay " + kLogs + "good.csv --graph graphs/mvdfc.yaml --case zeta_3 --out " + (dir / "x"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "graphs/mvdfc.yaml: error: a graph file has no cases (--case is for a scenario file)\n");
}

TEST(ReplayCli, ARunsTraceReplaysThroughItsGraphScenarioOrEffectiveYaml) {
  // mvdc run with the robot state traced, then mvdc replay of its trace.csv three ways: the
  // scenario and its case, the case's effective.yaml, the default output folder
  test::TempDir dir;
  test::CliResult r = test::run_cli(
      "run graphs/paper/damping_sweep.yaml --case zeta_2 --no-plot --set duration=0.3 "
      "--set outputs.robot_state=true --out " +
      (dir / "run"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string trace = dir / "run/zeta_2/trace.csv";
  const std::string same = "replay: 300 steps; largest |tau - tau_log| = 0 N*m (joint 1, t = 0.000 s)\n";
  r = test::run_cli("replay " + trace +
                    " --graph graphs/paper/damping_sweep.yaml --case zeta_2 --tolerance 1e-9 --out " + (dir / "a"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, same + "replay.csv in " + (dir / "a") + "\n");
  r = test::run_cli("replay " + trace + " --graph " + (dir / "run/zeta_2/effective.yaml") + " --tolerance 1e-9");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, same + "replay.csv in " + (dir / "run/zeta_2/replay") + "\n");
  // another case's graph (zeta = 1) does not command the same torques
  r = test::run_cli("replay " + trace +
                    " --graph graphs/paper/damping_sweep.yaml --case zeta_1 --tolerance 1e-9 --out " + (dir / "b"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("exceeds --tolerance 1e-09"), std::string::npos) << r.output;
}

TEST(ReplayCli, AScenarioWithSetEventsWarnsThatTheyAreNotReplayed) {
  test::TempDir dir;
  const test::CliResult r = test::run_cli(
      "replay " + kLogs + "good.csv --graph graphs/tasks/retune.yaml --case ramped --out " + (dir / "out"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("graphs/tasks/retune.yaml: warning: case ramped: its set: events (the first at t = 2 s) are "
                          "not in a log: replay does not apply them\n"),
            std::string::npos)
      << r.output;
}

TEST(ReplayCli, AnOrientationHoldNeedsTheOrientationColumns) {
  // graphs/panda_mvdfc.yaml holds the tool's orientation: a log without orientation.* cannot start it
  test::TempDir dir;
  const test::CliResult r = test::run_cli(
      "replay " + kLogs + "panda_no_orientation.csv --graph graphs/panda_mvdfc.yaml --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output,
            kLogs +
                "panda_no_orientation.csv:2: error: the controller cannot start at the first row: the "
                "impedance node holds the orientation, but the robot state has no orientation (docs/replay.md: "
                "what a log carries)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace

TEST(ReplayCli, ALogOfARotatedTaskFrameThroughAWorldFrameGraphIsConvertedWithAWarning) {
  // issue 30, item 2: before, the task-frame ee.* were read as the world's, silently (exit 0)
  test::TempDir dir;
  test::CliResult r = test::run_cli(
      "run graphs/tasks/inclined.yaml --no-plot --set duration=0.05 "
      "--set outputs.robot_state=true --out " +
      (dir / "run"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string trace = dir / "run/default/trace.csv";
  r = replay(trace, dir / "out");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.substr(0, r.output.find('\n') + 1),
            trace +
                ":2: warning: the log was recorded in a rotated task frame (its ee.x = 0.640856 m, ee_world.x = "
                "0.517101 m) and the graph has none: replay reads the world frame's ee_world.*, "
                "ee_velocity_world.*, f_sensed_world.*\n");
  // through its own graph at another angle: refused, nothing written
  r = test::run_cli("replay " + trace +
                    " --graph graphs/tasks/inclined.yaml --set controller.task_frame.rotation_angle=10 --out " +
                    (dir / "other"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(trace + ":2: error: the log was recorded in another task frame than the graph's"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "other"));
}
