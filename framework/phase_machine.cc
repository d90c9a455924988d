// Controller's phases (Graph::phases(), framework/phases.h): entering a phase and ending it on its
// condition, a fault or its timeout. Runs inside Controller::step: no allocation (the signals live
// in GraphState::PhaseState, the conditions are compiled), deterministic (durations in periods).
#include <cmath>
#include <limits>

#include "framework/controller.h"

namespace mvdc {

namespace {

// the faults that end a phase through `on_fault:` (a bad proximity reading is sanitized and not one)
constexpr std::uint32_t kPhaseFaults = ~static_cast<std::uint32_t>(kFaultBadProximity);

bool translational(const std::string& axis) { return axis == "x" || axis == "y" || axis == "z"; }

}  // namespace

void Controller::enter_phase(int index, const RobotState& robot) {
  GraphState::PhaseState& p = state_.phase;
  const Phase& phase = graph_->phases().phases[static_cast<std::size_t>(index)];
  p.current = index;
  p.periods = 0;
  p.held = 0;
  p.entry_position = robot.x;
  for (const PhaseInputValue& set : phase.set) {
    const bool rampable = graph_->inputs()[static_cast<std::size_t>(set.input)].decl.rampable;
    // checked when the graph was built: sizes and finiteness hold, so set_input accepts it
    set_input(InputId{set.input}, set.values, rampable ? phase.ramp : 0.0);
  }
}

void Controller::update_phases(const RobotState& robot, const SensorSignals& sensors, long periods) {
  GraphState::PhaseState& p = state_.phase;
  ControlOutput& out = state_.output;
  const Phase& phase = graph_->phases().phases[static_cast<std::size_t>(p.current)];
  p.periods += periods;
  bool fault = (out.faults & kPhaseFaults) != 0;
  if (phase.timeout_periods > 0 && p.periods >= phase.timeout_periods) {
    out.faults |= kFaultPhaseTimeout;
    fault = true;
  }
  if (fault && phase.on_fault >= 0 && phase.on_fault != p.current) {
    ++p.transitions;
    enter_phase(phase.on_fault, robot);
    return;
  }
  if (!phase.has_until || periods == 0) return;  // without an advanced period nothing new was sensed
  // the signals, in phase_signal_names() order
  double* s = p.signals.data();
  const auto& axes = graph_->axis_names();
  double moved = 0.0, force = 0.0;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (!translational(axes[a])) continue;
    const double d = robot.x[static_cast<Eigen::Index>(a)] - p.entry_position[static_cast<Eigen::Index>(a)];
    const double f = sensors.force[static_cast<Eigen::Index>(a)];
    moved += d * d;
    force += f * f;
  }
  double proximity = std::numeric_limits<double>::infinity();
  for (double d : sensors.proximity) proximity = d < proximity ? d : proximity;
  *s++ = static_cast<double>(p.periods) * graph_->control_period();
  *s++ = std::sqrt(moved);
  *s++ = std::sqrt(force);
  *s++ = proximity;
  *s++ = state_.singularity.manipulability();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const auto k = static_cast<Eigen::Index>(a);
    *s++ = sensors.force[k];
    *s++ = robot.x[k];
    *s++ = robot.dx[k];
  }
  const auto& nodes = graph_->nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].role != NodeRole::kVirtual) continue;
    const NodeMotion& m = state_.motion[i];
    for (int a = 0; a < nodes[i].axes(); ++a) {
      *s++ = m.x[a];
      *s++ = m.dx[a];
    }
  }
  double all_done = 1.0;
  bool ends = false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i].impl->has_end()) continue;
    const double done = nodes[i].impl->reached_end(
                            std::span<const double>(state_.pool.data() + nodes[i].state_offset, nodes[i].state_size))
                            ? 1.0
                            : 0.0;
    *s++ = done;
    all_done = done < all_done ? done : all_done;
    ends = true;
  }
  if (ends) *s++ = all_done;
  if (phase.until.evaluate(p.signals) == 0.0) {
    p.held = 0;
    return;
  }
  p.held += periods;
  if (p.held < phase.for_periods) return;
  ++p.transitions;
  enter_phase(phase.next, robot);
}

}  // namespace mvdc
