// Every graph under graphs/ loads; every case of the bad-input corpus tests/bad_yaml/ reports
// exactly its NAME.expected ("tests/bad_yaml/NAME.yaml:LINE:COL: error: KEY.PATH: message" lines). A
// NAME.known_bug file beside them names a framework bug: NAME.expected then holds the correct output
// and the case is skipped (with the reason) until the framework produces it.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "layers/builtins.h"

namespace mvdc {
namespace {

namespace fs = std::filesystem;

// Paths in messages are as given, relative to the repository root (the tests' working directory;
// set here too so that the binary can be run from anywhere).
class InSourceDir : public ::testing::Test {
 protected:
  void SetUp() override { fs::current_path(MVDC_SOURCE_DIR); }
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scenario (simulator input) has a top-level `controller:` or `robot:`; a graph file has neither.
// a scenario, or a design spec (graphs/design/: `requirements:`, docs/design.md): not a graph
bool is_scenario(const fs::path& p) {
  try {
    const YAML::Node root = YAML::LoadFile(p.string());
    return root.IsMap() && (root["controller"] || root["robot"] || root["requirements"]);
  } catch (const YAML::Exception&) {
    return false;  // a broken file is a graph that must fail the test below
  }
}

std::vector<std::string> graph_files() {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(MVDC_SOURCE_DIR) / "graphs")) {
    if (!entry.is_regular_file()) continue;
    const auto ext = entry.path().extension();
    if (ext != ".yaml" && ext != ".yml") continue;
    if (is_scenario(entry.path())) continue;
    out.push_back(fs::relative(entry.path(), MVDC_SOURCE_DIR).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST_F(InSourceDir, EveryGraphFileLoads) {
  const auto files = graph_files();
  EXPECT_GE(files.size(), 3u)
      << "graphs/mvdfc.yaml, graphs/mvdfc_proximity.yaml, graphs/series_admittance_impedance.yaml";
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    std::shared_ptr<const Graph> graph;
    try {
      graph = load_graph_file(f, builtin_registry());
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    ASSERT_NE(graph, nullptr);
    EXPECT_EQ(graph->source(), f);
    // and it runs: a controller over it steps cleanly from rest (on as many joints as its
    // per-joint torque limits name, else one per axis)
    const auto& max_torque = graph->safety().max_torque;
    const int joints = max_torque.size() > 1 ? static_cast<int>(max_torque.size()) : graph->axes();
    Controller controller(graph, joints);
    RobotState robot;
    robot.resize(graph->axes(), joints);
    robot.J.setIdentity();
    robot.has_orientation = true;  // for graphs whose impedance holds the orientation
    controller.reset(robot);
    SensorSignals sensors(graph->axes());
    EXPECT_TRUE(controller.step(robot, sensors, graph->control_period()).ok());
  }
}

// Every Panda graph (graphs/**/panda*.yaml: a graph file, or a scenario's inline controller) has
// the safe defaults of docs/hardware.md ("Safety values"): the force age, and for a torque command
// the Panda's torques (the torque rate is for the robot: it would act in the simulated first steps).
TEST_F(InSourceDir, EveryPandaGraphHasSafeDefaults) {
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator("graphs")) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name.rfind("panda", 0) != 0 || entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    YAML::Node graph = YAML::LoadFile(entry.path().string());
    if (graph["requirements"]) continue;  // a design spec (graphs/design/): its scenario is checked
    if (graph["controller"]) {
      if (graph["controller"].IsScalar()) continue;  // a graph file, checked as itself
      graph = graph["controller"];
    }
    const YAML::Node safety = graph["safety"];
    ASSERT_TRUE(safety && safety.IsMap()) << "no safety: section";
    EXPECT_EQ(safety["max_force_age"].as<int>(), 10);
    const bool position_command = YAML::Dump(graph["nodes"]).find("joint_position_command") != std::string::npos;
    if (!position_command) {
      EXPECT_EQ(safety["max_torque"].as<std::vector<double>>(), (std::vector<double>{87, 87, 87, 87, 12, 12, 12}));
    }
    ++checked;
  }
  EXPECT_EQ(checked, 5);  // panda_mvdfc.yaml and the inline controllers of panda_wiping, panda_position_interface,
                          // panda_wrist_sensor, panda_orientation_track
}

// A graph with sensor: (meant for hardware) without safety: warns, located at its sensor: value.
TEST(GraphWarnings, ASensorWithoutSafetyWarns) {
  const std::string body =
      "axes: [z]\ncontrol_period: 0.001\nsensor: {sign: environment_on_tool}\nnodes:\n"
      "  target: {type: target, position: [0]}\n  impedance: {type: impedance, reference: target, stiffness: 100, "
      "damping_ratio: 1}\n";
  Diagnostics d;
  build_graph(load_yaml_string(body, "hw.yaml"), ".", builtin_registry(), d);
  ASSERT_TRUE(d.empty()) << d.to_string();
  ASSERT_EQ(d.warnings().size(), 1U);
  EXPECT_EQ(d.warnings()[0].to_string(),
            "hw.yaml:3:9: warning: sensor: a graph for hardware (it reads a wrist sensor) without a safety: section: "
            "no torque, torque-rate or force-age limit acts; add one (docs/hardware.md, \"Safety values\")");
  Diagnostics with_safety;
  build_graph(load_yaml_string("safety: {max_force_age: 10}\n" + body, "hw.yaml"), ".", builtin_registry(),
              with_safety);
  EXPECT_TRUE(with_safety.warnings().empty());
}

TEST_F(InSourceDir, MvdfcGraphHasThePaperStructure) {
  auto graph = load_graph_file("graphs/mvdfc.yaml", builtin_registry());
  ASSERT_EQ(graph->nodes().size(), 4u);
  EXPECT_EQ(graph->nodes()[0].name, "target");
  EXPECT_EQ(graph->nodes()[1].name, "force_control");
  EXPECT_EQ(graph->nodes()[2].name, "admittance");
  EXPECT_EQ(graph->nodes()[3].name, "impedance");
  EXPECT_EQ(graph->nodes()[3].reference, 2);
  EXPECT_EQ(graph->nodes()[2].reference, 1);
  EXPECT_EQ(graph->nodes()[1].reference, 0);
}

// ---- the bad-input corpus ----

std::vector<std::string> bad_cases() {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(fs::path(MVDC_SOURCE_DIR) / "tests" / "bad_yaml")) {
    if (entry.path().extension() == ".yaml") out.push_back(entry.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class BadYaml : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { fs::current_path(MVDC_SOURCE_DIR); }
};

TEST_P(BadYaml, ReportsExactlyTheExpectedErrors) {
  const std::string name = GetParam();
  const std::string file = "tests/bad_yaml/" + name + ".yaml";
  const fs::path expected_path = fs::path("tests/bad_yaml") / (name + ".expected");
  ASSERT_TRUE(fs::exists(expected_path)) << "missing " << expected_path;
  std::string expected = read_text(expected_path);
  while (!expected.empty() && expected.back() == '\n') expected.pop_back();
  // every expected line names this file with a 1-based line and column and a key path (a syntax
  // error has none: "YAML syntax" stands in its place)
  const std::regex line_format("^" + std::regex_replace(file, std::regex(R"([.])"), R"(\.)") +
                               R"(:[1-9][0-9]*:[1-9][0-9]*: error: ([A-Za-z0-9_.\[\]-]+|YAML syntax): .+$)");
  std::istringstream lines(expected);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_TRUE(std::regex_match(line, line_format)) << "malformed expected line: " << line;
  }
  std::string actual;
  try {
    load_graph_file(file, builtin_registry());
    actual = "<loaded without error>";
  } catch (const ConfigError& e) {
    actual = e.what();
  }
  // NAME.known_bug: NAME.expected holds the correct output; the framework does not produce it yet
  const fs::path known_bug = fs::path("tests/bad_yaml") / (name + ".known_bug");
  if (fs::exists(known_bug)) {
    if (actual != expected)
      GTEST_SKIP() << "known framework bug: " << read_text(known_bug) << "actual output:\n" << actual;
    FAIL() << "fixed: " << known_bug << " can be deleted";
  }
  EXPECT_EQ(actual, expected);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadYaml, ::testing::ValuesIn(bad_cases()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

TEST(BadYamlCorpus, IsLargeEnough) { EXPECT_GE(bad_cases().size(), 30u); }

TEST(GraphFile, MissingFileIsAConfigError) {
  try {
    load_graph_file("no/such/graph.yaml", builtin_registry());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "no/such/graph.yaml: error: cannot open file");
  }
}

}  // namespace
}  // namespace mvdc
