// Force sensor: dead time, first-order low-pass, seeded noise, parameter checks.
#include "sim/force_sensor.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace mvdc::sim {
namespace {

AxisVector av(double a, double b) {
  AxisVector v(2);
  v << a, b;
  return v;
}

bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ForceSensor, DeadTimeShiftsTheInputExactly) {
  const double dt = 1e-3;
  for (double T : {0.0, 0.001, 0.01, 0.0105 - 0.0005}) {
    ForceSensorParams p;
    p.dead_time = T;
    ForceSensor s(p, dt, 2);
    const int n = static_cast<int>(std::lround(T / dt));
    EXPECT_EQ(s.delay_steps(), n);
    std::vector<AxisVector> in;
    for (int k = 0; k < 200; ++k) {
      in.push_back(av(std::sin(0.37 * k) * 12.345678901, std::exp(-0.01 * k) + 1e-7 * k));
      const AxisVector& out = s.update(in.back());
      for (int i = 0; i < 2; ++i) {
        const double expected = k >= n ? in[static_cast<std::size_t>(k - n)][i] : 0.0;
        ASSERT_TRUE(bitwise_equal(out[i], expected)) << "T=" << T << " k=" << k << " axis " << i;
      }
    }
  }
}

TEST(ForceSensor, ResetFillsTheDelayLine) {
  ForceSensorParams p;
  p.dead_time = 0.003;
  ForceSensor s(p, 1e-3, 2);
  s.reset(av(1.0, 2.0));
  EXPECT_EQ(s.update(av(5, 5))[1], 2.0);
  EXPECT_EQ(s.update(av(5, 5))[1], 2.0);
  EXPECT_EQ(s.update(av(5, 5))[1], 2.0);
  EXPECT_EQ(s.update(av(5, 5))[1], 5.0);
}

TEST(ForceSensor, LowPassMatchesTheAnalyticStepResponse) {
  const double dt = 1e-3;
  for (const bool by_cutoff : {false, true}) {
    ForceSensorParams p;
    double tau = 0.02;
    if (by_cutoff) {
      p.cutoff_hz = 30.0;
      tau = 1.0 / (2 * std::numbers::pi * 30.0);
    } else {
      p.time_constant = tau;
    }
    ForceSensor s(p, dt, 2);
    EXPECT_DOUBLE_EQ(s.time_constant(), tau);
    double max_err = 0.0;
    // Unit step held from t = 0; the k-th output is the lag's value at t = k dt.
    for (int k = 1; k <= 500; ++k) {
      const AxisVector& y = s.update(av(1.0, -3.0));
      const double expected = 1.0 - std::exp(-k * dt / tau);
      max_err = std::max({max_err, std::abs(y[0] - expected), std::abs(y[1] + 3.0 * expected)});
    }
    EXPECT_LT(max_err, 1e-12);
    std::printf("[ measured ] low-pass step response error (%s): %.3g\n", by_cutoff ? "cutoff" : "tau", max_err);
  }
}

TEST(ForceSensor, DelayComesBeforeTheFilter) {
  ForceSensorParams p;
  p.dead_time = 0.01;
  p.time_constant = 0.02;
  ForceSensor s(p, 1e-3, 1);
  AxisVector one(1);
  one << 1.0;
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(s.update(one)[0], 0.0);
  for (int k = 1; k <= 100; ++k) EXPECT_NEAR(s.update(one)[0], 1.0 - std::exp(-k * 1e-3 / 0.02), 1e-12);
}

TEST(ForceSensor, NoiseIsReproducibleFromItsSeed) {
  auto run = [](std::uint64_t seed) {
    ForceSensorParams p;
    p.noise_std = 0.5;
    p.seed = seed;
    ForceSensor s(p, 1e-3, 2);
    std::vector<double> out;
    for (int k = 0; k < 5000; ++k) {
      const AxisVector& y = s.update(av(10.0, 0.0));
      out.push_back(y[0]);
      out.push_back(y[1]);
    }
    return out;
  };
  const std::vector<double> a = run(42), b = run(42), c = run(43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // Statistics of the noise on axis 1 (true value 0): mean ~0, std ~0.5.
  double sum = 0, sum2 = 0;
  for (std::size_t i = 1; i < a.size(); i += 2) {
    sum += a[i];
    sum2 += a[i] * a[i];
  }
  const double n = static_cast<double>(a.size() / 2);
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5, 0.03);
}

TEST(ForceSensor, RejectsADeadTimeThatIsNotAMultipleOfThePeriod) {
  ForceSensorParams p;
  p.dead_time = 0.0105;
  try {
    ForceSensor s(p, 1e-3, 2);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dead time 0.0105 s is not a multiple of the control period 0.001 s"), std::string::npos) << msg;
  }
  p.dead_time = -0.001;
  EXPECT_THROW(ForceSensor(p, 1e-3, 2), std::invalid_argument);
  p.dead_time = 0.01 + 5e-10;  // within 1e-9: accepted
  EXPECT_EQ(ForceSensor(p, 1e-3, 2).delay_steps(), 10);
  p = ForceSensorParams{};
  p.cutoff_hz = 10;
  p.time_constant = 0.1;
  EXPECT_THROW(ForceSensor(p, 1e-3, 2), std::invalid_argument);
  EXPECT_THROW(ForceSensor(ForceSensorParams{}, 0.0, 2), std::invalid_argument);
  EXPECT_THROW(ForceSensor(ForceSensorParams{}, 1e-3, 2).update(AxisVector::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc::sim
