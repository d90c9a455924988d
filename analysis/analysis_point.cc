#include "analysis/analysis_point.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "analysis/contact_face.h"
#include "analysis/loop_model.h"
#include "framework/diagnostics.h"
#include "layers/trajectory.h"
#include "scenario/robots/robot_type.h"
#include "sim/planar_arm.h"
#include "sim/urdf_arm.h"

namespace mvdc::analysis {

namespace {

[[noreturn]] void bad_argument(const std::string& text, const std::string& message) {
  throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>("--at " + text), 1, 1}, "", message}});
}

// The whole of `s` as a finite number, else nullopt.
std::optional<double> whole_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The tool point at the reset, world coordinates on the graph's axes.
AxisVector tool_at_reset(const sim::ScenarioCase& c, const std::vector<std::string>& axes) {
  const auto n = static_cast<Eigen::Index>(axes.size());
  if (c.robot.initial_tool_position && c.robot.initial_tool_position->size() == n)
    return *c.robot.initial_tool_position;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  if (const sim::RobotType* type = sim::find_robot_type(c.robot.type); type && c.robot.initial_joint_positions)
    p = type->initial_tool_point(c.robot).value_or(Eigen::Vector3d::Zero());
  AxisVector x = AxisVector::Zero(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const int w = world_component(axes[static_cast<std::size_t>(a)]);
    if (w >= 0) x[a] = p[w];
  }
  return x;
}

std::string position_text(const AxisVector& x, const std::vector<std::string>& axes) {
  std::string s = "(";
  for (Eigen::Index a = 0; a < x.size(); ++a)
    s += fmt::format("{}{} = {:.6g}", a ? ", " : "", axes[static_cast<std::size_t>(a)], x[a]);
  return s + ")";
}

}  // namespace

AnalysisPoint parse_analysis_point(const std::string& text) {
  AnalysisPoint at;
  if (text == "last") return at;
  const std::string::size_type colon = text.find(':');
  const std::string form = text.substr(0, colon), value = colon == std::string::npos ? "" : text.substr(colon + 1);
  const auto v = whole_number(value);
  if (form == "waypoint" && colon != std::string::npos) {
    if (!v || *v < 0.0 || *v != std::floor(*v) || *v > 1e9)
      bad_argument(text, fmt::format("expected waypoint:K with K a waypoint's index from 0, found '{}'", value));
    at.kind = AnalysisPoint::Kind::kWaypoint;
    at.waypoint = static_cast<int>(*v);
    return at;
  }
  if (form == "time" && colon != std::string::npos) {
    if (!v || *v < 0.0)
      bad_argument(text, fmt::format("expected time:S with S >= 0 seconds after the reset, found '{}'", value));
    at.kind = AnalysisPoint::Kind::kTime;
    at.time = *v;
    return at;
  }
  bad_argument(text, "expected last, waypoint:K (K from 0) or time:S (s after the reset)");
}

std::string analysis_point_text(const AnalysisPoint& at) {
  switch (at.kind) {
    case AnalysisPoint::Kind::kLast: return "last";
    case AnalysisPoint::Kind::kWaypoint: return fmt::format("waypoint:{}", at.waypoint);
    case AnalysisPoint::Kind::kTime: return fmt::format("time:{:g}", at.time);
  }
  return "?";
}

std::optional<SourceAt> source_at(const sim::ScenarioCase& c, int source, const AnalysisPoint& at) {
  if (at.kind == AnalysisPoint::Kind::kLast) return std::nullopt;
  const Graph& graph = *c.graph;
  const GraphNode& g = graph.nodes()[static_cast<std::size_t>(source)];
  const std::vector<std::string>& axes = graph.axis_names();
  const std::vector<PathWaypoint>* points = g.impl->waypoints();
  SourceAt out;
  if (at.kind == AnalysisPoint::Kind::kWaypoint) {
    if (!points) {
      throw ConfigError({Diagnostic{g.mark, node_path(g) + ".type",
                                    fmt::format("--at {}: the source '{}' is a {}, not a trajectory: it has no "
                                                "waypoints (--at last or time:S analyse it where it is)",
                                                analysis_point_text(at), g.name, g.type)}});
    }
    if (static_cast<std::size_t>(at.waypoint) >= points->size()) {
      throw ConfigError({Diagnostic{g.mark, node_path(g) + ".waypoints",
                                    fmt::format("--at {}: the trajectory '{}' has {} waypoint{} (waypoint:0 .. "
                                                "waypoint:{})",
                                                analysis_point_text(at), g.name, points->size(),
                                                points->size() == 1 ? "" : "s", points->size() - 1)}});
    }
    const PathWaypoint& w = (*points)[static_cast<std::size_t>(at.waypoint)];
    out.position = w.position;
    out.note = fmt::format(
        "node {}: the trajectory is analysed at rest at waypoints[{}] {} m (reached at t = {:g} s; --at {}): the "
        "fixed point, not the motion through it",
        g.name, at.waypoint, position_text(w.position, axes), w.time, analysis_point_text(at));
    return out;
  }
  // time:S: the source itself, reset and advanced by whole control periods (what a run does)
  const long periods = std::lround(at.time / c.control_period);
  const AxisVector tool = tool_position_at_reset(c, axes);  // what the node sees: task axes
  RobotState robot;
  robot.x = tool;
  robot.dx = AxisVector::Zero(tool.size());
  std::vector<double> state(g.state_size);
  NodeMotion self;
  self.resize(g.axes());
  g.impl->reset(ResetContext{robot, tool, nullptr}, self, state);
  for (long k = 0; k < periods; ++k)
    g.impl->advance(nullptr, AxisVector::Zero(g.axes()), c.control_period, self, state);
  out.position = self.x;
  out.note = fmt::format(
      "node {}: the {} is analysed held at rest where it is at t = {:g} s, {} m (--at {}; its velocity there, {} "
      "m/s, is not modelled): the fixed point, not the motion through it",
      g.name, g.type, static_cast<double>(periods) * c.control_period, position_text(self.x, axes),
      analysis_point_text(at), position_text(self.dx, axes));
  return out;
}

AxisVector tool_position_at_reset(const sim::ScenarioCase& c, const std::vector<std::string>& axes) {
  return c.graph->task_frame().to_task(tool_at_reset(c, axes));
}

}  // namespace mvdc::analysis
