// Validation before the first step (errors and warnings), sweep validation over every grid point,
// failures that keep finished runs, and the small output rules (case names, CSV digits, metrics).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "layers/builtins.h"
#include "runner/metrics.h"
#include "scenario/scenario.h"
#include "studies/sweep.h"
#include "test_paths.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::source_path;

const std::string kPaper = source_path("graphs/paper/paper_scenario.yaml");

std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

std::string joined(const std::vector<Diagnostic>& list) {
  std::string out;
  for (const auto& d : list) out += (out.empty() ? "" : "\n") + d.to_string();
  return out;
}

// Every tests/runner/warning_scenarios/NAME.yaml loads without error and warns exactly NAME.expected.
TEST(Checks, WarningCorpus) {
  const std::filesystem::path dir = source_path("tests/runner/warning_scenarios");
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string relative = "tests/runner/warning_scenarios/" + entry.path().filename().string();
    const std::string expected =
        trimmed(test::read_text(entry.path().string().substr(0, entry.path().string().size() - 5) + ".expected"));
    SCOPED_TRACE(relative);
    std::vector<Diagnostic> warnings;
    ScenarioOptions options;
    options.warnings = &warnings;
    try {
      load_scenario(relative, options);
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
    }
    EXPECT_EQ(joined(warnings), expected);
    ++count;
  }
  EXPECT_EQ(count, 15);
}

TEST(Checks, ShippedScenariosHaveNoWarnings) {
  for (const char* file :
       {"graphs/paper/paper_scenario.yaml", "graphs/paper/damping_sweep.yaml", "graphs/paper/contact_loss.yaml",
        "graphs/paper/delay_sweep.yaml", "graphs/paper/panda_damping.yaml", "graphs/paper/panda_contact_loss.yaml"}) {
    if (!std::filesystem::exists(source_path(file))) continue;
    std::vector<Diagnostic> warnings;
    ScenarioOptions options;
    options.warnings = &warnings;
    load_scenario(source_path(file), options);
    EXPECT_EQ(joined(warnings), "") << file;
  }
}

TEST(Checks, WarningsAreReportedOnceOverCases) {
  // the zero stiffness is in every case of this file: one warning
  test::TempDir dir;
  std::ofstream(dir / "two.yaml") << test::read_text(
                                         source_path("tests/runner/warning_scenarios/zero_impedance_stiffness.yaml"))
                                  << "cases:\n  a: {}\n  b: {duration: 2}\n";
  std::vector<Diagnostic> warnings;
  ScenarioOptions options;
  options.warnings = &warnings;
  EXPECT_EQ(load_scenario(dir / "two.yaml", options).size(), 2u);
  EXPECT_EQ(warnings.size(), 1u) << joined(warnings);
}

TEST(Checks, CaseNameSurvivesItsEffectiveYaml) {
  auto cases = load_scenario(source_path("graphs/paper/damping_sweep.yaml"), {{}, {"zeta_2"}});
  ASSERT_EQ(cases.size(), 1u);
  test::TempDir dir;
  std::ofstream(dir / "effective.yaml") << cases[0].effective_yaml;
  // the controller is inlined, so the copy runs from anywhere
  auto again = load_scenario(dir / "effective.yaml", {});
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].name, "zeta_2");
  EXPECT_EQ(again[0].effective_yaml, cases[0].effective_yaml);
  // without cases: the default name is not written
  EXPECT_EQ(load_scenario(kPaper, {})[0].effective_yaml.find("name:"), std::string::npos);
}

// robot.urdf is relative to the scenario's folder: the effective YAML names it absolute, so that
// it loads from the folder a run writes it to; a study's hash (kAsWritten) keeps it as written.
TEST(Checks, AUrdfCasesEffectiveYamlLoadsFromAnotherFolder) {
  const std::string file = source_path("graphs/paper/panda_damping.yaml");
  auto cases = load_scenario(file, {{}, {"zeta_3"}});
  ASSERT_EQ(cases.size(), 1u);
  const std::string urdf = (std::filesystem::absolute(source_path("models/panda/panda.urdf"))).lexically_normal();
  EXPECT_NE(cases[0].effective_yaml.find("\n  urdf: " + urdf + "\n"), std::string::npos) << cases[0].effective_yaml;
  test::TempDir dir;
  std::ofstream(dir / "effective.yaml") << cases[0].effective_yaml;
  auto again = load_scenario(dir / "effective.yaml", {});
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].effective_yaml, cases[0].effective_yaml);
  EXPECT_EQ(std::filesystem::absolute(again[0].robot.urdf_path).lexically_normal(),
            std::filesystem::absolute(cases[0].robot.urdf_path).lexically_normal());
  // the run's file (cases kept) the same way; the hash's text as the scenario writes it
  std::string run_file;
  ScenarioOptions o;
  o.effective_yaml = &run_file;
  load_scenario(file, o);
  EXPECT_NE(run_file.find("\n  urdf: " + urdf + "\n"), std::string::npos) << run_file;
  const std::string hashed = effective_scenario_yaml(file, {});
  EXPECT_NE(hashed.find("\n  urdf: ../../models/panda/panda.urdf\n"), std::string::npos) << hashed;
  // otherwise the same text
  const std::string relative = "../../models/panda/panda.urdf";
  std::string as_written = run_file;
  as_written.replace(as_written.find(urdf), urdf.size(), relative);
  EXPECT_EQ(as_written, hashed);
}

TEST(Checks, SetCreatesAnOptionalSectionTheFileLacks) {
  const std::string file = source_path("graphs/paper/contact_loss.yaml");
  ASSERT_EQ(test::read_text(file).find("outputs:"), std::string::npos);
  auto cases = load_scenario(file, {parse_set_arguments({"outputs.plot=false", "metrics.settle_band=0.05"}), {}});
  ASSERT_FALSE(cases.empty());
  EXPECT_FALSE(cases[0].outputs.plot);
  EXPECT_TRUE(cases[0].outputs.trace);
  EXPECT_DOUBLE_EQ(cases[0].metrics.settle_band, 0.05);
  // a created section is still read strictly, positioned at the --set argument
  try {
    load_scenario(file, {parse_set_arguments({"outputs.plto=false"}), {}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "--set outputs.plto=false:1:14: error: outputs.plto: unknown key 'plto' (did you mean 'plot'?); valid keys: manipulability, plot, robot_state, trace, trace_every");
  }
}

TEST(Checks, SetMiddleKeySuggestsTheClosestKey) {
  try {
    load_scenario(kPaper, {parse_set_arguments({"controller.nodes.admitance.mass=2"}), {}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "--set controller.nodes.admitance.mass=2:1:33: error: controller.nodes.admitance.mass: no key "
                 "'controller.nodes.admitance' to set (did you mean 'admittance'?)");
  }
}

SweepOptions sweep_options(const std::string& out, std::vector<std::string> params) {
  SweepOptions o;
  for (const auto& p : params) o.params.push_back(parse_sweep_param(p));
  o.scenario.sets = parse_set_arguments({"duration=0.05", "outputs.plot=false"});
  o.out_dir = out;
  o.progress = false;
  return o;
}

TEST(Checks, SweepReportsTheErrorsOfEveryGridPointAsParam) {
  test::TempDir dir;
  try {
    run_sweep(kPaper, sweep_options(dir / "out", {"duration=0.05,-1,-2"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "--param duration=0.05,-1,-2:1:10: error: duration: must be positive, found -1\n"
                 "--param duration=0.05,-1,-2:1:10: error: duration: must be positive, found -2");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // a wrong path: one error for the whole --param, not one per value
  try {
    run_sweep(kPaper, sweep_options(dir / "out", {"controller.nodes.admitance.mass=1,2"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "--param controller.nodes.admitance.mass=1,2:1:33: error: controller.nodes.admitance.mass: no key "
                 "'controller.nodes.admitance' to set (did you mean 'admittance'?)");
  }
}

TEST(Checks, SweepRefusesAHugeGridBeforeLoadingIt) {
  std::string a = "sensors.force.noise_std=0", b = "sensors.force.seed=0";
  for (int i = 1; i < 400; ++i) {
    a += ",0";
    b += "," + std::to_string(i);
  }
  test::TempDir dir;
  try {
    run_sweep(kPaper, sweep_options(dir / "out", {a, b}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "--param: error: 1 case x 400 values x 400 values = 1.6e+05 runs, 1.6e+05 in this shard; a sweep runs at "
        "most 100000 per shard (every run is loaded and validated before the first starts): split it with --shard K/N");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Checks, AFailedSweepRunKeepsTheFinishedRuns) {
  test::TempDir dir;
  SweepOptions o = sweep_options(dir / "out", {"sensors.force.noise_std=0,0.1,0.2"});
  o.traces = true;
  // run 1's folder cannot be created: a file is in its place
  std::filesystem::create_directories(dir / "out/runs");
  std::ofstream(dir / "out/runs/1") << "in the way\n";
  try {
    run_sweep(kPaper, o);
    FAIL() << "no error";
  } catch (const SweepFailure& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("run 1 (default): ", 0), 0u) << what;
    EXPECT_NE(what.find("the 2 finished runs are in " + (dir / "out/summary.partial.csv")), std::string::npos) << what;
  }
  const std::string partial = test::read_text(dir / "out/summary.partial.csv");
  EXPECT_EQ(std::count(partial.begin(), partial.end(), '\n'), 3) << partial;  // header, runs 0 and 2
  EXPECT_EQ(partial.find("\n1,"), std::string::npos) << partial;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/runs/0/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/runs/2/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/summary.csv"));
}

TEST(Checks, SummaryCsvPrintsNineSignificantDigits) {
  SweepRun r;
  r.case_name = "c";
  r.result.metrics = {
      {"a", 0.1 + 0.2}, {"b", 10.0}, {"c", 1.0 / 3.0}, {"d", std::numeric_limits<double>::quiet_NaN()}, {"e", 2.5e-7}};
  EXPECT_EQ(sweep_summary_csv({}, {r}, true), "run,case,a,b,c,d,e\n0,c,0.3,10,0.333333333,,2.5e-07\n");
}

using test::metric;

TEST(Checks, OvershootAndRippleAreDefinedWhenTheForceConvergesFromBelow) {
  // f(t) = 10 (1 - exp(-t / 0.1)) never reaches 10 N; it enters the 2 % band at t = 0.1 ln 50
  MetricSeries s;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 0.001;
    s.t.push_back(t);
    s.force.push_back(10.0 * (1.0 - std::exp(-t / 0.1)));
    s.position.push_back(0.0);
  }
  MetricsInput in;
  in.desired_force = 10.0;
  in.settle_band = 0.02;
  const Metrics m = compute_metrics(s, in);
  EXPECT_DOUBLE_EQ(metric(m, "overshoot_percent"), 0.0);
  const std::size_t enter = static_cast<std::size_t>(std::ceil(0.1 * std::log(50.0) / 0.001));
  EXPECT_NEAR(metric(m, "ripple"), s.force.back() - s.force[enter], 1e-12);
  EXPECT_NEAR(metric(m, "ripple"), 0.2 - 10.0 * std::exp(-1.999 / 0.1), 5e-3);
  // a force that reaches F_d keeps its definition: from the first time it reaches it
  MetricSeries up = s;
  for (std::size_t i = 1000; i < up.force.size(); ++i) up.force[i] = i < 1100 ? 11.0 : 10.0;
  const Metrics m2 = compute_metrics(up, in);
  EXPECT_NEAR(metric(m2, "overshoot_percent"), 10.0, 1e-12);
  EXPECT_NEAR(metric(m2, "ripple"), 1.0, 1e-12);
}

TEST(Checks, DotLabelsForcesByType) {
  auto graph = load_graph_string(
      "axes: [z]\n"
      "nodes:\n"
      "  target: {type: target, position: [0]}\n"
      "  layer:\n"
      "    type: virtual_dynamics\n"
      "    reference: target\n"
      "    mass: 1\n"
      "    stiffness: 100\n"
      "    damping_ratio: 1\n"
      "    virtual_forces:\n"
      "      - {type: delayed_external_force, name: sensed}\n"
      "      - {type: force_error_integral, gain: [1], desired_force: [5]}\n"
      "  impedance: {type: impedance, reference: layer, stiffness: 1000}\n",
      builtin_registry(), "dot.yaml");
  const std::string dot = graph_to_dot(*graph);
  EXPECT_NE(dot.find("layer\\n(virtual_dynamics)\\n+ sensed (delayed_external_force)\\n+ force_error_integral\""),
            std::string::npos)
      << dot;
}

}  // namespace
}  // namespace mvdc::sim
