// Monte Carlo draws: the parser's exact errors, each distribution's moments over 20000 samples
// (5-sigma tolerances), truncation and grids, reproducibility by (seed, sample, index), and the
// Wilson interval.
#include "studies/distribution.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/diagnostics.h"
#include "studies/pass_rate.h"

namespace mvdc::sim {
namespace {

std::string error_of(const std::string& argument) {
  try {
    parse_distribution(argument);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::vector<double> samples(const std::string& argument, int n) {
  const Distribution d = parse_distribution(argument);
  std::vector<double> out;
  for (int s = 0; s < n; ++s) out.push_back(std::stod(draw(d, 42, static_cast<std::uint64_t>(s), 0)));
  return out;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double sum = 0;
  for (double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

constexpr int kN = 20000;

TEST(Distribution, ParseErrorsAreExact) {
  EXPECT_EQ(
      error_of("stiffness"),
      "--dist stiffness:1:1: error: expected PATH=NAME(ARGS) with NAME uniform, loguniform, normal, lognormal or choice, "
      "e.g. environment.objects.workpiece.stiffness=loguniform(1e4,1e5)");
  EXPECT_EQ(
      error_of("a=gauss(0,1)"),
      "--dist a=gauss(0,1):1:1: error: a: unknown distribution 'gauss': expected uniform, loguniform, normal, lognormal or choice");
  EXPECT_EQ(error_of("a=uniform(2,1)"),
            "--dist a=uniform(2,1):1:1: error: a: uniform(a,b): needs a < b, found a = 2, b = 1");
  EXPECT_EQ(error_of("a=uniform(1)"), "--dist a=uniform(1):1:1: error: a: uniform(a,b): expected 2 numbers, found 1");
  EXPECT_EQ(error_of("a=uniform(1,x)"),
            "--dist a=uniform(1,x):1:1: error: a: uniform(a,b): 'x' is not a finite number");
  EXPECT_EQ(error_of("a=loguniform(0,10)"),
            "--dist a=loguniform(0,10):1:1: error: a: loguniform(a,b): needs 0 < a, found a = 0");
  EXPECT_EQ(error_of("a=normal(0,-1)"),
            "--dist a=normal(0,-1):1:1: error: a: normal(mu,sigma): needs sigma > 0, found -1");
  EXPECT_EQ(error_of("a=lognormal(0,inf)"),
            "--dist a=lognormal(0,inf):1:1: error: a: lognormal(mu,sigma): 'inf' is not a finite number");
  EXPECT_EQ(error_of("a=choice(1,,2)"),
            "--dist a=choice(1,,2):1:1: error: a: choice(v1,v2,...): empty value in the list");
  const Distribution c = parse_distribution("x.y=choice([0.5, -0.5], [0.4, -0.5])");
  ASSERT_EQ(c.choices.size(), 2u);
  EXPECT_EQ(c.choices[1], "[0.4, -0.5]");
  EXPECT_EQ(c.path, "x.y");
}

TEST(Distribution, UniformAndLogUniformMoments) {
  const auto u = samples("p=uniform(2,5)", kN);
  EXPECT_NEAR(mean(u), 3.5, 5 * 3 / std::sqrt(12.0 * kN));
  EXPECT_NEAR(stddev(u), 3 / std::sqrt(12.0), 0.02);
  for (double x : u) ASSERT_TRUE(x >= 2 && x <= 5) << x;
  auto l = samples("p=loguniform(1e4,1e5)", kN);
  for (double& x : l) {
    ASSERT_TRUE(x >= 1e4 && x <= 1e5) << x;
    x = std::log10(x);
  }
  EXPECT_NEAR(mean(l), 4.5, 5 / std::sqrt(12.0 * kN));
}

TEST(Distribution, NormalAndLogNormalMoments) {
  const auto n = samples("p=normal(1,0.5)", kN);
  EXPECT_NEAR(mean(n), 1.0, 5 * 0.5 / std::sqrt(kN));
  EXPECT_NEAR(stddev(n), 0.5, 5 * 0.5 / std::sqrt(2.0 * kN));
  auto l = samples("p=lognormal(0,0.25)", kN);
  for (double& x : l) x = std::log(x);
  EXPECT_NEAR(mean(l), 0.0, 5 * 0.25 / std::sqrt(kN));
  EXPECT_NEAR(stddev(l), 0.25, 5 * 0.25 / std::sqrt(2.0 * kN));
}

TEST(Distribution, ChoiceFrequencies) {
  const Distribution d = parse_distribution("p=choice(a,b,c,d)");
  std::map<std::string, int> count;
  for (int s = 0; s < kN; ++s) ++count[draw(d, 3, static_cast<std::uint64_t>(s), 0)];
  ASSERT_EQ(count.size(), 4u);
  for (const auto& [value, n] : count) EXPECT_NEAR(n / double(kN), 0.25, 5 * std::sqrt(0.25 * 0.75 / kN)) << value;
}

TEST(Distribution, DrawsDependOnlyOnSeedSampleAndIndex) {
  const Distribution d = parse_distribution("p=uniform(0,1)");
  // the generator is pinned: these values are part of the documented results (docs/cluster.md)
  EXPECT_EQ(draw(d, 1, 0, 0), draw(d, 1, 0, 0));
  EXPECT_EQ(draw(d, 1, 0, 0), "0.6935121390102292");
  EXPECT_NE(draw(d, 1, 0, 0), draw(d, 2, 0, 0));
  EXPECT_NE(draw(d, 1, 0, 0), draw(d, 1, 1, 0));
  EXPECT_NE(draw(d, 1, 0, 0), draw(d, 1, 0, 1));
  // two distributions of one sample are uncorrelated
  double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  for (int s = 0; s < kN; ++s) {
    const double x = uniform01(9, static_cast<std::uint64_t>(s), 0), y = uniform01(9, static_cast<std::uint64_t>(s), 2);
    sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
  }
  const double n = kN, r = (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  EXPECT_LT(std::abs(r), 5 / std::sqrt(n));
}

// issue 30, item 7: truncation (min=, max=) and a grid (step=)
TEST(Distribution, OptionErrorsAreExact) {
  EXPECT_EQ(
      error_of("a=normal(0.3,0.2,mn=0)"),
      "--dist a=normal(0.3,0.2,mn=0):1:1: error: a: normal(mu,sigma): unknown option 'mn': expected min= or max=");
  EXPECT_EQ(error_of("a=uniform(0,1,min=0)"),
            "--dist a=uniform(0,1,min=0):1:1: error: a: uniform(a,b): unknown option 'min': expected step=");
  EXPECT_EQ(error_of("a=loguniform(1,10,step=1)"),
            "--dist a=loguniform(1,10,step=1):1:1: error: a: loguniform(a,b): takes no options, found 'step'");
  EXPECT_EQ(error_of("a=normal(0,1,min=x)"),
            "--dist a=normal(0,1,min=x):1:1: error: a: normal(mu,sigma): 'min=x' is not a finite number");
  EXPECT_EQ(
      error_of("a=normal(0,1,min=1,max=1)"),
      "--dist a=normal(0,1,min=1,max=1):1:1: error: a: normal(mu,sigma): needs min < max, found min = 1, max = 1");
  EXPECT_EQ(error_of("a=normal(0,1,min=4)"),
            "--dist a=normal(0,1,min=4):1:1: error: a: normal(mu,sigma): [min, max] holds 3.17e-05 of the "
            "distribution: at least 0.001 is needed (a draw is redrawn until it falls inside)");
  EXPECT_EQ(error_of("a=uniform(0.005,0.03,step=0.0007)"),
            "--dist a=uniform(0.005,0.03,step=0.0007):1:1: error: a: uniform(a,b): b - a = 0.025 must be a whole "
            "number (1 to 1e+09) of step = 0.0007, found 35.7142857 steps");
  EXPECT_EQ(error_of("a=uniform(0,1,step=0)"),
            "--dist a=uniform(0,1,step=0):1:1: error: a: uniform(a,b): needs step > 0, found step = 0");
  EXPECT_EQ(error_of("a=normal(0,1,min=-1,max=1)"), "no error");
}

TEST(Distribution, TruncatedNormalStaysInsideAndKeepsTheDrawsThatWereInside) {
  const Distribution plain = parse_distribution("p=normal(0.3,0.2)");
  const Distribution truncated = parse_distribution("p=normal(0.3,0.2,min=0)");
  std::vector<double> values;
  int redrawn = 0;
  for (int s = 0; s < kN; ++s) {
    const auto sample = static_cast<std::uint64_t>(s);
    const double x = std::stod(draw(truncated, 42, sample, 0));
    ASSERT_GE(x, 0.0) << s;
    const double untruncated = std::stod(draw(plain, 42, sample, 0));
    if (untruncated >= 0.0) {
      ASSERT_EQ(x, untruncated) << s;
    } else {
      ++redrawn;
    }
    values.push_back(x);
  }
  // P(z < -1.5) = 0.0668; the truncated mean mu + sigma phi(a) / (1 - Phi(a)), a = -1.5: 0.327759
  EXPECT_NEAR(redrawn / double(kN), 0.0668072, 5 * std::sqrt(0.0668 * 0.9332 / kN));
  EXPECT_NEAR(mean(values), 0.3 + 0.2 * 0.1295176 / 0.9331928, 5 * 0.2 / std::sqrt(kN));
  // both bounds, and lognormal: inside [min, max]
  const Distribution both = parse_distribution("p=lognormal(0,1,min=0.5,max=2)");
  for (int s = 0; s < 2000; ++s) {
    const double x = std::stod(draw(both, 7, static_cast<std::uint64_t>(s), 1));
    ASSERT_TRUE(x >= 0.5 && x <= 2.0) << x;
  }
}

TEST(Distribution, UniformOnAGridDrawsEveryGridValueAsItsShortestDecimal) {
  const Distribution d = parse_distribution("p=uniform(0.005,0.03,step=0.001)");
  std::map<std::string, int> count;
  for (int s = 0; s < kN; ++s) ++count[draw(d, 3, static_cast<std::uint64_t>(s), 0)];
  std::map<std::string, int> expected;
  for (int k = 5; k <= 30; ++k) expected[fmt::format("{}", k / 1000.0)] = 0;
  ASSERT_EQ(count.size(), 26u);
  for (const auto& [value, n] : count) {
    EXPECT_EQ(expected.count(value), 1u) << value;  // "0.012", never "0.012000000000000002"
    EXPECT_NEAR(n / double(kN), 1.0 / 26, 5 * std::sqrt((1.0 / 26) * (25.0 / 26) / kN)) << value;
  }
}

TEST(PassRate, WilsonIntervalClosedForms) {
  // 8 of 10: the textbook [0.4902, 0.9433]
  const WilsonInterval w = wilson_interval(8, 10);
  EXPECT_NEAR(w.low, 0.4901624715366418, 1e-12);
  EXPECT_NEAR(w.high, 0.9433178485456248, 1e-12);
  // none or all passed: the bound is z^2 / (n + z^2) from the other end
  const double z2 = 1.959963984540054 * 1.959963984540054;
  EXPECT_DOUBLE_EQ(wilson_interval(0, 10).low, 0.0);
  EXPECT_NEAR(wilson_interval(0, 10).high, z2 / (10 + z2), 1e-12);
  EXPECT_NEAR(wilson_interval(10, 10).low, 1 - z2 / (10 + z2), 1e-12);
  EXPECT_DOUBLE_EQ(wilson_interval(0, 0).low, 0.0);
  EXPECT_DOUBLE_EQ(wilson_interval(0, 0).high, 1.0);
}

TEST(PassRate, GroupsByCaseAndParamsInTableOrder) {
  const std::string table =
      "run,case,p,sample,q,m,pass\n"
      "0,a,1,0,0.5,3,1\n1,a,1,1,0.7,4,0\n2,a,\"[1, 2]\",0,0.5,3,1\n3,a,\"[1, 2]\",1,0.7,4,1\n";
  EXPECT_EQ(pass_rate_csv(table, 1),
            "case,p,passed,runs,pass_rate,wilson_low,wilson_high\n"
            "a,1,1,2,0.5000,0.0945,0.9055\n"
            "a,\"[1, 2]\",2,2,1.0000,0.3424,1.0000\n");
}

}  // namespace
}  // namespace mvdc::sim
