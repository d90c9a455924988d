#include "scenario/scenario.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include <fmt/format.h>

#include "framework/graph_builder.h"
#include "framework/plugin_policy.h"
#include "framework/task_frame.h"
#include "layers/builtins.h"
#include "runner/runner.h"
#include "scenario/overrides.h"
#include "scenario/robot_spec.h"
#include "scenario/scenario_checks.h"
#include "scenario/scenario_keys.h"
#include "scenario/scenario_root.h"
#include "scenario/scenario_sections.h"

namespace mvdc::sim {

namespace {

namespace fs = std::filesystem;
using scenario_sections::read_environment;
using scenario_sections::read_events;
using scenario_sections::read_fixed;
using scenario_sections::read_sensors;

// --- sections ------------------------------------------------------------------------------

void read_outputs(const ConfigNode& node, OutputSpec& o, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  const KeySection& keys = scenario_keys::outputs();
  r.declare_keys(keys.names());
  const ParamValues v = read_params(keys.keys, r, 0, d);
  if (v.has("trace")) o.trace = v.boolean("trace");
  if (v.has("plot")) o.plot = v.boolean("plot");
  if (v.has("trace_every")) o.trace_every = static_cast<int>(v.integer("trace_every"));
  if (v.has("robot_state")) o.robot_state = v.boolean("robot_state");
  if (v.has("manipulability")) o.manipulability = v.boolean("manipulability");
  r.finish();
}

// The force axis and desired force from the graph's first force that regulates one.
void default_metrics(const Graph& graph, MetricsSpec& m) {
  for (const GraphNode& node : graph.nodes()) {
    for (const GraphForce& force : node.forces) {
      const auto regulation = force.impl->regulation();
      if (!regulation) continue;
      const AxisVector& fd = regulation->desired_force;
      Eigen::Index best = 0;
      fd.cwiseAbs().maxCoeff(&best);
      m.axis = node.axis_index[static_cast<std::size_t>(best)];
      m.desired_force = fd[best];
      return;
    }
  }
}

void read_metrics(const ConfigNode& node, const Graph* graph, MetricsSpec& m, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  const KeySection& keys = scenario_keys::metrics();
  r.declare_keys(keys.names());
  if (auto a = r.take("axis")) {
    if (auto name = read_string(*a, d); name && graph) {
      const auto& axes = graph->axis_names();
      auto it = std::find(axes.begin(), axes.end(), *name);
      if (it == axes.end())
        d.error(a->mark(), a->path(), fmt::format("unknown axis '{}'; axes: {}", *name, join_names(axes)));
      else m.axis = static_cast<int>(it - axes.begin());
    }
  }
  const ParamValues v = read_params(keys.keys, r, 0, d);
  if (v.given("desired_force") && v.has("desired_force")) m.desired_force = v.number("desired_force");
  if (v.has("settle_band")) m.settle_band = v.number("settle_band");
  if (v.given("loss_after") && v.has("loss_after")) m.loss_after = v.number("loss_after");
  r.finish();
}

// `expect:` of every case, then `cases.NAME.expect:` of this one
void read_case_expectations(const std::optional<ConfigNode>& all, const ConfigNode& root, const std::string& case_name,
                            ScenarioCase& c, Diagnostics& d) {
  std::optional<ConfigNode> own;
  if (auto cases = root.find("cases"); cases && !case_name.empty()) {
    if (auto entry = cases->find(case_name); entry && entry->is_map()) own = entry->find("expect");
  }
  if (!all && !own) return;
  ExpressionNames names;
  names.values = summary_metric_names();
  for (const auto& n : analysis_metric_names()) names.values.push_back(n);
  // with errors in the graph no column is known: check the syntax only
  const ExpressionNames* known = nullptr;
  if (c.graph) {
    names.columns = expectable_trace_columns(c);
    known = &names;
  }
  // windows past the duration are `mvdc test`'s error: a shorter `run` or `sweep` still runs
  if (all) read_expectations(*all, known, 0.0, c.expectations, d);
  if (own) read_expectations(*own, known, 0.0, c.expectations, d);
}

// --- one case ------------------------------------------------------------------------------

struct LoadedTrees {
  ConfigNode root;
  std::optional<ConfigNode> controller_file;  // when `controller:` names a file
  std::shared_ptr<MarkOverrides> marks = std::make_shared<MarkOverrides>();
};

std::string base_dir_of(const std::string& path) {
  const std::string dir = fs::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

}  // namespace

// A scenario file and the controller files its cases name, each parsed once (ScenarioSource);
// every case with overrides works on a copy of the trees (clone_keeping_marks).
struct ParsedScenario {
  std::string path;
  ConfigNode root;
  struct ControllerFile {
    std::optional<ConfigNode> tree;
    std::vector<Diagnostic> errors;  // of loading it
  };
  std::map<std::string, ControllerFile> controllers;  // by resolved path

  const ControllerFile& controller(const std::string& file) {
    auto it = controllers.find(file);
    if (it != controllers.end()) return it->second;
    ControllerFile c;
    try {
      c.tree = load_yaml_file(file);
    } catch (const ConfigError& e) {
      c.errors = e.diagnostics();
    }
    return controllers.emplace(file, std::move(c)).first->second;
  }
};

namespace {

ConfigNode copy_of(const ConfigNode& tree, const std::shared_ptr<MarkOverrides>& marks) {
  return ConfigNode(clone_keeping_marks(tree, *marks), tree.file(), tree.path(), {}, marks);
}

// The case's trees: the scenario and the controller file it names, with the overrides applied.
LoadedTrees load_trees(ParsedScenario& parsed, const std::string& case_name, const std::vector<Override>& sets,
                       const std::vector<Override>& params, Diagnostics& d) {
  const std::string& path = parsed.path;
  LoadedTrees t;
  std::optional<ConfigNode> case_entry;
  if (!case_name.empty()) {
    if (auto cases = parsed.root.find("cases")) {
      if (auto entry = cases->find(case_name); entry && entry->is_map() && entry->size() > 0) case_entry = entry;
    }
  }
  // without overrides the parsed trees are used as they are; with some, a copy takes them
  const bool copy = case_entry || !sets.empty() || !params.empty();
  t.root = copy ? copy_of(parsed.root, t.marks) : parsed.root;
  // the case's overrides first, then the command line's
  std::vector<Override> overrides;
  if (case_entry) {
    if (auto entry = t.root.find("cases")->find(case_name)) {
      for (const auto& [key, value] : entry->entries()) {
        if (key.text() == "expect") continue;  // the case's expectations, read by read_case
        overrides.push_back(Override{key.text(), value.yaml(), key.mark(), t.root.file(), {}, {}});
      }
    }
  }
  // the options' values are written into this load's trees, so each load takes a copy of them
  // (apply_override shares the node it writes); yaml-cpp does not promise that reading one node
  // on several threads at once is safe, and options may be shared, so the copies are taken one at a time
  {
    static std::mutex copying;
    std::lock_guard<std::mutex> lock(copying);
    for (const auto* list : {&sets, &params}) {
      for (const Override& o : *list) {
        overrides.push_back(o);
        overrides.back().value.reset(YAML::Clone(o.value));  // rebinds (operator= would write into o.value)
      }
    }
  }
  // `controller:` itself first: it names the file that `controller.` paths reach into
  for (const Override& o : overrides) {
    if (o.path == "controller") apply_override(t.root.yaml(), o, *t.marks, d);
  }
  if (auto c = t.root.with_overrides(t.marks).find("controller"); c && c->is_scalar()) {
    fs::path p(c->text());
    if (p.is_relative()) p = fs::path(base_dir_of(path)) / p;
    const auto& file = parsed.controller(p.lexically_normal().string());
    if (file.tree) t.controller_file = copy ? copy_of(*file.tree, t.marks) : *file.tree;
    for (const auto& diag : file.errors) {
      d.error(diag.mark.line > 0 ? diag.mark : c->mark(), diag.path.empty() ? c->path() : diag.path,
              diag.mark.line > 0 ? diag.message : fmt::format("{}: {}", p.string(), diag.message));
    }
  }
  const std::string prefix = "controller.";
  for (const Override& o : overrides) {
    if (o.path == "controller") continue;
    if (t.controller_file && o.path.rfind(prefix, 0) == 0) {
      Override inner = o;
      inner.path = o.path.substr(prefix.size());
      inner.display_prefix = prefix;
      apply_override(t.controller_file->yaml(), inner, *t.marks, d);
    } else {
      apply_override(t.root.yaml(), o, *t.marks, d);
    }
  }
  t.root = t.root.with_overrides(t.marks);
  if (t.controller_file) t.controller_file = t.controller_file->with_overrides(t.marks);
  return t;
}

// A wrist sensor and a graph's `sensor:` section come together: the section reads the sensor's
// wrench, and without the section the graph would read SensorSignals::force, which nothing fills.
void check_wrist_sensor(const ScenarioCase& c, const LoadedTrees& t, Diagnostics& d) {
  const ConfigNode& graph_root = t.controller_file ? *t.controller_file : *t.root.find("controller");
  if (c.wrist && !c.graph->has_sensor()) {
    const ConfigNode wrist = *t.root.find("sensors")->find("wrist");
    d.error(wrist.mark(), wrist.path(),
            "the controller has no `sensor:` section, so nothing reads this sensor (its force would be "
            "SensorSignals::force, which no sensor fills); add one (docs/realtime-api.md)");
  }
  if (!c.wrist && c.graph->has_sensor()) {
    const auto section = graph_root.find("sensor");
    d.error(section ? section->mark() : graph_root.mark(), section ? section->path() : graph_root.path(),
            "the scenario has no wrist force/torque sensor (sensors.wrist) for this section to read");
  }
}

// How an effective YAML names the files the trees name relative to their own file (robot.urdf, a
// graph's plugin paths): as written (a study's hash), or absolute (what a run or a design writes:
// it loads from any folder).
enum class FilePaths { kAsWritten, kAbsolute };

// keep_cases false: one case's configuration, which names the case (`name:`) so that running
// the file again gives the same case name.
std::string emit_effective(const LoadedTrees& t, bool keep_cases, const std::string& case_name, FilePaths files) {
  const bool absolute = files == FilePaths::kAbsolute;
  // a relative path in `dir` as an absolute one
  auto absolute_in = [](const std::string& dir, const YAML::Node& text) {
    const fs::path p(text.Scalar());
    return p.is_absolute() ? text.Scalar() : fs::absolute(fs::path(dir) / p).lexically_normal().string();
  };
  // a graph with its plugin paths (not names) absolute; a copy, the trees stay as parsed
  auto graph_with_absolute_plugins = [&](const YAML::Node& graph, const std::string& dir) {
    if (!absolute || !graph.IsMap() || !graph["plugins"] || !graph["plugins"].IsSequence()) return graph;
    YAML::Node copy = YAML::Clone(graph);
    for (std::size_t i = 0; i < copy["plugins"].size(); ++i) {
      YAML::Node entry = copy["plugins"][i];
      if (entry.IsScalar() && !is_plugin_name(entry.Scalar())) entry = absolute_in(dir, entry);
    }
    return copy;
  };
  const std::string scenario_dir = t.root.file() ? base_dir_of(*t.root.file()) : std::string(".");
  YAML::Node out(YAML::NodeType::Map);
  if (!keep_cases && !case_name.empty()) out["name"] = case_name;
  for (auto it = t.root.yaml().begin(); it != t.root.yaml().end(); ++it) {
    const std::string key = it->first.Scalar();
    if (key == "cases" && !keep_cases) continue;
    if (key == "name" && !keep_cases && !case_name.empty()) continue;
    if (key == "controller" && t.controller_file) {
      out[key] = graph_with_absolute_plugins(t.controller_file->yaml(), t.controller_file->file()
                                                                            ? base_dir_of(*t.controller_file->file())
                                                                            : scenario_dir);
    } else if (key == "controller") {
      out[key] = graph_with_absolute_plugins(it->second, scenario_dir);
    } else if (const YAML::Node given = it->second;
               key == "robot" && absolute && given.IsMap() && given["urdf"] && given["urdf"].IsScalar()) {
      YAML::Node robot = YAML::Clone(given);
      robot["urdf"] = absolute_in(scenario_dir, given["urdf"]);
      out[key] = robot;
    } else {
      out[key] = it->second;
    }
  }
  YAML::Emitter e;
  e << out;
  return std::string(e.c_str()) + "\n";
}

// The sensors' dead times must be whole numbers of control periods.
void check_dead_times(const ScenarioCase& c, const LoadedTrees& t, Diagnostics& d) {
  const double samples = c.force_sensor.dead_time / c.control_period;
  if (std::abs(samples - std::round(samples)) > 1e-9 * std::max(1.0, samples)) {
    auto s = t.root.find("sensors");
    auto f = s ? s->find("force") : std::nullopt;
    auto dt = f ? f->find("dead_time") : std::nullopt;
    d.error(dt ? dt->mark() : t.root.mark(), "sensors.force.dead_time",
            fmt::format("{:g} s is not a multiple of the control period {:g} s", c.force_sensor.dead_time,
                        c.control_period));
  }
  if (c.wrist) {
    const double wrist_samples = c.wrist->dead_time / c.control_period;
    if (std::abs(wrist_samples - std::round(wrist_samples)) > 1e-9 * std::max(1.0, wrist_samples)) {
      auto dt = t.root.find("sensors")->find("wrist")->find("dead_time");
      d.error(
          dt->mark(), dt->path(),
          fmt::format("{:g} s is not a multiple of the control period {:g} s", c.wrist->dead_time, c.control_period));
    }
  }
}

ScenarioCase read_case(const std::string& path, const std::string& name, const LoadedTrees& t, Diagnostics& d) {
  ScenarioCase c;
  c.name = name.empty() ? "default" : name;
  c.source = path;
  const std::size_t errors_at_start = d.size();
  MappingReader r(t.root, d);
  if (!r.ok()) return c;
  r.declare_keys(scenario_keys::top_level().names());
  r.allow("description");
  r.allow("cases");  // read by the loader
  if (auto n = r.take("name")) {
    // the case name of a file without cases: (an effective.yaml written for one case has it)
    if (auto s = read_string(*n, d)) {
      if (t.root.find("cases"))
        d.error(n->mark(), n->path(), "a scenario with cases: names each case by its key; remove name:");
      else if (s->empty() || *s == "." || *s == ".." || s->find('/') != std::string::npos)
        d.error(n->mark(), n->path(),
                fmt::format("'{}' is not a case name (it names a folder: no '/', not '.' or '..')", *s));
      else if (name.empty()) c.name = *s;
    }
  }
  if (auto n = r.require("duration", "s")) {
    if (auto v = read_positive(*n, d)) c.duration = *v;
  }
  auto period_node = r.take("control_period");
  if (auto n = r.take("physics_substeps")) {
    const ParamDecl& decl = scenario_keys::top_level().key("physics_substeps");
    if (auto v = read_integer(*n, d)) {
      if (static_cast<double>(*v) < *decl.min || static_cast<double>(*v) > *decl.max)
        d.error(n->mark(), n->path(), fmt::format("must be {:g} to {:g}, found {}", *decl.min, *decl.max, *v));
      else c.physics_substeps = static_cast<int>(*v);
    }
  }
  if (auto n = r.take("gravity")) {
    if (auto v = read_fixed<3>(*n, d)) c.gravity = *v;
  }
  if (auto n = r.require("robot")) read_robot(*n, base_dir_of(path), c.robot, d);
  if (auto n = r.take("environment")) read_environment(*n, c.objects, d);
  if (auto n = r.take("sensors")) read_sensors(*n, c, d);
  // controller: a file path or an inline graph
  if (auto n = r.require("controller", "a graph file path or an inline graph")) {
    if (n->is_scalar()) {
      if (t.controller_file) {
        c.graph = build_graph(*t.controller_file, base_dir_of(*t.controller_file->file()), builtin_registry(), d);
      }
    } else {
      c.graph = build_graph(*n, base_dir_of(path), builtin_registry(), d);
    }
  }
  if (c.graph) {
    c.control_period = c.graph->control_period();
    default_metrics(*c.graph, c.metrics);
    const std::vector<std::string> robot_axes = robot_task_axes(c.robot);
    if (!robot_axes.empty() && c.graph->axis_names() != robot_axes) {
      const ConfigNode& graph_root = t.controller_file ? *t.controller_file : *t.root.find("controller");
      const auto axes_node = graph_root.find("axes");
      d.error(axes_node ? axes_node->mark() : graph_root.mark(), axes_node ? axes_node->path() : "controller.axes",
              fmt::format("the robot has task axes [{}], the controller has [{}]", join_names(robot_axes),
                          join_names(c.graph->axis_names())));
    }
    if (const auto robot = t.root.find("robot"); robot && robot->is_map())
      check_position_servo(c.robot, *c.graph, *robot, d);
  }
  if (c.graph) check_wrist_sensor(c, t, d);
  if (period_node) {
    if (auto v = read_positive(*period_node, d); v && c.graph && std::abs(*v - c.graph->control_period()) > 1e-12) {
      d.error(period_node->mark(), period_node->path(),
              fmt::format("{:g} s differs from the controller's control_period {:g} s", *v, c.graph->control_period()));
    }
  }
  if (auto n = r.take("events")) read_events(*n, c, d);
  if (auto n = r.take("outputs")) read_outputs(*n, c.outputs, d);
  if (auto n = r.take("metrics")) read_metrics(*n, c.graph.get(), c.metrics, d);
  read_case_expectations(r.take("expect"), t.root, name, c, d);
  r.finish();
  check_dead_times(c, t, d);
  if (d.size() == errors_at_start) {
    const ConfigNode& graph_root = t.controller_file ? *t.controller_file : *t.root.find("controller");
    check_scenario_case(c, t.root, graph_root, d);
  }
  c.effective_yaml = emit_effective(t, false, name.empty() ? (c.name == "default" ? std::string() : c.name) : name,
                                    FilePaths::kAbsolute);
  return c;
}

// Every warning once, in order, appended to `out` (when given).
void collect_warnings(const Diagnostics& d, std::vector<Diagnostic>* out) {
  if (!out) return;
  for (const auto& w : d.warnings()) {
    const std::string text = w.to_string();
    if (std::none_of(out->begin(), out->end(), [&](const Diagnostic& o) { return o.to_string() == text; }))
      out->push_back(w);
  }
}

void dedupe_and_throw(const Diagnostics& d) {
  std::vector<Diagnostic> unique;
  std::set<std::string> seen;
  for (const auto& diag : d.list()) {
    if (seen.insert(diag.to_string()).second) unique.push_back(diag);
  }
  if (!unique.empty()) throw ConfigError(std::move(unique));
}

}  // namespace

namespace {

std::vector<std::string> case_names_of(const ConfigNode& root) {
  std::vector<std::string> names;
  Diagnostics d;
  if (auto cases = root.find("cases")) {
    MappingReader r(*cases, d);
    if (r.ok()) {
      for (const auto& [key, value] : cases->entries()) {
        r.allow(key.text());
        if (!value.is_map())
          d.error(value.mark(), value.path(),
                  fmt::format("expected a mapping of PATH: value overrides, found {}", value.describe()));
        if (std::find(names.begin(), names.end(), key.text()) == names.end()) names.push_back(key.text());
      }
      if (names.empty()) d.error(cases->mark(), cases->path(), "no cases");
    }
  }
  d.throw_if_any();
  if (names.empty()) names.push_back("default");
  return names;
}

}  // namespace

ScenarioSource::ScenarioSource(const std::string& path)
    : parsed_(std::make_unique<ParsedScenario>(ParsedScenario{path, load_yaml_file(path), {}})) {
  refuse_graph_root(parsed_->root);
}

ScenarioSource::~ScenarioSource() = default;
ScenarioSource::ScenarioSource(ScenarioSource&&) noexcept = default;
ScenarioSource& ScenarioSource::operator=(ScenarioSource&&) noexcept = default;

const std::string& ScenarioSource::path() const { return parsed_->path; }

std::vector<std::string> ScenarioSource::case_names() const { return case_names_of(parsed_->root); }

std::vector<std::string> scenario_case_names(const std::string& path) { return ScenarioSource(path).case_names(); }

std::vector<ScenarioCase> ScenarioSource::load(const ScenarioOptions& options) {
  ParsedScenario& parsed = *parsed_;
  const std::string& path = parsed.path;
  std::vector<std::string> names = case_names_of(parsed.root);
  const bool has_cases = static_cast<bool>(parsed.root.find("cases"));
  if (!options.cases.empty()) {
    Diagnostics d;
    for (const auto& wanted : options.cases) {
      if (std::find(names.begin(), names.end(), wanted) == names.end()) {
        d.error(SourceMark{std::make_shared<const std::string>(path), 0, 0}, "cases",
                fmt::format("unknown case '{}'{}; cases: {}", wanted, did_you_mean(wanted, names), join_names(names)));
      }
    }
    d.throw_if_any();
    names = options.cases;
  }
  Diagnostics d;
  std::vector<ScenarioCase> out;
  for (const auto& name : names) {
    LoadedTrees trees = load_trees(parsed, has_cases ? name : std::string(), options.sets, options.params, d);
    out.push_back(read_case(path, has_cases ? name : std::string(), trees, d));
  }
  if (options.effective_yaml) {
    LoadedTrees trees = load_trees(parsed, std::string(), options.sets, {}, d);
    *options.effective_yaml = emit_effective(trees, true, std::string(), FilePaths::kAbsolute);
  }
  dedupe_and_throw(d);
  collect_warnings(d, options.warnings);
  return out;
}

std::string ScenarioSource::effective_yaml(const std::vector<Override>& sets) {
  Diagnostics d;
  LoadedTrees trees = load_trees(*parsed_, std::string(), sets, {}, d);
  dedupe_and_throw(d);
  return emit_effective(trees, true, std::string(), FilePaths::kAsWritten);
}

std::vector<ScenarioCase> load_scenario(const std::string& path, const ScenarioOptions& options) {
  return ScenarioSource(path).load(options);
}

std::string effective_scenario_yaml(const std::string& path, const std::vector<Override>& sets) {
  return ScenarioSource(path).effective_yaml(sets);
}

}  // namespace mvdc::sim
