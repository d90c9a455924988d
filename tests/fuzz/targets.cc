#include "tests/fuzz/targets.h"

#include <cxxabi.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <typeinfo>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "framework/cartesian_robot.h"
#include "framework/config_node.h"
#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "framework/plugin_policy.h"
#include "framework/robot_state.h"
#include "framework/sensor_signals.h"
#include "layers/builtins.h"

#ifdef MVDC_FUZZ_WITH_SIM
#include "scenario/overrides.h"
#include "scenario/scenario.h"
#include "studies/sweep.h"
#endif

namespace mvdc::fuzz {

namespace fs = std::filesystem;

namespace {

std::string& fixture_storage() {
  static std::string dir;
  return dir;
}

std::string type_name(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(t.name());
}

// Runs `f`; a ConfigError is the documented refusal, everything else escaping is a finding.
template <typename F>
Result guard(F&& f) {
  try {
    f();
    return {Outcome::kAccepted, {}};
  } catch (const ConfigError& e) {
    if (e.diagnostics().empty() || std::string_view(e.what()).empty()) {
      return {Outcome::kFinding, "a ConfigError without diagnostics"};
    }
    for (const Diagnostic& d : e.diagnostics()) {
      if (d.message.empty()) return {Outcome::kFinding, fmt::format("a diagnostic without a message: {}", e.what())};
    }
    return {Outcome::kRejected, e.what()};
  } catch (const YAML::Exception& e) {
    return {Outcome::kFinding,
            fmt::format("{} escaped (a yaml-cpp exception, not a ConfigError): {}", type_name(typeid(e)), e.what())};
  } catch (const std::exception& e) {
    return {Outcome::kFinding, fmt::format("{} escaped (not a ConfigError): {}", type_name(typeid(e)), e.what())};
  } catch (...) {
    return {Outcome::kFinding, "an exception of unknown type escaped"};
  }
}

bool mentions(std::string_view input, std::string_view word) { return input.find(word) != std::string_view::npos; }

void copy_into(const fs::path& from, const fs::path& dir) {
  fs::create_directories(dir);
  fs::copy_file(from, dir / from.filename(), fs::copy_options::overwrite_existing);
}

void remove_fixture() {
  std::error_code ec;
  if (!fixture_storage().empty()) fs::remove_all(fixture_storage(), ec);
}

void write_file(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("fuzz: cannot write " + path.string());
}

#ifdef MVDC_FUZZ_WITH_SIM
fs::path scenario_path() { return fs::path(fixture_dir()) / "r/graphs/paper/scenario.yaml"; }
fs::path paper_scenario_path() { return fs::path(fixture_dir()) / "r/graphs/paper/paper_scenario.yaml"; }

const YAML::Node& paper_tree() {
  static const YAML::Node tree = YAML::LoadFile(paper_scenario_path().string());
  return tree;
}
#endif

// Loads no library, whatever an input names (framework/plugin_policy.h).
PluginPolicy no_plugins() {
  PluginPolicy policy;
  policy.load = false;
  return policy;
}

}  // namespace

void setup_fixture(const std::string& source_dir) {
  if (!fixture_storage().empty()) return;
  // every graph of the process, a scenario's too, is built without loading a plugin
  set_default_plugin_policy(no_plugins());
  const char* env = std::getenv("MVDC_FUZZ_TMPDIR");
  const fs::path base = env && *env ? fs::path(env) : fs::temp_directory_path();
  // MVDC_FUZZ_FIXTURE: the directory itself, for a reproducible run (scripts/fuzz.sh FUZZ_RUNS),
  // whose inputs must not depend on a pid in the paths the loaders compare
  const char* fixed = std::getenv("MVDC_FUZZ_FIXTURE");
  const fs::path dir = fixed && *fixed ? fs::path(fixed) : base / fmt::format("mvdc-fuzz-{}", ::getpid());
  const fs::path src(source_dir);
  // <dir>/r/graphs/paper/scenario.yaml is the scenario: "../mvdfc.yaml" (graphs/paper/*),
  // "../../../graphs/mvdfc.yaml" (tests/runner/bad_scenarios/*), "mvdfc.yaml" and
  // "../../models/panda/panda.urdf" all resolve.
  for (const char* graph : {"graphs/mvdfc.yaml", "graphs/panda_mvdfc.yaml"}) {
    for (const char* to : {"graphs", "r/graphs", "r/graphs/paper"}) copy_into(src / graph, dir / to);
  }
  copy_into(src / "models/panda/panda.urdf", dir / "r/models/panda");
  copy_into(src / "graphs/paper/paper_scenario.yaml", dir / "r/graphs/paper");
  fixture_storage() = dir.string();
  std::atexit(remove_fixture);
}

const std::string& fixture_dir() {
  if (fixture_storage().empty()) throw std::logic_error("fuzz: setup_fixture() was not called");
  return fixture_storage();
}

Result check_graph(std::string_view input) {
  if (mentions(input, "plugins")) return {Outcome::kSkipped, "mentions plugins"};
  return guard([&] {
    auto graph = load_graph_string(std::string(input), builtin_registry(), "<fuzz>", fixture_dir(), no_plugins());
    if (!graph) throw std::logic_error("load_graph_string returned null without a ConfigError");
    (void)graph_to_text(*graph);
    (void)graph_to_dot(*graph);
    const int axes = graph->axes();
    Controller controller(graph, axes);
    RobotState robot = cartesian_robot(axes);
    // the harness's robot (q = 0) may be one the graph cannot start from, e.g. outside a
    // joint_position_command's joint limits: reset's documented refusal of that state, not of the file
    try {
      controller.reset(robot);
    } catch (const std::invalid_argument&) {
      return;
    }
    SensorSignals sensors(axes);
    for (int i = 0; i < 20; ++i) {
      sensors.force.setConstant(i % 2 ? 5.0 : -5.0);
      sensors.force_sample = static_cast<std::uint64_t>(i + 1);
      (void)controller.step(robot, sensors, graph->control_period());
    }
  });
}

#ifdef MVDC_FUZZ_WITH_SIM

Result check_scenario(std::string_view input) {
  for (std::string_view word : {"plugins", "dev/", "proc/", "sys/"}) {
    if (mentions(input, word)) return {Outcome::kSkipped, fmt::format("mentions {}", word)};
  }
  const fs::path path = scenario_path();
  write_file(path, input);
  return guard([&] {
    auto cases = sim::load_scenario(path.string(), {});
    for (const auto& c : cases) {
      if (!c.graph) throw std::logic_error(fmt::format("case '{}' loaded without a graph", c.name));
      // the configuration that ran must read back (it is written next to every result)
      try {
        (void)YAML::Load(c.effective_yaml);
      } catch (const YAML::Exception& e) {
        throw std::logic_error(fmt::format("case '{}': effective_yaml does not parse: {}", c.name, e.what()));
      }
    }
  });
}

Result check_arguments(std::string_view input) {
  const std::string argument(input);
  Result worst{Outcome::kRejected, {}};
  auto merge = [&](Result r) {
    if (worst.outcome == Outcome::kFinding) return;
    if (r.outcome == Outcome::kFinding || (r.outcome == Outcome::kAccepted && worst.outcome == Outcome::kRejected))
      worst = r;
  };
  bool applied_cleanly = false;
  merge(guard([&] {
    sim::Override o = sim::parse_set_argument(argument);
    YAML::Node tree = YAML::Clone(paper_tree());
    MarkOverrides marks;
    Diagnostics diagnostics;
    sim::apply_override(tree, o, marks, diagnostics);
    (void)ConfigNode(tree, std::make_shared<const std::string>("<fuzz>"), "").mark();
    applied_cleanly = diagnostics.empty();
    diagnostics.throw_if_any();
  }));
  if (applied_cleanly && worst.outcome != Outcome::kFinding) {
    merge(guard([&] {
      sim::ScenarioOptions options;
      options.sets.push_back(sim::parse_set_argument(argument));
      (void)sim::load_scenario(paper_scenario_path().string(), options);
    }));
  }
  merge(guard([&] {
    sim::SweepParam p = sim::parse_sweep_param(argument);
    if (p.values.empty()) throw std::logic_error("parse_sweep_param returned no values");
    for (const auto& v : p.values) (void)sim::parse_override(p.path, v, p.shown());
  }));
  merge(guard([&] {
    auto [k, n] = sim::parse_shard(argument);
    if (k < 1 || k > n) throw std::logic_error(fmt::format("parse_shard accepted {}/{}", k, n));
  }));
  return worst;
}

#else

Result check_scenario(std::string_view) { return {Outcome::kSkipped, "built without the simulator"}; }
Result check_arguments(std::string_view) { return {Outcome::kSkipped, "built without the simulator"}; }

#endif

}  // namespace mvdc::fuzz
