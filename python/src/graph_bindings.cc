// mvdc.Graph, mvdc.load_graph, mvdc.validate and mvdc.load_plugin.
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "framework/plugin_loader.h"
#include "framework/plugin_policy.h"
#include "layers/builtins.h"
#include "python/src/bindings.h"
#include "python/src/graph_handle.h"
#include "python/src/numpy_convert.h"
#include "scenario/overrides.h"
#include "scenario/scenario_root.h"

#if MVDC_WITH_SIMULATOR
#include "scenario/scenario.h"
#endif

namespace py = pybind11;

namespace mvdc::python {

namespace {

py::object param_value(const ParamValue& v) {
  if (!v.present) return py::none();
  switch (v.decl->kind) {
    case ParamKind::kNumber: return py::float_(v.number);
    case ParamKind::kInteger: return py::int_(v.integer);
    case ParamKind::kBoolean: return py::bool_(v.boolean);
    case ParamKind::kChoice: return py::str(v.text);
    case ParamKind::kAxisVector: return vector_to_numpy(v.vector);
    case ParamKind::kAxisMatrix: return matrix_to_numpy(v.matrix);
    case ParamKind::kText: return py::str(v.text);
    case ParamKind::kFixedList: return vector_to_numpy(v.vector);
    case ParamKind::kCustom: return py::none();  // read by its section's own code, not kept here
  }
  return py::none();
}

py::dict params_dict(const ParamValues& params) {
  py::dict d;
  for (const ParamValue& v : params.all()) d[py::str(v.decl->name)] = param_value(v);
  return d;
}

py::list node_list(const Graph& graph) {
  py::list out;
  for (const GraphNode& n : graph.nodes()) {
    py::dict node;
    node["name"] = n.name;
    node["type"] = n.type;
    node["role"] = node_role_name(n.role);
    node["reference"] = n.reference >= 0
                            ? py::object(py::str(graph.nodes()[static_cast<std::size_t>(n.reference)].name))
                            : py::object(py::none());
    node["axes"] = n.axis_names;
    node["params"] = params_dict(n.params);
    py::list forces;
    for (const GraphForce& f : n.forces) {
      py::dict force;
      force["label"] = f.label;
      force["type"] = f.type;
      force["params"] = params_dict(f.params);
      forces.append(force);
    }
    node["virtual_forces"] = forces;
    out.append(node);
  }
  return out;
}

// A plugin loaded on its own, to list and check its types (a graph loads its own plugins).
struct PluginHandle {
  std::shared_ptr<PluginLibrary> library;  // first: destroyed (unloaded) after the registry
  std::shared_ptr<Registry> registry;
  std::vector<std::string> node_types;
  std::vector<std::string> virtual_force_types;
};

#if !MVDC_WITH_SIMULATOR
// A scenario refused by a module built without the simulator, in the words of the OFF CLI.
[[noreturn]] void refuse_scenario(const std::string& path) {
  throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(path), 0, 0}, "",
                                "a scenario: this mvdc was built without the simulator (MVDC_SIMULATOR=OFF); it "
                                "reads graph files only"}});
}
#endif

// mvdc.load_graph: a graph file, or a scenario case's graph (case=NAME).
GraphHandle load_graph_handle(const std::string& path, const std::vector<std::string>& sets,
                              const std::string& case_name, const std::vector<std::string>& trust,
                              bool trust_graph_dir) {
  const auto error = [&](const std::string& message) {
    return ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(path), 0, 0}, "", message}});
  };
  // a scenario is one error, as `mvdc graph` says it, rather than every graph key it lacks;
  // with case=, the case's controller (its overrides and `set` applied)
  const ConfigNode root = load_yaml_file(path);
  if (!sim::is_scenario_root(root)) {
    if (!case_name.empty()) throw error("a graph file has no cases (case= is for a scenario file)");
    PluginPolicy plugins = PluginPolicy::from_environment();
    plugins.trusted_dirs.insert(plugins.trusted_dirs.end(), trust.begin(), trust.end());
    plugins.trust_graph_dir = trust_graph_dir;
    return GraphHandle{load_graph_file_with_sets(path, sets, builtin_registry(), plugins)};
  }
#if MVDC_WITH_SIMULATOR
  if (case_name.empty()) {
    const auto controller = root.find("controller");
    const std::string hint =
        controller && controller->is_scalar()
            ? fmt::format(": its controller is {} (relative to the scenario's folder)", controller->text())
            : std::string();
    throw error(
        "a scenario, not a controller graph; load_graph loads a graph file, or a scenario case's "
        "graph with case=NAME" +
        hint);
  }
  return GraphHandle{
      sim::load_scenario(path, sim::ScenarioOptions{parse_set_arguments(sets), {case_name}}).front().graph};
#else
  refuse_scenario(path);  // with or without case=
#endif
}

// mvdc.validate: what a graph or scenario file holds, once it loads.
py::dict validate_file(const std::string& path) {
  py::dict out;
  if (sim::is_scenario_root(load_yaml_file(path))) {
#if MVDC_WITH_SIMULATOR
    const auto cases = sim::load_scenario(path, {});
    std::vector<std::string> names;
    for (const auto& c : cases) names.push_back(c.name);
    out["kind"] = "scenario";
    out["cases"] = names;
#else
    refuse_scenario(path);
#endif
  } else {
    const auto graph = load_graph_file(path, builtin_registry());
    out["kind"] = "graph";
    out["nodes"] = graph->nodes().size();
  }
  return out;
}

// mvdc.load_plugin: a plugin loaded on its own, with the types it adds to the built-ins.
std::unique_ptr<PluginHandle> load_plugin_handle(const std::string& path) {
  auto handle = std::make_unique<PluginHandle>();
  handle->registry = std::make_shared<Registry>(builtin_registry());
  const Registry& builtins = builtin_registry();
  handle->library = load_plugin(path, *handle->registry);
  for (const auto& name : handle->registry->node_type_names()) {
    if (!builtins.find_node_type(name)) handle->node_types.push_back(name);
  }
  for (const auto& name : handle->registry->virtual_force_type_names()) {
    if (!builtins.find_virtual_force_type(name)) handle->virtual_force_types.push_back(name);
  }
  return handle;
}

// The Graph class.
void bind_graph_class(py::module_& m) {
  py::class_<GraphHandle>(m, "Graph", R"doc(
A built, validated, immutable controller graph (load it with mvdc.load_graph).

str(graph) is the listing `mvdc graph FILE` prints: every node in evaluation order with every
parameter after defaults. Pass it to mvdc.Controller to run it.)doc")
      .def_property_readonly(
          "axes", [](const GraphHandle& g) { return g.graph->axis_names(); },
          "Task axis names in graph order, e.g. ['x', 'z'].")
      .def_property_readonly(
          "control_period", [](const GraphHandle& g) { return g.graph->control_period(); }, "Control period, s.")
      .def_property_readonly(
          "nodes", [](const GraphHandle& g) { return node_list(*g.graph); },
          "Nodes in evaluation order, each a dict: name, type, role ('source', 'virtual' or "
          "'command'), reference (name or None), axes, params (after defaults; vectors and "
          "matrices as numpy arrays), virtual_forces (label, type, params).")
      .def_property_readonly(
          "node_names",
          [](const GraphHandle& g) {
            std::vector<std::string> names;
            for (const GraphNode& n : g.graph->nodes()) names.push_back(n.name);
            return names;
          },
          "Node names in evaluation order.")
      .def_property_readonly(
          "observable_names", [](const GraphHandle& g) { return g.graph->observable_names(); },
          "Every virtual force's observable, 'node.label.value', as Controller.observables keys.")
      .def_property_readonly(
          "inputs",
          [](const GraphHandle& g) {
            py::list out;
            for (const GraphInput& input : g.graph->inputs()) {
              py::dict d;
              d["name"] = input.name;
              d["size"] = input.decl.size;
              d["unit"] = input.decl.unit;
              d["rampable"] = input.decl.rampable;
              d["description"] = input.decl.description;
              out.append(d);
            }
            return out;
          },
          "Every run-time input, as `mvdc graph` lists them, each a dict: name ('NODE.INPUT' or "
          "'NODE.FORCE.INPUT', the names scenario set: events take), size, unit, rampable, description.")
      .def_property_readonly(
          "source", [](const GraphHandle& g) { return g.graph->source(); }, "The file the graph was built from.")
      .def(
          "to_dot", [](const GraphHandle& g) { return graph_to_dot(*g.graph); },
          "Graphviz dot text, as `mvdc graph --dot` prints.")
      .def("__str__", [](const GraphHandle& g) { return graph_to_text(*g.graph); })
      .def("__repr__", [](const GraphHandle& g) {
        std::string axes;
        for (const auto& a : g.graph->axis_names()) axes += (axes.empty() ? "" : ", ") + a;
        return fmt::format("<mvdc.Graph '{}': {} nodes, axes [{}]>", g.graph->source(), g.graph->nodes().size(), axes);
      });
}

// The Plugin class.
void bind_plugin_class(py::module_& m) {
  py::class_<PluginHandle>(m, "Plugin", R"doc(
A plugin shared library loaded by mvdc.load_plugin: its path and the node and virtual-force types
it registers. A graph names its plugins under `plugins:` and loads them itself, as the CLI does;
loading one here checks it (ABI version, entry points, type names) and lists what it adds.)doc")
      .def_property_readonly("path", [](const PluginHandle& p) { return p.library->path(); })
      .def_property_readonly(
          "node_types", [](const PluginHandle& p) { return p.node_types; },
          "Names of the node types the plugin registers.")
      .def_property_readonly(
          "virtual_force_types", [](const PluginHandle& p) { return p.virtual_force_types; },
          "Names of the virtual-force types the plugin registers.")
      .def("__repr__", [](const PluginHandle& p) {
        return fmt::format("<mvdc.Plugin '{}': {} node types, {} virtual-force types>", p.library->path(),
                           p.node_types.size(), p.virtual_force_types.size());
      });
}

}  // namespace

void bind_graph(py::module_& m) {
  bind_graph_class(m);
  m.def("_load_graph", &load_graph_handle, py::arg("path"), py::arg("sets"), py::arg("case"), py::arg("trust"),
        py::arg("trust_graph_dir"));
  m.def("_validate", &validate_file, py::arg("path"));
  bind_plugin_class(m);
  m.def("_load_plugin", &load_plugin_handle, py::arg("path"));
}

}  // namespace mvdc::python
