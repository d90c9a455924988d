// `mvdc rt-check GRAPH` (docs/realtime-api.md, "Evidence"): the graph's Controller against a
// synthetic plant, through mvdc::RtLoop (SCHED_FIFO, mlockall, prefault, pinned to the last CPU),
// at the graph's control period for a number of seconds; prints the wake-up latency and step
// time percentiles, the missed deadlines, the page faults and context switches after the warm-up;
// optionally under stress-ng load on the other CPUs and against a cyclictest baseline on the same
// CPU. Writes DIR/rt_check.json and DIR/rt_check_latency.png.
//
// The plant: one joint per graph axis (J = I, q = x), each a 1 kg point mass driven by the
// command's torque (a position graph's joint command is followed exactly), and a linear spring
// wall (kWallStiffness) on the graph's last axis kWallOffset above the first source node's
// position, which the tool starts kStartOffset above: a graph that presses on its last axis
// (graphs/mvdfc.yaml: 5 mm below the surface) makes contact and settles on its force.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>

namespace mvdc::sim {

inline constexpr double kWallStiffness = 20000.0;  ///< N/m
inline constexpr double kWallOffset = 0.005;       ///< m above the source node on the last axis
inline constexpr double kStartOffset = 0.02;       ///< m above the wall at the start

struct RtCheckOptions {
  std::string graph_file;
  double seconds = 60.0;  ///< measured, after the warm-up
  double period = 0.0;    ///< s; 0: the graph's control period (must be a whole multiple of it)
  bool load = false;      ///< stress-ng --cpu N on the other CPUs
  std::string out_dir = "out/rt_check";
  double warmup_seconds = 0.5;      ///< run before the measurement, not recorded
  double cyclictest_seconds = 5.0;  ///< the cyclictest baseline's duration; 0: none
  int priority = 80;                ///< SCHED_FIFO priority of the loop (and of cyclictest)
};

/// A bad option, or a tool --load needs that is missing: "mvdc rt-check: error: --period: ...",
/// exit status 2, nothing written.
struct RtCheckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs the check, prints to `out`; returns the exit status (0). Throws ConfigError for a bad
/// graph, RtCheckError for bad options (both before anything is written) and std::runtime_error
/// for a failure while running.
int rt_check(const RtCheckOptions& options, std::ostream& out);

}  // namespace mvdc::sim
