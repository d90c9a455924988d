// Scenario loading: cases, --set overrides (also into a controller file), strict errors.
#include "scenario/scenario.h"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "studies/sweep.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

using test::source_path;

const std::string kPaper = source_path("graphs/paper/paper_scenario.yaml");
const std::string kSweep = source_path("graphs/paper/damping_sweep.yaml");

double node_ratio(const ScenarioCase& c, const std::string& node, int axis = 1) {
  const int i = c.graph->find(node);
  return c.graph->nodes()[static_cast<std::size_t>(i)].params.vector("damping_ratio")[axis];
}

// as the CLI loads: the --set arguments parsed, then the scenario loaded
std::string error_of(const std::string& path, const std::vector<std::string>& sets,
                     const std::vector<std::string>& cases = {}) {
  try {
    load_scenario(path, {parse_set_arguments(sets), cases});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string error_of_options(const std::string& path, const ScenarioOptions& options) {
  try {
    load_scenario(path, options);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, PaperScenarioHasTheDesignNumbers) {
  auto cases = load_scenario(kPaper, {});
  ASSERT_EQ(cases.size(), 1u);
  const ScenarioCase& c = cases[0];
  EXPECT_EQ(c.name, "default");
  EXPECT_DOUBLE_EQ(c.duration, 3.0);
  EXPECT_DOUBLE_EQ(c.control_period, 0.001);
  EXPECT_DOUBLE_EQ(c.force_sensor.dead_time, 0.01);
  ASSERT_EQ(c.objects.size(), 1u);
  EXPECT_EQ(c.objects[0].name, "workpiece");
  EXPECT_DOUBLE_EQ(c.objects[0].contact.stiffness, 50000.0);
  const BoxGeometry& box = std::get<BoxGeometry>(c.objects[0].geometry);
  EXPECT_DOUBLE_EQ(box.center.z() + box.half_extents.z(), -0.5);  // top face
  EXPECT_EQ(c.graph->axis_names(), (std::vector<std::string>{"x", "z"}));
  EXPECT_EQ(c.metrics.axis, 1);
  EXPECT_DOUBLE_EQ(c.metrics.desired_force, 10.0);
  EXPECT_DOUBLE_EQ(node_ratio(c, "admittance"), 3.0);
}

TEST(Scenario, CasesOverrideTheControllerFile) {
  auto cases = load_scenario(kSweep, {});
  ASSERT_EQ(cases.size(), 4u);
  for (int z = 1; z <= 4; ++z) {
    const ScenarioCase& c = cases[static_cast<std::size_t>(z - 1)];
    EXPECT_EQ(c.name, "zeta_" + std::to_string(z));
    EXPECT_DOUBLE_EQ(node_ratio(c, "admittance"), z);
    EXPECT_DOUBLE_EQ(node_ratio(c, "force_control"), z);
  }
}

TEST(Scenario, SetOverridesAfterTheCase) {
  ScenarioOptions o;
  o.sets = parse_set_arguments({"sensors.force.dead_time=0.02", "controller.nodes.admittance.damping_ratio=3",
                                "controller.nodes.force_control.damping_ratio=[2, 5]"});
  o.cases = {"zeta_1"};
  auto cases = load_scenario(kSweep, o);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_DOUBLE_EQ(cases[0].force_sensor.dead_time, 0.02);
  EXPECT_DOUBLE_EQ(node_ratio(cases[0], "admittance"), 3.0);  // the command line wins over the case
  EXPECT_DOUBLE_EQ(node_ratio(cases[0], "force_control", 0), 2.0);
  EXPECT_DOUBLE_EQ(node_ratio(cases[0], "force_control", 1), 5.0);
}

TEST(Scenario, SetCanAddAKeyTheFileLacks) {
  auto cases = load_scenario(kPaper, {parse_set_arguments({"controller.nodes.admittance.integrator=exact"}), {}});
  const auto& node = cases[0].graph->nodes()[static_cast<std::size_t>(cases[0].graph->find("admittance"))];
  EXPECT_EQ(node.params.choice("integrator"), "exact");
}

// The "file" of a --set error is the argument; the column counts within it (1-based).
TEST(Scenario, BadSetValuePointsAtTheArgument) {
  EXPECT_EQ(error_of(kPaper, {"controller.nodes.admittance.mass=-1"}),
            "--set controller.nodes.admittance.mass=-1:1:34: error: nodes.admittance.mass: must be positive, found -1");
  EXPECT_EQ(error_of(kPaper, {"sensors.force.dead_time=abc"}),
            "--set sensors.force.dead_time=abc:1:25: error: sensors.force.dead_time: expected a number, found 'abc'");
  EXPECT_EQ(
      error_of(kPaper, {"sensor.force.dead_time=0.02"}),
      "--set sensor.force.dead_time=0.02:1:24: error: sensor.force.dead_time: no key 'sensor' to set (did you mean 'sensors'?)");
  EXPECT_EQ(error_of(kPaper, {"duration"}),
            "--set duration:1:1: error: expected PATH=VALUE, e.g. sensors.force.dead_time=0.02");
  // a typo in the last key is reported as the unknown key it is, at the argument
  EXPECT_EQ(
      error_of(kPaper, {"controller.nodes.admittance.stifness=3"}),
      "--set controller.nodes.admittance.stifness=3:1:38: error: nodes.admittance.stifness: unknown key 'stifness' "
      "(did you mean 'stiffness'?); valid keys: axes, damping, damping_ratio, initial, integrator, mass, reference, "
      "stiffness, type, virtual_forces");
}

// issue 28: a study's value built as an Override (a stability-map cell's dead time, a scalar node
// of its {:.9g} text) loads as the "PATH=VALUE" text it replaced: the same number, the same effective.yaml.
TEST(Scenario, AProgrammaticOverrideLoadsAsItsTextDid) {
  const double T = 0.012 + 3e-12;  // s; float noise below the 9 digits
  const std::string key = "sensors.force.dead_time";
  ScenarioOptions text, built;
  text.params = {parse_set_argument(fmt::format("{}={:.9g}", key, T), "--delay 0.005:0.02:0.001")};
  built.params = {make_override(key, YAML::Node(fmt::format("{:.9g}", T)), "--delay 0.005:0.02:0.001")};
  const ScenarioCase a = load_scenario(kPaper, text).front();
  const ScenarioCase b = load_scenario(kPaper, built).front();
  EXPECT_EQ(a.force_sensor.dead_time, 0.012);  // rounded to 9 digits, exactly the double of "0.012"
  EXPECT_EQ(b.force_sensor.dead_time, 0.012);
  EXPECT_NE(b.force_sensor.dead_time, T);
  EXPECT_EQ(a.effective_yaml, b.effective_yaml);
  EXPECT_NE(b.effective_yaml.find("    dead_time: 0.012\n"), std::string::npos) << b.effective_yaml;
  // an error about the value points at it as it did: the value starts after "KEY="
  built.params = {make_override(key, YAML::Node("0.0125"), "--delay 0.005:0.02:0.0005")};
  text.params = {parse_set_argument(key + "=0.0125", "--delay 0.005:0.02:0.0005")};
  const std::string expected =
      "--delay 0.005:0.02:0.0005:1:25: error: sensors.force.dead_time: 0.0125 s is not a multiple of the control "
      "period 0.001 s";
  EXPECT_EQ(error_of_options(kPaper, built), expected);
  EXPECT_EQ(error_of_options(kPaper, text), expected);
}

// The bad --set arguments are refused where they are parsed, with the messages the load gave.
TEST(Scenario, BadSetArgumentsAreRefusedWhereParsed) {
  try {
    (void)parse_set_arguments({"duration=1", "duration", "a..b=1", "duration=[1", "duration"});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set duration:1:1: error: expected PATH=VALUE, e.g. sensors.force.dead_time=0.02\n"
              "--set a..b=1:1:1: error: a..b: not a key path (dotted keys, [i] for list elements)\n"
              "--set duration=[1:1:10: error: duration: YAML syntax in the value: end of sequence flow not found");
  }
  const Override o = parse_set_argument("controller.nodes.admittance.damping_ratio=[2, 5]");
  EXPECT_EQ(o.argument, "controller.nodes.admittance.damping_ratio=[2, 5]");  // shard.yaml's sets: keep it
  EXPECT_EQ(*o.mark.file, "--set controller.nodes.admittance.damping_ratio=[2, 5]");
  EXPECT_EQ(o.mark.column, 43);
}

// Options are parsed once and loaded many times (a sweep's runs): every load writes a copy of the
// values, so a later override that writes into an earlier one's value changes that load only.
TEST(Scenario, OptionsLoadedAgainGiveTheSameCase) {
  ScenarioOptions o;
  o.sets = parse_set_arguments({"gravity=[0, 0, -9.81]", "gravity[2]=-5"});
  for (int load = 0; load < 2; ++load) EXPECT_EQ(load_scenario(kPaper, o).front().gravity.z(), -5.0);
  EXPECT_EQ(o.sets[0].value[2].Scalar(), "-9.81");  // the parsed value itself is untouched
  o.sets.pop_back();
  EXPECT_EQ(load_scenario(kPaper, o).front().gravity.z(), -9.81);
}

TEST(Scenario, UnknownCaseListsTheCases) {
  EXPECT_EQ(
      error_of(kSweep, {}, {"zeta_9"}),
      kSweep + ": error: cases: unknown case 'zeta_9' (did you mean 'zeta_1'?); cases: zeta_1, zeta_2, zeta_3, zeta_4");
}

TEST(Scenario, EffectiveYamlInlinesTheControllerAndReloads) {
  test::TempDir dir;
  auto cases = load_scenario(kSweep, {parse_set_arguments({"sensors.force.dead_time=0.02"}), {"zeta_2"}});
  const std::string path = dir / "effective.yaml";
  std::ofstream(path) << cases[0].effective_yaml;
  auto again = load_scenario(path, {});
  ASSERT_EQ(again.size(), 1u);  // cases are gone: it is the configuration that ran
  EXPECT_DOUBLE_EQ(again[0].force_sensor.dead_time, 0.02);
  EXPECT_DOUBLE_EQ(node_ratio(again[0], "admittance"), 2.0);
  EXPECT_EQ(again[0].graph->nodes().size(), cases[0].graph->nodes().size());
}

// Every file in tests/runner/bad_scenarios/NAME.yaml fails with exactly NAME.expected.
TEST(Scenario, BadScenarioCorpus) {
  const std::filesystem::path dir = source_path("tests/runner/bad_scenarios");
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string relative = "tests/runner/bad_scenarios/" + entry.path().filename().string();
    std::string expected =
        test::read_text(entry.path().string().substr(0, entry.path().string().size() - 5) + ".expected");
    while (!expected.empty() && expected.back() == '\n') expected.pop_back();
    SCOPED_TRACE(relative);
    std::string actual;
    try {
      load_scenario(relative, {});
      actual = "no error";
    } catch (const ConfigError& e) {
      actual = e.what();
    }
    EXPECT_EQ(actual, expected);
    ++count;
  }
  EXPECT_GE(count, 8);
}

}  // namespace
}  // namespace mvdc::sim
