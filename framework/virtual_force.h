// A virtual force: anything turned into a force that drives a virtual object (MVDC).
//
// A built VirtualForce holds parameters only and is immutable; its mutable state (ring buffers,
// integrals, on/off flags) lives in the GraphState as `state_size()` doubles that the framework
// allocates once and passes in. compute() is called once per control period inside the real-time
// step: it must not allocate, lock or do I/O.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "framework/graph_input.h"
#include "framework/linear_model.h"
#include "framework/node_motion.h"
#include "framework/robot_state.h"
#include "framework/sensor_signals.h"

namespace mvdc {

/// Inputs of one virtual-force evaluation.
struct ForceContext {
  const RobotState& robot;
  const SensorSignals& sensors;
  const AxisVector& sensed_force;  ///< sensors.force on the owning node's axes, N
  const NodeMotion& self;          ///< owning node's motion at the start of the period
  const NodeMotion* reference;     ///< its reference's motion (null for none)
  double dt;                       ///< control period, s
};

class VirtualForce {
 public:
  virtual ~VirtualForce() = default;

  /// Number of doubles of state this force needs; fixed at build time.
  virtual std::size_t state_size() const { return 0; }
  /// Sets the initial state (default: all zero).
  virtual void reset(std::span<double> state) const;
  /// Computes the force on the node's axes into `force` (already sized and zeroed), N.
  void compute(const ForceContext& context, std::span<double> state, AxisVector& force) const {
    force.setZero();
    do_compute(context, state, force);
  }
  /// Names of observable state values (e.g. "integral.z", "active.z"), fixed at build time.
  virtual std::vector<std::string> observable_names() const { return {}; }
  /// Writes the observable values (one per name) from `state`.
  virtual void observe(std::span<const double> state, std::span<double> out) const;

  // Capabilities (framework/linear_model.h); not real-time.
  /// The force linearised at an operating point, for the stability analysis. Default: none (the
  /// analysis refuses the force by its type).
  virtual std::optional<ForceLinearModel> linear_model(const ForceOperatingPoint&) const { return std::nullopt; }
  /// The force it regulates, for the metrics and the scenario checks. Default: none.
  virtual std::optional<ForceRegulation> regulation() const { return std::nullopt; }
  /// Values read at build time that are not declared parameters, for `mvdc graph` (e.g.
  /// {"desired_force_schedule", "[[0, 0, 10], [2, 0, 20]] s, N"}). Default: none.
  virtual std::vector<std::pair<std::string, std::string>> derived_values() const { return {}; }

  // Capability: run-time inputs (framework/graph_input.h). Default: none.
  /// The force's inputs, fixed at build time.
  virtual std::vector<InputDecl> inputs() const { return {}; }
  /// Writes the current value of input `index` into `out` (its declared size). Real-time: no
  /// allocation. Default: zeros.
  virtual void read_input(int index, std::span<const double> state, std::span<double> out) const;
  /// Makes `values` (finite, the declared size) the value of input `index` from this control
  /// period on; called at the start of a period, before compute(). Real-time: no allocation,
  /// lock or I/O. Default: ignores it.
  virtual void write_input(int index, std::span<const double> values, std::span<double> state) const;

 protected:
  virtual void do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const = 0;
};

}  // namespace mvdc
