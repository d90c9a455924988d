// Monte Carlo draws: the parser's exact errors, each distribution's moments over 20000 samples
// (5-sigma tolerances), reproducibility by (seed, sample, index), and the Wilson interval.
#include "sim/runner/distribution.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "framework/diagnostics.h"
#include "sim/runner/pass_rate.h"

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
