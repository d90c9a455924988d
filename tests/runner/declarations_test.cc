// Declare once: every key a scenario, graph or design-spec file may hold is declared
// (framework/graph_keys.cc, scenario/scenario_keys.cc, design/design_keys.cc), the readers
// accept exactly those, the reference lists them; the scenario file is parsed once per load.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "design/design_keys.h"
#include "framework/graph_builder.h"
#include "framework/graph_keys.h"
#include "framework/reference_doc.h"
#include "layers/builtins.h"
#include "scenario/scenario.h"
#include "scenario/scenario_keys.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

namespace fs = std::filesystem;
using test::source_path;

std::string sorted_names(const KeySection& s) {
  std::vector<std::string> n = s.names();
  std::sort(n.begin(), n.end());
  return join_names(n);
}

std::string load_error(const std::string& path, const ScenarioOptions& options = {}) {
  try {
    load_scenario(path, options);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// The parts `mvdc reference` prints after the graph part.
std::vector<ReferencePart> file_parts() {
  return {scenario_keys::reference_part(), design::design_keys::reference_part()};
}

TEST(Declarations, CommittedReferenceIsMvdcReference) {
  const std::string committed = test::read_text(source_path("docs/yaml-reference.md"));
  EXPECT_EQ(committed, yaml_reference_markdown(builtin_registry(), file_parts()))
      << "regenerate: mvdc reference > docs/yaml-reference.md";
}

TEST(Declarations, ReferenceListsEveryDeclaredKey) {
  const std::string doc = yaml_reference_markdown(builtin_registry(), file_parts());
  std::vector<const KeySection*> sections = scenario_keys::all();
  sections.push_back(&graph_top_level_keys());
  sections.push_back(&safety_keys());
  for (const KeySection* s : design::design_keys::all()) sections.push_back(s);
  for (const KeySection* s : sections) {
    const std::string heading = "### `" + (s->path.empty() ? std::string("(top level)") : s->path) + "`";
    const std::size_t at = doc.find(heading + "\n\n" + s->description);
    ASSERT_NE(at, std::string::npos) << heading;
    for (const ParamDecl& k : s->keys)
      EXPECT_NE(doc.find("| `" + k.name + "` |", at), std::string::npos) << s->path << "." << k.name;
  }
  EXPECT_NE(doc.find("| `trace_every` | integer | - | 1 | write every Nth control step's trace row |"),
            std::string::npos);
  EXPECT_NE(doc.find("| `max_force_age` | integer | - | none |"), std::string::npos);
}

// Every shipped scenario and graph loads with every reader bound to its declaration: a key a
// reader takes without a declaration throws std::logic_error (MappingReader::declare_keys).
TEST(Declarations, EveryShippedFileReadsOnlyDeclaredKeys) {
  int scenarios = 0, graphs = 0;
  for (const char* dir : {"graphs", "graphs/paper", "graphs/tasks", "examples"}) {
    if (!fs::is_directory(source_path(dir))) continue;
    for (const auto& entry : fs::directory_iterator(source_path(dir))) {
      if (entry.path().extension() != ".yaml") continue;
      const std::string file = entry.path().string();
      SCOPED_TRACE(file);
      const ConfigNode root = load_yaml_file(file);
      if (root.find("robot") || root.find("controller")) {
        EXPECT_NO_THROW(load_scenario(file, {}));
        ++scenarios;
      } else {
        EXPECT_NO_THROW(load_graph_file(file, builtin_registry()));
        ++graphs;
      }
    }
  }
  EXPECT_GE(scenarios, 6);
  EXPECT_GE(graphs, 4);
}

TEST(Declarations, BoundReaderRefusesAnUndeclaredKey) {
  Diagnostics d;
  const ConfigNode node = load_yaml_string("a: 1\n", "t.yaml");
  MappingReader r(node, d);
  r.declare_keys({"a"});
  EXPECT_TRUE(r.take("a").has_value());
  EXPECT_THROW(r.take("b"), std::logic_error);
}

// An unknown key's message lists the valid keys: for these sections exactly the declared ones.
TEST(Declarations, UnknownKeyListsExactlyTheDeclaredKeys) {
  const std::string file = "tests/runner/bad_scenarios/negative_duration.yaml";
  struct Probe {
    const char* set;
    const KeySection& section;
    const char* path;
  };
  const Probe probes[] = {
      {"outputs.zzz=1", scenario_keys::outputs(), "outputs.zzz"},
      {"sensors.force.zzz=1", scenario_keys::force_sensor(), "sensors.force.zzz"},
      {"sensors.zzz=1", scenario_keys::sensors(), "sensors.zzz"},
      {"metrics.zzz=1", scenario_keys::metrics(), "metrics.zzz"},
      {"controller.safety.zzz=1", safety_keys(), "safety.zzz"},
      {"zzz=1", scenario_keys::top_level(), "zzz"},
  };
  for (const Probe& p : probes) {
    SCOPED_TRACE(p.set);
    ScenarioOptions o;
    o.sets = parse_set_arguments({"duration=1", p.set});
    const std::string error = load_error(file, o);
    EXPECT_NE(error.find(std::string(p.path) + ": unknown key 'zzz'; valid keys: " + sorted_names(p.section)),
              std::string::npos)
        << error;
  }
  // the graph's top level (a scenario's inline controller reads the same keys)
  try {
    load_graph_string("axes: [z]\nzzz: 1\nnodes: {t: {type: target, position: 0}}\n", builtin_registry(), "g.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("zzz: unknown key 'zzz'; valid keys: " + sorted_names(graph_top_level_keys())),
              std::string::npos)
        << e.what();
  }
}

// The defaults the reference shows are the ones a run uses.
TEST(Declarations, DeclaredDefaultsAreTheStructDefaults) {
  auto number = [](const KeySection& s, const char* key) { return std::get<double>(s.key(key).default_value); };
  const ForceSensorParams f;
  EXPECT_EQ(number(scenario_keys::force_sensor(), "dead_time"), f.dead_time);
  EXPECT_EQ(number(scenario_keys::force_sensor(), "noise_std"), f.noise_std);
  const OutputSpec o;
  EXPECT_EQ(std::get<bool>(scenario_keys::outputs().key("trace").default_value), o.trace);
  EXPECT_EQ(std::get<bool>(scenario_keys::outputs().key("plot").default_value), o.plot);
  EXPECT_EQ(number(scenario_keys::outputs(), "trace_every"), o.trace_every);
  EXPECT_EQ(number(scenario_keys::metrics(), "settle_band"), MetricsSpec{}.settle_band);
  EXPECT_EQ(number(scenario_keys::object(), "damping"), ContactParams{}.damping);
  EXPECT_EQ(number(scenario_keys::robot("planar_2link"), "tip_radius"), PlanarArmParams{}.tip_radius);
  EXPECT_EQ(number(scenario_keys::robot("urdf"), "tip_radius"), UrdfArmParams{}.tip_radius);
  EXPECT_EQ(number(scenario_keys::top_level(), "physics_substeps"), ScenarioCase{}.physics_substeps);
}

TEST(Declarations, TraceEveryIsReadAndDefaultsToOne) {
  const std::string file = "graphs/paper/paper_scenario.yaml";
  EXPECT_EQ(load_scenario(file, {})[0].outputs.trace_every, 1);
  ScenarioOptions o;
  o.sets = parse_set_arguments({"outputs.trace_every=10"});
  EXPECT_EQ(load_scenario(file, o)[0].outputs.trace_every, 10);
  o.sets = parse_set_arguments({"outputs.trace_every=0"});
  EXPECT_EQ(load_error(file, o),
            "--set outputs.trace_every=0:1:21: error: outputs.trace_every: must be positive, found 0");
  o.sets = parse_set_arguments({"outputs.trace_every=2.5"});
  EXPECT_EQ(load_error(file, o),
            "--set outputs.trace_every=2.5:1:21: error: outputs.trace_every: expected an integer, found '2.5'");
}

// The scenario file is parsed once per load, and the controller file it names once, however
// many cases (before: the scenario 3 + N times, N = cases, plus the controller N + 1 times).
TEST(Declarations, ScenarioIsParsedOncePerLoad) {
  const std::string file = "graphs/paper/damping_sweep.yaml";  // 4 cases, controller: ../mvdfc.yaml
  std::string effective;
  ScenarioOptions o;
  o.sets = parse_set_arguments({"sensors.force.dead_time=0.01"});
  o.effective_yaml = &effective;
  const std::size_t before = yaml_parse_count();
  const auto cases = load_scenario(file, o);
  EXPECT_EQ(yaml_parse_count() - before, 2u);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(effective, effective_scenario_yaml(file, o.sets));
  // each case got its own copy: the cases' overrides did not leak into each other
  auto ratio = [](const ScenarioCase& c) {
    return c.graph->nodes()[static_cast<std::size_t>(c.graph->find("admittance"))].params.vector("damping_ratio")[1];
  };
  EXPECT_EQ(ratio(cases[0]), 1.0);
  EXPECT_EQ(ratio(cases[3]), 4.0);
  for (const auto& c : cases) EXPECT_DOUBLE_EQ(c.force_sensor.dead_time, 0.01);
}

// One ScenarioSource loads like load_scenario() every time (each load's overrides work on a copy),
// parsing the scenario and the controller file once for all its loads.
TEST(Declarations, AScenarioSourceLoadsLikeAFreshLoadEveryTime) {
  const std::string file = "graphs/paper/damping_sweep.yaml";
  const std::size_t before = yaml_parse_count();
  ScenarioSource source(file);
  std::vector<std::string> effective;
  for (const std::string ratio : {"2", "5", "2"}) {
    ScenarioOptions o;
    o.sets = parse_set_arguments({"duration=0.5"});
    o.cases = {"zeta_3"};
    o.params = {parse_override("controller.nodes.admittance.damping_ratio", ratio, "--param")};
    const auto cases = source.load(o);
    ASSERT_EQ(cases.size(), 1u);
    effective.push_back(cases.front().effective_yaml);
  }
  const std::vector<Override> duration = parse_set_arguments({"duration=0.5"});
  EXPECT_EQ(source.effective_yaml(duration), effective_scenario_yaml(file, duration));
  EXPECT_EQ(source.case_names(), scenario_case_names(file));
  const std::size_t parses = yaml_parse_count() - before;
  EXPECT_EQ(parses, 2u + 2u + 1u);  // the source's 2, effective_scenario_yaml's 2, scenario_case_names' 1
  EXPECT_EQ(effective[0], effective[2]);
  EXPECT_NE(effective[0], effective[1]);
  auto fresh = load_scenario(
      file, {duration, {"zeta_3"}, {parse_override("controller.nodes.admittance.damping_ratio", "5", "--param")}});
  EXPECT_EQ(effective[1], fresh.front().effective_yaml);
}

// A case's override keeps its position in the file although it is applied to a copy of the tree.
TEST(Declarations, ACaseOverrideErrorPointsAtTheCaseEntry) {
  test::TempDir dir;
  std::string bad = test::read_text(source_path("graphs/paper/damping_sweep.yaml"));
  auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
  };
  replace("controller: ../mvdfc.yaml", "controller: " + source_path("graphs/mvdfc.yaml"));
  replace("controller.nodes.force_control.damping_ratio: 2", "controller.nodes.force_control.damping_ratio: -2");
  const std::size_t at = bad.find("damping_ratio: -2");
  const long line = 1 + std::count(bad.begin(), bad.begin() + static_cast<long>(at), '\n');
  const long column = static_cast<long>(at - bad.rfind('\n', at)) + 15;  // 1-based, at the value
  const std::string path = dir / "sweep.yaml";
  { std::ofstream(path) << bad; }
  EXPECT_EQ(load_error(path), path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                                  ": error: nodes.force_control.damping_ratio: must be non-negative, found -2");
}

}  // namespace
}  // namespace mvdc::sim
