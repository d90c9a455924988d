#include "framework/msd_integrator.h"

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace mvdc {

std::string integrator_name(Integrator integrator) {
  return integrator == Integrator::kExact ? "exact" : "semi_implicit_euler";
}

MsdIntegrator::MsdIntegrator(Integrator method, const AxisMatrix& mass, const AxisMatrix& damping,
                             const AxisMatrix& stiffness, double dt)
    : method_(method), dt_(dt), mass_inverse_(mass.inverse()), damping_(damping), stiffness_(stiffness) {
  const int n = static_cast<int>(mass.rows());
  if (method_ != Integrator::kExact) return;
  // augmented exponential: exp([[A, B], [0, 0]] dt) = [[Phi, Gamma], [0, I]]
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  augmented.block(0, n, n, n).setIdentity();
  augmented.block(n, 0, n, n) = -Eigen::MatrixXd(mass_inverse_ * stiffness_);
  augmented.block(n, n, n, n) = -Eigen::MatrixXd(mass_inverse_ * damping_);
  augmented.block(n, 2 * n, n, n) = Eigen::MatrixXd(mass_inverse_);
  const Eigen::MatrixXd e = (augmented * dt).exp();
  phi_ = e.block(0, 0, 2 * n, 2 * n);
  gamma_ = e.block(0, 2 * n, 2 * n, n);
}

void MsdIntegrator::acceleration(const AxisVector& e, const AxisVector& de, const AxisVector& f,
                                 AxisVector& dde) const {
  dde.noalias() = mass_inverse_ * (f - damping_ * de - stiffness_ * e);
}

void MsdIntegrator::step(AxisVector& e, AxisVector& de, const AxisVector& f) const {
  const auto n = e.size();
  if (method_ == Integrator::kSemiImplicitEuler) {
    AxisVector dde;
    acceleration(e, de, f, dde);
    de += dt_ * dde;
    e += dt_ * de;
    return;
  }
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxAxes, 1> z(2 * n), next(2 * n);
  z << e, de;
  next.noalias() = phi_ * z;
  next.noalias() += gamma_ * f;
  e = next.head(n);
  de = next.tail(n);
}

}  // namespace mvdc
