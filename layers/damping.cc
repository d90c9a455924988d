#include "layers/damping.h"

#include <cmath>

namespace mvdc {

bool is_diagonal(const AxisMatrix& m) {
  return (m - AxisMatrix(m.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0;
}

std::optional<AxisVector> damping_ratio_of(const ParamValues& params, int axes) {
  if (params.given("damping")) return std::nullopt;
  return params.given("damping_ratio") ? params.vector("damping_ratio") : AxisVector(AxisVector::Ones(axes));
}

void add_damping_params(std::vector<ParamDecl>& params) {
  params.push_back(non_negative(axis_matrix_param("damping", "N*s/m", "damping D; give either this or damping_ratio")));
  params.push_back(non_negative(axis_vector_param(
      "damping_ratio", "",
      "damping ratio zeta per axis, D = 2 zeta sqrt(K M) (diagonal K and M); default 1 when no damping is given")));
}

std::optional<AxisMatrix> resolve_damping(const BuildContext& context, const AxisMatrix& mass,
                                          const AxisMatrix& stiffness) {
  const ParamValues& p = context.params;
  const bool has_matrix = p.given("damping");
  const bool has_ratio = p.given("damping_ratio");
  if (has_matrix && has_ratio) {
    context.error("damping_ratio", "give either damping or damping_ratio, not both");
    return std::nullopt;
  }
  if (has_matrix) return p.matrix("damping");
  if (!is_diagonal(mass) || !is_diagonal(stiffness)) {
    context.error(has_ratio ? "damping_ratio" : "damping",
                  "damping_ratio needs a diagonal mass and stiffness; give damping as a matrix instead");
    return std::nullopt;
  }
  const int n = static_cast<int>(mass.rows());
  AxisVector zeta = has_ratio ? p.vector("damping_ratio") : AxisVector::Ones(n);
  AxisMatrix d = AxisMatrix::Zero(n, n);
  for (int i = 0; i < n; ++i) d(i, i) = 2.0 * zeta[i] * std::sqrt(stiffness(i, i) * mass(i, i));
  return d;
}

}  // namespace mvdc
