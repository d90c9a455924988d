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

MsdCoefficients MsdIntegrator::coefficients() const {
  const bool exact = method_ == Integrator::kExact;
  return MsdCoefficients{method_,
                         axes(),
                         dt_,
                         mass_inverse_.data(),
                         damping_.data(),
                         stiffness_.data(),
                         exact ? phi_.data() : nullptr,
                         exact ? gamma_.data() : nullptr};
}

void MsdIntegrator::acceleration(const AxisVector& e, const AxisVector& de, const AxisVector& f,
                                 AxisVector& dde) const {
  dde.resize(e.size());
  msd_acceleration<Eigen::Dynamic>(coefficients(), e.data(), de.data(), f.data(), dde.data());
}

void MsdIntegrator::step(AxisVector& e, AxisVector& de, const AxisVector& f) const {
  msd_step<Eigen::Dynamic>(coefficients(), e.data(), de.data(), f.data());
}

}  // namespace mvdc

namespace mvdc {

void MsdIntegrator::pack(std::span<double> out) const {
  double* p = out.data();
  auto put = [&p](const auto& m) {
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) *p++ = m(r, c);
  };
  put(mass_inverse_);
  put(damping_);
  put(stiffness_);
  if (method_ == Integrator::kExact) {
    put(phi_);
    put(gamma_);
  }
}

void MsdIntegrator::set_diagonal(const AxisVector& mass, const AxisVector& damping, const AxisVector& stiffness) {
  const int n = axes();
  mass_inverse_.setZero();
  damping_.setZero();
  stiffness_.setZero();
  for (int i = 0; i < n; ++i) {
    mass_inverse_(i, i) = 1.0 / mass[i];
    damping_(i, i) = damping[i];
    stiffness_(i, i) = stiffness[i];
  }
  if (method_ != Integrator::kExact) return;
  phi_.setZero();
  gamma_.setZero();
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
    augmented(0, 1) = 1.0;
    augmented(1, 0) = -stiffness[i] / mass[i];
    augmented(1, 1) = -damping[i] / mass[i];
    augmented(1, 2) = 1.0 / mass[i];
    const Eigen::Matrix3d e = (augmented * dt_).exp();
    phi_(i, i) = e(0, 0);
    phi_(i, n + i) = e(0, 1);
    phi_(n + i, i) = e(1, 0);
    phi_(n + i, n + i) = e(1, 1);
    gamma_(i, i) = e(0, 2);
    gamma_(n + i, i) = e(1, 2);
  }
}

}  // namespace mvdc
