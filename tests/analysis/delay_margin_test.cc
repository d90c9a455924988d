// Closed-form delay margins: first- and second-order loops with a dead time, to 1 %.
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/delay_margin.h"

namespace mvdc::analysis {
namespace {

using Eigen::MatrixXd;

// s + a + k e^{-sT} = 0: x' = -a x + u, y = -k x, u(t) = y(t - T).
// For k > a: w = sqrt(k^2 - a^2), T* = acos(-a / k) / w.
TEST(DelayMargin, FirstOrderLoopMatchesClosedForm) {
  for (auto [a, k] : {std::pair{1.0, 5.0}, std::pair{2.0, 2.5}, std::pair{0.0, 10.0}, std::pair{50.0, 400.0}}) {
    MatrixXd A(1, 1), B(1, 1), C(1, 1);
    A << -a;
    B << 1.0;
    C << -k;
    const DelayMargin m = continuous_delay_margin(A, B, C);
    const double w = std::sqrt(k * k - a * a);
    const double expected = std::acos(-a / k) / w;
    ASSERT_EQ(m.kind, DelayMargin::Kind::kFinite) << "a " << a << " k " << k;
    EXPECT_NEAR(m.margin, expected, 0.01 * expected) << "a " << a << " k " << k;
    EXPECT_NEAR(m.frequency, w, 0.01 * w);
    std::printf("[ closed form ] first order a %g k %g: T* %.6g s, analysis %.6g s (%.2e rel)\n", a, k, expected,
                m.margin, std::abs(m.margin - expected) / expected);
  }
}

TEST(DelayMargin, FirstOrderLoopWithWeakFeedbackIsDelayIndependent) {
  MatrixXd A(1, 1), B(1, 1), C(1, 1);
  A << -3.0;
  B << 1.0;
  C << -2.0;  // |k| < a: |H(jw)| < 1 everywhere
  const DelayMargin m = continuous_delay_margin(A, B, C);
  EXPECT_EQ(m.kind, DelayMargin::Kind::kDelayIndependent);
  EXPECT_TRUE(m.crossings.empty());
}

TEST(DelayMargin, UnstableWithoutDelayIsReported) {
  MatrixXd A(1, 1), B(1, 1), C(1, 1);
  A << 1.0;
  B << 1.0;
  C << 0.5;
  const DelayMargin m = continuous_delay_margin(A, B, C);
  EXPECT_EQ(m.kind, DelayMargin::Kind::kUnstableWithoutDelay);
  EXPECT_EQ(m.margin, 0.0);
}

// An admittance M e'' + D e' + K e = F(t - T) pressing a spring F = -k e it tracks exactly:
// M s^2 + D s + K + k e^{-sT} = 0. Crossing: (K - M w^2)^2 + D^2 w^2 = k^2,
// e^{-jwT} = -(K - M w^2 + j D w) / k.
double second_order_critical_delay(double M, double D, double K, double k, double* omega) {
  const double b = D * D - 2.0 * M * K, c = K * K - k * k;
  const double disc = b * b - 4.0 * M * M * c;
  double best = std::numeric_limits<double>::infinity();
  for (double sign : {1.0, -1.0}) {
    const double w2 = (-b + sign * std::sqrt(disc)) / (2.0 * M * M);
    if (!(w2 > 0.0)) continue;
    const double w = std::sqrt(w2);
    const std::complex<double> e = -std::complex<double>(K - M * w2, D * w) / k;  // = e^{-jwT}
    double phase = std::fmod(-std::arg(e), 2.0 * std::numbers::pi);
    if (phase < 0.0) phase += 2.0 * std::numbers::pi;
    if (phase / w < best) {
      best = phase / w;
      *omega = w;
    }
  }
  return best;
}

TEST(DelayMargin, SecondOrderLoopMatchesClosedForm) {
  struct Case {
    double M, zeta, K, k;
  };
  for (const Case& c : {Case{1.0, 1.0, 500.0, 50000.0}, Case{1.0, 3.0, 500.0, 50000.0}, Case{2.0, 0.2, 100.0, 150.0},
                        Case{1.0, 0.5, 500.0, 4975.0}}) {
    const double D = 2.0 * c.zeta * std::sqrt(c.K * c.M);
    MatrixXd A(2, 2), B(2, 1), C(1, 2);
    A << 0.0, 1.0, -c.K / c.M, -D / c.M;
    B << 0.0, 1.0 / c.M;
    C << -c.k, 0.0;
    double w = 0.0;
    const double expected = second_order_critical_delay(c.M, D, c.K, c.k, &w);
    const DelayMargin m = continuous_delay_margin(A, B, C);
    ASSERT_EQ(m.kind, DelayMargin::Kind::kFinite);
    EXPECT_NEAR(m.margin, expected, 0.01 * expected) << "zeta " << c.zeta << " k " << c.k;
    EXPECT_NEAR(m.frequency, w, 0.01 * w);
    std::printf("[ closed form ] second order M %g zeta %g K %g k %g: T* %.6g s, analysis %.6g s (%.2e rel)\n", c.M,
                c.zeta, c.K, c.k, expected, m.margin, std::abs(m.margin - expected) / expected);
  }
}

// The sampled version of x[k+1] = p x[k] + u[k], y = -g x, u[k] = y[k - n]: for a first-order
// discrete loop the crossing is where |g / (z - p)| = 1 on the unit circle; check the predicted
// fractional n against the exact integer stability boundary of the augmented system.
TEST(DelayMargin, DiscreteMarginBracketsTheIntegerBoundary) {
  MatrixXd Phi(1, 1), Gamma(1, 1), C(1, 1);
  Phi << 0.95;
  Gamma << 1.0;
  C << -0.2;
  const DelayMargin m = discrete_delay_margin(Phi, Gamma, C, 1e-3);
  ASSERT_EQ(m.kind, DelayMargin::Kind::kFinite);
  const double n_c = m.margin / 1e-3;
  const int below = static_cast<int>(std::floor(n_c)), above = static_cast<int>(std::ceil(n_c));
  EXPECT_LT(discrete_spectral_radius(Phi, Gamma, C, below), 1.0) << n_c;
  EXPECT_GT(discrete_spectral_radius(Phi, Gamma, C, above), 1.0) << n_c;
}

}  // namespace
}  // namespace mvdc::analysis
