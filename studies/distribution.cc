#include "studies/distribution.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "framework/diagnostics.h"

namespace mvdc::sim {

namespace {

ConfigError dist_error(const std::string& argument, const std::string& path, const std::string& message) {
  return ConfigError(
      {Diagnostic{SourceMark{std::make_shared<const std::string>("--dist " + argument), 1, 1}, path, message}});
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// splits "a,b,[c,d]" at top-level commas
std::vector<std::string> split_arguments(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  out.push_back(current);
  for (auto& s : out) {
    const auto first = s.find_first_not_of(' ');
    const auto last = s.find_last_not_of(' ');
    s = first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  }
  return out;
}

constexpr double kMaxGridIntervals = 1e9;   // uniform step=: at most this many steps from a to b
constexpr double kMinTruncatedMass = 1e-3;  // min=, max=: the least probability [min, max] may hold
constexpr int kMaxRedraws = 100000;         // (1 - 1e-3)^1e5 = e^-100: a truncated draw always lands

// P(min <= X <= max) of a normal or lognormal distribution
double truncated_mass(const Distribution& d) {
  const bool log = d.kind == Distribution::Kind::kLogNormal;
  const auto cdf = [&](double x) {
    if (log) {
      if (!(x > 0.0)) return 0.0;
      x = std::log(x);
    }
    return 0.5 * std::erfc(-(x - d.a) / (d.b * M_SQRT2));
  };
  return (std::isfinite(d.max) ? cdf(d.max) : 1.0) - (std::isfinite(d.min) ? cdf(d.min) : 0.0);
}

}  // namespace

Distribution parse_distribution(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  const std::size_t open = argument.find('(', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || eq == 0 || open == std::string::npos || argument.back() != ')') {
    throw dist_error(argument, "",
                     "expected PATH=NAME(ARGS) with NAME uniform, loguniform, normal, lognormal or choice, "
                     "e.g. environment.objects.workpiece.stiffness=loguniform(1e4,1e5)");
  }
  Distribution d;
  d.path = argument.substr(0, eq);
  d.text = argument;
  const std::string name = argument.substr(eq + 1, open - eq - 1);
  const std::vector<std::string> args = split_arguments(argument.substr(open + 1, argument.size() - open - 2));
  if (name == "choice") {
    d.kind = Distribution::Kind::kChoice;
    for (const auto& a : args) {
      if (a.empty()) throw dist_error(argument, d.path, "choice(v1,v2,...): empty value in the list");
    }
    d.choices = args;
    return d;
  }
  if (name == "uniform") d.kind = Distribution::Kind::kUniform;
  else if (name == "loguniform") d.kind = Distribution::Kind::kLogUniform;
  else if (name == "normal") d.kind = Distribution::Kind::kNormal;
  else if (name == "lognormal") d.kind = Distribution::Kind::kLogNormal;
  else
    throw dist_error(
        argument, d.path,
        fmt::format("unknown distribution '{}': expected uniform, loguniform, normal, lognormal or choice", name));
  const bool range = d.kind == Distribution::Kind::kUniform || d.kind == Distribution::Kind::kLogUniform;
  const std::string usage = fmt::format("{}({})", name, range ? "a,b" : "mu,sigma");
  // the numbers, then NAME=VALUE options
  std::vector<std::string> numbers, options;
  for (const auto& a : args) (a.find('=') == std::string::npos ? numbers : options).push_back(a);
  if (numbers.size() != 2)
    throw dist_error(argument, d.path, fmt::format("{}: expected 2 numbers, found {}", usage, numbers.size()));
  const auto number = [&](const std::string& text, const std::string& shown) {
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(x))
      throw dist_error(argument, d.path, fmt::format("{}: '{}' is not a finite number", usage, shown));
    return x;
  };
  d.a = number(numbers[0], numbers[0]);
  d.b = number(numbers[1], numbers[1]);
  const char* allowed = d.kind == Distribution::Kind::kUniform      ? "step="
                        : d.kind == Distribution::Kind::kLogUniform ? nullptr
                                                                    : "min= or max=";
  for (const auto& option : options) {
    const std::size_t eq_at = option.find('=');
    const std::string key = option.substr(0, eq_at);
    const bool known = d.kind == Distribution::Kind::kUniform      ? key == "step"
                       : d.kind == Distribution::Kind::kLogUniform ? false
                                                                   : key == "min" || key == "max";
    if (!known) {
      throw dist_error(argument, d.path,
                       allowed ? fmt::format("{}: unknown option '{}': expected {}", usage, key, allowed)
                               : fmt::format("{}: takes no options, found '{}'", usage, key));
    }
    const double x = number(option.substr(eq_at + 1), option);
    (key == "step" ? d.step : key == "min" ? d.min : d.max) = x;
  }
  if (range && !(d.a < d.b))
    throw dist_error(argument, d.path, fmt::format("{}: needs a < b, found a = {}, b = {}", usage, d.a, d.b));
  if (d.kind == Distribution::Kind::kLogUniform && !(d.a > 0.0)) {
    throw dist_error(argument, d.path, fmt::format("{}: needs 0 < a, found a = {}", usage, d.a));
  }
  if (!range && !(d.b > 0.0))
    throw dist_error(argument, d.path, fmt::format("{}: needs sigma > 0, found {}", usage, d.b));
  if (d.kind == Distribution::Kind::kUniform && !options.empty()) {
    if (!(d.step > 0.0))
      throw dist_error(argument, d.path, fmt::format("{}: needs step > 0, found step = {}", usage, d.step));
    const double intervals = (d.b - d.a) / d.step;
    const double whole = std::round(intervals);
    if (whole < 1.0 || whole > kMaxGridIntervals || std::abs(intervals - whole) > 1e-9 * std::max(1.0, whole)) {
      throw dist_error(
          argument, d.path,
          fmt::format("{}: b - a = {:g} must be a whole number (1 to {:g}) of step = {}, found {:.9g} steps", usage,
                      d.b - d.a, kMaxGridIntervals, d.step, intervals));
    }
  }
  if (!range && (std::isfinite(d.min) || std::isfinite(d.max))) {
    if (!(d.min < d.max))
      throw dist_error(argument, d.path,
                       fmt::format("{}: needs min < max, found min = {}, max = {}", usage, d.min, d.max));
    const double mass = truncated_mass(d);
    if (!(mass >= kMinTruncatedMass)) {
      throw dist_error(argument, d.path,
                       fmt::format("{}: [min, max] holds {:.3g} of the distribution: at least {:g} is needed (a draw "
                                   "is redrawn until it falls inside)",
                                   usage, mass, kMinTruncatedMass));
    }
  }
  return d;
}

double uniform01(std::uint64_t seed, std::uint64_t sample, std::uint64_t stream) {
  const std::uint64_t x = splitmix64(splitmix64(splitmix64(seed) ^ sample) ^ stream);
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

std::string draw(const Distribution& d, std::uint64_t seed, std::uint64_t sample, std::uint64_t index) {
  // two independent uniforms per distribution (streams 2i and 2i + 1); the second is used by the
  // normal draws (Box-Muller)
  const double u1 = uniform01(seed, sample, 2 * index);
  // attempt k of a truncated draw takes its uniforms from streams k * 2^32 + 2i, + 1 (attempt 0
  // is the untruncated draw: a truncated distribution draws the same value wherever that is inside)
  auto standard_normal = [&](std::uint64_t attempt) {
    const std::uint64_t stream = (attempt << 32) + 2 * index;
    const double v1 = attempt == 0 ? u1 : uniform01(seed, sample, stream);
    const double v2 = uniform01(seed, sample, stream + 1);
    return std::sqrt(-2.0 * std::log(1.0 - v1)) * std::cos(2.0 * M_PI * v2);
  };
  auto truncated = [&](auto value_of) {
    double x = value_of(standard_normal(0));
    for (int attempt = 1; !(x >= d.min && x <= d.max) && attempt < kMaxRedraws; ++attempt)
      x = value_of(standard_normal(static_cast<std::uint64_t>(attempt)));
    return std::clamp(x, d.min, d.max);
  };
  switch (d.kind) {
    case Distribution::Kind::kUniform: {
      if (d.step == 0.0) return fmt::format("{}", d.a + (d.b - d.a) * u1);
      // one of the n + 1 grid values, each as its shortest decimal at 15 digits (0.005 + 7 * 0.001 = 0.012)
      const double n = std::round((d.b - d.a) / d.step);
      const double k = std::min(n, std::floor(u1 * (n + 1.0)));
      const double value = std::strtod(fmt::format("{:.15g}", d.a + k * d.step).c_str(), nullptr);
      return fmt::format("{}", value);
    }
    case Distribution::Kind::kLogUniform:
      return fmt::format("{}", std::exp(std::log(d.a) + (std::log(d.b) - std::log(d.a)) * u1));
    case Distribution::Kind::kNormal: return fmt::format("{}", truncated([&](double z) { return d.a + d.b * z; }));
    case Distribution::Kind::kLogNormal:
      return fmt::format("{}", truncated([&](double z) { return std::exp(d.a + d.b * z); }));
    case Distribution::Kind::kChoice: {
      const auto n = d.choices.size();
      return d.choices[std::min(n - 1, static_cast<std::size_t>(u1 * static_cast<double>(n)))];
    }
  }
  return {};
}

}  // namespace mvdc::sim
