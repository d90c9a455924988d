#include "framework/contact_force_cap.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "framework/controller.h"
#include "framework/graph_keys.h"
#include "framework/param_decl.h"

namespace mvdc {

namespace {

std::vector<int> translational_axes(const std::vector<std::string>& axis_names) {
  std::vector<int> out;
  for (std::size_t a = 0; a < axis_names.size(); ++a) {
    if (axis_names[a] == "x" || axis_names[a] == "y" || axis_names[a] == "z") out.push_back(static_cast<int>(a));
  }
  return out;
}

}  // namespace

void read_contact_force_cap(const ConfigNode& node, const std::vector<std::string>& axis_names, ContactForceCap& cap,
                            Diagnostics& d) {
  const KeySection& keys = contact_force_cap_keys();
  MappingReader r(node, d);
  if (!r.ok()) return;
  r.declare_keys(keys.names());
  const std::size_t errors_at_start = d.size();
  const ParamValues v = read_params(keys.keys, r, static_cast<int>(axis_names.size()), d);
  r.finish();
  if (d.size() != errors_at_start) return;
  const std::string path = node.path();
  const bool norm = v.given("norm"), limit = v.given("limit");
  if (norm == limit) {
    d.error(norm ? v.mark("limit") : node.mark(), norm ? v.path("limit") : path,
            norm ? "give `norm` or `limit`, not both" : "give `norm` (N, over x, y, z) or `limit` (one per axis)");
    return;
  }
  const bool retract = v.choice("reaction") == "retract";
  const bool translational = !translational_axes(axis_names).empty();
  if (norm && !translational) {
    d.error(v.mark("norm"), v.path("norm"), "the graph has no x, y or z axis to take a force norm over (use `limit`)");
    return;
  }
  if (retract) {
    for (const char* key : {"distance", "speed"}) {
      if (!v.given(key)) {
        d.error(v.mark("reaction"), v.path("reaction"), fmt::format("`reaction: retract` needs `{}`", key));
        return;
      }
    }
    if (!translational) {
      d.error(v.mark("reaction"), v.path("reaction"),
              "the graph has no x, y or z axis to retract along (use `reaction: hold`)");
      return;
    }
  } else {
    for (const char* key : {"distance", "speed"}) {
      if (v.given(key)) {
        d.error(v.mark(key), v.path(key), fmt::format("`{}` is only read with `reaction: retract`", key));
        return;
      }
    }
  }
  cap.reaction = retract ? ContactForceCap::Reaction::kRetract : ContactForceCap::Reaction::kHold;
  if (norm) cap.norm = v.number("norm");
  else cap.limit = v.vector("limit");
  if (retract) {
    cap.distance = v.number("distance");
    cap.speed = v.number("speed");
  }
}

ContactForceCapState::ContactForceCapState(const std::vector<std::string>& axis_names, double period)
    : translational_(translational_axes(axis_names)), period_(period) {
  const auto axes = static_cast<Eigen::Index>(axis_names.size());
  start_.setZero(axes);
  direction_.setZero(axes);
  reference_.setZero(axes);
}

void ContactForceCapState::reset() {
  tripped_ = false;
  periods_ = 0;
  retracted_ = 0.0;
  start_.setZero();
  direction_.setZero();
  reference_.setZero();
}

bool ContactForceCapState::exceeds(const ContactForceCap& cap, const AxisVector& force) const {
  if (cap.limit.size() > 0) {
    for (Eigen::Index a = 0; a < force.size(); ++a) {
      if (std::abs(force[a]) > cap.limit[a]) return true;
    }
    return false;
  }
  double square = 0.0;
  for (int a : translational_) square += force[a] * force[a];
  return square > cap.norm * cap.norm;
}

bool ContactForceCapState::update(const ContactForceCap& cap, const AxisVector& force, const AxisVector& tool,
                                  long periods) {
  if (!cap.enabled()) return false;
  if (!tripped_) {
    if (periods <= 0 || !exceeds(cap, force)) return false;
    // the trip step: the reaction starts from the tool, along this step's force on x, y, z
    tripped_ = true;
    start_ = tool;
    direction_.setZero();
    if (cap.reaction == ContactForceCap::Reaction::kRetract) {
      double square = 0.0;
      for (int a : translational_) square += force[a] * force[a];
      if (square > 0.0) {
        const double norm = std::sqrt(square);
        for (int a : translational_) direction_[a] = force[a] / norm;
      }
    }
  }
  periods_ += std::max(0L, periods);
  retracted_ = cap.reaction == ContactForceCap::Reaction::kRetract
                   ? std::min(cap.distance, cap.speed * static_cast<double>(periods_) * period_)
                   : 0.0;
  for (Eigen::Index a = 0; a < reference_.size(); ++a) reference_[a] = start_[a] + retracted_ * direction_[a];
  return true;
}

// The cap inside Controller::step: judged on a step with a valid force (`periods` > 0), latched.
// While tripped, every command node's reference is the reaction's (the held path of
// compute_command then follows it at rest) and the virtual objects do not advance.
bool Controller::cap_contact_force(const RobotState& robot, const SensorSignals& sensors, long periods) {
  const ContactForceCap& cap = graph_->safety().max_contact_force;
  if (!cap.enabled()) return false;
  if (!state_.contact_cap.update(cap, sensors.force, robot.x, periods)) return false;
  const AxisVector& reference = state_.contact_cap.reference();
  for (const GraphNode& node : graph_->nodes()) {
    if (node.role != NodeRole::kCommand) continue;
    NodeMotion& m = state_.motion[static_cast<std::size_t>(node.reference)];
    for (int a = 0; a < node.axes(); ++a) m.x[a] = reference[node.axis_index[static_cast<std::size_t>(a)]];
    m.dx.setZero();
    m.ddx.setZero();
  }
  state_.output.faults |= kFaultContactForceCap;
  return true;
}

}  // namespace mvdc
