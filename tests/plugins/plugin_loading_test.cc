// Plugin loading through a graph's `plugins:` list: the exact error of every way a plugin can be
// wrong, and the numbers a good plugin's virtual force puts into a controller's output. The test
// plugins are in the build tree, which ctest trusts (MVDC_TRUSTED_DIRS, tests/plugins/CMakeLists.txt);
// a copy elsewhere is loaded with a policy that trusts its directory.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "framework/plugin_api.h"
#include "framework/plugin_policy.h"
#include "layers/builtins.h"

namespace {

using mvdc::ConfigError;

const std::string kGood = GOOD_PLUGIN_PATH;
const std::string kNoRegister = NO_REGISTER_PLUGIN_PATH;
const std::string kNoAbi = NO_ABI_PLUGIN_PATH;
const std::string kWrongAbi = WRONG_ABI_PLUGIN_PATH;
const std::string kDuplicate = DUPLICATE_BUILTIN_PLUGIN_PATH;
const std::string kThrowing = THROWING_PLUGIN_PATH;
const std::string kUndefined = UNDEFINED_SYMBOL_PLUGIN_PATH;
const std::string kExample = EXAMPLE_PLUGIN_PATH;

// One axis: target at 0 -> object (mass 2, no spring, no damper) driven by `force` -> impedance
// (K = 1000, D = 0). The plugin list comes first, one entry per line from line 3 (column 5) on.
std::string one_axis_graph(const std::vector<std::string>& plugins, const std::string& force) {
  std::string text = "axes: [z]\n";
  if (!plugins.empty()) {
    text += "plugins:\n";
    for (const auto& p : plugins) text += "  - \"" + p + "\"\n";
  }
  text +=
      "nodes:\n"
      "  target: {type: target, position: 0}\n"
      "  object:\n"
      "    type: virtual_dynamics\n"
      "    reference: target\n"
      "    mass: 2\n"
      "    stiffness: 0\n"
      "    damping: 0\n";
  if (!force.empty()) text += "    virtual_forces:\n      - " + force + "\n";
  text += "  impedance: {type: impedance, reference: object, stiffness: 1000, damping: 0}\n";
  return text;
}

// The message of loading `text` (which must fail), every diagnostic on its own line.
std::string load_error(const std::string& text, const std::string& base_dir = ".",
                       const mvdc::PluginPolicy& policy = mvdc::default_plugin_policy()) {
  try {
    mvdc::load_graph_string(text, mvdc::builtin_registry(), "plugins.yaml", base_dir, policy);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the graph loaded:\n" << text;
  return {};
}

std::string builtin_force_types() {
  std::string out;
  for (const auto& name : mvdc::builtin_registry().virtual_force_type_names()) {
    out += (out.empty() ? "" : ", ") + name;
  }
  return out;
}

mvdc::RobotState robot_at(const mvdc::AxisVector& x) {
  mvdc::RobotState robot;
  robot.resize(static_cast<int>(x.size()), static_cast<int>(x.size()));
  robot.x = x;
  robot.J.setIdentity();
  return robot;
}

// A unique temporary directory, removed with the object.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "mvdc-plugin-test.XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
    path = templ;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// The environment's policy, also trusting `dir`.
mvdc::PluginPolicy trusting(const std::filesystem::path& dir) {
  mvdc::PluginPolicy policy = mvdc::PluginPolicy::from_environment();
  policy.trusted_dirs.push_back(dir.string());
  return policy;
}

// ---- errors -------------------------------------------------------------------------------------

TEST(PluginErrors, MissingFile) {
  const std::string missing = "/nonexistent/mvdc/no_such_plugin.so";
  EXPECT_EQ(load_error(one_axis_graph({missing}, "")),
            "plugins.yaml:3:5: error: plugins[0]: plugin file '" + missing + "' does not exist");
}

TEST(PluginErrors, RelativePathIsResolvedAgainstTheBaseDirectory) {
  EXPECT_EQ(load_error(one_axis_graph({"sub/../no_such_plugin.so"}, ""), "/nonexistent/graphs"),
            "plugins.yaml:3:5: error: plugins[0]: plugin file '/nonexistent/graphs/no_such_plugin.so' does not exist");
}

TEST(PluginErrors, NotASharedLibrary) {
  TempDir dir;
  const std::string path = (dir.path / "not_a_plugin.so").string();
  std::ofstream(path) << "this is not an ELF file\n";
  const std::string prefix = "plugins.yaml:3:5: error: plugins[0]: cannot load plugin '" + path + "': " + path + ": ";
  const std::string message = load_error(one_axis_graph({path}, ""), ".", trusting(dir.path));
  EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(PluginErrors, UndefinedSymbol) {
  EXPECT_EQ(load_error(one_axis_graph({kUndefined}, "")), "plugins.yaml:3:5: error: plugins[0]: cannot load plugin '" +
                                                              kUndefined + "': " + kUndefined +
                                                              ": undefined symbol: mvdc_test_symbol_nobody_defines");
}

TEST(PluginErrors, NoRegistrationEntryPoint) {
  EXPECT_EQ(
      load_error(one_axis_graph({kNoRegister}, "")),
      "plugins.yaml:3:5: error: plugins[0]: plugin '" + kNoRegister + "' has no entry point mvdc_register_plugin");
}

TEST(PluginErrors, NoAbiVersionEntryPoint) {
  EXPECT_EQ(load_error(one_axis_graph({kNoAbi}, "")),
            "plugins.yaml:3:5: error: plugins[0]: plugin '" + kNoAbi +
                "' has no entry point mvdc_plugin_abi_version (use MVDC_PLUGIN_ABI_EXPORT)");
}

TEST(PluginErrors, WrongAbiVersion) {
  const std::uint32_t host = mvdc::kPluginAbiVersion;
  // (the plugin's registration would throw: it must not run)
  EXPECT_EQ(load_error(one_axis_graph({kWrongAbi}, "")),
            "plugins.yaml:3:5: error: plugins[0]: plugin '" + kWrongAbi + "' was built for plugin ABI version " +
                std::to_string(host + 41) + ", this mvdc has version " + std::to_string(host) + "; rebuild the plugin");
}

TEST(PluginErrors, TypeNameOfABuiltin) {
  EXPECT_EQ(load_error(one_axis_graph({kDuplicate}, "")),
            "plugins.yaml:3:5: error: plugins[0]: plugin '" + kDuplicate +
                "': virtual force type 'proximity' is already registered (by built-in)");
}

TEST(PluginErrors, TypeNameOfAnotherPlugin) {
  EXPECT_EQ(load_error(one_axis_graph({kGood, kGood}, "{type: constant_force, value: 1}")),
            "plugins.yaml:4:5: error: plugins[1]: plugin '" + kGood +
                "': virtual force type 'constant_force' is already registered (by plugin " + kGood + ")");
}

TEST(PluginErrors, RegistrationThrows) {
  EXPECT_EQ(load_error(one_axis_graph({kThrowing}, "")),
            "plugins.yaml:3:5: error: plugins[0]: plugin '" + kThrowing +
                "' failed to register: the test plugin refuses to register");
}

TEST(PluginErrors, EveryBadPluginIsReportedAtItsOwnLine) {
  try {
    mvdc::load_graph_string(one_axis_graph({kNoAbi, kGood, kThrowing}, ""), mvdc::builtin_registry(), "plugins.yaml");
    FAIL() << "the graph loaded";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].path, "plugins[0]");
    EXPECT_EQ(e.diagnostics()[0].mark.line, 3);
    EXPECT_EQ(e.diagnostics()[1].path, "plugins[2]");
    EXPECT_EQ(e.diagnostics()[1].mark.line, 5);
    EXPECT_EQ(e.diagnostics()[1].mark.column, 5);
  }
}

TEST(PluginErrors, PluginsMustBeAListOfPaths) {
  EXPECT_EQ(load_error("axes: [z]\nplugins: {a: 1}\nnodes: {}\n"),
            "plugins.yaml:2:10: error: plugins: expected a list of names, found a mapping\n"
            "plugins.yaml:3:8: error: nodes: the graph has no nodes");
}

TEST(PluginErrors, WithoutThePluginItsTypeIsUnknown) {
  EXPECT_EQ(load_error(one_axis_graph({}, "{type: constant_force, value: 1}")),
            "plugins.yaml:11:16: error: nodes.object.virtual_forces[0].type: unknown virtual force type "
            "'constant_force'; valid types: " +
                builtin_force_types());
  EXPECT_EQ(builtin_force_types(), "delayed_external_force, force_error_integral, proximity");
}

TEST(PluginErrors, AFailedLoadLeavesOtherGraphsAlone) {
  load_error(one_axis_graph({kDuplicate}, ""));
  load_error(one_axis_graph({kThrowing}, ""));
  // each graph has its own registry: the next one sees the built-ins and its own plugins only
  auto graph =
      mvdc::load_graph_string(one_axis_graph({kGood}, "{type: constant_force, value: 1}"), mvdc::builtin_registry());
  EXPECT_NE(graph->registry().find_virtual_force_type("constant_force"), nullptr);
  EXPECT_EQ(graph->registry().find_virtual_force_type("proximity")->origin, "built-in");
  EXPECT_EQ(mvdc::builtin_registry().find_virtual_force_type("constant_force"), nullptr);
}

// ---- a good plugin ------------------------------------------------------------------------------

TEST(GoodPlugin, TypeIsRegisteredWithItsOrigin) {
  auto graph =
      mvdc::load_graph_string(one_axis_graph({kGood}, "{type: constant_force, value: 4}"), mvdc::builtin_registry());
  const mvdc::VirtualForceType* type = graph->registry().find_virtual_force_type("constant_force");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->origin, "plugin " + kGood);
  ASSERT_EQ(type->params.size(), 1u);
  EXPECT_EQ(type->params[0].name, "value");
  EXPECT_TRUE(type->params[0].required);
}

TEST(GoodPlugin, ItsParametersAreValidatedLikeABuiltin) {
  EXPECT_EQ(load_error(one_axis_graph({kGood}, "{type: constant_force}")),
            "plugins.yaml:13:9: error: nodes.object.virtual_forces[0].value: missing required key");
}

TEST(GoodPlugin, RelativePathFromTheBaseDirectory) {
  const std::filesystem::path p(kGood);
  auto graph = mvdc::load_graph_string(one_axis_graph({p.filename().string()}, "{type: constant_force, value: 4}"),
                                       mvdc::builtin_registry(), "plugins.yaml", p.parent_path().string());
  EXPECT_NE(graph->registry().find_virtual_force_type("constant_force"), nullptr);
}

TEST(GoodPlugin, ChangesTheControllerOutputByTheExpectedAmount) {
  // F = 4 N on a free 2 kg object: e'' = 2 m/s^2. Semi-implicit Euler from rest at the tool (0):
  // after n periods e = 2 dt^2 n(n+1)/2, and the impedance (K = 1000, D = 0) pulls the resting
  // tool toward it with 1000 e.
  auto with =
      mvdc::load_graph_string(one_axis_graph({kGood}, "{type: constant_force, value: 4}"), mvdc::builtin_registry());
  auto without = mvdc::load_graph_string(one_axis_graph({}, ""), mvdc::builtin_registry());
  mvdc::AxisVector x(1);
  x << 0.0;
  const mvdc::RobotState robot = robot_at(x);
  const mvdc::SensorSignals sensors(1);
  mvdc::Controller a(with, 1), b(without, 1);
  a.reset(robot);
  b.reset(robot);
  const double dt = 0.001;
  for (int n = 1; n <= 10; ++n) {
    const mvdc::ControlOutput& out = a.step(robot, sensors, dt);
    const mvdc::ControlOutput& base = b.step(robot, sensors, dt);
    ASSERT_TRUE(out.ok());
    const double e = 2.0 * dt * dt * n * (n + 1) / 2.0;
    EXPECT_NEAR(out.task_force[0], 1000.0 * e, 1e-12) << "step " << n;
    EXPECT_NEAR(out.torque[0], 1000.0 * e, 1e-12) << "step " << n;
    EXPECT_EQ(base.task_force[0], 0.0);
    EXPECT_EQ(a.state().force_value[0][0], 4.0);
    EXPECT_DOUBLE_EQ(a.motion(with->find("object")).ddx[0], 2.0);
  }
  EXPECT_NEAR(a.state().output.task_force[0], 0.11, 1e-12);  // n = 10: 1000 * 2e-6 * 55
}

TEST(GoodPlugin, TheGraphKeepsThePluginLoaded) {
  std::unique_ptr<mvdc::Controller> controller;
  {
    auto graph =
        mvdc::load_graph_string(one_axis_graph({kGood}, "{type: constant_force, value: 4}"), mvdc::builtin_registry());
    controller = std::make_unique<mvdc::Controller>(graph, 1);
  }  // only the controller holds the graph (and so the plugin) now
  mvdc::AxisVector x(1);
  x << 0.0;
  controller->reset(robot_at(x));
  controller->step(robot_at(x), mvdc::SensorSignals(1), 0.001);
  EXPECT_EQ(controller->state().force_value[0][0], 4.0);
}

// ---- the example plugin (examples/plugins/deadband_external_force.cc) --------------------------

// Two axes; the admittance is driven by `force` (M = 1, K = 500, zeta = 3), target at the origin.
std::string two_axis_graph(const std::vector<std::string>& plugins, const std::string& force) {
  std::string text = "axes: [x, z]\n";
  for (const auto& p : plugins) text += "plugins: [\"" + p + "\"]\n";
  text +=
      "nodes:\n"
      "  target: {type: target, position: [0, 0]}\n"
      "  admittance:\n"
      "    type: virtual_dynamics\n"
      "    reference: target\n"
      "    mass: 1\n"
      "    stiffness: 500\n"
      "    damping_ratio: 3\n"
      "    virtual_forces:\n"
      "      - " +
      force +
      "\n"
      "  impedance: {type: impedance, reference: admittance, stiffness: 5000, damping_ratio: 1}\n";
  return text;
}

struct Trace {
  std::vector<mvdc::AxisVector> task_force;  // per step
  mvdc::AxisVector force;                    // the virtual force of the last step
  std::vector<double> observables;
};

Trace simulate(const std::shared_ptr<const mvdc::Graph>& graph, double fx, double fz, int steps) {
  mvdc::AxisVector x = mvdc::AxisVector::Zero(2);
  const mvdc::RobotState robot = robot_at(x);
  mvdc::SensorSignals sensors(2);
  sensors.force << fx, fz;
  mvdc::Controller controller(graph, 2);
  controller.reset(robot);
  Trace r;
  for (int k = 0; k < steps; ++k) {
    const mvdc::ControlOutput& out = controller.step(robot, sensors, 0.001);
    EXPECT_TRUE(out.ok());
    r.task_force.push_back(out.task_force);
  }
  r.force = controller.state().force_value[0];
  r.observables = controller.state().observables;
  return r;
}

const std::string kDeadband = "{type: deadband_external_force, width: [1, 2], gain: [1, 0.5]}";

TEST(ExamplePlugin, InsideTheDeadbandNothingMoves) {
  auto graph = mvdc::load_graph_string(two_axis_graph({kExample}, kDeadband), mvdc::builtin_registry());
  const Trace r = simulate(graph, -0.9, 2.0, 20);
  EXPECT_EQ(r.force, mvdc::AxisVector::Zero(2));
  for (const auto& f : r.task_force) EXPECT_EQ(f, mvdc::AxisVector::Zero(2));
}

TEST(ExamplePlugin, OutsideTheDeadbandItIsTheShiftedForce) {
  // F_ext = (3, -5): deadband output (3 - 1, 0.5 (-5 + 2)) = (2, -1.5); the built-in
  // delayed_external_force passes (3, -5). The layers are linear and start at rest on the target,
  // so the commanded force is that ratio per axis, at every step.
  auto plugin = mvdc::load_graph_string(two_axis_graph({kExample}, kDeadband), mvdc::builtin_registry());
  auto builtin =
      mvdc::load_graph_string(two_axis_graph({}, "{type: delayed_external_force}"), mvdc::builtin_registry());
  const Trace p = simulate(plugin, 3.0, -5.0, 50);
  const Trace b = simulate(builtin, 3.0, -5.0, 50);
  EXPECT_DOUBLE_EQ(p.force[0], 2.0);
  EXPECT_DOUBLE_EQ(p.force[1], -1.5);
  EXPECT_DOUBLE_EQ(b.force[0], 3.0);
  for (std::size_t k = 0; k < p.task_force.size(); ++k) {
    EXPECT_NEAR(p.task_force[k][0], b.task_force[k][0] * 2.0 / 3.0, 1e-12 * std::abs(b.task_force[k][0]) + 1e-15);
    EXPECT_NEAR(p.task_force[k][1], b.task_force[k][1] * 0.3, 1e-12 * std::abs(b.task_force[k][1]) + 1e-15);
  }
  EXPECT_GT(p.task_force.back()[0], 0.0);  // the admittance yields to +x, the tool is pulled along
  EXPECT_LT(p.task_force.back()[1], 0.0);
}

TEST(ExamplePlugin, FilterStateAndObservables) {
  auto graph = mvdc::load_graph_string(
      two_axis_graph({kExample}, "{type: deadband_external_force, width: 1, time_constant: 0.01}"),
      mvdc::builtin_registry());
  ASSERT_EQ(graph->observable_names(), (std::vector<std::string>{"admittance.deadband_external_force.filtered.x",
                                                                 "admittance.deadband_external_force.filtered.z"}));
  const double alpha = 1.0 - std::exp(-0.001 / 0.01);
  const Trace one = simulate(graph, 4.0, 0.0, 1);
  EXPECT_DOUBLE_EQ(one.observables[0], alpha * 4.0);
  EXPECT_EQ(one.force[0], 0.0);  // 0.38 N filtered: still inside the deadband
  const Trace many = simulate(graph, 4.0, 0.0, 30);
  const double filtered = 4.0 * (1.0 - std::pow(1.0 - alpha, 30));
  EXPECT_NEAR(many.observables[0], filtered, 1e-12);
  EXPECT_NEAR(many.force[0], filtered - 1.0, 1e-12);
}

TEST(ExamplePlugin, ReportsItsOwnParameterErrorsAtTheirPosition) {
  EXPECT_EQ(load_error(two_axis_graph({kExample}, "{type: deadband_external_force, width: 1, time_constant: 0.0005}")),
            "plugins.yaml:12:66: error: nodes.admittance.virtual_forces[0].time_constant: must be 0 (no filter) or "
            "at least the control period");
  EXPECT_EQ(load_error(two_axis_graph({kExample}, "{type: deadband_external_force, width: [1, -2]}")),
            "plugins.yaml:12:52: error: nodes.admittance.virtual_forces[0].width[1]: must be non-negative, found -2");
}

TEST(ExamplePlugin, LoadsFromAGraphFileWithARelativePath) {
  TempDir dir;
  std::filesystem::create_directories(dir.path / "plugins");
  std::filesystem::copy_file(kExample, dir.path / "plugins" / "deadband_external_force.so");
  const std::string file = (dir.path / "graph.yaml").string();
  std::ofstream(file) << two_axis_graph({"plugins/deadband_external_force.so"}, kDeadband);
  mvdc::PluginPolicy policy = mvdc::PluginPolicy::from_environment();
  policy.trust_graph_dir = true;  // --trust-graph-dir
  auto graph = mvdc::load_graph_file(file, mvdc::builtin_registry(), policy);
  EXPECT_EQ(graph->registry().find_virtual_force_type("deadband_external_force")->origin,
            "plugin " + (dir.path / "plugins" / "deadband_external_force.so").string());
  EXPECT_DOUBLE_EQ(simulate(graph, 3.0, -5.0, 1).force[1], -1.5);
}

TEST(ExamplePlugin, TheCheckedInExampleGraphNamesItsPlugin) {
  // examples/plugins/deadband_admittance.yaml names `deadband_external_force`, found in the search
  // path (MVDC_PLUGIN_PATH=build/examples/plugins)
  const std::filesystem::path source(MVDC_SOURCE_DIR);
  mvdc::PluginPolicy policy;
  policy.search_path = {std::filesystem::path(kExample).parent_path().string()};
  auto graph = mvdc::load_graph_file((source / "examples/plugins/deadband_admittance.yaml").string(),
                                     mvdc::builtin_registry(), policy);
  EXPECT_NE(graph->registry().find_virtual_force_type("deadband_external_force"), nullptr);
  EXPECT_EQ(mvdc::plugin_files(graph->registry()),
            std::vector<std::string>{std::filesystem::canonical(kExample).string()});
}

}  // namespace
