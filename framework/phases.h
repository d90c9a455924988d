// The graph's `phases:`: a task as a sequence of phases, each setting run-time inputs on entry
// (with a ramp) and ending when its `until:` condition over the controller's own signals has held
// for `for:` seconds, or going to its `on_fault:` phase on a fault or its `timeout:`
// (docs/tasks.md, Phases). Read and compiled once when the graph is built; Controller::step
// evaluates the current phase's condition without allocating.
#pragma once

#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/expression.h"

namespace mvdc {

class Graph;

/// A run-time input value set on entry to a phase (Controller::set_input).
struct PhaseInputValue {
  int input = -1;              ///< index into Graph::inputs()
  std::vector<double> values;  ///< the input's size
};

struct Phase {
  std::string name;
  SourceMark mark;
  std::vector<PhaseInputValue> set;
  double ramp = 0.0;         ///< s, the ramp of every rampable value of `set`
  bool has_until = false;    ///< without `until:` the phase lasts until a fault
  std::string until_text;    ///< the condition as written
  CompiledExpression until;  ///< over Phases::signal_names()
  long for_periods = 0;      ///< control periods `until` must hold in a row (0: the first)
  long timeout_periods = 0;  ///< control periods before a timeout; 0: none
  int next = -1;             ///< the phase entered when `until` holds
  int on_fault = -1;         ///< the phase entered on a fault or the timeout; -1: none
};

/// Every phase, and the signals their conditions read (the slots of Phase::until).
struct PhasePlan {
  std::vector<Phase> phases;
  std::vector<std::string> signal_names;

  bool empty() const { return phases.empty(); }
  /// Index of the phase named `name`, -1 when absent.
  int find(std::string_view name) const;
};

/// The names a phase condition may read, in slot order: `phase_time` (s), `moved` (m, the tool's
/// distance from where it was on entry, over x, y, z), `force_norm` (N, over x, y, z),
/// `proximity` (m, the smallest reading; inf without one), per graph axis A `force.A`, `x.A`,
/// `dx.A` (the force the controller used and the tool, task frame), and per virtual node N and
/// axis A `N.x.A`, `N.dx.A`; with trajectories (nodes with an end), per such node N `N.done` (1 at its
/// end, else 0) and `trajectory_done` (1 when every one of them is done).
std::vector<std::string> phase_signal_names(const Graph& graph);

/// Reads `phases:` strictly against the built graph (its inputs, axes and nodes): every error of
/// the section goes to `diagnostics`.
PhasePlan read_phases(const ConfigNode& node, const Graph& graph, Diagnostics& diagnostics);

}  // namespace mvdc
