// The static equilibrium of the loop model (docs/analysis.md): the controller at rest, without
// contact or pressing one face, with every force at its affine model.
#pragma once

#include <optional>
#include <vector>

#include "sim/analysis/loop_model.h"

namespace mvdc::analysis {

struct Equilibrium {
  AxisVector x;                                           ///< tool, m
  std::vector<AxisVector> e;                              ///< per model node: e = x - x_ref, m
  AxisVector force;                                       ///< environment on the tool, N
  std::vector<std::vector<Eigen::VectorXd>> force_state;  ///< per node, per force: its state z
};

/// The contact: force = Ke * normal * (offset - normal . x) (a face pressed), or none.
struct ContactSpring {
  AxisVector normal;  ///< on the task axes, outward
  double offset = 0.0;
  double stiffness = 0.0;  ///< N/m
};

/// Solves the affine static equations; nullopt when they have no unique solution.
std::optional<Equilibrium> solve_static(const LoopModel& m, const std::optional<ContactSpring>& contact);

}  // namespace mvdc::analysis
