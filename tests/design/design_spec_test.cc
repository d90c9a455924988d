// The design spec reader (design/design_spec.h): a good spec read back, the grid values in
// closed form, and every bad input reported at once, located in the spec.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "../runner/test_paths.h"
#include "design/design_spec.h"
#include "scenario/expectations.h"

namespace mvdc::design {
namespace {

using test::source_path;

const std::string kFixture = "tests/design/data/delay_zeta.yaml";

// A spec written to a fresh folder, "@PAPER@" standing for the shipped graphs/paper folder.
struct TempSpec {
  test::TempDir dir;
  std::string path = dir / "spec.yaml";
  explicit TempSpec(std::string text) {
    for (std::size_t at; (at = text.find("@PAPER@")) != std::string::npos;)
      text.replace(at, 7, source_path("graphs/paper"));
    std::ofstream(path) << text;
  }
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
    s.replace(at, from.size(), to);
  return s;
}

// Every error of loading `text`, the spec's file named "spec.yaml" (or "no error").
std::string errors_of(const std::string& text) {
  TempSpec spec(text);
  try {
    load_design_spec(spec.path);
  } catch (const ConfigError& e) {
    return replace_all(e.what(), spec.path, "spec.yaml");
  }
  return "no error";
}

// The warnings of loading `text`, one per line.
std::string warnings_of(const std::string& text) {
  TempSpec spec(text);
  std::vector<Diagnostic> warnings;
  load_design_spec(spec.path, &warnings);
  std::string out;
  for (const auto& w : warnings) out += replace_all(w.to_string(), spec.path, "spec.yaml") + "\n";
  return out;
}

DesignParameter range_parameter(DesignParameter::Scale scale, double low, double high, int levels) {
  DesignParameter p;
  p.scale = scale;
  p.low = low;
  p.high = high;
  p.levels = levels;
  return p;
}

using Values = std::vector<std::string>;

// `set:` as the --set arguments it is shown as in messages
Values arguments_of(const std::vector<Override>& sets) {
  Values out;
  for (const Override& o : sets) out.push_back(o.argument);
  return out;
}

TEST(DesignSpec, ReadsTheSampleSpecFieldByField) {
  std::vector<Diagnostic> warnings;
  const DesignSpec s = load_design_spec(source_path(kFixture), &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(s.file, source_path(kFixture));
  EXPECT_EQ(s.scenario, source_path("graphs/paper/delay_sweep.yaml"));
  EXPECT_EQ(s.case_name, "zeta_3");
  EXPECT_EQ(arguments_of(s.sets), (Values{"outputs.trace=false", "metrics.settle_band=0.02"}));
  ASSERT_EQ(s.parameters.size(), 1u);
  const DesignParameter& z = s.parameters[0];
  EXPECT_EQ(z.name, "zeta");
  EXPECT_EQ(z.paths, (std::vector<std::string>{"controller.nodes.admittance.damping_ratio",
                                               "controller.nodes.force_control.damping_ratio"}));
  EXPECT_EQ(z.scale, DesignParameter::Scale::kLog);
  EXPECT_EQ(z.low, 1.0);
  EXPECT_EQ(z.high, 10.0);
  EXPECT_EQ(z.levels, 7);
  EXPECT_EQ(z.mark.line, 6);
  EXPECT_EQ(z.mark.column, 3);
  ASSERT_EQ(s.conditions.size(), 1u);
  const DesignCondition& c = s.conditions[0];
  EXPECT_EQ(c.name, "dead_time");
  EXPECT_EQ(c.distribution.path, "sensors.force.dead_time");
  EXPECT_EQ(c.distribution.kind, sim::Distribution::Kind::kUniform);
  EXPECT_EQ(c.distribution.a, 0.005);
  EXPECT_EQ(c.distribution.b, 0.03);
  EXPECT_EQ(c.nominal, "0.01");  // the scenario's own dead time
  ASSERT_EQ(s.requirements.size(), 2u);
  EXPECT_EQ(s.requirements[0].condition.text(), "delay_margin_s > 1.2 * dead_time");
  EXPECT_EQ(s.requirements[0].probability, 0.95);
  EXPECT_EQ(s.requirements[0].name, "delay_margin_s > 1.2 * dead_time");
  EXPECT_EQ(s.requirements[1].name, "settles");
  EXPECT_EQ(s.objective.expression.text(), "settling_time");
  EXPECT_TRUE(s.objective.minimize);
  EXPECT_EQ(s.max_samples, 160);
  EXPECT_EQ(s.batch, 16);
  EXPECT_EQ(s.compare_samples, 50);
  EXPECT_EQ(s.baseline, (std::vector<std::string>{"3"}));
  EXPECT_EQ(s.text, test::read_text(source_path(kFixture)));
}

// --- the grid values --------------------------------------------------------------------------

TEST(DesignSpecValues, LinearIsEqualStepsWithExactEnds) {
  using S = DesignParameter::Scale;
  EXPECT_EQ(range_parameter(S::kLinear, 1, 10, 7).values(), (Values{"1", "2.5", "4", "5.5", "7", "8.5", "10"}));
  // 0.1 + 2 * 0.1 is 0.30000000000000004 in doubles: the grid value is 0.3
  EXPECT_EQ(range_parameter(S::kLinear, 0.1, 0.5, 5).values(), (Values{"0.1", "0.2", "0.3", "0.4", "0.5"}));
  EXPECT_EQ(range_parameter(S::kLinear, -1, 1, 2).values(), (Values{"-1", "1"}));
  EXPECT_EQ(range_parameter(S::kLinear, 0, 1, 3).values(), (Values{"0", "0.5", "1"}));
}

TEST(DesignSpecValues, LogIsGeometricWithExactEnds) {
  using S = DesignParameter::Scale;
  EXPECT_EQ(range_parameter(S::kLog, 1, 100, 3).values(), (Values{"1", "10", "100"}));
  EXPECT_EQ(range_parameter(S::kLog, 0.5, 8, 5).values(), (Values{"0.5", "1", "2", "4", "8"}));
  EXPECT_EQ(range_parameter(S::kLog, 1e-3, 1, 4).values(), (Values{"0.001", "0.01", "0.1", "1"}));
  // 1e4 * sqrt(10), to 15 significant digits
  EXPECT_EQ(range_parameter(S::kLog, 1e4, 1e5, 3).values(), (Values{"10000", "31622.7766016838", "100000"}));
  // the sample spec's zeta: 10^(k/6), each ratio 1.4678 to 1e-14
  const Values zeta = range_parameter(S::kLog, 1, 10, 7).values();
  ASSERT_EQ(zeta.size(), 7u);
  EXPECT_EQ(zeta.front(), "1");
  EXPECT_EQ(zeta.back(), "10");
  for (std::size_t k = 0; k < zeta.size(); ++k)
    EXPECT_NEAR(std::stod(zeta[k]), std::pow(10.0, static_cast<double>(k) / 6.0),
                1e-14 * std::pow(10.0, static_cast<double>(k) / 6.0))
        << k;
}

TEST(DesignSpecValues, IntegerIsTheRoundedLinearGridWithoutRepeats) {
  using S = DesignParameter::Scale;
  EXPECT_EQ(range_parameter(S::kInteger, 1, 4, 4).values(), (Values{"1", "2", "3", "4"}));
  // 1, 1.5, 2, ..., 4 rounded half away from zero: 1, 2, 2, 3, 3, 4, 4 -> no repeats
  EXPECT_EQ(range_parameter(S::kInteger, 1, 4, 7).values(), (Values{"1", "2", "3", "4"}));
  // 0, 2.5, 5, 7.5, 10 -> 0, 3, 5, 8, 10
  EXPECT_EQ(range_parameter(S::kInteger, 0, 10, 5).values(), (Values{"0", "3", "5", "8", "10"}));
  // -1, -0.5 (rounds to -1: a repeat), 0 (never "-0"), 0.5 -> 1, 1
  EXPECT_EQ(range_parameter(S::kInteger, -1, 1, 5).values(), (Values{"-1", "0", "1"}));
}

TEST(DesignSpecValues, ChoicesAreTheirYamlTexts) {
  DesignParameter p;
  p.scale = DesignParameter::Scale::kChoice;
  p.choices = {"previous_step", "[1, 2]"};
  EXPECT_EQ(p.values(), p.choices);
}

// Read from a file: an integer scale without levels has every integer of its range; choices keep
// their YAML text (quotes, flow lists); numbers their text as written.
TEST(DesignSpec, ReadsEveryScaleAndTheOnlyCase) {
  TempSpec spec(R"(scenario: @PAPER@/paper_scenario.yaml
parameters:
  zeta: {paths: [controller.nodes.admittance.damping_ratio], range: [1, 4], levels: 4}
  k: {path: environment.objects.workpiece.stiffness, range: [1e4, 1e5], scale: log, levels: 3}
  every: {path: outputs.trace_every, range: [1, 10], scale: integer}
  sample: {path: sensors.force.sample, choices: [previous_step, "control_instant"]}
  gravity: {path: gravity, choices: [[0, 0, -9.81], [0, 0, -1.62]]}
conditions:
  dead_time:
    path: sensors.force.dead_time
    dist: uniform(0.005, 0.03, step=0.001)
    nominal: 0.020
  stiffness: {path: environment.objects.workpiece.damping, dist: 'choice(0, 10)'}
requirements:
  - condition: settling_time < 1 and zeta > 1
    probability: 0.9
objective: {maximize: delay_margin_s}
)");
  const DesignSpec s = load_design_spec(spec.path);
  EXPECT_EQ(s.case_name, "default");
  EXPECT_EQ(s.scenario, source_path("graphs/paper/paper_scenario.yaml"));
  ASSERT_EQ(s.parameters.size(), 5u);
  EXPECT_EQ(s.parameters[0].values(), (Values{"1", "2", "3", "4"}));
  EXPECT_EQ(s.parameters[1].values(), (Values{"10000", "31622.7766016838", "100000"}));
  EXPECT_EQ(s.parameters[2].scale, DesignParameter::Scale::kInteger);
  EXPECT_EQ(s.parameters[2].levels, 10);
  EXPECT_EQ(s.parameters[2].values(), (Values{"1", "2", "3", "4", "5", "6", "7", "8", "9", "10"}));
  EXPECT_EQ(s.parameters[3].scale, DesignParameter::Scale::kChoice);
  EXPECT_EQ(s.parameters[3].values(), (Values{"previous_step", "\"control_instant\""}));
  EXPECT_EQ(s.parameters[4].values(), (Values{"[0, 0, -9.81]", "[0, 0, -1.62]"}));
  ASSERT_EQ(s.conditions.size(), 2u);
  EXPECT_EQ(s.conditions[0].nominal, "0.020");  // as written
  EXPECT_EQ(s.conditions[1].distribution.kind, sim::Distribution::Kind::kChoice);
  EXPECT_EQ(s.conditions[1].nominal, "0");  // the scenario's workpiece damping
  EXPECT_FALSE(s.objective.minimize);
  EXPECT_EQ(s.objective.expression.text(), "delay_margin_s");
  EXPECT_EQ(s.max_samples, 400);  // the defaults
  EXPECT_EQ(s.batch, 16);
  EXPECT_EQ(s.compare_samples, 100);
  EXPECT_TRUE(s.baseline.empty());
  EXPECT_TRUE(s.sets.empty());
}

TEST(DesignSpec, TheScenarioIsRelativeToTheSpecsFolder) {
  // the tests run in the source folder: a relative spec path gives a relative scenario path
  const DesignSpec s = load_design_spec(kFixture);
  EXPECT_EQ(s.file, kFixture);
  EXPECT_EQ(s.scenario, "graphs/paper/delay_sweep.yaml");
}

// `set:` keeps each value as the spec parsed it (a flow list, a quoted string), shown by its YAML
// text, in the file's order.
TEST(DesignSpec, SetKeepsTheYamlTextOfEachValue) {
  TempSpec spec(R"(scenario: @PAPER@/paper_scenario.yaml
set:
  gravity: [0, 0, -9.81]
  sensors.force.sample: "control_instant"
  outputs: {trace: false, plot: false}
  duration: 2.50
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, choices: [2, 3]}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {minimize: settling_time}
)");
  const std::vector<Override> sets = load_design_spec(spec.path).sets;
  EXPECT_EQ(arguments_of(sets), (Values{"gravity=[0, 0, -9.81]", "sensors.force.sample=\"control_instant\"",
                                        "outputs={trace: false, plot: false}", "duration=2.50"}));
  ASSERT_EQ(sets.size(), 4u);
  EXPECT_EQ(sets[0].path, "gravity");
  ASSERT_TRUE(sets[0].value.IsSequence());
  EXPECT_EQ(sets[0].value[2].as<double>(), -9.81);
  EXPECT_EQ(sets[1].value.Tag(), "!");  // quoted: a string, as the scenario reads it
  EXPECT_EQ(sets[1].value.Scalar(), "control_instant");
  EXPECT_EQ(sets[2].value["plot"].Scalar(), "false");
  EXPECT_EQ(sets[3].value.Scalar(), "2.50");  // the text as written
  // named in messages as the --set of it: the value starts after "PATH="
  EXPECT_EQ(*sets[3].mark.file, "--set duration=2.50");
  EXPECT_EQ(sets[3].mark.column, 10);
}

TEST(DesignSpec, DesignExpressionNamesAreMetricsAnalysisParametersConditions) {
  const DesignSpec s = load_design_spec(source_path(kFixture));
  const ExpressionNames names = design_expression_names(s);
  std::vector<std::string> expected = sim::summary_metric_names();
  for (const auto& n : sim::analysis_metric_names()) expected.push_back(n);
  expected.push_back("zeta");
  expected.push_back("dead_time");
  EXPECT_EQ(names.values, expected);
  EXPECT_FALSE(names.columns.has_value());
}

// --- bad input: every error at once, located in the spec ------------------------------------------

TEST(DesignSpecErrors, AnEmptySpecMissesEveryRequiredKey) {
  EXPECT_EQ(errors_of(""),
            "spec.yaml:1:1: error: scenario: missing required key\n"
            "spec.yaml:1:1: error: parameters: missing required key\n"
            "spec.yaml:1:1: error: requirements: missing required key\n"
            "spec.yaml:1:1: error: objective: missing required key");
}

TEST(DesignSpecErrors, UnknownKeysWrongTypesAndBadGrids) {
  EXPECT_EQ(
      errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
requirments: []
parameters:
  zeta:
    path: controller.nodes.admittance.damping_ratio
    paths: [controller.nodes.force_control.damping_ratio]
    range: [10, 1]
    scale: quadratic
    levels: many
    step: 1
  k:
    path: controller.nodes.admittance.damping_ratio
    range: [0, 10]
    scale: log
    levels: 1
  n: {path: controller.nodes.force_control.damping_ratio, range: [0.5, 3], scale: integer}
  c: {path: sensors.force.sample, choices: []}
  d: {range: [1, 2], choices: [1]}
  e: {path: sensors.force.seed, range: 1, levels: 2}
  f: {path: sensors.force.cutoff_frequency, choices: [a, b, a], scale: log}
  g: {path: sensors.force.noise_std, range: [1, 2]}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {minimize: settling_time}
)"),
      "spec.yaml:9:12: error: parameters.zeta.scale: unknown value 'quadratic'; valid values: linear, log, integer\n"
      "spec.yaml:10:13: error: parameters.zeta.levels: expected an integer, found 'many'\n"
      "spec.yaml:7:12: error: parameters.zeta.paths: give `path` or `paths`, not both\n"
      "spec.yaml:8:12: error: parameters.zeta.range: needs low < high, found [10, 1]\n"
      "spec.yaml:11:5: error: parameters.zeta.step: unknown key 'step'; valid keys: "
      "choices, levels, path, paths, range, scale\n"
      "spec.yaml:14:12: error: parameters.k.range: a log scale needs low > 0, found 0\n"
      "spec.yaml:16:13: error: parameters.k.levels: at least 2 grid values (the ends), found 1\n"
      "spec.yaml:17:66: error: parameters.n.range: an integer scale needs integer ends, found [0.5, 3]\n"
      "spec.yaml:18:44: error: parameters.c.choices: expected a list of at least one value, found a list of 0\n"
      "spec.yaml:19:6: error: parameters.d: missing `path` or `paths` (the scenario key paths the parameter's "
      "value is written into)\n"
      "spec.yaml:19:31: error: parameters.d.choices: give `range` or `choices`, not both\n"
      "spec.yaml:20:40: error: parameters.e.range: expected a list of 2 numbers [low, high], found '1'\n"
      "spec.yaml:21:61: error: parameters.f.choices[2]: 'a' is already a choice\n"
      "spec.yaml:21:72: error: parameters.f.scale: a choice list takes no `scale`: its values are the choices\n"
      "spec.yaml:22:6: error: parameters.g.levels: missing required key (the number of grid values, ends "
      "included)\n"
      "spec.yaml:3:1: error: requirments: unknown key 'requirments' (did you mean 'requirements'?); valid keys: "
      "baseline, case, certify, compare, conditions, description, objective, parameters, requirements, "
      "scenario, set");
}

TEST(DesignSpecErrors, NamesConditionsRequirementsAndTheObjective) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
parameters:
  settling_time: {path: controller.nodes.admittance.damping_ratio, range: [1, 4], levels: 4}
  k: {path: controller.nodes.force_control.damping_ratio, range: [1, 4], levels: 4}
  2x: {path: controller.nodes.admittance.mass, range: [1, 4], levels: 4}
conditions:
  delay_margin_s: {path: sensors.force.dead_time, dist: 'uniform(0.03, 0.005)'}
  k: {path: sensors.force.dead_time, dist: 'triangle(0, 1)'}
  dt: {path: sensors.force.dead_time, dist: uniform(0.005, 0.03)}
  noise: {path: sensors.force.noise_std, dist: 'uniform(0, 0.1)'}
requirements:
  - {condition: settling_time, probability: 1.5}
  - {condition: setling_time < 1 and zta > 1, probability: 0}
  - {condition: 'max(abs(f_ext.q - 10), t=2..4) < 0.2', probability: 0.9}
  - [1]
  - {probability: 0.9}
objective: {minimize: settling_time, maximize: overshoot_percent}
)"),
            "spec.yaml:4:3: error: parameters.settling_time: 'settling_time' is a metric's name: name the parameter "
            "otherwise\n"
            "spec.yaml:6:3: error: parameters.2x: '2x' is not a name expressions can read: letters, digits and _, not "
            "starting with a digit\n"
            "spec.yaml:8:3: error: conditions.delay_margin_s: 'delay_margin_s' is an analysis value's name: name the "
            "condition otherwise\n"
            "spec.yaml:8:57: error: conditions.delay_margin_s.dist: uniform(a,b): needs a < b, found a = 0.03, b = "
            "0.005\n"
            "spec.yaml:9:3: error: conditions.k: 'k' is also a parameter's name: name the condition otherwise\n"
            "spec.yaml:9:44: error: conditions.k.dist: unknown distribution 'triangle': expected uniform, loguniform, "
            "normal, lognormal or choice\n"
            "spec.yaml:10:45: error: conditions.dt.dist: 'uniform(0.005' ends at a comma: inside {...} quote the "
            "distribution, e.g. dist: 'loguniform(1e4, 1e5)'\n"
            "spec.yaml:10:60: error: conditions.dt.0.03): unknown key '0.03)'; valid keys: dist, nominal, path\n"
            "spec.yaml:13:45: error: requirements[0].probability: must be between 0 and 1 (both excluded), found 1.5\n"
            "spec.yaml:13:17: error: requirements[0].condition: expected a condition (a comparison such as "
            "'settling_time < 1'), found the number 'settling_time'\n"
            "spec.yaml:14:60: error: requirements[1].probability: must be between 0 and 1 (both excluded), found 0\n"
            "spec.yaml:16:5: error: requirements[3]: expected a mapping, found a list of 1\n"
            "spec.yaml:17:5: error: requirements[4].condition: missing required key\n"
            "spec.yaml:18:48: error: objective.maximize: give `minimize` or `maximize`, not both\n"
            "spec.yaml:11:17: error: conditions.noise.path: the scenario leaves sensors.force.noise_std out (its "
            "default applies): give the condition a `nominal:`\n"
            "spec.yaml:14:17: error: requirements[1].condition: unknown name 'setling_time' (did you mean "
            "'settling_time'?)\n"
            "spec.yaml:14:38: error: requirements[1].condition: unknown name 'zta' (did you mean 'dt'?)\n"
            "spec.yaml:15:26: error: requirements[2].condition: unknown trace column 'f_ext.q' (did you mean "
            "'f_ext.x'?)\n"
            "spec.yaml:15:41: error: requirements[2].condition: window t=2..4 ends after the run's duration (3 s)");
}

TEST(DesignSpecErrors, AnObjectiveNeedsMinimizeOrMaximize) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/paper_scenario.yaml
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 4], levels: 4}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {minimise: settling_time}
)"),
            "spec.yaml:6:13: error: objective.minimise: unknown key 'minimise' (did you mean 'minimize'?); valid "
            "keys: maximize, minimize\n"
            "spec.yaml:6:12: error: objective: give `minimize` or `maximize` (an expression such as "
            "'settling_time')");
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/paper_scenario.yaml
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 4], levels: 4}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {}
certify: {max_samples: 10, batch: 16}
compare: {samples: 0}
)"),
            "spec.yaml:6:12: error: objective: give `minimize` or `maximize` (an expression such as "
            "'settling_time')\n"
            "spec.yaml:7:35: error: certify.batch: a batch of 16 is more than max_samples = 10\n"
            "spec.yaml:8:20: error: compare.samples: must be positive, found 0");
}

TEST(DesignSpecErrors, TheCaseMustBeNamedAndExist) {
  const std::string rest = R"(
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 4], levels: 4}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {minimize: settling_time}
)";
  EXPECT_EQ(errors_of("scenario: @PAPER@/delay_sweep.yaml" + rest),
            "spec.yaml:1:1: error: case: the scenario has 4 cases: give `case:`, one of zeta_1, zeta_2, zeta_3, "
            "zeta_4");
  EXPECT_EQ(errors_of("scenario: @PAPER@/delay_sweep.yaml\ncase: zeta3" + rest),
            "spec.yaml:2:7: error: case: unknown case 'zeta3' (did you mean 'zeta_3'?); cases: zeta_1, zeta_2, "
            "zeta_3, zeta_4");
  EXPECT_EQ(errors_of("scenario: @PAPER@/../mvdfc.yaml" + rest),
            "spec.yaml:1:11: error: scenario: " + source_path("graphs/mvdfc.yaml") +
                " is not a scenario (it has neither robot: nor controller:)");
  EXPECT_EQ(errors_of("scenario: @PAPER@/no_such.yaml" + rest),
            "spec.yaml:1:11: error: scenario: " + source_path("graphs/paper/no_such.yaml") + ": cannot open file");
}

// The scenario refuses a path or a value: said at the spec's path (or `nominal:`, or `set:` key),
// with the value that was tried; a path that is not there is said once, not at every value.
TEST(DesignSpecErrors, PathsTheScenarioRefusesAreLocatedInTheSpec) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
set: {outputs.trac: false, metrics.settle_band: -1}
parameters:
  zeta:
    paths: [controller.nodes.admitance.damping_ratio, controller.nodes.force_control.damping_ratio]
    range: [-1, 10]
    levels: 3
  mode: {path: sensors.force.sample, choices: [previous_step, control_instant, exact]}
conditions:
  lag: {path: sensors.force.time_constant, dist: 'uniform(0, 0.1)', nominal: -1}
requirements:
  - {condition: settling_time < 1, probability: 0.95}
objective: {minimize: settling_time}
)"),
            "spec.yaml:3:7: error: set.outputs.trac: unknown key 'trac' (did you mean 'trace'?); valid keys: "
            "manipulability, plot, robot_state, trace, trace_every\n"
            "spec.yaml:3:28: error: set.metrics.settle_band: must be positive, found -1\n"
            "spec.yaml:6:13: error: parameters.zeta.paths[0]: controller.nodes.admitance.damping_ratio = -1: no key "
            "'controller.nodes.admitance' to set (did you mean 'admittance'?)\n"
            "spec.yaml:11:78: error: conditions.lag.nominal: sensors.force.time_constant = -1: must be non-negative, "
            "found -1\n"
            "spec.yaml:6:55: error: parameters.zeta.paths[1]: controller.nodes.force_control.damping_ratio = -1: must "
            "be non-negative, found -1\n"
            "spec.yaml:9:16: error: parameters.mode.path: sensors.force.sample = exact: unknown value 'exact'; valid "
            "values: previous_step, control_instant");
}

// The grid's last value is tried on the scenario too, not only its first.
TEST(DesignSpecErrors, AValueRefusedOnlyAtTheGridsEnd) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/paper_scenario.yaml
parameters:
  substeps: {path: physics_substeps, range: [1, 2000], scale: integer}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {minimize: settling_time}
)"),
            "spec.yaml:3:20: error: parameters.substeps.path: physics_substeps = 2000: must be 1 to 1000, found 2000");
}

TEST(DesignSpecErrors, TheBaselineGivesEveryParameterOnce) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 10], scale: log, levels: 3}
  fc: {path: controller.nodes.force_control.damping_ratio, range: [1, 4], scale: integer}
  mode: {path: sensors.force.sample, choices: [previous_step, control_instant]}
requirements:
  - {condition: settling_time < 1, probability: 0.95}
objective: {minimize: settling_time}
baseline: {zeta: 3, fc: 2.5, mode: exact, extra: 1}
)"),
            "spec.yaml:10:25: error: baseline.fc: expected an integer, found '2.5'\n"
            "spec.yaml:10:36: error: baseline.mode: 'exact' is not one of the choices previous_step, control_instant\n"
            "spec.yaml:10:43: error: baseline.extra: unknown key 'extra'; valid keys: fc, mode, zeta");
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 10], scale: log, levels: 3}
  fc: {path: controller.nodes.force_control.damping_ratio, range: [1, 4], scale: integer}
requirements:
  - {condition: settling_time < 1, probability: 0.95}
objective: {minimize: settling_time}
baseline: {zeta: 3}
)"),
            "spec.yaml:9:11: error: baseline.fc: missing required key (every parameter needs a baseline value)");
  // a complete baseline is loaded too: its values are said at the baseline
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 10], scale: log, levels: 3}
  fc: {path: controller.nodes.force_control.damping_ratio, range: [1, 4], scale: integer}
requirements:
  - {condition: settling_time < 1, probability: 0.95}
objective: {minimize: settling_time}
baseline: {zeta: -3, fc: 2}
)"),
            "spec.yaml:9:18: error: baseline.zeta: controller.nodes.admittance.damping_ratio = -3: must be "
            "non-negative, found -3");
}

TEST(DesignSpecErrors, AGridOfMoreThan100000Points) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/paper_scenario.yaml
parameters:
  a: {path: controller.nodes.admittance.damping_ratio, range: [1, 4], levels: 400}
  b: {path: controller.nodes.force_control.damping_ratio, range: [1, 4], levels: 300}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {minimize: settling_time}
)"),
            "spec.yaml:3:3: error: parameters: the grid has 120000 points (a 400 x b 300): at most 100000");
  // an integer scale without levels has every integer of its range
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/paper_scenario.yaml
parameters:
  every: {path: outputs.trace_every, range: [1, 1e9], scale: integer}
requirements:
  - {condition: settling_time < 1, probability: 0.9}
objective: {minimize: settling_time}
)"),
            "spec.yaml:3:3: error: parameters: the grid has 1000000000 points (every 1000000000): at most 100000");
}

// Every condition's law is tried on the scenario: its ends and one draw, said at the `dist:`.
TEST(DesignSpecErrors, DrawsTheScenarioRefusesAreLocatedAtTheDistribution) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 10], scale: log, levels: 3}
conditions:
  dead_time: {path: sensors.force.dead_time, dist: 'uniform(0.005, 0.03)'}
  noise: {path: sensors.force.noise_std, dist: 'normal(0.05, 0.1, min=-0.1, max=0.2)', nominal: 0}
  sample: {path: sensors.force.sample, dist: 'choice(previous_step, exact)', nominal: previous_step}
requirements:
  - {condition: settling_time < 1, probability: 0.95}
objective: {minimize: settling_time}
)"),
            "spec.yaml:7:48: error: conditions.noise.dist: sensors.force.noise_std = -0.1 (the distribution's low "
            "end): must be non-negative, found -0.1\n"
            "spec.yaml:8:46: error: conditions.sample.dist: sensors.force.sample = exact (one of its choices): unknown "
            "value 'exact'; valid values: previous_step, control_instant\n"
            "spec.yaml:6:52: error: conditions.dead_time.dist: sensors.force.dead_time = 0.02233780347525573 (a "
            "draw): 0.0223378 s is not a multiple of the control period 0.001 s; uniform(a, b, step=s) draws only a "
            "+ k s");
}

TEST(DesignSpecErrors, APathIsWrittenByOneParameterOrCondition) {
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
parameters:
  zeta: {paths: [controller.nodes.admittance.damping_ratio, controller.nodes.admittance.damping_ratio], range: [1, 4], levels: 4}
  fc: {path: controller.nodes.admittance.damping_ratio, range: [1, 4], levels: 4}
conditions:
  dead_time: {path: sensors.force.dead_time, dist: 'uniform(0.005, 0.03, step=0.001)'}
  delay: {path: sensors.force.dead_time, dist: 'uniform(0.005, 0.03, step=0.001)'}
requirements:
  - {condition: settling_time < 1, probability: 0.95}
objective: {minimize: settling_time}
)"),
            "spec.yaml:4:61: error: parameters.zeta.paths[1]: controller.nodes.admittance.damping_ratio is also "
            "written by parameters.zeta: give each path to one of them\n"
            "spec.yaml:5:14: error: parameters.fc.path: controller.nodes.admittance.damping_ratio is also written by "
            "parameters.zeta: give each path to one of them\n"
            "spec.yaml:8:17: error: conditions.delay.path: sensors.force.dead_time is also written by "
            "conditions.dead_time: give each path to one of them");
}

TEST(DesignSpecErrors, TheSpecFileItself) {
  EXPECT_EQ(errors_of("scenario: [a\n"), "spec.yaml:2:1: error: YAML syntax: end of sequence flow not found");
  try {
    load_design_spec("no/such/spec.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "no/such/spec.yaml: error: cannot open file");
  }
}

// The scenario's own errors are said in the scenario, with the spec's.
TEST(DesignSpecErrors, ABadScenarioIsReportedInTheScenario) {
  test::TempDir dir;
  std::string scenario = test::read_text(source_path("graphs/paper/paper_scenario.yaml"));
  scenario = replace_all(scenario, "controller: ../mvdfc.yaml", "controller: " + source_path("graphs/mvdfc.yaml"));
  scenario = replace_all(scenario, "duration: 3.0", "duration: -3.0");
  std::ofstream(dir / "scenario.yaml") << scenario;
  const std::string errors = errors_of(R"(scenario: )" + (dir / "scenario.yaml") + R"(
parameters:
  zeta: {path: controller.nodes.admittance.damping_ratio, range: [1, 4], levels: 4}
requirements:
  - {condition: setling_time < 1, probability: 0.9}
objective: {minimize: settling_time}
)");
  EXPECT_EQ(errors, (dir / "scenario.yaml") +
                        ":5:11: error: duration: must be positive, found -3\n"
                        "spec.yaml:5:17: error: requirements[0].condition: unknown name 'setling_time' (did you mean "
                        "'settling_time'?)");
}

// Every section of the wrong shape: an error each, nothing read from it.
TEST(DesignSpecErrors, SectionsOfTheWrongShape) {
  EXPECT_EQ(errors_of(R"(scenario: [a, b]
case: {a: 1}
set: [1]
parameters: [1, 2]
conditions: []
requirements: {a: 1}
objective: 3
certify: 5
compare: [1]
baseline: 3
description: 1
)"),
            "spec.yaml:1:11: error: scenario: expected a name, found a list of 2\n"
            "spec.yaml:2:7: error: case: expected a name, found a mapping\n"
            "spec.yaml:3:6: error: set: expected a mapping, found a list of 1\n"
            "spec.yaml:4:13: error: parameters: expected a mapping, found a list of 2\n"
            "spec.yaml:5:13: error: conditions: expected a mapping, found a list of 0\n"
            "spec.yaml:6:15: error: requirements: expected a list of {condition: ..., probability: ...}, found a "
            "mapping\n"
            "spec.yaml:7:12: error: objective: expected a mapping, found '3'\n"
            "spec.yaml:8:10: error: certify: expected a mapping, found '5'\n"
            "spec.yaml:9:10: error: compare: expected a mapping, found a list of 1\n"
            "spec.yaml:10:11: error: baseline: expected a mapping, found '3'");
  EXPECT_EQ(errors_of(R"(scenario: @PAPER@/paper_scenario.yaml
parameters:
  zeta: 3
  k: {}
conditions:
  dead_time: 0.01
  noise: {}
requirements:
  - {condition: [1], probability: [1]}
  - {condition: '', probability: 0.9}
  - {condition: settling_time <, probability: 0.9}
objective: {minimize: {a: 1}}
)"),
            "spec.yaml:3:9: error: parameters.zeta: expected a mapping, found '3'\n"
            "spec.yaml:4:6: error: parameters.k: missing `path` or `paths` (the scenario key paths the parameter's "
            "value is written into)\n"
            "spec.yaml:4:6: error: parameters.k: missing `range` or `choices` (the parameter's values)\n"
            "spec.yaml:6:14: error: conditions.dead_time: expected a mapping, found '0.01'\n"
            "spec.yaml:7:10: error: conditions.noise.path: missing required key\n"
            "spec.yaml:7:10: error: conditions.noise.dist: missing required key\n"
            "spec.yaml:9:35: error: requirements[0].probability: expected a number, found a list of 1\n"
            "spec.yaml:9:17: error: requirements[0].condition: expected a condition such as 'settling_time < 1', "
            "found a list of 1\n"
            "spec.yaml:10:17: error: requirements[1].condition: expected a condition such as 'settling_time < 1', "
            "found ''\n"
            "spec.yaml:11:32: error: requirements[2].condition: expected a number, a name or '(', found the end of "
            "the expression\n"
            "spec.yaml:12:23: error: objective.minimize: expected an expression such as 'settling_time', found a "
            "mapping");
}

// --- warnings ---------------------------------------------------------------------------------

TEST(DesignSpecWarnings, ALowProbabilityAndARangeWithoutTheScenariosValue) {
  EXPECT_EQ(warnings_of(R"(scenario: @PAPER@/delay_sweep.yaml
case: zeta_3
parameters:
  zeta:
    paths: [controller.nodes.admittance.damping_ratio, controller.nodes.force_control.damping_ratio]
    range: [4, 10]
    levels: 4
  k: {path: environment.objects.workpiece.stiffness, range: [1e4, 1e5], scale: log, levels: 3}
requirements:
  - {condition: settling_time < 1, probability: 0.4}
  - {condition: delay_margin_s > 0.01, probability: 0.5}
objective: {minimize: settling_time}
)"),
            "spec.yaml:10:49: warning: requirements[0].probability: 0.4 is below 0.5: the requirement may fail more "
            "often than it holds\n"
            "spec.yaml:6:12: warning: parameters.zeta.range: the scenario's own "
            "controller.nodes.admittance.damping_ratio = 3 is outside the range [4, 10]\n"
            "spec.yaml:6:12: warning: parameters.zeta.range: the scenario's own "
            "controller.nodes.force_control.damping_ratio = 3 is outside the range [4, 10]\n");
}

}  // namespace
}  // namespace mvdc::design
