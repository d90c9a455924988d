// Margins where they matter: the located warnings of a dead time beyond (or within 20 % of) the
// predicted margin and of a set: retune that brings the margin there, from the library and the CLI.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "analysis/margin_warnings.h"
#include "tests/runner/test_paths.h"

namespace mvdc::analysis {
namespace {

using test::source_path;

std::vector<Diagnostic> warnings_of(const std::string& file, const std::string& c,
                                    const std::vector<std::string>& sets = {}) {
  const sim::ScenarioOptions o{parse_set_arguments(sets), {c}};
  return margin_warnings(sim::load_scenario(file, o).front(), o.sets);
}

TEST(MarginWarnings, RetuneThatBringsTheMarginNearTheDeadTimeWarnsAtItsEvent) {
  const std::string file = source_path("graphs/tasks/retune.yaml");
  for (const char* c : {"instant", "ramped"}) {
    const auto w = warnings_of(file, c);
    ASSERT_EQ(w.size(), 1u) << c;  // before it: 10 ms against 22.38 ms, no warning
    EXPECT_TRUE(w[0].warning);
    EXPECT_EQ(w[0].to_string(),
              file + ":37:7: warning: events[0].set: case " + c +
                  ": this retune at t = 2 s takes the predicted delay margin from 22.38 ms to 12.20 ms: the loop "
                  "dead time 10.00 ms is within 20 % of the predicted delay margin 12.20 ms (mvdc analyze with its "
                  "values as --set)");
  }
  // the same retune at a dead time of 5 ms leaves room (5 < 0.8 * 12.2): no warning
  EXPECT_TRUE(warnings_of(file, "instant", {"sensors.force.dead_time=0.005"}).empty());
}

TEST(MarginWarnings, DeadTimeBeyondOrNearTheMarginWarnsAtTheDeadTime) {
  const std::string file = source_path("graphs/paper/damping_sweep.yaml");
  const std::string at = file + ":28:16: warning: sensors.force.dead_time: case ";
  auto w = warnings_of(file, "zeta_1");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].to_string(), at + "zeta_1: the loop dead time 10.00 ms is beyond the predicted delay margin 7.56 ms "
                                   "(mvdc analyze): the force loop is expected to oscillate");
  w = warnings_of(file, "zeta_2");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].to_string(), at + "zeta_2: the loop dead time 10.00 ms is within 20 % of the predicted delay margin "
                                   "11.87 ms (mvdc analyze): the force loop is expected to ring, with no room for the "
                                   "model's error");
  EXPECT_TRUE(warnings_of(file, "zeta_3").empty());  // 10 ms of 22.38 ms
  EXPECT_TRUE(warnings_of(file, "zeta_4").empty());
  // a case the analysis refuses (a cylinder), or in free space, has no margin to warn about
  EXPECT_TRUE(warnings_of(source_path("graphs/tasks/curved.yaml"), "arc_reference").empty());
  EXPECT_TRUE(warnings_of(source_path("graphs/tasks/track_in_air.yaml"), "plain").empty());
  // a rotated task frame is analysed: 10 ms of 21.68 ms
  EXPECT_TRUE(margin_warnings(sim::load_scenario(source_path("graphs/tasks/inclined.yaml"), {}).front(), {}).empty());
}

// The controller reads the wrist sensor: the loop's dead time is sensors.wrist.dead_time, and the
// warning is at that key (graphs/paper/panda_wrist_sensor.yaml:55:16).
TEST(MarginWarnings, AWristSensorsDeadTimeWarnsAtTheWristsKey) {
  const std::string file = source_path("graphs/paper/panda_wrist_sensor.yaml");
  EXPECT_TRUE(warnings_of(file, "conditioned").empty());                                    // 5 ms of 69.58 ms
  EXPECT_TRUE(warnings_of(file, "conditioned", {"sensors.force.dead_time=0.08"}).empty());  // not in the loop
  const auto w = warnings_of(file, "conditioned", {"sensors.wrist.dead_time=0.075"});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].to_string(), file +
                                  ":55:16: warning: sensors.wrist.dead_time: case conditioned: the loop dead time "
                                  "75.00 ms is beyond the predicted delay margin 69.58 ms (mvdc analyze): the force "
                                  "loop is expected to oscillate");
}

int run_cli(const std::string& args, std::string& err, const test::TempDir& dir) {
  const std::string cmd = std::string(MVDC_CLI) + " " + args + " >/dev/null 2>" + (dir / "err.txt");
  const int status = std::system(cmd.c_str());
  err = test::read_text(dir / "err.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(MarginWarnings, ValidateRunAnalyzeAndStabilityMapPrintThemAndWerrorMakesThemErrors) {
  test::TempDir dir;
  const std::string file = source_path("graphs/tasks/retune.yaml");
  const std::string warning = file + ":37:7: warning: events[0].set: case instant: this retune at t = 2 s";
  const std::string error = file + ":37:7: error: events[0].set: case instant: this retune at t = 2 s";
  const std::string map =
      "stability-map " + file + " --case instant --param sensors.force.noise_std=0 --delay 0:0.01:0.01";
  std::string err;
  for (const std::string& command :
       {"validate " + file, "analyze " + file + " --case instant", map + " --out " + (dir / "m")}) {
    EXPECT_EQ(run_cli(command, err, dir), 0) << command << err;
    EXPECT_EQ(err.rfind(warning, 0), 0u) << command << err;
    EXPECT_EQ(run_cli(command + " --werror", err, dir), 2) << command << err;
    EXPECT_EQ(err.rfind(error, 0), 0u) << command << err;
  }
  EXPECT_EQ(run_cli("run --werror " + file + " --case instant --out " + (dir / "run"), err, dir), 2) << err;
  EXPECT_EQ(err.rfind(error, 0), 0u) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "run"));  // nothing run or written
}

}  // namespace
}  // namespace mvdc::analysis
