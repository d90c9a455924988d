// The static equilibrium of the loop model (docs/analysis.md): the controller at rest, without
// contact or pressing one face, with every force at its affine model.
#pragma once

#include <optional>
#include <vector>

#include "analysis/loop_model.h"

namespace mvdc::analysis {

struct Equilibrium {
  AxisVector x;                                           ///< tool, m
  std::vector<AxisVector> e;                              ///< per model node: e = x - x_ref, m
  AxisVector force;                                       ///< environment on the tool, N
  std::vector<std::vector<Eigen::VectorXd>> force_state;  ///< per node, per force: its state z
};

/// The contact: force = Ke (offset - normal . x) (normal + slide) - k_t P_t (x - anchor) (a face
/// pressed), or none. Frictionless: slide = 0, k_t = 0. Sticking: the anchor spring k_t along the
/// face (P_t projects on it; analysis/contact_friction.h). Sliding: slide = mu_k t, the
/// friction mu_k F_n along the unit tangent t it acts in.
struct ContactSpring {
  AxisVector normal;  ///< on the task axes, outward
  double offset = 0.0;
  double stiffness = 0.0;             ///< N/m
  AxisVector slide;                   ///< empty: none
  double tangential_stiffness = 0.0;  ///< k_t, N/m; 0: no anchor spring
  AxisMatrix tangent_projector;       ///< P_t on the task axes (with k_t > 0)
  AxisVector anchor;                  ///< m, task axes (with k_t > 0)

  AxisVector force(const AxisVector& x) const;  ///< N, the environment on the tool at x
};

/// The frictionless contact: the normal spring alone.
inline ContactSpring normal_spring(const AxisVector& normal, double offset, double stiffness) {
  ContactSpring s;
  s.normal = normal;
  s.offset = offset;
  s.stiffness = stiffness;
  return s;
}

/// Solves the affine static equations; nullopt when they have no unique solution.
std::optional<Equilibrium> solve_static(const LoopModel& m, const std::optional<ContactSpring>& contact);

}  // namespace mvdc::analysis
