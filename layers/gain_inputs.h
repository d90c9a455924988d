// The run-time gain inputs of a layer with diagonal gains (virtual_dynamics: mass, stiffness,
// damping, damping_ratio; impedance: stiffness, damping, damping_ratio), kept in a block of the
// node's state so that retuning never allocates (docs/tasks.md, "Bumpless retuning").
//
// Block layout (5 axes + 1 doubles): mass, stiffness, damping (each `axes`, kg, N/m, N*s/m), the
// damping ratio zeta per axis, a flag per axis (1: D_ii follows 2 zeta sqrt(K_ii M_ii), 0: D_ii is
// fixed), then the count of rejected writes.
//
// Semantics of a write (one value per axis, applied to every axis at once):
//   mass, stiffness: replace M_ii / K_ii; an axis whose damping follows its ratio keeps the ratio.
//   damping:         fixes D_ii; the axis no longer follows a ratio.
//   damping_ratio:   the axis follows the ratio again, D_ii = 2 zeta_i sqrt(K_ii M_ii).
// A value out of bounds (mass <= 0, anything else < 0, or not finite) is rejected as a whole: the
// old gains stay and the block's rejected count goes up by one (per rejected write, so a ramp
// toward a bad value counts each period it is refused).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "framework/graph_input.h"
#include "framework/types.h"

namespace mvdc {

enum class GainInput { kMass, kStiffness, kDamping, kDampingRatio };

/// The declarations of `which` (in that order), one value per axis, rampable.
std::vector<InputDecl> gain_input_decls(std::span<const GainInput> which, int axes);

class GainBlock {
 public:
  static std::size_t size(int axes) { return 5 * static_cast<std::size_t>(axes) + 1; }

  GainBlock(std::span<double> block, int axes) : block_(block), axes_(axes) {}

  /// The gains at reset: diagonal mass, stiffness and damping; `ratio` when the damping follows a
  /// damping ratio (YAML `damping_ratio`, or neither key given), nullopt when fixed (`damping`).
  void reset(const AxisMatrix& mass, const AxisMatrix& stiffness, const AxisMatrix& damping,
             const std::optional<AxisVector>& ratio);
  /// Applies a write; false when rejected (the gains are unchanged, the rejected count went up).
  bool write(GainInput input, std::span<const double> values);

  double mass(int axis) const { return at(0, axis); }
  double stiffness(int axis) const { return at(1, axis); }
  double damping(int axis) const { return at(2, axis); }

 private:
  double& at(int row, int axis) { return block_[static_cast<std::size_t>(row * axes_ + axis)]; }
  double at(int row, int axis) const { return block_[static_cast<std::size_t>(row * axes_ + axis)]; }
  void follow_ratio(int axis);

  std::span<double> block_;
  int axes_;
};

/// The current value of `input` (one per axis) from a block; damping_ratio of an axis with fixed
/// damping is its effective ratio D / (2 sqrt(K M)) (0 when K M = 0).
void read_gain(std::span<const double> block, int axes, GainInput input, std::span<double> out);
/// Writes rejected since reset.
double rejected_gain_writes(std::span<const double> block, int axes);

}  // namespace mvdc
