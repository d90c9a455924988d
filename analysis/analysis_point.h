// Where on a moving source the in-contact loop is linearised (`mvdc analyze --at`, docs/analysis.md):
// the source held at rest at its last waypoint (the default), at one waypoint, or where its path
// is at a time. The analysis is of that fixed point, not of the motion through it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/types.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {

struct AnalysisPoint {
  enum class Kind {
    kLast,      ///< `last`: the source's own linear model (a trajectory: its last waypoint)
    kWaypoint,  ///< `waypoint:K`: the trajectory's waypoint K, counted from 0 as in waypoints[K]
    kTime,      ///< `time:S`: where the source is S seconds after the reset (whole control periods)
  };
  Kind kind = Kind::kLast;
  int waypoint = 0;
  double time = 0.0;  ///< s
};

/// Parses an `--at` argument; a ConfigError located at "--at TEXT" when it is none of the forms.
AnalysisPoint parse_analysis_point(const std::string& text);

/// The argument text of a point ("last", "waypoint:2", "time:1.5").
std::string analysis_point_text(const AnalysisPoint& at);

/// The held source of a chain at a chosen point.
struct SourceAt {
  AxisVector position;  ///< m, the source's axes (all of the graph's)
  std::string note;     ///< how it was chosen, for the report's notes
};

/// Where the source node `source` (a graph index) of case `c` is held at `at`; nullopt for
/// `last` (its linear model's position stands). A ConfigError at the node for a waypoint of a
/// source that is not a trajectory, or one it does not have.
std::optional<SourceAt> source_at(const sim::ScenarioCase& c, int source, const AnalysisPoint& at);

/// The tool point at the reset on the graph's task axes (in its task frame), m: where the
/// approach starts.
AxisVector tool_position_at_reset(const sim::ScenarioCase& c, const std::vector<std::string>& axes);

}  // namespace mvdc::analysis
