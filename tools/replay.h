// `mvdc replay`: a graph driven by a recorded log (tools/replay_log.h) instead of the
// simulator — reset at the first row's robot state, one Controller::step per row — writing the
// commands it would have sent, its virtual states and fault bits to replay.csv, and comparing its
// commands with the ones the log recorded (docs/replay.md).
#pragma once

#include <memory>
#include <string>

#include "framework/graph.h"
#include "tools/replay_log.h"

namespace mvdc::sim {

struct ReplayResult {
  long steps = 0;
  long fault_steps = 0;   ///< steps whose output reported a fault
  bool position = false;  ///< the graph commands joint positions (q_cmd.<j>, dq_cmd.<j>) rather than torques
  /// What was compared with the log: "tau" (N*m) or "q_cmd" (rad); empty when the log has no
  /// recorded commands of the kind the graph outputs.
  std::string compared;
  double largest_difference = 0.0;  ///< max over rows and joints of |command - recorded|
  int joint = 1;                    ///< where it was: the joint (1-based) and the row's t, s
  double time = 0.0;
};

/// Replays `log` through `graph` and writes `out_dir`/replay.csv atomically (creating `out_dir` once
/// the controller has started, so that a log it cannot start on writes nothing), in the trace format:
/// t, the commands (tau.<j>, or q_cmd.<j> and dq_cmd.<j>), the force the controller used
/// (f_sensed.*: Controller::force(), conditioned with `sensor:`), each target's and virtual object's
/// position, each virtual force's value and observables, f_cmd.*, faults, limits (docs/replay.md;
/// the names are trace.csv's). Throws LogError when the controller cannot start at the first row (e.g. a
/// graph whose impedance needs the task inertia, which a log does not carry).
/// A directory that cannot be created or written: std::runtime_error.
ReplayResult replay(const ReplayLog& log, std::shared_ptr<const Graph> graph, const std::string& out_dir);

/// The line `mvdc replay` prints, e.g.
/// "replay: 3000 steps; largest |tau - tau_log| = 0 N*m (joint 1, t = 0.000 s)".
std::string replay_summary(const ReplayResult& result);

}  // namespace mvdc::sim
