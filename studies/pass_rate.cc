#include "studies/pass_rate.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace mvdc::sim {

namespace {

// one CSV line into fields; "..." quotes a field with commas (as sweep_summary_csv writes them)
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

}  // namespace

WilsonInterval wilson_interval(long passed, long runs, double z) {
  if (runs <= 0) return {};
  const double n = static_cast<double>(runs), p = static_cast<double>(passed) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string pass_rate_csv(const std::string& summary_csv, std::size_t params) {
  std::istringstream in(summary_csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  if (header.size() < 3 + params || header.back() != "pass")
    throw std::runtime_error("the summary table has no 'pass' column");
  struct Group {
    std::string key;
    long passed = 0, runs = 0;
  };
  std::vector<Group> groups;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != header.size())
      throw std::runtime_error(
          fmt::format("summary row '{}' has {} columns, the header {}", line, f.size(), header.size()));
    std::string key = f[1];
    for (std::size_t p = 0; p < params; ++p) key += "," + f[2 + p];
    if (groups.empty() || groups.back().key != key) groups.push_back({key});
    groups.back().runs += 1;
    groups.back().passed += f.back() == "1" ? 1 : 0;
  }
  std::string out = "case";
  for (std::size_t p = 0; p < params; ++p) out += "," + header[2 + p];
  out += ",passed,runs,pass_rate,wilson_low,wilson_high\n";
  for (const Group& g : groups) {
    const WilsonInterval w = wilson_interval(g.passed, g.runs);
    out += fmt::format("{},{},{},{:.4f},{:.4f},{:.4f}\n", g.key, g.passed, g.runs,
                       static_cast<double>(g.passed) / static_cast<double>(g.runs), w.low, w.high);
  }
  return out;
}

std::string pass_rate_text(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> f = split_csv_line(line);
    // the last five columns: passed, runs, rate, low, high
    std::string key;
    for (std::size_t i = 0; i + 5 < f.size(); ++i) key += (i ? " " : "") + f[i];
    if (out.empty()) {
      out += fmt::format("{:<32} {:>8} {:>10} {:>20}\n", key, "passed", "pass rate", "Wilson 95 %");
      continue;
    }
    const std::size_t n = f.size();
    out += fmt::format("{:<32} {:>8} {:>10} {:>20}\n", key, f[n - 5] + "/" + f[n - 4], f[n - 3],
                       "[" + f[n - 2] + ", " + f[n - 1] + "]");
  }
  return out;
}

}  // namespace mvdc::sim
