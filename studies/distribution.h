// Monte Carlo draws for `mvdc sweep --sample N --seed S --dist PATH=uniform(a,b)`: one parameter
// distribution per --dist, drawn by a counter-based generator so that the value of run (sample,
// distribution) depends only on the seed and those two numbers — every shard of a job array, and
// every thread, draws exactly the samples one machine would.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace mvdc::sim {

struct Distribution {
  enum class Kind { kUniform, kLogUniform, kNormal, kLogNormal, kChoice } kind = Kind::kUniform;
  std::string path;                  ///< dotted key path, as for --set
  std::string text;                  ///< the argument as given, "PATH=uniform(a,b)"
  double a = 0.0, b = 0.0;           ///< uniform/loguniform: the range; normal/lognormal: mu, sigma
  std::vector<std::string> choices;  ///< choice: the YAML texts, drawn with equal probability
  /// normal/lognormal `min=`, `max=`: the draw truncated to [min, max] (redrawn until inside)
  double min = -HUGE_VAL, max = HUGE_VAL;
  double step = 0.0;  ///< uniform `step=`: the grid a, a + step, ..., b (0: continuous)
};

/// Parses "PATH=uniform(a,b)" (optionally "uniform(a,b,step=s)": one of the grid values a + k s,
/// equally likely), "PATH=loguniform(a,b)" (0 < a < b; log x uniform), "PATH=normal(mu,sigma)",
/// "PATH=lognormal(mu,sigma)" (log x normal; both optionally truncated: "normal(mu,sigma,min=x,max=y)")
/// or "PATH=choice(v1,v2,...)" (commas inside [] or {} do not split). Throws ConfigError with the
/// argument as the file name.
Distribution parse_distribution(const std::string& argument);

/// A uniform double in [0, 1) from (seed, sample, stream): SplitMix64 over the three numbers.
double uniform01(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream);

/// The value of distribution number `index` (0-based, in --dist order) for Monte Carlo sample
/// `sample` as YAML text (numbers in their shortest exact decimal form).
std::string draw(const Distribution& distribution, std::uint64_t seed, std::uint64_t sample, std::uint64_t index);

}  // namespace mvdc::sim
