#include "framework/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace mvdc {

const double LatencyHistogram::kResolution = std::pow(10.0, 0.5 / kBinsPerDecade) - 1.0;

namespace {

// Lower edges of bins 1 .. kBins + 1, ns; computed once so that bin_of is exact at the edges.
struct Edges {
  std::array<double, LatencyHistogram::kBins + 2> e{};
  Edges() {
    for (int b = 1; b <= LatencyHistogram::kBins + 1; ++b) {
      e[static_cast<std::size_t>(b)] = std::pow(10.0, static_cast<double>(b - 1) / LatencyHistogram::kBinsPerDecade);
    }
  }
};
const Edges& edges() {
  static const Edges kEdges;
  return kEdges;
}

}  // namespace

LatencyHistogram::LatencyHistogram() { edges(); }

double LatencyHistogram::lower_edge(int bin) {
  return edges().e[static_cast<std::size_t>(std::clamp(bin, 1, kBins + 1))];
}

int LatencyHistogram::bin_of(std::int64_t ns) {
  if (ns < 1) return 0;
  const double v = static_cast<double>(ns);
  const auto& e = edges().e;
  if (v >= e[kBins + 1]) return kBins + 1;
  int b = 1 + static_cast<int>(std::floor(std::log10(v) * kBinsPerDecade));
  b = std::clamp(b, 1, kBins);
  // log10's rounding may put a value next to an edge one bin off: the edges decide
  while (b > 1 && v < e[static_cast<std::size_t>(b)]) --b;
  while (b < kBins && v >= e[static_cast<std::size_t>(b + 1)]) ++b;
  return b;
}

void LatencyHistogram::record(std::int64_t ns) {
  ++bins_[static_cast<std::size_t>(bin_of(ns))];
  ++count_;
  min_ = std::min(min_, ns);
  max_ = std::max(max_, ns);
  sum_ += ns;
}

void LatencyHistogram::clear() { *this = LatencyHistogram(); }

double LatencyHistogram::percentile(double q) const {
  if (count_ == 0) return 0.0;
  if (q >= 1.0) return static_cast<double>(max_);
  if (q <= 0.0) return static_cast<double>(min_);
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  int bin = 0;
  for (; bin <= kBins + 1; ++bin) {
    seen += bins_[static_cast<std::size_t>(bin)];
    if (seen >= rank) break;
  }
  double value;
  if (bin == 0) {
    value = static_cast<double>(min_);  // below 1 ns: the minimum is the best the bins know
  } else if (bin == kBins + 1) {
    value = static_cast<double>(max_);
  } else {
    value = std::sqrt(lower_edge(bin) * lower_edge(bin + 1));
  }
  return std::clamp(value, static_cast<double>(min_), static_cast<double>(max_));
}

}  // namespace mvdc
