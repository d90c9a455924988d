#include "layers/gain_inputs.h"

#include <cmath>

namespace mvdc {

namespace {
// rows of the block
constexpr int kMassRow = 0, kStiffnessRow = 1, kDampingRow = 2, kRatioRow = 3, kFollowsRow = 4;

double cell(std::span<const double> block, int axes, int row, int axis) {
  return block[static_cast<std::size_t>(row * axes + axis)];
}

bool in_bounds(GainInput input, double v) {
  if (!std::isfinite(v)) return false;
  return input == GainInput::kMass ? v > 0.0 : v >= 0.0;
}
}  // namespace

std::vector<InputDecl> gain_input_decls(std::span<const GainInput> which, int axes) {
  std::vector<InputDecl> decls;
  for (GainInput input : which) {
    switch (input) {
      case GainInput::kMass:
        decls.push_back({"mass", axes, "kg", "diagonal of M (> 0); damping given as a ratio keeps the ratio", true,
                         Bound::kPositive});
        break;
      case GainInput::kStiffness:
        decls.push_back({"stiffness", axes, "N/m", "diagonal of K (>= 0); damping given as a ratio keeps the ratio",
                         true, Bound::kNonNegative});
        break;
      case GainInput::kDamping:
        decls.push_back(
            {"damping", axes, "N*s/m", "diagonal of D (>= 0), fixed from then on", true, Bound::kNonNegative});
        break;
      case GainInput::kDampingRatio:
        decls.push_back({"damping_ratio", axes, "", "zeta per axis (>= 0): D = 2 zeta sqrt(K M) from then on", true,
                         Bound::kNonNegative});
        break;
    }
  }
  return decls;
}

void GainBlock::reset(const AxisMatrix& mass, const AxisMatrix& stiffness, const AxisMatrix& damping,
                      const std::optional<AxisVector>& ratio) {
  for (int i = 0; i < axes_; ++i) {
    at(kMassRow, i) = mass(i, i);
    at(kStiffnessRow, i) = stiffness(i, i);
    at(kDampingRow, i) = damping(i, i);  // as resolved at build time (bitwise the YAML's D)
    at(kRatioRow, i) = ratio ? (*ratio)[i] : 0.0;
    at(kFollowsRow, i) = ratio ? 1.0 : 0.0;
  }
  block_[size(axes_) - 1] = 0.0;
}

void GainBlock::follow_ratio(int axis) {
  // the formula of resolve_damping (layers/damping.cc), so a ratio written back gives its D exactly
  at(kDampingRow, axis) = 2.0 * at(kRatioRow, axis) * std::sqrt(at(kStiffnessRow, axis) * at(kMassRow, axis));
}

bool GainBlock::write(GainInput input, std::span<const double> values) {
  for (int i = 0; i < axes_; ++i) {
    if (!in_bounds(input, values[static_cast<std::size_t>(i)])) {
      block_[size(axes_) - 1] += 1.0;
      return false;
    }
  }
  for (int i = 0; i < axes_; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    switch (input) {
      case GainInput::kMass:
      case GainInput::kStiffness:
        at(input == GainInput::kMass ? kMassRow : kStiffnessRow, i) = v;
        if (at(kFollowsRow, i) != 0.0) follow_ratio(i);
        break;
      case GainInput::kDamping:
        at(kDampingRow, i) = v;
        at(kFollowsRow, i) = 0.0;
        break;
      case GainInput::kDampingRatio:
        at(kRatioRow, i) = v;
        at(kFollowsRow, i) = 1.0;
        follow_ratio(i);
        break;
    }
  }
  return true;
}

void read_gain(std::span<const double> block, int axes, GainInput input, std::span<double> out) {
  for (int i = 0; i < axes; ++i) {
    double v = 0.0;
    switch (input) {
      case GainInput::kMass: v = cell(block, axes, kMassRow, i); break;
      case GainInput::kStiffness: v = cell(block, axes, kStiffnessRow, i); break;
      case GainInput::kDamping: v = cell(block, axes, kDampingRow, i); break;
      case GainInput::kDampingRatio: {
        if (cell(block, axes, kFollowsRow, i) != 0.0) {
          v = cell(block, axes, kRatioRow, i);
        } else {
          const double km = cell(block, axes, kStiffnessRow, i) * cell(block, axes, kMassRow, i);
          v = km > 0.0 ? cell(block, axes, kDampingRow, i) / (2.0 * std::sqrt(km)) : 0.0;
        }
        break;
      }
    }
    out[static_cast<std::size_t>(i)] = v;
  }
}

double rejected_gain_writes(std::span<const double> block, int axes) { return block[GainBlock::size(axes) - 1]; }

}  // namespace mvdc
