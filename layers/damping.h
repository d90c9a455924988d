// Damping given either as a matrix (`damping`, N*s/m) or as a ratio (`damping_ratio` zeta,
// D = 2 zeta sqrt(K M) per axis); shared by the virtual-dynamics and impedance layers.
#pragma once

#include <optional>

#include "framework/registry.h"

namespace mvdc {

/// The two declarations, appended to a type's parameter list.
void add_damping_params(std::vector<ParamDecl>& params);
/// Resolves D from the node's `damping` / `damping_ratio` with its mass and stiffness; reports
/// "give either..." errors and returns nullopt on error.
std::optional<AxisMatrix> resolve_damping(const BuildContext& context, const AxisMatrix& mass,
                                          const AxisMatrix& stiffness);
/// The damping ratio per axis when the damping follows one (`damping_ratio` given, or neither key:
/// 1 per axis); nullopt when `damping` is given as a matrix.
std::optional<AxisVector> damping_ratio_of(const ParamValues& params, int axes);
/// Every off-diagonal entry exactly 0.
bool is_diagonal(const AxisMatrix& m);

}  // namespace mvdc
