// Run-time inputs of a graph: named values that an embedding program sets between control steps
// (a target's position, a trajectory's goal, a desired force, a layer's gains).
//
// A node or virtual-force type declares its inputs (`inputs()`, fixed at build time) and keeps
// their current values in its state in the GraphState pool, so that setting one never allocates.
// The graph names each one "NODE.INPUT" (a node's) or "NODE.FORCE.INPUT" (a virtual force's, FORCE
// being its label); Controller::input_id resolves a name to an InputId once, before the loop, and
// Controller::set_input hands a value over (docs/realtime-api.md: when it takes effect, ramps, and
// the threading contract).
#pragma once

#include <string>

#include "framework/param_decl.h"

namespace mvdc {

/// One run-time input of a node or virtual-force type.
struct InputDecl {
  std::string name;         ///< within its node or force: "position", "desired_force", "stiffness"
  int size = 0;             ///< number of doubles the value has (e.g. the node's axis count)
  std::string unit;         ///< SI unit of each value, "" for none
  std::string description;  ///< one line, for `mvdc graph` and the reference
  /// The controller may move it linearly from its current value to a new one over a given time
  /// (gains, forces, positions). false: applied at once only (e.g. a goal with its own duration).
  bool rampable = true;
  /// What every value must meet: Controller::set_input refuses a value beyond it, and a scenario's
  /// `set:` event is checked against it at load.
  Bound bound = Bound::kAny;
};

/// A graph's input, resolved by Controller::input_id (an index into Graph::inputs()).
struct InputId {
  int index = -1;
};

/// A graph's input: who owns it and what it is.
struct GraphInput {
  std::string name;  ///< "NODE.INPUT" or "NODE.FORCE.INPUT"
  int node = -1;     ///< index into Graph::nodes()
  int force = -1;    ///< index into that node's forces, -1 for the node's own input
  int index = -1;    ///< index into the owner's inputs()
  InputDecl decl;
};

}  // namespace mvdc
