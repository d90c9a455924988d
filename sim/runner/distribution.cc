#include "sim/runner/distribution.h"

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
  if (args.size() != 2)
    throw dist_error(argument, d.path, fmt::format("{}: expected 2 numbers, found {}", usage, args.size()));
  double v[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(args[static_cast<std::size_t>(i)].c_str(), &end);
    if (args[static_cast<std::size_t>(i)].empty() || *end != '\0' || !std::isfinite(v[i])) {
      throw dist_error(argument, d.path,
                       fmt::format("{}: '{}' is not a finite number", usage, args[static_cast<std::size_t>(i)]));
    }
  }
  d.a = v[0];
  d.b = v[1];
  if (range && !(d.a < d.b))
    throw dist_error(argument, d.path, fmt::format("{}: needs a < b, found a = {}, b = {}", usage, d.a, d.b));
  if (d.kind == Distribution::Kind::kLogUniform && !(d.a > 0.0)) {
    throw dist_error(argument, d.path, fmt::format("{}: needs 0 < a, found a = {}", usage, d.a));
  }
  if (!range && !(d.b > 0.0))
    throw dist_error(argument, d.path, fmt::format("{}: needs sigma > 0, found {}", usage, d.b));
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
  auto standard_normal = [&] {
    const double u2 = uniform01(seed, sample, 2 * index + 1);
    return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * M_PI * u2);
  };
  switch (d.kind) {
    case Distribution::Kind::kUniform: return fmt::format("{}", d.a + (d.b - d.a) * u1);
    case Distribution::Kind::kLogUniform:
      return fmt::format("{}", std::exp(std::log(d.a) + (std::log(d.b) - std::log(d.a)) * u1));
    case Distribution::Kind::kNormal: return fmt::format("{}", d.a + d.b * standard_normal());
    case Distribution::Kind::kLogNormal: return fmt::format("{}", std::exp(d.a + d.b * standard_normal()));
    case Distribution::Kind::kChoice: {
      const auto n = d.choices.size();
      return d.choices[std::min(n - 1, static_cast<std::size_t>(u1 * static_cast<double>(n)))];
    }
  }
  return {};
}

}  // namespace mvdc::sim
