#include "scenario/source_points.h"

#include "scenario/config_path.h"
#include "scenario/scenario.h"

namespace mvdc::sim {

std::vector<SourcePoint> source_points(const ScenarioCase& c, const ConfigNode& graph_root) {
  std::vector<SourcePoint> points;
  const Graph& graph = *c.graph;
  for (const GraphNode& node : graph.nodes()) {
    if (node.axes() != graph.axes()) continue;
    auto add = [&](const AxisVector& on_node_axes, const SourceMark& mark, const std::string& path, bool target) {
      AxisVector task(graph.axes());
      for (int a = 0; a < node.axes(); ++a) task[node.axis_index[static_cast<std::size_t>(a)]] = on_node_axes[a];
      points.push_back(SourcePoint{graph.task_frame().to_world(task), mark, path, target});
    };
    if (node.type == "target" && node.params.has("position")) {
      add(node.params.vector("position"), node.params.mark("position"), node.params.path("position"), true);
      continue;
    }
    const std::vector<PathWaypoint>* waypoints = node.impl->waypoints();
    if (!waypoints) continue;
    if (node.params.has("start"))
      add(node.params.vector("start"), node.params.mark("start"), node.params.path("start"), false);
    const std::optional<ConfigNode> yaml = find_path(graph_root, {"nodes", node.name.c_str()});
    const std::optional<ConfigNode> list = yaml ? yaml->find("waypoints") : std::nullopt;
    if (!list || !list->is_sequence()) continue;
    for (std::size_t k = 0; k < waypoints->size() && k < list->size(); ++k) {
      const std::optional<ConfigNode> position = list->at(k).find("position");
      if (position) add((*waypoints)[k].position, position->mark(), position->path(), false);
    }
  }
  return points;
}

void report_unreachable(const SourcePoint& point, const std::string& why, Diagnostics& d) {
  if (!point.target) {
    d.error(point.mark, point.path, why);
    return;
  }
  d.warning(point.mark, point.path,
            why + ": the virtual objects pull the tool toward it and the arm to full stretch (positions are in m)");
}

}  // namespace mvdc::sim
