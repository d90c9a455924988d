// LatencyHistogram (framework/latency_histogram.h): bins, exact count / min / max, and
// percentiles against closed forms within the stated resolution.
#include "framework/latency_histogram.h"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

namespace mvdc {
namespace {

// |estimate / truth - 1| within the histogram's resolution (and the rounding of a double)
void expect_within_resolution(double estimate, double truth, const char* what) {
  EXPECT_LE(std::abs(estimate / truth - 1.0), LatencyHistogram::kResolution + 1e-12)
      << what << ": estimate " << estimate << " ns, truth " << truth << " ns";
}

TEST(LatencyHistogram, ResolutionIsHalfABinOfAHundredPerDecade) {
  EXPECT_NEAR(LatencyHistogram::kResolution, 0.011579, 1e-6);
  EXPECT_EQ(LatencyHistogram::kBins, 900);
}

TEST(LatencyHistogram, BinsAreLogSpacedFromOneNanosecondToOneSecond) {
  EXPECT_EQ(LatencyHistogram::bin_of(-5), 0);
  EXPECT_EQ(LatencyHistogram::bin_of(0), 0);
  EXPECT_EQ(LatencyHistogram::bin_of(1), 1);
  EXPECT_EQ(LatencyHistogram::bin_of(10), 101);  // 10 ns is the lower edge of the second decade
  EXPECT_EQ(LatencyHistogram::bin_of(9), 96);    // log10(9) = 0.954
  EXPECT_EQ(LatencyHistogram::bin_of(1'000'000), 601);
  EXPECT_EQ(LatencyHistogram::bin_of(999'999'999), 900);
  EXPECT_EQ(LatencyHistogram::bin_of(1'000'000'000), 901);  // overflow
  EXPECT_DOUBLE_EQ(LatencyHistogram::lower_edge(601), 1e6);
  // every value lies in its bin's [lower, upper)
  for (std::int64_t v = 1; v < 2'000'000; v = v * 3 / 2 + 1) {
    const int b = LatencyHistogram::bin_of(v);
    EXPECT_GE(static_cast<double>(v), LatencyHistogram::lower_edge(b)) << v;
    EXPECT_LT(static_cast<double>(v), LatencyHistogram::lower_edge(b + 1)) << v;
  }
}

TEST(LatencyHistogram, AConstantIsExactAtEveryPercentile) {
  LatencyHistogram h;
  for (int i = 0; i < 1000; ++i) h.record(12345);
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_EQ(h.min(), 12345);
  EXPECT_EQ(h.max(), 12345);
  EXPECT_DOUBLE_EQ(h.mean(), 12345.0);
  for (double q : {0.0, 0.5, 0.9, 0.99, 0.999, 0.9999, 1.0}) EXPECT_DOUBLE_EQ(h.percentile(q), 12345.0) << q;
}

TEST(LatencyHistogram, UniformSamplesGiveTheirQuantilesWithinTheResolution) {
  // the integers 1000 .. 1000000 ns: the value of rank r is 999 + r
  LatencyHistogram h;
  const std::int64_t lo = 1000, hi = 1'000'000;
  for (std::int64_t v = lo; v <= hi; ++v) h.record(v);
  const auto n = static_cast<double>(hi - lo + 1);
  EXPECT_EQ(h.count(), static_cast<std::uint64_t>(n));
  EXPECT_EQ(h.max(), hi);
  EXPECT_DOUBLE_EQ(h.mean(), 0.5 * static_cast<double>(lo + hi));
  for (double q : {0.5, 0.9, 0.99, 0.999, 0.9999}) {
    const double truth = static_cast<double>(lo - 1) + std::ceil(q * n);
    expect_within_resolution(h.percentile(q), truth, "uniform");
  }
  EXPECT_DOUBLE_EQ(h.percentile(1.0), static_cast<double>(hi));
  EXPECT_DOUBLE_EQ(h.percentile(0.0), static_cast<double>(lo));
}

TEST(LatencyHistogram, LogUniformSamplesGiveTheirQuantilesWithinTheResolution) {
  // v_i = 10^(3 + 6 i / n), i = 0 .. n-1: the q-quantile is 10^(3 + 6 q) (1 us .. 1 s)
  LatencyHistogram h;
  const int n = 600'000;
  for (int i = 0; i < n; ++i) h.record(std::llround(std::pow(10.0, 3.0 + 6.0 * i / n)));
  for (double q : {0.5, 0.9, 0.99, 0.999, 0.9999}) {
    const double rank = std::ceil(q * n);  // 1-based: sample i = rank - 1
    const double truth = std::round(std::pow(10.0, 3.0 + 6.0 * (rank - 1.0) / n));
    expect_within_resolution(h.percentile(q), truth, "log-uniform");
  }
}

TEST(LatencyHistogram, TheMaximumOfAnOutlierIsKeptExactly) {
  LatencyHistogram h;
  for (int i = 0; i < 999; ++i) h.record(100);
  h.record(5'000'003);
  EXPECT_EQ(h.max(), 5'000'003);
  EXPECT_DOUBLE_EQ(h.percentile(1.0), 5'000'003.0);
  expect_within_resolution(h.percentile(0.999), 100.0, "rank 999");  // rank ceil(999) = 999: still 100
  expect_within_resolution(h.percentile(0.9995), 5'000'003.0, "rank 1000");
  EXPECT_LE(h.percentile(0.9995), 5'000'003.0);  // clipped to the maximum
  EXPECT_EQ(h.bin_count(LatencyHistogram::bin_of(100)), 999u);
  h.record(2'000'000'000);  // 2 s: the overflow bin, the maximum still exact
  EXPECT_EQ(h.bin_count(LatencyHistogram::kBins + 1), 1u);
  EXPECT_DOUBLE_EQ(h.percentile(1.0), 2e9);
  h.clear();
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.max(), 0);
  EXPECT_EQ(h.percentile(0.5), 0.0);
}

}  // namespace
}  // namespace mvdc
