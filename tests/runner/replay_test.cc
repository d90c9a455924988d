// Replay of a simulated run's trace through its own graph (issue 14): the run with
// outputs.robot_state: true, its trace.csv read as a log, the graph stepped from it. Every
// command, virtual state, force and fault bit of replay.csv equals the trace's (the controller is
// deterministic and the trace prints every double in its shortest round-trip form), so the
// largest torque difference is 0 N*m — the issue asks for 1e-9 N*m.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "scenario/scenario.h"
#include "test_paths.h"
#include "tests/support/scenario_run.h"
#include "tools/replay.h"
#include "tools/replay_log.h"

namespace mvdc::sim {
namespace {

namespace test = mvdc::test;

// A CSV of numbers as the tests read it: the header's names, then the rows.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
};

Csv read_csv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line, field;
  std::getline(in, line);
  std::stringstream header(line);
  while (std::getline(header, field, ',')) csv.columns.push_back(field);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<double> row;
    while (std::getline(s, field, ',')) row.push_back(std::strtod(field.c_str(), nullptr));
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

ScenarioOptions with_sets(std::vector<std::string> sets) {
  ScenarioOptions options;
  options.sets = parse_set_arguments(sets);
  return options;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

struct Replayed {
  ScenarioCase scenario;
  Csv trace, replayed;
  ReplayResult result;
};

// Runs case `name` of `file` with robot_state traced into `dir`, then replays its trace.csv.
Replayed run_and_replay(const test::TempDir& dir, const std::string& file, const std::string& name,
                        std::vector<std::string> sets) {
  sets.push_back("outputs.robot_state=true");
  ScenarioOptions options;
  options.sets = parse_set_arguments(sets);
  if (!name.empty()) options.cases = {name};
  Replayed out;
  out.scenario = load_scenario(test::source_path(file), options).front();
  RunOptions run;
  run.case_dir = dir / "run";
  run.write_plot = false;
  EXPECT_TRUE(run_case(out.scenario, run).completed);
  const ReplayLog log = ReplayLog::read(dir / "run/trace.csv", *out.scenario.graph);
  out.result = replay(log, out.scenario.graph, dir / "replay");
  out.trace = read_csv(dir / "run/trace.csv");
  out.replayed = read_csv(dir / "replay/replay.csv");
  return out;
}

// Every column of replay.csv is a trace.csv column with the same values, row by row.
void expect_replay_equals_trace(const Replayed& r) {
  ASSERT_EQ(r.replayed.rows.size(), r.trace.rows.size());
  for (std::size_t c = 0; c < r.replayed.columns.size(); ++c) {
    const std::string& name = r.replayed.columns[c];
    const int t = r.trace.column(name);
    ASSERT_GE(t, 0) << name;
    long differ = 0;
    for (std::size_t k = 0; k < r.trace.rows.size(); ++k)
      differ += !same(r.replayed.rows[k][c], r.trace.rows[k][static_cast<std::size_t>(t)]);
    EXPECT_EQ(differ, 0) << name;
  }
}

void expect_reproduced(const Replayed& r, long steps) {
  EXPECT_EQ(r.result.steps, steps);
  EXPECT_EQ(r.result.compared, "tau");
  EXPECT_LE(r.result.largest_difference, 1e-9);  // measured: 0 N*m on every scenario below
  ::testing::Test::RecordProperty("largest_tau_difference", test::number_text(r.result.largest_difference));
  expect_replay_equals_trace(r);
}

TEST(Replay, PaperScenarioReproducesItsTorques) {
  test::TempDir dir;
  const Replayed r = run_and_replay(dir, "graphs/paper/paper_scenario.yaml", "", {"duration=1.5"});
  expect_reproduced(r, 1500);
  EXPECT_EQ(r.result.fault_steps, 0);
  EXPECT_EQ(replay_summary(r.result), "replay: 1500 steps; largest |tau - tau_log| = 0 N*m (joint 1, t = 0.000 s)");
  // the columns, and a few values: t on the period, the virtual objects' positions, the integral
  EXPECT_EQ(r.replayed.columns.front(), "t");
  EXPECT_EQ(r.replayed.columns[1], "tau.1");
  EXPECT_EQ(r.replayed.columns[2], "tau.2");
  // the force the controller used (docs/hardware.md's checklist reads it), equal to the trace's
  EXPECT_EQ(r.replayed.columns[3], "f_sensed.x");
  EXPECT_EQ(r.replayed.columns[4], "f_sensed.z");
  EXPECT_EQ(r.replayed.columns.back(), "limits");
  EXPECT_EQ(r.replayed.rows[1000][0], 1.0);
  const auto value = [](const Csv& csv, std::size_t row, const std::string& name) {
    const int c = csv.column(name);
    EXPECT_GE(c, 0) << name;
    return c < 0 ? std::nan("") : csv.rows[row][static_cast<std::size_t>(c)];
  };
  for (std::size_t k = 0; k < r.replayed.rows.size(); k += 100) EXPECT_EQ(value(r.replayed, k, "target.z"), -0.505);
  // the torque is J^T f_cmd at the log's Jacobian (the impedance has no posture term)
  for (std::size_t k : {std::size_t{0}, std::size_t{700}, std::size_t{1499}}) {
    for (int j = 1; j <= 2; ++j) {
      const std::string n = std::to_string(j);
      const double jt_f = value(r.trace, k, "J.x." + n) * value(r.replayed, k, "f_cmd.x") +
                          value(r.trace, k, "J.z." + n) * value(r.replayed, k, "f_cmd.z");
      EXPECT_NEAR(value(r.replayed, k, "tau." + n), jt_f, 1e-12) << k;
    }
  }
  // holding 10 N: the command pushes the tool down against the workpiece's 10 N
  EXPECT_NEAR(value(r.replayed, 1499, "f_cmd.z"), -10.0, 0.05);
  EXPECT_NE(r.replayed.column("force_control.force_error_integral.integral.z"), -1);
}

TEST(Replay, PandaScenarioReproducesItsTorques) {
  test::TempDir dir;
  const Replayed r = run_and_replay(dir, "graphs/paper/panda_damping.yaml", "zeta_3", {"duration=0.5"});
  expect_reproduced(r, 500);
  // the orientation columns are there (the graph holds the tool's orientation)
  EXPECT_GE(r.trace.column("orientation.w"), 0);
  EXPECT_GE(r.trace.column("J_angular.z.7"), 0);
}

TEST(Replay, RotatedTaskFrameReproducesItsTorques) {
  // the task-frame columns ee.*, f_sensed.* are rotated; replay reads the world's
  test::TempDir dir;
  const Replayed r = run_and_replay(dir, "graphs/tasks/inclined.yaml", "", {"duration=1.0"});
  expect_reproduced(r, 1000);
  for (const char* c : {"ee_world.x", "ee_velocity_world.z", "f_sensed_world.z"}) EXPECT_GE(r.trace.column(c), 0) << c;
}

// The inclined plane (task frame 20 deg about y) run with the robot state into DIR/run: its
// trace has ee.* in the task frame and ee_world.* beside it.
ScenarioCase run_inclined(const test::TempDir& dir) {
  const ScenarioCase c = load_scenario(test::source_path("graphs/tasks/inclined.yaml"),
                                       with_sets({"duration=0.05", "outputs.robot_state=true"}))
                             .front();
  RunOptions run;
  run.case_dir = dir / "run";
  run.write_plot = false;
  EXPECT_TRUE(run_case(c, run).completed);
  return c;
}

TEST(Replay, ARotatedLogThroughAWorldFrameGraphReadsItsWorldColumnsAndWarns) {
  // before: the task-frame ee.* were read as the world's tool position (issue 30, item 2)
  test::TempDir dir;
  run_inclined(dir);
  const ScenarioCase world =
      load_scenario(test::source_path("graphs/paper/paper_scenario.yaml"), with_sets({})).front();
  const std::string trace = dir / "run/trace.csv";
  const ReplayLog log = ReplayLog::read(trace, *world.graph);
  const Csv csv = read_csv(trace);
  RobotState robot;
  robot.resize(2, 2);
  SensorSignals sensors(2);
  log.fill(0, robot, sensors);
  const std::vector<double>& first = csv.rows.front();
  EXPECT_EQ(robot.x[0], first[static_cast<std::size_t>(csv.column("ee_world.x"))]);
  EXPECT_EQ(robot.x[1], first[static_cast<std::size_t>(csv.column("ee_world.z"))]);
  EXPECT_EQ(robot.dx[1], first[static_cast<std::size_t>(csv.column("ee_velocity_world.z"))]);
  EXPECT_NE(robot.x[0], first[static_cast<std::size_t>(csv.column("ee.x"))]);
  ASSERT_EQ(log.warnings().size(), 1u);
  EXPECT_EQ(log.warnings().front(),
            trace +
                ":2: warning: the log was recorded in a rotated task frame (its ee.x = 0.640856 m, ee_world.x = "
                "0.517101 m) and the graph has none: replay reads the world frame's ee_world.*, "
                "ee_velocity_world.*, f_sensed_world.*");
}

TEST(Replay, ALogOfAnotherTaskFrameIsRefusedAtItsFirstRow) {
  test::TempDir dir;
  run_inclined(dir);
  const ScenarioCase other = load_scenario(test::source_path("graphs/tasks/inclined.yaml"),
                                           with_sets({"controller.task_frame.rotation_angle=10"}))
                                 .front();
  const std::string trace = dir / "run/trace.csv";
  std::string error = "no error";
  try {
    ReplayLog::read(trace, *other.graph);
  } catch (const LogError& e) {
    error = e.what();
  }
  EXPECT_EQ(error,
            trace +
                ":2: error: the log was recorded in another task frame than the graph's: its ee.x = 0.640856 "
                "m, but the graph's task_frame (10 deg about [0, 1, 0]) puts its ee_world.* at ee.x = 0.58791 m; "
                "replay it through a graph with the task frame it was recorded in");
  // the same log through its own graph reads without a warning
  EXPECT_TRUE(ReplayLog::read(trace, *run_inclined(dir).graph).warnings().empty());
}

TEST(Replay, ContactLossAndForceFaultsAreReproduced) {
  // a NaN force for 50 ms, a dropout that makes the force stale (max_force_age 3), then the
  // workpiece removed: the faults come from the logged force and force_sample
  test::TempDir dir;
  const Replayed r = run_and_replay(
      dir, "graphs/paper/contact_loss.yaml", "zeta2_4",
      {"duration=2.0", "controller.safety={max_force_age: 3}",
       "events=[{time: 1.0, fault: nan, sensor: force, duration: 0.05}, {time: 1.2, fault: dropout, sensor: force, "
       "duration: 0.05}, {time: 1.5, remove: workpiece}]"});
  expect_reproduced(r, 2000);
  const int faults = r.trace.column("faults");
  long fault_rows = 0;
  for (const auto& row : r.trace.rows) fault_rows += row[static_cast<std::size_t>(faults)] != 0.0;
  EXPECT_EQ(r.result.fault_steps, fault_rows);
  EXPECT_EQ(fault_rows, 50 + 47);  // every NaN period; the dropout's 50 but the first 3 (max_force_age)
}

TEST(Replay, RobotStateColumns) {
  const std::vector<std::string> planar = trace_columns(
      load_scenario(test::source_path("graphs/paper/paper_scenario.yaml"), with_sets({"outputs.robot_state=true"}))
          .front());
  const std::vector<std::string> tail(planar.end() - 10, planar.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"limits", "q.1", "q.2", "dq.1", "dq.2", "J.x.1", "J.x.2", "J.z.1", "J.z.2",
                                            "force_sample"}));
  // off by default: every existing trace keeps its columns
  const std::vector<std::string> plain =
      trace_columns(load_scenario(test::source_path("graphs/paper/paper_scenario.yaml"), with_sets({})).front());
  EXPECT_EQ(plain.back(), "limits");
  EXPECT_EQ(planar.size(), plain.size() + 9);
}

// The paper scenario run with `sets` into DIR/run, and what reading its trace.csv as a replay log
// says (the LogError's message; "no error" when it reads).
std::string replay_error_of_paper_run(const test::TempDir& dir, const std::vector<std::string>& sets) {
  const ScenarioCase c = load_scenario(test::source_path("graphs/paper/paper_scenario.yaml"), with_sets(sets)).front();
  RunOptions run;
  run.case_dir = dir / "run";
  run.write_plot = false;
  run_case(c, run);
  try {
    ReplayLog::read(dir / "run/trace.csv", *c.graph);
  } catch (const LogError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Replay, ATraceWithoutTheRobotStateSaysHowToGetIt) {
  test::TempDir dir;
  EXPECT_EQ(replay_error_of_paper_run(dir, {"duration=0.01"}),
            (dir / "run/trace.csv") +
                ":1: error: no robot state columns (q.<j>, dq.<j>, J.<axis>.<j>): a trace.csv has them when its "
                "scenario runs with `outputs.robot_state: true` (mvdc run --set outputs.robot_state=true); replay "
                "needs t, q.<j>, dq.<j>, ee.<axis>, ee_velocity.<axis>, J.<axis>.<j> and f_sensed.<axis> or the raw "
                "wrench.fx .. wrench.tz (axes x, z) (docs/replay.md)");
}

TEST(Replay, TraceEveryNIsNotAtThePeriod) {
  test::TempDir dir;
  EXPECT_EQ(replay_error_of_paper_run(dir, {"duration=0.01", "outputs.trace_every=2", "outputs.robot_state=true"}),
            (dir / "run/trace.csv") +
                ":3: error: t = 0.002 s, expected 0.001 s: the rows must be one control period (0.001 s, the "
                "graph's) apart");
}

}  // namespace
}  // namespace mvdc::sim
