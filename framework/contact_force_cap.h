// safety.max_contact_force: a cap on the sensed contact force (the conditioned force the controller
// uses, task frame), as a norm over x, y, z or per graph axis, with a declared reaction. The step
// whose force first exceeds the cap reports kFaultContactForceCap and starts the reaction in that
// same step; latched until Controller::reset() (docs/reliability.md, "Contact force cap").
//   hold:    the virtual objects freeze and the command nodes follow the tool's position at the
//            trip, at rest;
//   retract: the same, but on x, y, z the reference moves from the tool's position at the trip
//            along the force of the trip step (away from the surface) by `distance` at `speed`,
//            then holds there.
// Allocation-free after construction; the reaction counts control periods (deterministic).
#pragma once

#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/types.h"

namespace mvdc {

struct ContactForceCap {
  enum class Reaction { kNone, kHold, kRetract };
  Reaction reaction = Reaction::kNone;  ///< kNone: no cap
  double norm = 0.0;                    ///< N, over the graph's x, y, z; 0: per axis (`limit`)
  AxisVector limit;                     ///< per graph axis, N or N*m; empty: the norm
  double distance = 0.0;                ///< m, retract only
  double speed = 0.0;                   ///< m/s, retract only

  bool enabled() const { return reaction != Reaction::kNone; }
};

/// Reads `safety.max_contact_force` strictly for a graph on `axis_names`.
void read_contact_force_cap(const ConfigNode& node, const std::vector<std::string>& axis_names, ContactForceCap& cap,
                            Diagnostics& diagnostics);

/// The cap's run-time state: the trip, the reaction's start and its progress.
class ContactForceCapState {
 public:
  ContactForceCapState() = default;
  /// Sizes the state for a graph on `axis_names` with control period `period` (s).
  ContactForceCapState(const std::vector<std::string>& axis_names, double period);

  void reset();
  /// Whether `force` (graph axes, task frame) exceeds `cap`: |f_xyz| > norm, or some |f_a| > limit_a.
  bool exceeds(const ContactForceCap& cap, const AxisVector& force) const;
  /// One step with a valid force (`periods` control periods advanced; 0 for a step that cannot be
  /// judged, which neither trips nor moves the reaction). `tool` is the tool position, graph axes,
  /// task frame. Returns whether the cap is tripped after the step.
  bool update(const ContactForceCap& cap, const AxisVector& force, const AxisVector& tool, long periods);

  bool tripped() const { return tripped_; }
  /// The reaction's reference of this step, graph axes (valid once tripped).
  const AxisVector& reference() const { return reference_; }
  /// m, how far the reference has moved along the retract direction.
  double retracted() const { return retracted_; }
  /// The retract direction: the unit force of the trip step on x, y, z (0 for a hold, or when
  /// that force had no x, y, z component), graph axes.
  const AxisVector& direction() const { return direction_; }

 private:
  std::vector<int> translational_;  ///< graph axis indices of x, y, z
  double period_ = 0.0;
  bool tripped_ = false;
  long periods_ = 0;  ///< control periods since the trip, the trip step's included
  AxisVector start_, direction_, reference_;
  double retracted_ = 0.0;
};

}  // namespace mvdc
