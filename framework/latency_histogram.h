// A fixed log-scale histogram of durations (ns) for a real-time loop's wake-up latency and step
// time: 1 ns .. 1 s in kBinsPerDecade bins per decade, plus an underflow bin (< 1 ns, negatives
// included) and an overflow bin (>= 1 s). The storage is a member array: record() never
// allocates, locks or does I/O. The count, the minimum, the maximum and the sum are exact; a
// percentile is read from the bins: the true sample quantile lies in the bin returned, so the
// estimate (the bin's geometric centre, clipped to [min, max]) is within kResolution of it
// (relative), or exact when clipped.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

namespace mvdc {

class LatencyHistogram {
 public:
  static constexpr int kBinsPerDecade = 100;
  static constexpr int kDecades = 9;  ///< 1 ns .. 1 s
  static constexpr int kBins = kBinsPerDecade * kDecades;
  /// Relative half-width of a bin around its geometric centre: 10^(1 / (2 kBinsPerDecade)) - 1
  /// (1.16 %), the error bound of percentile() for a value in 1 ns .. 1 s.
  static const double kResolution;

  LatencyHistogram();
  /// One sample, ns. Real-time: no allocation, no lock, no I/O (a log10 and a few compares).
  void record(std::int64_t ns);
  void clear();

  std::uint64_t count() const { return count_; }
  std::int64_t min() const { return count_ ? min_ : 0; }  ///< ns, exact (0 when empty)
  std::int64_t max() const { return count_ ? max_ : 0; }  ///< ns, exact (0 when empty)
  double mean() const { return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0; }  ///< ns
  /// The q-quantile (0 <= q <= 1), ns: the value of rank ceil(q count) (at least 1) read from its
  /// bin; q = 1 gives max() exactly, q = 0 min(). 0 when empty.
  double percentile(double q) const;

  /// Bin i of 0 .. kBins + 1: 0 is the underflow, kBins + 1 the overflow, bin b in 1 .. kBins
  /// holds [lower_edge(b), lower_edge(b + 1)) ns.
  std::uint64_t bin_count(int i) const { return bins_[static_cast<std::size_t>(i)]; }
  static double lower_edge(int bin);  ///< ns: 10^((bin - 1) / kBinsPerDecade) for 1 .. kBins + 1
  static int bin_of(std::int64_t ns);

 private:
  std::array<std::uint64_t, kBins + 2> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t max_ = std::numeric_limits<std::int64_t>::min();
  std::int64_t sum_ = 0;  ///< ns: overflows only after 292 years of samples
};

}  // namespace mvdc
