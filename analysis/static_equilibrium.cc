#include "analysis/static_equilibrium.h"

#include <Eigen/LU>

namespace mvdc::analysis {

using Eigen::MatrixXd;
using Eigen::VectorXd;

AxisVector ContactSpring::force(const AxisVector& x) const {
  AxisVector f = stiffness * normal * (offset - normal.dot(x));  // F_n n
  if (slide.size() > 0) f += stiffness * (offset - normal.dot(x)) * slide;
  if (tangential_stiffness > 0.0) f -= tangential_stiffness * (tangent_projector * (x - anchor));
  return f;
}

// Unknowns z = [x, e_1..e_V, every force's state]; residuals: each node's spring against its
// forces, each force's z' = 0, the impedance against the contact force. Affine in z, so one
// linear solve with a finite-difference Jacobian (exact).
std::optional<Equilibrium> solve_static(const LoopModel& m, const std::optional<ContactSpring>& contact) {
  const int n = m.n;
  int unknowns = n + n * static_cast<int>(m.nodes.size());
  std::vector<std::vector<int>> state_at(m.nodes.size());
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    for (const ForceSlot& f : m.nodes[v].forces) {
      state_at[v].push_back(unknowns);
      unknowns += f.model.states();
    }
  }
  auto contact_force = [&](const AxisVector& x) -> AxisVector {
    if (!contact) return AxisVector::Zero(n);
    return contact->force(x);
  };
  auto residual = [&](const VectorXd& z) {
    VectorXd r(unknowns);
    int row = 0;
    const AxisVector x = z.head(n);
    const AxisVector F = contact_force(x);
    std::vector<AxisVector> pos(m.nodes.size());
    for (std::size_t v = 0; v < m.nodes.size(); ++v) {
      const LinearNode& node = m.nodes[v];
      const AxisVector e = z.segment(n + n * static_cast<int>(v), n);
      VectorXd f = VectorXd::Zero(n);
      for (std::size_t k = 0; k < node.forces.size(); ++k) {
        const ForceLinearModel& fm = node.forces[k].model;
        const VectorXd s = fm.states() ? VectorXd(z.segment(state_at[v][k], fm.states())) : VectorXd();
        f += fm.Ds * F + fm.f0;
        if (fm.states()) {
          f += fm.C * s;
          r.segment(row, fm.states()) = fm.A * s + fm.Bs * F + fm.c;
          row += fm.states();
        }
      }
      r.segment(row, n) = node.K * e - f;
      row += n;
      pos[v] = (node.ref >= 0 ? pos[static_cast<std::size_t>(node.ref)] : m.X0) + e;
    }
    const AxisVector ref = m.leaf >= 0 ? pos[static_cast<std::size_t>(m.leaf)] : m.X0;
    r.segment(row, n) = -m.command_stiffness() * (x - ref) + F;
    return r;
  };
  const VectorXd r0 = residual(VectorXd::Zero(unknowns));
  MatrixXd J(unknowns, unknowns);
  for (int j = 0; j < unknowns; ++j) J.col(j) = residual(VectorXd::Unit(unknowns, j)) - r0;
  Eigen::FullPivLU<MatrixXd> lu(J);
  if (lu.rank() < unknowns) return std::nullopt;
  const VectorXd z = lu.solve(-r0);
  Equilibrium eq;
  eq.x = z.head(n);
  eq.force = contact_force(eq.x);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    eq.e.push_back(z.segment(n + n * static_cast<int>(v), n));
    std::vector<VectorXd> states;
    for (std::size_t k = 0; k < m.nodes[v].forces.size(); ++k) {
      states.push_back(z.segment(state_at[v][k], m.nodes[v].forces[k].model.states()));
    }
    eq.force_state.push_back(std::move(states));
  }
  return eq;
}

}  // namespace mvdc::analysis
