#include "design/design_table.h"

#include <cmath>
#include <cstdlib>
#include <memory>

#include <fmt/format.h>

#include "framework/diagnostics.h"
#include "scenario/expectations.h"
#include "studies/pass_rate.h"

namespace mvdc::design {

namespace {

std::string field(std::string v) {
  for (char& c : v)
    if (c == '\n' || c == '\r') c = ' ';
  if (v.find_first_of(",\"") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// as summary.csv: 9 significant digits, empty without a value
std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(); }

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> candidates_columns(const DesignSpec& spec) {
  std::vector<std::string> out{"point"};
  for (const auto& p : spec.parameters) out.push_back(p.name);
  out.emplace_back("stage");
  for (const auto& n : sim::analysis_metric_names()) out.push_back(n);
  for (const auto& n : sim::summary_metric_names()) out.push_back(n);
  out.emplace_back("objective");
  const std::size_t k = spec.requirements.size();
  for (std::size_t r = 1; r <= k; ++r) out.push_back(fmt::format("nominal.{}", r));
  out.emplace_back("samples");
  for (std::size_t r = 1; r <= k; ++r)
    for (const char* column : {"passed", "rate", "wilson_low", "wilson_high"})
      out.push_back(fmt::format("{}.{}", column, r));
  out.emplace_back("failed_requirement");
  out.emplace_back("note");
  return out;
}

std::string candidates_header(const DesignSpec& spec) {
  std::string out;
  for (const std::string& column : candidates_columns(spec)) out += (out.empty() ? "" : ",") + field(column);
  return out + "\n";
}

std::string candidates_csv(const DesignSpec& spec, const std::vector<Candidate>& candidates, bool header) {
  std::string out = header ? candidates_header(spec) : std::string();
  for (const Candidate& c : candidates) {
    out += std::to_string(c.point);
    for (const auto& v : c.values) out += "," + field(v);
    out += std::string(",") + stage_name(c.stage);
    for (double v : c.analysis) out += "," + number(v);
    for (double v : c.metrics) out += "," + number(v);
    out += "," + number(c.objective);
    for (int pass : c.nominal_pass) out += pass < 0 ? std::string(",") : fmt::format(",{}", pass);
    out += fmt::format(",{}", c.samples);
    for (long passed : c.passed) {
      if (c.samples == 0) {
        out += ",,,,";
        continue;
      }
      const sim::WilsonInterval w = sim::wilson_interval(passed, c.samples);
      out += fmt::format(",{},{},{},{}", passed, number(static_cast<double>(passed) / static_cast<double>(c.samples)),
                         number(w.low), number(w.high));
    }
    out += c.failed_requirement < 0 ? std::string(",") : fmt::format(",{}", c.failed_requirement + 1);
    out += "," + field(c.note) + "\n";
  }
  return out;
}

std::vector<Candidate> parse_candidates_csv(const DesignSpec& spec, const std::string& text, const std::string& file) {
  const auto file_name = std::make_shared<const std::string>(file);
  auto fail = [&](int line, const std::string& message) {
    throw ConfigError({Diagnostic{SourceMark{file_name, line, 1}, "", message}});
  };
  const std::string header = candidates_header(spec);
  if (text.compare(0, header.size(), header) != 0)
    fail(1, fmt::format("the header is not the one of {}'s candidates.csv: expected {}", spec.file,
                        header.substr(0, header.size() - 1)));
  const std::size_t analyses = sim::analysis_metric_names().size(), metrics = sim::summary_metric_names().size();
  const std::size_t params = spec.parameters.size(), requirements = spec.requirements.size();
  const std::size_t columns = 1 + params + 1 + analyses + metrics + 1 + requirements + 1 + 4 * requirements + 2;
  std::vector<Candidate> out;
  std::size_t at = header.size();
  int line = 1;
  auto to_number = [&](const std::string& s) {
    if (s.empty()) return std::nan("");
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) fail(line, fmt::format("'{}' is not a number", s));
    return v;
  };
  auto to_long = [&](const std::string& s) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size()) fail(line, fmt::format("'{}' is not a whole number", s));
    return v;
  };
  while (at < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', at);
    const std::string row = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    at = end == std::string::npos ? text.size() : end + 1;
    const std::vector<std::string> f = split_csv(row);
    if (f.size() != columns) fail(line, fmt::format("{} fields, the header has {}", f.size(), columns));
    Candidate c;
    std::size_t i = 0;
    c.point = to_long(f[i++]);
    if (c.point != static_cast<long>(out.size()))
      fail(line, fmt::format("point '{}' where point {} belongs", f[0], out.size()));
    for (std::size_t p = 0; p < params; ++p) c.values.push_back(f[i++]);
    const std::string& stage = f[i++];
    bool known = false;
    for (Stage s :
         {Stage::kScreenedOut, Stage::kNominalFailed, Stage::kRejected, Stage::kUndecided, Stage::kCertified}) {
      if (stage == stage_name(s)) {
        c.stage = s;
        known = true;
      }
    }
    if (!known) fail(line, fmt::format("unknown stage '{}'", stage));
    for (std::size_t k = 0; k < analyses; ++k) c.analysis.push_back(to_number(f[i++]));
    for (std::size_t k = 0; k < metrics; ++k) c.metrics.push_back(to_number(f[i++]));
    c.objective = to_number(f[i++]);
    for (std::size_t r = 0; r < requirements; ++r) {
      const std::string& s = f[i++];
      c.nominal_pass.push_back(s.empty() ? -1 : static_cast<int>(to_long(s)));
    }
    c.samples = to_long(f[i++]);
    for (std::size_t r = 0; r < requirements; ++r) {
      c.passed.push_back(c.samples == 0 ? 0 : to_long(f[i]));
      i += 4;
    }
    const std::string& failed = f[i++];
    c.failed_requirement = failed.empty() ? -1 : static_cast<int>(to_long(failed)) - 1;
    c.note = f[i++];
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace mvdc::design
