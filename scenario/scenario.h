// A scenario file: robot, environment, sensors, the controller graph, events, duration, outputs,
// and named `cases:` (sets of overrides) — loaded strictly, one ScenarioCase per case
// (docs/scenarios.md describes the format).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "framework/graph.h"
#include "framework/overrides.h"
#include "scenario/expectations.h"
#include "scenario/robot_spec.h"
#include "scenario/scenario_root.h"
#include "scenario/shapes/shape_geometry.h"
#include "sim/environment.h"
#include "sim/force_sensor.h"
#include "sim/planar_arm.h"
#include "sim/wrist_sensor.h"

namespace mvdc::sim {

struct ObjectSpec {
  std::string name;
  ShapeGeometry geometry;  ///< its shape and where it is (scenario/shapes/)
  ContactParams contact;
  bool present = true;  ///< in the world at t = 0
  SourceMark mark;      ///< its entry under environment.objects, for messages
};

struct ProximitySpec {
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  ///< world, from the tool
  double range = 0.3;                                     ///< m
};

/// One input of a `set:` event: a graph input (Graph::inputs()) and its new value.
struct InputSetting {
  std::string name;            ///< "NODE.INPUT" or "NODE.FORCE.INPUT"
  int input = -1;              ///< index into Graph::inputs()
  std::vector<double> values;  ///< the input's size (one number in the file is every entry)
};

struct EventSpec {
  double time = 0.0;  ///< s
  enum class Action { kRemove, kInsert, kFault, kSet } action = Action::kRemove;
  std::string object;
  int object_index = -1;
  // fault injection (action kFault): what the controller sees from `time` for `duration`
  enum class Fault { kNaN, kFreeze, kDropout, kSpike } fault = Fault::kNaN;
  enum class Sensor { kForce, kProximity } sensor = Sensor::kForce;
  double duration = 0.0;   ///< s
  double magnitude = 0.0;  ///< spike: added to every selected value (N, or m for proximity)
  int channel = -1;        ///< force: axis index (-1 = all axes); proximity: channel (-1 = all)
  // run-time inputs (action kSet): handed to Controller::set_input at the first step at or after `time`
  std::vector<InputSetting> inputs;
  double ramp = 0.0;  ///< s, for every input of the event (0: at once)
};

/// `outputs:` (declared in scenario_keys.cc, which gives the defaults the reader applies).
struct OutputSpec {
  bool trace = true;
  bool plot = true;
  int trace_every = 1;          ///< trace.csv keeps every N-th control step (the first is step 0)
  bool robot_state = false;     ///< trace.csv also has the robot state columns (q.*, dq.*, J.*, ...; docs/replay.md)
  bool manipulability = false;  ///< trace.csv also has the column manipulability (Controller::manipulability())
};

/// Which axis and force the metrics judge (default: from the graph's first force that declares a regulation).
struct MetricsSpec {
  int axis = -1;               ///< index among the graph's axes
  double desired_force = 0.0;  ///< N
  double settle_band = 0.02;   ///< fraction of |desired_force|
  /// s: without a scheduled removal, the loss is the first fall of the force to 0 at or after it (< 0: not set)
  double loss_after = -1.0;
};

struct ScenarioCase {
  std::string name;       ///< case name ("default" without `cases:`)
  std::string source;     ///< scenario file
  double duration = 0.0;  ///< s
  double control_period = 0.001;
  int physics_substeps = 1;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  RobotSpec robot;
  std::vector<ObjectSpec> objects;
  ForceSensorParams force_sensor;
  std::vector<ProximitySpec> proximity;
  /// sensors.wrist: the wrist force/torque sensor (its tool is already in robot.urdf.chain)
  std::optional<WristSensorParams> wrist;
  std::vector<EventSpec> events;  ///< sorted by time
  OutputSpec outputs;
  MetricsSpec metrics;
  std::shared_ptr<const Graph> graph;
  std::string effective_yaml;  ///< the configuration that ran (controller inlined, overrides applied, files absolute)
  std::vector<Expectation> expectations;  ///< `expect:` of every case, then this case's own
};

struct ScenarioOptions {
  /// --set overrides (parse_set_arguments: parsed by the front end, once), applied after the case's
  std::vector<Override> sets;
  std::vector<std::string> cases;  ///< run only these (empty: all)
  /// A study's values for this run (a sweep's --param values and draws, a map cell's dead time),
  /// each named in messages by its mark ("--param PATH=v1,v2"), applied after `sets`.
  std::vector<Override> params = {};
  /// When set, every warning of the load (docs/reliability.md) is appended here, each once.
  std::vector<Diagnostic>* warnings = nullptr;
  /// When set, receives what a run writes as its effective.yaml, from the same parse of the file:
  /// effective_scenario_yaml(path, sets) with the files it names relative to the scenario's folder
  /// (robot.urdf, a graph's plugin paths) absolute, so that it loads from any folder.
  std::string* effective_yaml = nullptr;
};
// Every load writes a copy of each override's value into its own copy of the trees, so options
// (and their values) may be shared by loads on other threads. An override with a value_file is
// not for options (its value's positions would be lost in the copy): cases: only.

struct ParsedScenario;

/// A scenario file parsed once (and each controller file it names once, when a load first needs
/// it), to load its cases many times over, e.g. a sweep's runs: every load with overrides works on
/// a copy of the trees, so each gives what load_scenario() of the file gives. Not thread-safe: one
/// per thread. Throws ConfigError when the file cannot be read or parsed.
class ScenarioSource {
 public:
  explicit ScenarioSource(const std::string& path);
  ~ScenarioSource();
  ScenarioSource(ScenarioSource&&) noexcept;
  ScenarioSource& operator=(ScenarioSource&&) noexcept;

  const std::string& path() const;
  /// As scenario_case_names().
  std::vector<std::string> case_names() const;
  /// As load_scenario().
  std::vector<ScenarioCase> load(const ScenarioOptions& options);
  /// As effective_scenario_yaml().
  std::string effective_yaml(const std::vector<Override>& sets);

 private:
  std::unique_ptr<ParsedScenario> parsed_;
};

/// Loads every selected case and checks everything that can be checked before a run's first step.
/// Throws ConfigError listing every error (exit status 2 material). The scenario file is parsed
/// once (and each controller file it names once); every case with overrides works on a copy.
std::vector<ScenarioCase> load_scenario(const std::string& path, const ScenarioOptions& options);

/// The scenario with only the --set overrides applied and the controller inlined (cases kept), its
/// files named as the scenario writes them: a study hashes it, the same wherever the checkout is.
std::string effective_scenario_yaml(const std::string& path, const std::vector<Override>& sets);

/// The case names of a scenario file, in file order ({"default"} without `cases:`).
std::vector<std::string> scenario_case_names(const std::string& path);

}  // namespace mvdc::sim
