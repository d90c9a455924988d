// Friction in the analysis' contact (docs/analysis.md, Friction): which regime the contact law
// (sim/contact_law.h) is in at the operating point, and the contact's stiffness and damping
// there. Sticking: the anchor spring-damper (k_t, c_t) along the face with the normal one, so
// the tangential axes carry the delayed force too. Sliding: the friction mu_k F_n along the slip,
// a bounded force whose slope along the face is 0 (the law has no regularisation) and which
// follows F_n.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/static_equilibrium.h"
#include "framework/types.h"
#include "sim/contact_law.h"

namespace mvdc::analysis {

enum class ContactRegime { kFrictionless, kSticking, kSliding };

/// "frictionless", "sticking", "sliding".
const char* regime_name(ContactRegime regime);

/// P_t on the task axes: the projector on the face's tangent plane, the world axes among the
/// task axes minus n n^T (an axis that is no world axis gets nothing).
AxisMatrix tangent_projector(const AxisVector& normal, const std::vector<std::string>& axes);

/// Where the straight approach from `start` to `rest` (task axes, m) first touches the face
/// n.p <= offset; nullopt unless start is outside and rest inside.
std::optional<AxisVector> approach_contact(const AxisVector& start, const AxisVector& rest, const AxisVector& normal,
                                           double offset);

/// The sticking contact: the normal spring and the anchor spring k_t P_t about `anchor`.
ContactSpring sticking_spring(const sim::ContactParams& c, const AxisVector& normal, double offset,
                              const AxisMatrix& tangent_projector, const AxisVector& anchor);

/// The sliding contact: the normal spring and mu_k F_n along the unit tangent `direction` (the
/// way the friction acts on the tool, against the slip).
ContactSpring sliding_spring(const sim::ContactParams& c, const AxisVector& normal, double offset,
                             const AxisVector& direction);

struct RegimeDecision {
  ContactRegime regime = ContactRegime::kFrictionless;
  double normal_force = 0.0;      ///< F_n, N
  double tangential_force = 0.0;  ///< |P_t F|, what the equilibrium needs along the face, N
  double limit = 0.0;             ///< mu_s F_n, N
  AxisVector direction;           ///< unit tangent of P_t F (0 when none is needed)
};

/// Sticking iff the tangential force the static equilibrium needs is within mu_s F_n (so a point
/// that needs none sticks); frictionless when mu_k = mu_s = 0.
RegimeDecision decide_regime(const sim::ContactParams& c, const AxisVector& normal, const AxisMatrix& tangent_projector,
                             const AxisVector& force);

struct ContactMatrices {
  AxisMatrix K, D;  ///< F_env = -K dx - D dv about the operating point, N/m and N*s/m
};

/// frictionless: K n n^T, D n n^T; sticking: K n n^T + k_t P_t, D n n^T + c_t P_t; sliding:
/// K (n + mu_k t) n^T, D (n + mu_k t) n^T with t = `direction`.
ContactMatrices contact_matrices(const sim::ContactParams& c, ContactRegime regime, const AxisVector& normal,
                                 const AxisMatrix& tangent_projector, const AxisVector& direction);

/// The note that says which regime was assumed and why (object named).
std::string regime_note(const std::string& object, const sim::ContactParams& c, const RegimeDecision& d,
                        bool anchor_from_approach);

}  // namespace mvdc::analysis
