#include "analysis/contact_friction.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/contact_face.h"

namespace mvdc::analysis {

const char* regime_name(ContactRegime regime) {
  switch (regime) {
    case ContactRegime::kFrictionless: return "frictionless";
    case ContactRegime::kSticking: return "sticking";
    case ContactRegime::kSliding: return "sliding";
  }
  return "?";
}

AxisMatrix tangent_projector(const AxisVector& normal, const std::vector<std::string>& axes) {
  const auto n = static_cast<Eigen::Index>(axes.size());
  AxisMatrix P = AxisMatrix::Zero(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    if (world_component(axes[static_cast<std::size_t>(a)]) >= 0) P(a, a) = 1.0;
  return P - normal * normal.transpose();
}

std::optional<AxisVector> approach_contact(const AxisVector& start, const AxisVector& rest, const AxisVector& normal,
                                           double offset) {
  const double outside = normal.dot(start) - offset, inside = offset - normal.dot(rest);
  if (!(outside > 0.0) || !(inside > 0.0)) return std::nullopt;
  return AxisVector(start + (outside / (outside + inside)) * (rest - start));
}

ContactSpring sticking_spring(const sim::ContactParams& c, const AxisVector& normal, double offset,
                              const AxisMatrix& tangent_projector, const AxisVector& anchor) {
  ContactSpring s = normal_spring(normal, offset, c.stiffness);
  s.tangential_stiffness = c.tangential_stiffness();
  s.tangent_projector = tangent_projector;
  s.anchor = anchor;
  return s;
}

ContactSpring sliding_spring(const sim::ContactParams& c, const AxisVector& normal, double offset,
                             const AxisVector& direction) {
  ContactSpring s = normal_spring(normal, offset, c.stiffness);
  s.slide = c.friction * direction;
  return s;
}

RegimeDecision decide_regime(const sim::ContactParams& c, const AxisVector& normal, const AxisMatrix& tangent_projector,
                             const AxisVector& force) {
  RegimeDecision d;
  d.normal_force = normal.dot(force);
  const AxisVector ft = tangent_projector * force;
  d.tangential_force = ft.norm();
  d.limit = c.static_coefficient() * d.normal_force;
  d.direction =
      d.tangential_force > 0.0 ? AxisVector(ft / d.tangential_force) : AxisVector(AxisVector::Zero(ft.size()));
  if (c.frictionless()) d.regime = ContactRegime::kFrictionless;
  else d.regime = d.tangential_force <= d.limit ? ContactRegime::kSticking : ContactRegime::kSliding;
  return d;
}

ContactMatrices contact_matrices(const sim::ContactParams& c, ContactRegime regime, const AxisVector& normal,
                                 const AxisMatrix& tangent_projector, const AxisVector& direction) {
  ContactMatrices m;
  switch (regime) {
    case ContactRegime::kFrictionless:
      m.K = c.stiffness * normal * normal.transpose();
      m.D = c.damping * normal * normal.transpose();
      break;
    case ContactRegime::kSticking:
      m.K = c.stiffness * normal * normal.transpose() + c.tangential_stiffness() * tangent_projector;
      m.D = c.damping * normal * normal.transpose() + c.tangential_damping() * tangent_projector;
      break;
    case ContactRegime::kSliding: {
      // dF = (n + mu_k t) dF_n, dF_n = -K n^T dx - D n^T dv: the friction follows F_n
      const AxisVector along = normal + c.friction * direction;
      m.K = c.stiffness * along * normal.transpose();
      m.D = c.damping * along * normal.transpose();
      break;
    }
  }
  return m;
}

std::string regime_note(const std::string& object, const sim::ContactParams& c, const RegimeDecision& d,
                        bool anchor_from_approach) {
  const std::string needs = fmt::format(
      "friction of '{}' (mu_s = {:.3g}, mu_k = {:.3g}): the equilibrium needs {:.3f} N along the surface at "
      "F_n = {:.3f} N",
      object, c.static_coefficient(), c.friction, d.tangential_force, d.normal_force);
  const std::string anchor = anchor_from_approach
                                 ? "the anchor where the straight approach from the start to the rest point first "
                                   "touches the surface"
                                 : "the anchor at the frictionless equilibrium: a moving source, or a start inside "
                                   "the object";
  if (d.regime == ContactRegime::kSticking) {
    return fmt::format(
        "{}, within mu_s F_n = {:.3f} N: the contact sticks ({}); modelled as the anchor spring k_t = {:.6g} N/m, "
        "c_t = {:.6g} N*s/m along the surface with the normal spring, so the delayed force feeds back along the "
        "surface too; an oscillation that grows there is bounded by mu_k F_n (it slips): a stick-slip limit cycle",
        needs, d.limit, anchor, c.tangential_stiffness(), c.tangential_damping());
  }
  return fmt::format(
      "{} ({}), beyond mu_s F_n = {:.3f} N: the contact slides, to where mu_k F_n holds it; modelled as the "
      "friction mu_k F_n against the slip, which follows F_n and has no slope along the surface (the law has no "
      "regularisation); the analysis is of that point",
      needs, anchor, d.limit);
}

}  // namespace mvdc::analysis
