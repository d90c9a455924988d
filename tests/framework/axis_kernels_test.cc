// The size-specialised kernels of the control step (framework/axis_kernels.h, msd_integrator.h,
// layers/impedance.cc) give the same bits as the Eigen expressions on the fixed-capacity types that
// they replace, for every axis count 1..6: the fixed-size instantiations (1, 2, 3, 6) and the
// run-time sized fallback (4, 5) alike.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "framework/axis_kernels.h"
#include "framework/msd_integrator.h"
#include "layers/impedance.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

bool same_bits(const AxisVector& a, const AxisVector& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

struct Random {
  std::mt19937_64 engine{20261221};
  double operator()(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine); }
  AxisVector vector(int n, double scale) {
    AxisVector v(n);
    for (int i = 0; i < n; ++i) v[i] = (*this)(-scale, scale);
    return v;
  }
  // a full matrix: diagonal in [lo, hi], off-diagonal terms up to 10 % of lo
  AxisMatrix matrix(int n, double lo, double hi) {
    AxisMatrix m(n, n);
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < n; ++r) m(r, c) = r == c ? (*this)(lo, hi) : (*this)(-0.1 * lo, 0.1 * lo);
    return m;
  }
};

TEST(AxisKernels, WithAxisCountFixesOneTwoThreeAndSix) {
  auto fixed = [](int n) { return kernels::with_axis_count(n, [](auto axes) { return decltype(axes)::value; }); };
  EXPECT_EQ(fixed(1), 1);
  EXPECT_EQ(fixed(2), 2);
  EXPECT_EQ(fixed(3), 3);
  EXPECT_EQ(fixed(6), 6);
  EXPECT_EQ(fixed(4), Eigen::Dynamic);
  EXPECT_EQ(fixed(5), Eigen::Dynamic);
}

TEST(AxisKernels, AllFiniteFindsEveryNonFiniteValueAtEveryPosition) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (int n = 1; n <= kMaxAxes; ++n) {
    AxisVector v = AxisVector::Constant(n, std::numeric_limits<double>::max());
    v[0] = -0.0;
    v[n - 1] = std::numeric_limits<double>::denorm_min();
    EXPECT_TRUE(kernels::all_finite_axes(v)) << n;
    EXPECT_TRUE(kernels::all_finite_axes(v, v, v)) << n;
    for (int i = 0; i < n; ++i) {
      for (double b : bad) {
        AxisVector w = v;
        w[i] = b;
        EXPECT_FALSE(kernels::all_finite_axes(w)) << n << " axes, " << b << " at " << i;
        EXPECT_FALSE(kernels::all_finite_axes(v, v, w)) << n << " axes, " << b << " at " << i << " of the third";
        EXPECT_FALSE(kernels::all_finite(w)) << n;
      }
    }
  }
}

TEST(AxisKernels, AccelerationEqualsTheEigenExpressionForEverySize) {
  Random random;
  for (int n = 1; n <= kMaxAxes; ++n) {
    for (int trial = 0; trial < 200; ++trial) {
      const AxisMatrix m_inv = random.matrix(n, 0.1, 2.0), d = random.matrix(n, 10, 90), k = random.matrix(n, 100, 900);
      const AxisVector e = random.vector(n, 0.01), de = random.vector(n, 0.1), f = random.vector(n, 20);
      AxisVector expected;
      expected.noalias() =
          m_inv * (f - d * de - k * e);  // what MsdIntegrator::acceleration computed before the kernels
      const MsdCoefficients c{
          Integrator::kSemiImplicitEuler, n, 0.001, m_inv.data(), d.data(), k.data(), nullptr, nullptr};
      AxisVector fixed(n), dynamic(n);
      kernels::with_axis_count(n, [&](auto axes) {
        msd_acceleration<decltype(axes)::value>(c, e.data(), de.data(), f.data(), fixed.data());
      });
      msd_acceleration<Eigen::Dynamic>(c, e.data(), de.data(), f.data(), dynamic.data());
      ASSERT_TRUE(same_bits(fixed, expected)) << n << " axes, trial " << trial;
      ASSERT_TRUE(same_bits(dynamic, expected)) << n << " axes, trial " << trial;
    }
  }
}

// The steps before the kernels, spelled out with the fixed-capacity Eigen types.
void eigen_step(Integrator method, const AxisMatrix& m_inv, const AxisMatrix& d, const AxisMatrix& k,
                const MsdIntegrator::StateMatrix& phi, const MsdIntegrator::InputMatrix& gamma, double dt,
                AxisVector& e, AxisVector& de, const AxisVector& f) {
  const auto n = e.size();
  if (method == Integrator::kSemiImplicitEuler) {
    AxisVector dde;
    dde.noalias() = m_inv * (f - d * de - k * e);
    de += dt * dde;
    e += dt * de;
    return;
  }
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxAxes, 1> z(2 * n), next(2 * n);
  z << e, de;
  next.noalias() = phi * z;
  next.noalias() += gamma * f;
  e = next.head(n);
  de = next.tail(n);
}

TEST(AxisKernels, StepInPlaceOnThePackedStateEqualsTheEigenStepForEverySizeAndMethod) {
  Random random;
  const double dt = 0.001;
  for (Integrator method : {Integrator::kSemiImplicitEuler, Integrator::kExact}) {
    for (int n = 1; n <= kMaxAxes; ++n) {
      SCOPED_TRACE(integrator_name(method) + ", " + std::to_string(n) + " axes");
      const AxisMatrix mass = random.matrix(n, 0.5, 3.0), d = random.matrix(n, 10, 90), k = random.matrix(n, 100, 900);
      const MsdIntegrator integrator(method, mass, d, k, dt);
      std::vector<double> packed(integrator.packed_size());
      integrator.pack(packed);
      // the Eigen side reads the same coefficients back into its own matrices
      AxisMatrix m_inv(n, n), dd(n, n), kk(n, n);
      MsdIntegrator::StateMatrix phi;
      MsdIntegrator::InputMatrix gamma;
      const double* p = packed.data();
      auto get = [&p](auto& m, Eigen::Index rows, Eigen::Index cols) {
        m.resize(rows, cols);
        for (Eigen::Index c = 0; c < cols; ++c)
          for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = *p++;
      };
      get(m_inv, n, n);
      get(dd, n, n);
      get(kk, n, n);
      if (method == Integrator::kExact) {
        get(phi, 2 * n, 2 * n);
        get(gamma, 2 * n, n);
      }
      // the node's state layout: e, then e' (VirtualDynamics)
      std::vector<double> state(2 * static_cast<std::size_t>(n));
      AxisVector e = random.vector(n, 0.01), de = random.vector(n, 0.1);
      std::copy(e.data(), e.data() + n, state.begin());
      std::copy(de.data(), de.data() + n, state.begin() + n);
      const MsdCoefficients c = integrator.packed(packed);
      for (int step = 0; step < 300; ++step) {
        const AxisVector f = random.vector(n, 20);
        eigen_step(method, m_inv, dd, kk, phi, gamma, dt, e, de, f);
        kernels::with_axis_count(
            n, [&](auto axes) { msd_step<decltype(axes)::value>(c, state.data(), state.data() + n, f.data()); });
        ASSERT_TRUE(same_bits(Eigen::Map<const AxisVector>(state.data(), n), e)) << "step " << step;
        ASSERT_TRUE(same_bits(Eigen::Map<const AxisVector>(state.data() + n, n), de)) << "step " << step;
      }
      // and the integrator object's own step is the same kernel
      AxisVector e2 = random.vector(n, 0.01), de2 = random.vector(n, 0.1), e3 = e2, de3 = de2;
      const AxisVector f = random.vector(n, 20);
      integrator.step(e2, de2, f);
      eigen_step(method, m_inv, dd, kk, phi, gamma, dt, e3, de3, f);
      EXPECT_TRUE(same_bits(e2, e3));
      EXPECT_TRUE(same_bits(de2, de3));
    }
  }
}

TEST(AxisKernels, ImpedanceCommandEqualsTheEigenExpressionForEverySize) {
  Random random;
  const int joints = 7;
  for (int n = 1; n <= kMaxAxes; ++n) {
    SCOPED_TRACE(std::to_string(n) + " axes");
    Impedance::Gains gains;
    gains.stiffness = random.matrix(n, 1000, 6000);
    gains.damping = random.matrix(n, 50, 200);
    gains.mass = AxisMatrix::Identity(n, n);
    const Impedance impedance(gains);
    RobotState robot = test::fake_robot(random.vector(n, 0.5), joints);
    std::vector<double> state(impedance.state_size());
    NodeMotion self;
    self.resize(n);
    impedance.reset(ResetContext{robot, robot.x, nullptr}, self, state);
    for (int trial = 0; trial < 100; ++trial) {
      NodeMotion reference;
      reference.x = random.vector(n, 0.5);
      reference.dx = random.vector(n, 0.2);
      reference.ddx = random.vector(n, 1.0);
      const AxisVector x = random.vector(n, 0.5), dx = random.vector(n, 0.2);
      TaskJacobian jacobian(n, joints);
      for (Eigen::Index i = 0; i < jacobian.size(); ++i) jacobian.data()[i] = random(-1.0, 1.0);
      AxisVector force = AxisVector::Zero(n);
      JointVector torque = JointVector::Zero(joints);
      impedance.command(CommandContext{robot, reference, x, dx, jacobian, 0.001}, state, force, torque);
      AxisVector expected_force;
      expected_force.noalias() = -gains.damping * (dx - reference.dx);  // the Eigen code before the kernel
      expected_force.noalias() -= gains.stiffness * (x - reference.x);
      JointVector expected_torque;
      expected_torque.noalias() = jacobian.transpose() * expected_force;
      ASSERT_TRUE(same_bits(force, expected_force)) << "trial " << trial;
      ASSERT_EQ(torque.size(), joints);
      ASSERT_EQ(std::memcmp(torque.data(), expected_torque.data(), sizeof(double) * joints), 0) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace mvdc
