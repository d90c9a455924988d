// mvdc merge: shards of a Monte Carlo sweep and of a simulated stability map join into the
// single-machine outputs byte for byte; holes, overlaps, other studies and damaged folders are
// refused with their positions, and nothing is written then; the kinds are the table merge is given.
#include "studies/merge.h"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "analysis/stability_map.h"
#include "design/design_command.h"
#include "design/study_kinds.h"
#include "runner/plot.h"
#include "studies/shard_file.h"
#include "studies/sweep.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

namespace fs = std::filesystem;
using test::read_text;

void write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string merge_error(const std::vector<std::string>& dirs, const std::string& out,
                        const StudyKinds& kinds = design::study_kinds()) {
  try {
    merge_shards(dirs, out, kinds);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

SweepOptions monte_carlo(const std::string& out, int shard, int shards) {
  SweepOptions o;
  o.params = {parse_sweep_param("sensors.force.dead_time=0.005,0.01")};
  o.scenario.sets = parse_set_arguments({"duration=0.3"});
  o.scenario.cases = {"zeta_3"};
  o.samples = 3;
  o.seed = 11;
  o.dists = {parse_distribution("environment.objects.workpiece.stiffness=loguniform(1e4,1e5)"),
             parse_distribution("robot.link_masses=choice([1.0, 1.0],[1.3, 0.7])")};
  o.shard = shard;
  o.shards = shards;
  o.out_dir = out;
  o.progress = false;
  return o;
}

TEST(Merge, MonteCarloShardsEqualTheSingleRunByteForByte) {
  test::TempDir dir;
  const std::string scenario = test::source_path("graphs/paper/damping_sweep.yaml");
  const auto single = run_sweep(scenario, monte_carlo(dir / "single", 1, 1));
  ASSERT_EQ(single.size(), 6u);  // 2 dead times x 3 samples, the sample innermost
  // common random numbers: sample s draws the same values at every grid point
  EXPECT_EQ(single[1].draws, single[4].draws);
  EXPECT_NE(single[0].draws[0], single[1].draws[0]);
  for (int k = 1; k <= 4; ++k) run_sweep(scenario, monte_carlo(dir / ("s" + std::to_string(k)), k, 4));
  const MergedStudy merged =
      merge_shards({dir / "s3", dir / "s1", dir / "s4", dir / "s2"}, dir / "merged", design::study_kinds());
  EXPECT_EQ(merged.kind, "sweep");
  EXPECT_EQ(merged.total, 6);
  EXPECT_EQ(read_text(dir / "merged/summary.csv"), read_text(dir / "single/summary.csv"));
  EXPECT_EQ(read_text(dir / "merged/shard.yaml"), read_text(dir / "single/shard.yaml"));
  const std::string head = read_text(dir / "single/summary.csv").substr(0, 120);
  EXPECT_EQ(
      head.rfind(
          "run,case,sensors.force.dead_time,sample,environment.objects.workpiece.stiffness,robot.link_masses,desired_force,",
          0),
      0u)
      << head;
  EXPECT_NE(read_text(dir / "s2/shard.yaml").find("runs:\n  shard: 2/4\n  begin: 1\n  end: 3\n  total: 6\n"),
            std::string::npos);
}

TEST(Merge, StabilityMapShardsEqualTheSingleMapIncludingThePng) {
  test::TempDir dir;
  const std::string scenario = test::source_path("graphs/paper/paper_scenario.yaml");
  auto options = [&](const std::string& out, int shard, int shards) {
    analysis::StabilityMapOptions o;
    o.param = parse_sweep_param("controller.nodes.admittance.damping_ratio=2,4");
    o.delays = analysis::parse_delay_range("0.01:0.02:0.01");
    o.scenario.sets = parse_set_arguments({"duration=0.3"});
    o.simulate = true;
    o.shard = shard;
    o.shards = shards;
    o.out_dir = out;
    o.progress = false;
    return o;
  };
  std::string note;
  ASSERT_EQ(analysis::stability_map(scenario, options(dir / "single", 1, 1), note).size(), 4u);
  EXPECT_EQ(analysis::stability_map(scenario, options(dir / "s1", 1, 3), note).size(), 1u);
  EXPECT_EQ(analysis::stability_map(scenario, options(dir / "s2", 2, 3), note).size(), 1u);
  EXPECT_EQ(analysis::stability_map(scenario, options(dir / "s3", 3, 3), note).size(), 2u);
  EXPECT_FALSE(fs::exists(dir / "s1/stability_map.png"));
  EXPECT_EQ(design::run_merge_command({dir / "s1", dir / "s2", dir / "s3"}, dir / "merged", 1), 0);
  EXPECT_EQ(read_text(dir / "merged/stability_map.csv"), read_text(dir / "single/stability_map.csv"));
  const std::string map = read_text(dir / "merged/stability_map.csv");
  EXPECT_EQ(std::count(map.begin(), map.end(), '\n'), 5);  // header + 2 values x 2 dead times
  EXPECT_EQ(read_text(dir / "merged/shard.yaml"), read_text(dir / "single/shard.yaml"));
  if (gnuplot_available()) {
    ASSERT_FALSE(read_text(dir / "single/stability_map.png").empty());
    EXPECT_EQ(read_text(dir / "merged/stability_map.png"), read_text(dir / "single/stability_map.png"));
  }
}

// hand-made shard folders of a 3-run study
const char* kStudy =
    "study:\n"
    "  kind: sweep\n"
    "  scenario: s.yaml\n"
    "  params:\n"
    "    - path: p\n"
    "      values: [1, 2, 3]\n";

void make_shard(const std::string& dir, int k, long begin, long end, const std::string& study = kStudy) {
  write(dir + "/shard.yaml", study + shard_runs_block({k, 3, begin, end, 3}));
  std::string table = k == 1 ? "run,case,p,m\n" : "";
  for (long r = begin; r < end; ++r) table += fmt::format("{},default,{},0.5\n", r, r + 1);
  write(dir + "/summary.csv", table);
}

TEST(Merge, HolesOverlapsAndOtherStudiesAreRefusedWithPositions) {
  test::TempDir dir;
  make_shard(dir / "a", 1, 0, 1);
  make_shard(dir / "b", 2, 1, 2);
  make_shard(dir / "c", 3, 2, 3);
  EXPECT_EQ(merge_error({dir / "a", dir / "c"}, dir / "out"),
            dir / "c/shard.yaml:8:3: error: runs: no shard has run 1 (the study has runs 0 to 2, this shard run 2)");
  EXPECT_EQ(
      merge_error({dir / "a", dir / "b"}, dir / "out"),
      dir /
          "b/shard.yaml:8:3: error: runs: no shard has run 2 (the study has runs 0 to 2, the last shard given ends at 1)");
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "b", dir / "c"}, dir / "out"),
            dir / "b/shard.yaml:8:3: error: runs: run 1 of this shard also in " + dir / "b/shard.yaml");
  std::string other = kStudy;
  other.replace(other.find("[1, 2, 3]"), 9, "[1, 2, 4]");
  make_shard(dir / "d", 3, 2, 3, other);
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "d"}, dir / "out"),
            dir / "d/shard.yaml:6:22: error: study.params[0].values[2]: '4' here, '3' in " + dir / "a/shard.yaml" +
                ": the shards are not one study");
  EXPECT_EQ(
      merge_error({dir / "a", dir / "nothing"}, dir / "out"),
      dir /
          "nothing/shard.yaml:1:1: error: cannot open file: not a finished shard of mvdc sweep, stability-map or design "
          "(the file is written when its table is complete)");
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "c"}, dir / "a"),
            dir / "a:1:1: error: is also the --out folder: merge into a new folder");
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_NO_THROW(merge_shards({dir / "c", dir / "a", dir / "b"}, dir / "out", design::study_kinds()));
  EXPECT_EQ(read_text(dir / "out/summary.csv"), "run,case,p,m\n0,default,1,0.5\n1,default,2,0.5\n2,default,3,0.5\n");
  EXPECT_EQ(read_text(dir / "out/shard.yaml"),
            std::string(kStudy) + "runs:\n  shard: 1/1\n  begin: 0\n  end: 3\n  total: 3\n");
}

TEST(Merge, DamagedFoldersAreRefusedWithPositions) {
  test::TempDir dir;
  make_shard(dir / "a", 1, 0, 1);
  make_shard(dir / "b", 2, 1, 2);
  make_shard(dir / "c", 3, 2, 3);
  write(dir / "b/summary.csv", "1,default,2,0.5\n7,default,3,0.5\n");
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out"),
            dir / "b/summary.csv:1:1: error: 2 rows, but " + dir / "b/shard.yaml" + " says run 1 (1 rows)");
  write(dir / "b/summary.csv", "7,default,3,0.5\n");
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out"),
            dir / "b/summary.csv:1:1: error: run '7' where run 1 belongs (" + dir / "b/shard.yaml" + " has run 1)");
  write(dir / "b/summary.csv", "1,default,2,0.5");
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out"),
            dir / "b/summary.csv:1:1: error: the last line is not terminated: the file is incomplete");
  fs::remove(dir / "b/summary.csv");
  EXPECT_EQ(
      merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out"),
      dir /
          "b/summary.csv:1:1: error: cannot open file (shard.yaml is there: the folder was changed after the shard finished)");
  write(dir / "b/shard.yaml", std::string(kStudy) + "runs:\n  shard: 2/3\n  begin: 1\n  end: 2\n  totl: 3\n");
  EXPECT_EQ(
      merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out"),
      dir / "b/shard.yaml:8:3: error: runs.total: missing required key\n" + dir / "b/shard.yaml" +
          ":11:3: error: runs.totl: unknown key 'totl' (did you mean 'total'?); valid keys: begin, end, shard, total");
  write(dir / "b/shard.yaml", std::string(kStudy) + "runs:\n  shard: 2/3\n  begin: 2\n  end: 1\n  total: 3\n");
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out"),
            dir / "b/shard.yaml:8:3: error: runs: expected 0 <= begin <= end <= total, found 2, 1, 3");
  write(dir / "b/shard.yaml", "study:\n  kind: table\nruns:\n  shard: 2/3\n  begin: 1\n  end: 2\n  total: 3\n");
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out"),
            dir / "b/shard.yaml:2:9: error: study.kind: expected sweep, stability-map or design, found 'table'");
  // a stability map whose axes do not make its cells
  write(
      dir / "m/shard.yaml",
      "study:\n  kind: stability-map\n  param:\n    path: p\n    values: [1, 2]\n  delays: [0.01]\n  simulate: true\n" +
          shard_runs_block({1, 1, 0, 3, 3}));
  write(dir / "m/stability_map.csv", "p,dead_time_s\n1,0.01\n2,0.01\n3,0.01\n");
  EXPECT_EQ(merge_error({dir / "m"}, dir / "out"),
            dir / "m/shard.yaml:2:3: error: study: 2 values x 1 dead times do not make the 3 cells of runs.total");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Merge, TheKindsAreTheTableMergeIsGiven) {
  // the one table: its order is the messages'
  std::vector<std::string> names, tables;
  for (const StudyKind* kind : design::study_kinds()) {
    names.push_back(kind->name);
    tables.push_back(kind->table + (kind->numbered_rows ? " (numbered)" : ""));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"sweep", "stability-map", "design"}));
  EXPECT_EQ(tables,
            (std::vector<std::string>{"summary.csv (numbered)", "stability_map.csv", "candidates.csv (numbered)"}));
  EXPECT_EQ(find_study_kind(design::study_kinds(), "design"), &design::design_study_kind());
  EXPECT_EQ(find_study_kind(design::study_kinds(), "table"), nullptr);

  // a kind the table does not have is refused with the table's own names
  test::TempDir dir;
  make_shard(dir / "a", 1, 0, 1);
  make_shard(dir / "b", 2, 1, 2);
  make_shard(dir / "c", 3, 2, 3);
  const StudyKinds maps = {&analysis::stability_map_study_kind()};
  EXPECT_EQ(merge_error({dir / "a", dir / "b", dir / "c"}, dir / "out", maps),
            dir / "a/shard.yaml:2:9: error: study.kind: expected stability-map, found 'sweep'\n" +
                dir / "b/shard.yaml" + ":2:9: error: study.kind: expected stability-map, found 'sweep'\n" +
                dir / "c/shard.yaml" + ":2:9: error: study.kind: expected stability-map, found 'sweep'");
  const StudyKinds two = {&analysis::stability_map_study_kind(), &design::design_study_kind()};
  EXPECT_EQ(merge_error({dir / "nothing"}, dir / "out", two),
            dir /
                "nothing/shard.yaml:1:1: error: cannot open file: not a finished shard of mvdc stability-map or "
                "design (the file is written when its table is complete)");
  EXPECT_FALSE(fs::exists(dir / "out"));
  // the same shards with the sweep in the table
  const StudyKinds sweeps = {&sweep_study_kind()};
  EXPECT_NO_THROW(merge_shards({dir / "a", dir / "b", dir / "c"}, dir / "out", sweeps));
  EXPECT_EQ(read_text(dir / "out/summary.csv"), "run,case,p,m\n0,default,1,0.5\n1,default,2,0.5\n2,default,3,0.5\n");
}

TEST(Merge, ADesignStudyWithoutItsSpecIsRefusedBeforeAnythingIsWritten) {
  test::TempDir dir;
  write(dir / "d/shard.yaml", "study:\n  kind: design\n  seed: 1\n" + shard_runs_block({1, 1, 0, 1, 1}));
  write(dir / "d/candidates.csv", "point,x\n0,1\n");
  EXPECT_EQ(merge_error({dir / "d"}, dir / "out"),
            dir / "d/shard.yaml:2:3: error: study: missing required key 'spec'\n" + dir / "d/shard.yaml" +
                ":2:3: error: study: missing required key 'spec_hash'");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace mvdc::sim
