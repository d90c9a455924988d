// mvdc sweep --sample/--dist/--criterion and mvdc merge on the command line: exact errors with
// exit status 2 and nothing written; a criterion's pass column and Wilson interval.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "test_paths.h"

namespace {

using Result = mvdc::test::CliResult;

Result run(const std::string& arguments) { return mvdc::test::run_cli(arguments); }

const std::string kScenario = "graphs/paper/paper_scenario.yaml";

TEST(StudyCli, BadMonteCarloArgumentsExitTwoAndWriteNothing) {
  mvdc::test::TempDir dir;
  const std::string out = " --out " + (dir / "out");
  struct Case {
    std::string arguments, message;
  } cases[] = {
      {"--sample 2", "--sample 2:1:1: error: needs at least one --dist PATH=NAME(ARGS)\n"},
      {"--dist 'a=uniform(0,1)'", "--dist a=uniform(0,1):1:1: error: needs --sample N (the number of draws)\n"},
      {"", "--param:1:1: error: a sweep needs --param PATH=v1,v2,... or --sample N with --dist\n"},
      {"--sample 2 --dist 'duration=uniform(1,0)'",
       "--dist duration=uniform(1,0):1:1: error: duration: uniform(a,b): needs a < b, found a = 1, b = 0\n"},
      {"--param duration=1,2 --sample 2 --dist 'duration=uniform(1,2)'",
       "--dist duration=uniform(1,2):1:1: error: duration is also a --param\n"},
      {"--param duration=0.1,0.2 --shard 3/3", "--shard 3/3:1:1: error: the study has 2 runs: at most 2 shards\n"},
      {"--param duration=0.1 --criterion 'settling_tme < 1'",
       "--criterion settling_tme < 1:1:1: error: unknown metric 'settling_tme' (did you mean 'settling_time'?)\n"},
      {"--param duration=0.1 --criterion 'peak_force'",
       "--criterion peak_force:1:1: error: expected a condition (a comparison such as 'settling_time < 1'), found the number 'peak_force'\n"},
      {"--param duration=0.1 --criterion 'max(f_ext.z, t=0..1) < 3'",
       "--criterion max(f_ext.z, t=0..1) < 3:1:14: error: trace windows are not available here, only metrics\n"},
  };
  for (const Case& c : cases) {
    const Result r = run("sweep " + kScenario + " " + c.arguments + out);
    EXPECT_EQ(r.status, 2) << c.arguments;
    EXPECT_EQ(r.output, c.message) << c.arguments;
    EXPECT_FALSE(std::filesystem::exists(dir / "out/summary.csv")) << c.arguments;
  }
}

// issue 30, item 7: a draw the scenario cannot take is named by its --dist and sample (it used to
// read "--set sensors.force.dead_time=0.0223...": neither); on the period's grid the study runs
TEST(StudyCli, ADrawTheScenarioCannotTakeNamesItsDistAndSample) {
  mvdc::test::TempDir dir;
  const std::string study = "sweep graphs/paper/damping_sweep.yaml --case zeta_3 --sample 2 --set duration=0.05 ";
  Result r = run(study + "--dist 'sensors.force.dead_time=uniform(0.005,0.03)' --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output,
            "--dist sensors.force.dead_time=uniform(0.005,0.03) sample 0 (sensors.force.dead_time=0.02233780347525573)"
            ":1:25: error: sensors.force.dead_time: 0.0223378 s is not a multiple of the control period 0.001 s\n"
            "--dist sensors.force.dead_time=uniform(0.005,0.03) sample 1 (sensors.force.dead_time=0.013540782766669795)"
            ":1:25: error: sensors.force.dead_time: 0.0135408 s is not a multiple of the control period 0.001 s\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // the same draws on the 1 ms grid: 0.005 + floor(u (n + 1)) ms, n = 25
  r = run(study + "--dist 'sensors.force.dead_time=uniform(0.005,0.03,step=0.001)' --out " + (dir / "grid"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string table = mvdc::test::read_text(dir / "grid/summary.csv");
  EXPECT_NE(table.find("\n0,zeta_3,0,0.023,"), std::string::npos) << table;
  EXPECT_NE(table.find("\n1,zeta_3,1,0.013,"), std::string::npos) << table;
}

TEST(StudyCli, MergeOfAFolderThatIsNoShardExitsTwo) {
  mvdc::test::TempDir dir;
  const Result r = run("merge " + (dir / "none") + " --out " + (dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.output,
      dir / "none/shard.yaml" +
          ":1:1: error: cannot open file: not a finished shard of mvdc sweep, stability-map or design (the file is written when its table is complete)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(StudyCli, ShardedCriterionSweepMergesIntoTheSamePassRates) {
  mvdc::test::TempDir dir;
  const std::string study =
      "sweep graphs/paper/damping_sweep.yaml --case zeta_2 --case zeta_4 --sample 3 --seed 5 "
      "--dist 'sensors.force.dead_time=choice(0.005,0.02)' --set duration=0.6 "
      "--criterion 'finite == 1 and peak_force > 5'";
  ASSERT_EQ(run(study + " --out " + (dir / "single")).status, 0);
  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(run(study + " --shard " + std::to_string(k) + "/3 --out " + (dir / ("s" + std::to_string(k)))).status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "s1/pass_rate.csv"));  // a part of the table has no pass rate
  const Result merged =
      run("merge " + (dir / "s1") + " " + (dir / "s2") + " " + (dir / "s3") + " --out " + (dir / "merged"));
  ASSERT_EQ(merged.status, 0) << merged.output;
  EXPECT_NE(merged.output.find("criterion: finite == 1 and peak_force > 5\n"), std::string::npos) << merged.output;
  using mvdc::test::read_text;
  EXPECT_EQ(read_text(dir / "merged/summary.csv"), read_text(dir / "single/summary.csv"));
  EXPECT_EQ(read_text(dir / "merged/pass_rate.csv"), read_text(dir / "single/pass_rate.csv"));
  // at 0.6 s zeta = 2 has pressed beyond 5 N in every sample, zeta = 4 (slower) not yet touched:
  // 3 of 3, Wilson [1 - z^2/(3 + z^2), 1], and 0 of 3, [0, z^2/(3 + z^2)]
  EXPECT_EQ(read_text(dir / "single/pass_rate.csv"),
            "case,passed,runs,pass_rate,wilson_low,wilson_high\n"
            "zeta_2,3,3,1.0000,0.4385,1.0000\n"
            "zeta_4,0,3,0.0000,0.0000,0.5615\n");
}

// docs/cluster.md's Monte Carlo example on its first 20 samples per damping ratio (the draws
// depend only on the seed and the sample number, so these are the study's samples 0-19)
TEST(StudyCli, TheDocumentedMonteCarloExampleOnASmallSample) {
  mvdc::test::TempDir dir;
  const Result r = run(
      "sweep graphs/paper/damping_sweep.yaml --case zeta_2 --case zeta_3 --case zeta_4 --sample 20 --seed 1 "
      "--dist 'environment.objects.workpiece.stiffness=loguniform(1e4,1e5)' "
      "--dist 'sensors.force.dead_time=choice(0.005,0.006,0.007,0.008,0.009,0.010,0.011,0.012,0.013,0.014,0.015,0.016,0.017,0.018,0.019,0.020)' "
      "--criterion 'settling_time < 1 and abs(steady_state_error) < 0.1' --jobs 2 --out " +
      (dir / "mc"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(mvdc::test::read_text(dir / "mc/pass_rate.csv"),
            "case,passed,runs,pass_rate,wilson_low,wilson_high\n"
            "zeta_2,10,20,0.5000,0.2993,0.7007\n"
            "zeta_3,19,20,0.9500,0.7639,0.9911\n"
            "zeta_4,20,20,1.0000,0.8389,1.0000\n");
  EXPECT_NE(r.output.find("zeta_3                              19/20     0.9500     [0.7639, 0.9911]\n"),
            std::string::npos)
      << r.output;
}

}  // namespace
