// The study engine of `mvdc design` (design/design_study.h) on the paper's 2-link arm
// (graphs/paper/delay_sweep.yaml, case zeta_3): the stages with numbers (a screened-out margin,
// certification after exactly 80 samples, a rejection in the first batch), determinism over seeds
// and jobs, shards + merge byte for byte, the "no feasible point" report, and design.yaml passing
// `mvdc test`.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../runner/run_cli.h"
#include "../runner/test_paths.h"
#include "design/design_evaluator.h"
#include "design/design_outputs.h"
#include "design/design_spec.h"
#include "design/design_study.h"
#include "scenario/expectations.h"
#include "studies/distribution.h"
#include "studies/pass_rate.h"

namespace mvdc::design {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::run_cli;
using test::source_path;

const std::string kDeadTime = "sensors.force.dead_time=uniform(0.005,0.03,step=0.001)";
constexpr double kZ = 1.959963984540054;

Expression condition(const std::string& text) {
  return Expression::parse(text, ExpressionSource::command_line("requirement", text));
}

// one zeta per listed value (choices), dead time drawn over 5..30 ms, nominal 10 ms
DesignSpec zeta_spec(const std::vector<std::string>& zetas, const std::vector<std::string>& requirements) {
  DesignSpec spec;
  spec.file = "zeta-spec";
  spec.scenario = source_path("graphs/paper/delay_sweep.yaml");
  spec.case_name = "zeta_3";
  DesignParameter zeta;
  zeta.name = "zeta";
  zeta.paths = {"controller.nodes.admittance.damping_ratio", "controller.nodes.force_control.damping_ratio"};
  zeta.scale = DesignParameter::Scale::kChoice;
  zeta.choices = zetas;
  spec.parameters = {zeta};
  DesignCondition dead_time;
  dead_time.name = "dead_time";
  dead_time.distribution = sim::parse_distribution(kDeadTime);
  dead_time.nominal = "0.01";
  spec.conditions = {dead_time};
  for (const auto& r : requirements) spec.requirements.push_back({condition(r), 0.95, r});
  spec.objective.expression = Expression::parse("settling_time", ExpressionSource::command_line("objective", "x"));
  spec.text = "zeta-spec";
  return spec;
}

DesignResult design_of(const DesignSpec& spec, int jobs = 1, const std::string& out = {}, std::uint64_t seed = 1) {
  DesignOptions o;
  o.jobs = jobs;
  o.seed = seed;
  o.out_dir = out;
  o.progress = false;
  return run_design(spec, o);
}

double analysis_value(const Candidate& c, const std::string& name) {
  const auto names = sim::analysis_metric_names();
  return c.analysis[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
}

TEST(DesignStages, AMarginBelowTheRequirementIsScreenedOutWithoutARun) {
  // zeta 1: the analysed margin is 7.56 ms, below the nominal 10 ms
  const DesignResult r = design_of(zeta_spec({"1"}, {"delay_margin_s > dead_time", "late_ripple < 0.1"}));
  ASSERT_EQ(r.candidates.size(), 1u);
  const Candidate& c = r.candidates[0];
  EXPECT_EQ(c.stage, Stage::kScreenedOut);
  EXPECT_NEAR(analysis_value(c, "delay_margin_s"), 0.00756, 0.00005);
  EXPECT_EQ(c.failed_requirement, 0);
  EXPECT_EQ(c.nominal_pass, (std::vector<int>{0, -1}));  // the second reads a metric: not judged
  EXPECT_EQ(c.samples, 0);
  EXPECT_TRUE(std::isnan(c.objective));
  EXPECT_EQ(c.note, "delay_margin_s = 0.00755669, bound > dead_time = 0.01");
  EXPECT_EQ(r.runs, 0);
  EXPECT_EQ(r.analyses, 1);
  EXPECT_EQ(r.chosen, -1);
  EXPECT_TRUE(r.design_yaml.empty());
}

TEST(DesignStages, AnAlwaysPassingPointIsCertifiedAfterExactlyEightySamples) {
  // all-pass at p = 0.95: the Wilson low bound of n/n is n / (n + z^2), >= 0.95 from n = 73 on;
  // with batches of 16 the first check past it is at 80 (64 is not enough)
  EXPECT_NEAR(sim::wilson_interval(80, 80).low, 80.0 / (80.0 + kZ * kZ), 1e-12);
  EXPECT_GE(sim::wilson_interval(73, 73).low, 0.95);
  EXPECT_LT(sim::wilson_interval(72, 72).low, 0.95);
  EXPECT_LT(sim::wilson_interval(64, 64).low, 0.95);
  EXPECT_LT(64.0 / (64.0 + kZ * kZ), 0.95);
  // zeta 6: a margin above the largest dead time drawn, 30 ms
  const DesignResult r = design_of(zeta_spec({"6"}, {"delay_margin_s > dead_time"}));
  const Candidate& c = r.candidates.at(0);
  ASSERT_GT(analysis_value(c, "delay_margin_s"), 0.03);
  EXPECT_EQ(c.stage, Stage::kCertified);
  EXPECT_EQ(c.samples, 80);
  EXPECT_EQ(c.passed, (std::vector<long>{80}));
  EXPECT_EQ(c.failed_requirement, -1);
  EXPECT_EQ(r.chosen, 0);
  EXPECT_EQ(r.runs, 1 + 80);      // the nominal run and the samples
  EXPECT_EQ(r.analyses, 1 + 80);  // the screen and every sample (the requirement reads the margin)
  EXPECT_NE(r.design_yaml.find("\nexpect:\n  - delay_margin_s > 0.01\n"), std::string::npos) << r.design_yaml;
}

TEST(DesignStages, AFailureInTheFirstBatchRejectsThePointWithThatRequirement) {
  // zeta 3: margin 22.4 ms, so the samples that draw more dead time fail the second requirement
  const DesignSpec spec = zeta_spec({"3"}, {"dominant_damping_ratio > 0.5", "delay_margin_s > dead_time"});
  const DesignResult r = design_of(spec);
  const Candidate& c = r.candidates.at(0);
  const double margin = analysis_value(c, "delay_margin_s");
  EXPECT_NEAR(margin, 0.02238, 0.00005);
  long below = 0;  // the samples of the first batch that draw less dead time than the margin
  for (long s = 0; s < 16; ++s)
    below += std::strtod(sim::draw(spec.conditions[0].distribution, 1, s, 0).c_str(), nullptr) < margin;
  ASSERT_LT(sim::wilson_interval(below, 16).high, 0.95);
  EXPECT_EQ(c.stage, Stage::kRejected);
  EXPECT_EQ(c.samples, 16);
  EXPECT_EQ(c.passed, (std::vector<long>{16, below}));
  EXPECT_EQ(c.failed_requirement, 1);
  EXPECT_EQ(c.nominal_pass, (std::vector<int>{1, 1}));
  EXPECT_EQ(r.chosen, -1);
}

TEST(DesignStages, ADrawTheScenarioCannotTakeIsBadInputBeforeAnythingRuns) {
  // a continuous dead time is off the 1 ms control period's grid
  DesignSpec spec = zeta_spec({"3"}, {"late_ripple < 0.1"});
  spec.conditions[0].distribution = sim::parse_distribution("sensors.force.dead_time=uniform(0.005,0.03)");
  test::TempDir dir;
  try {
    design_of(spec, 1, dir / "out");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 16u);  // the first batch's draws, each once
    EXPECT_EQ(e.diagnostics()[0].to_string(),
              "zeta-spec conditions.dead_time sample 0 (sensors.force.dead_time=0.02233780347525573):1:25: error: "
              "sensors.force.dead_time: 0.0223378 s is not a multiple of the control period 0.001 s");
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(DesignStages, ConditionsAtNominalReplaceExactlyTheParameterAndConditionNames) {
  const DesignSpec spec = zeta_spec({"3"}, {});
  const std::string text = "delay_margin_s > 1.2 * dead_time and zeta < 20 and max(abs(f_ext.z), t=1..2) < zeta";
  const std::string expected = "delay_margin_s > 1.2 * 0.01 and (-2) < 20 and max(abs(f_ext.z), t=1..2) < (-2)";
  EXPECT_EQ(condition_at(condition(text), spec, {"-2"}, {"0.01"}), expected);
  // without marks (a text of unknown position) the names are found as whole words
  EXPECT_EQ(condition_at(Expression::parse(text, ExpressionSource{}), spec, {"-2"}, {"0.01"}), expected);
}

// the small design of tests/design/data/study_zeta.yaml, once, on the command line
struct Study {
  test::TempDir dir;
  std::string spec = source_path("tests/design/data/study_zeta.yaml");
  std::string out = dir / "whole";
  test::CliResult result = run_cli("design " + spec + " --out " + out, "2>/dev/null");
};
const Study& study() {
  static const Study s;
  return s;
}

const char* const kOutputs[] = {"candidates.csv", "design.yaml", "report.md", "shard.yaml"};

TEST(DesignStudy, TheSmallDesignChoosesTheOnlyCertifiedZeta) {
  const Study& s = study();
  ASSERT_EQ(s.result.status, 0) << s.result.output;
  EXPECT_NE(s.result.output.find("5 points: 1 screened out, 2 nominal failed, 1 rejected, 0 undecided, 1 certified"),
            std::string::npos)
      << s.result.output;
  EXPECT_NE(s.result.output.find("core-seconds"), std::string::npos);
  const std::string csv = read_text(s.out + "/candidates.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_EQ(csv.substr(0, csv.find('\n')).substr(0, 30), "point,zeta,stage,delay_margin_");
}

TEST(DesignStudy, TheSameSeedGivesTheSameBytesOnOneOrTwoThreadsAndAnotherSeedOtherDraws) {
  const Study& s = study();
  ASSERT_EQ(s.result.status, 0) << s.result.output;
  const DesignSpec spec = load_design_spec(s.spec);
  const std::string two = s.dir / "two_jobs";
  design_of(spec, 2, two);
  for (const char* f : kOutputs) EXPECT_EQ(read_text(two + "/" + f), read_text(s.out + "/" + f)) << f;
  const std::string other = s.dir / "seed_2";
  design_of(spec, 2, other, 2);
  EXPECT_NE(sample_conditions(spec, 2, 0), sample_conditions(spec, 1, 0));
  // (this grid's pass counts happen to come out the same for seeds 1 and 2; the comparison's do not)
  EXPECT_NE(read_text(other + "/report.md"), read_text(s.out + "/report.md"));
}

TEST(DesignStudy, ShardsMergedGiveTheUnshardedBytes) {
  const Study& s = study();
  ASSERT_EQ(s.result.status, 0) << s.result.output;
  for (const char* k : {"1", "2"}) {
    const auto r =
        run_cli(fmt::format("design {} --shard {}/2 --jobs 2 --out {}", s.spec, k, s.dir / k), "2>/dev/null");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(s.dir / k + "/design.yaml"));
  }
  const auto merged = run_cli(fmt::format("merge {} {} --out {}", s.dir / "1", s.dir / "2", s.dir / "merged"));
  ASSERT_EQ(merged.status, 0) << merged.output;
  for (const char* f : kOutputs) EXPECT_EQ(read_text(s.dir / "merged/" + f), read_text(s.out + "/" + f)) << f;
}

TEST(DesignStudy, MergeRefusesShardsOfAnotherSeedOrSpecWithALocatedMessage) {
  // the studies are compared before the slices: first shards are enough (and cheap: two points)
  const std::string spec = source_path("tests/design/data/study_zeta.yaml");
  test::TempDir dir;
  ASSERT_EQ(run_cli(fmt::format("design {} --shard 1/2 --seed 2 --out {}", spec, dir / "a"), "2>&1").status, 0);
  ASSERT_EQ(run_cli(fmt::format("design {} --shard 1/2 --out {}", spec, dir / "b"), "2>&1").status, 0);
  auto r = run_cli(fmt::format("merge {} {} --out {}", dir / "a", dir / "b", dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, dir / "b/shard.yaml:5:9: error: study.seed: '1' here, '2' in " + dir / "a/shard.yaml" +
                          ": the shards are not one study\n");
  // another spec (a copy with another comparison)
  std::string text = read_text(spec);
  text.replace(text.find("samples: 8"), 10, "samples: 9");
  text.replace(text.find("../../../graphs"), 15, source_path("graphs"));
  std::ofstream(dir / "other.yaml") << text;
  ASSERT_EQ(run_cli(fmt::format("design {} --shard 1/2 --out {}", dir / "other.yaml", dir / "c"), "2>&1").status, 0);
  r = run_cli(fmt::format("merge {} {} --out {}", dir / "c", dir / "b", dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, fmt::format("{}: error: study.spec: '{}' here, '{}' in {}: the shards are not one study\n",
                                  dir / "b/shard.yaml:3:9", spec, dir / "other.yaml", dir / "c/shard.yaml"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(DesignStudy, NoFeasiblePointWritesNoDesignAndNamesTheRequirementThatEndedMost) {
  test::TempDir dir;
  const auto r =
      run_cli(fmt::format("design {} --out {}", source_path("tests/design/data/infeasible_zeta.yaml"), dir / "out"),
              "2>/dev/null");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("no point meets the requirements"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/design.yaml"));
  const std::string report = read_text(dir / "out/report.md");
  EXPECT_NE(report.find("**No point meets the requirements.** The requirement that ended the most points: 1 "
                        "`delay_margin_s > 1` (5 of 5 points).\n"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| screened_out | 5 |\n"), std::string::npos);
  // the five screens and the baseline's
  EXPECT_NE(report.find("0 simulations and 6 analyses"), std::string::npos) << report;
}

TEST(DesignStudy, TheDesignYamlPassesMvdcTestWithTheConditionsAtTheirNominalValues) {
  const Study& s = study();
  ASSERT_EQ(s.result.status, 0) << s.result.output;
  const std::string yaml = read_text(s.out + "/design.yaml");
  EXPECT_EQ(yaml.rfind("# mvdc design " + s.spec + " (seed 1): point 3 of 5, zeta = ", 0), 0u) << yaml;
  EXPECT_NE(yaml.find("\nexpect:\n  - delay_margin_s > 0.01\n  - late_ripple < 0.1\n"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("cases:"), std::string::npos);
  const auto r = run_cli("test " + s.out + "/design.yaml");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 passed, 0 failed"), std::string::npos) << r.output;
}

TEST(DesignStudy, BadShardsExitTwoBeforeAnythingRuns) {
  test::TempDir dir;
  const std::string spec = source_path("tests/design/data/study_zeta.yaml");
  auto r = run_cli(fmt::format("design {} --shard 3/2 --out {}", spec, dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "--shard 3/2:1:1: error: expected K/N with 1 <= K <= N, e.g. 2/4\n");
  r = run_cli(fmt::format("design {} --shard 6/6 --out {}", spec, dir / "out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "--shard 6/6:1:1: error: the design has 5 points: at most 5 shards\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace mvdc::design
