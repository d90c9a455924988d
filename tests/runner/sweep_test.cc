// mvdc sweep: the grid equals individual runs; shards concatenate; threads change nothing.
#include "studies/sweep.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "framework/atomic_file.h"
#include "framework/config_node.h"
#include "scenario/scenario.h"
#include "studies/shard_file.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

using test::source_path;

const std::string kSweep = source_path("graphs/paper/damping_sweep.yaml");

SweepOptions options(const std::string& out, int jobs, int shard = 1, int shards = 1) {
  SweepOptions o;
  o.params = {parse_sweep_param("controller.nodes.admittance.damping_ratio=2,3,4")};
  o.scenario.sets = parse_set_arguments({"duration=0.8"});
  o.scenario.cases = {"zeta_2", "zeta_3"};
  o.jobs = jobs;
  o.shard = shard;
  o.shards = shards;
  o.out_dir = out;
  o.progress = false;
  return o;
}

TEST(Sweep, RowsEqualIndividualRuns) {
  test::TempDir dir;
  auto runs = run_sweep(kSweep, options(dir / "all", 2));
  ASSERT_EQ(runs.size(), 6u);  // 2 cases x 3 values, cases outermost
  EXPECT_EQ(runs[4].case_name, "zeta_3");
  EXPECT_EQ(runs[4].values[0], "3");
  auto single = load_scenario(
      kSweep, {parse_set_arguments({"duration=0.8", "controller.nodes.admittance.damping_ratio=3"}), {"zeta_3"}});
  const RunResult alone = run_case(single.front(), {});
  ASSERT_EQ(alone.metrics.size(), runs[4].result.metrics.size());
  for (std::size_t i = 0; i < alone.metrics.size(); ++i) {
    const double a = alone.metrics[i].second, b = runs[4].result.metrics[i].second;
    EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << alone.metrics[i].first;
  }
}

TEST(Sweep, ShardsConcatenateToTheFullTableAndThreadsChangeNothing) {
  test::TempDir dir;
  run_sweep(kSweep, options(dir / "one", 1));
  run_sweep(kSweep, options(dir / "two", 2));
  run_sweep(kSweep, options(dir / "s1", 1, 1, 3));
  run_sweep(kSweep, options(dir / "s2", 1, 2, 3));
  run_sweep(kSweep, options(dir / "s3", 2, 3, 3));
  const std::string full = test::read_text(dir / "one/summary.csv");
  EXPECT_EQ(std::count(full.begin(), full.end(), '\n'), 7);  // header + 6 rows
  EXPECT_EQ(full, test::read_text(dir / "two/summary.csv"));
  EXPECT_EQ(full, test::read_text(dir / "s1/summary.csv") + test::read_text(dir / "s2/summary.csv") +
                      test::read_text(dir / "s3/summary.csv"));
}

// Each loading thread parses the scenario and its controller file once, whatever the number of
// runs (before: 2 per run, plus the case names and the study's hash: 19 for these 8 runs), and the
// study's hash is still that of effective_scenario_yaml.
TEST(Sweep, EachThreadParsesTheFilesOnce) {
  test::TempDir dir;
  const std::string paper = source_path("graphs/paper/paper_scenario.yaml");
  for (int jobs : {1, 2}) {
    SweepOptions o;
    o.params = {parse_sweep_param("controller.nodes.admittance.damping_ratio=2,2.5,3,3.5,4,4.5,5,5.5")};
    o.scenario.sets = parse_set_arguments({"duration=0.05"});
    o.jobs = jobs;
    o.out_dir = dir / ("jobs" + std::to_string(jobs));
    o.progress = false;
    const std::size_t before = yaml_parse_count();
    EXPECT_EQ(run_sweep(paper, o).size(), 8u);
    const std::size_t parses = yaml_parse_count() - before;  // with 2 jobs the other thread may get no run
    if (jobs == 1) EXPECT_EQ(parses, 2u);
    else EXPECT_TRUE(parses == 2u || parses == 4u) << parses;
    const std::string hash = content_hash(effective_scenario_yaml(paper, o.scenario.sets));
    EXPECT_NE(test::read_text(o.out_dir + "/shard.yaml").find("scenario_hash: " + hash), std::string::npos);
  }
  EXPECT_EQ(test::read_text(dir / "jobs1/summary.csv"), test::read_text(dir / "jobs2/summary.csv"));
  EXPECT_EQ(test::read_text(dir / "jobs1/shard.yaml"), test::read_text(dir / "jobs2/shard.yaml"));
}

// shard.yaml is written and fsynced while the runs run, but appears only after summary.csv of a
// whole sweep; a sweep that does not finish leaves neither it nor its temporary file.
TEST(Sweep, TheShardFileAppearsOnlyForAWholeSweepAndLeavesNoTemporaryFile) {
  test::TempDir dir;
  auto temporaries = [](const std::filesystem::path& out) {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(out))
      n += e.path().string().find(".tmp-") != std::string::npos;
    return n;
  };
  SweepOptions o = options(dir / "cancelled", 2);
  const std::atomic<bool> cancel{true};
  o.cancel = &cancel;
  EXPECT_TRUE(run_sweep(kSweep, o).empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "cancelled/summary.partial.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cancelled/shard.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir / "cancelled/summary.csv"));
  EXPECT_EQ(temporaries(dir / "cancelled"), 0);

  EXPECT_EQ(run_sweep(kSweep, options(dir / "whole", 2)).size(), 6u);
  EXPECT_NE(test::read_text(dir / "whole/shard.yaml").find("kind: sweep"), std::string::npos);
  EXPECT_EQ(temporaries(dir / "whole"), 0);
}

// AtomicFile::sync() ahead of commit(): what is written after it is still written and synced.
TEST(Sweep, AnAtomicFileSyncedEarlyKeepsWhatIsWrittenAfter) {
  test::TempDir dir;
  const std::string path = dir / "early.txt";
  AtomicFile f(path);
  f.write("written, ");
  f.sync();
  EXPECT_FALSE(std::filesystem::exists(path));
  f.write("then more");
  f.commit();
  EXPECT_EQ(test::read_text(path), "written, then more");
}

TEST(Sweep, ArgumentErrors) {
  auto message = [](auto f) {
    try {
      f();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] { parse_shard("3/2"); }), "--shard 3/2:1:1: error: expected K/N with 1 <= K <= N, e.g. 2/4");
  EXPECT_EQ(message([] { parse_sweep_param("a.b"); }),
            "--param a.b:1:1: error: expected PATH=v1,v2,... e.g. controller.nodes.admittance.damping_ratio=1,2,3");
  const SweepParam p = parse_sweep_param("controller.nodes.target.position=[0.5, -0.5],[0.4, -0.5]");
  ASSERT_EQ(p.values.size(), 2u);
  EXPECT_EQ(p.values[1], "[0.4, -0.5]");
}

}  // namespace
}  // namespace mvdc::sim
