#include "design/design_outputs.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "design/design_evaluator.h"
#include "runner/atomic_file.h"
#include "runner/plot.h"
#include "scenario/expectations.h"
#include "studies/pass_rate.h"

namespace mvdc::design {

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("-"); }

std::string values_text(const DesignSpec& spec, const std::vector<std::string>& values) {
  std::string out;
  for (std::size_t p = 0; p < spec.parameters.size() && p < values.size(); ++p)
    out += fmt::format("{}{} = {}", p ? ", " : "", spec.parameters[p].name, values[p]);
  return out;
}

std::string conditions_text(const DesignSpec& spec) {
  std::string out;
  for (const auto& c : spec.conditions) out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", c.name, c.nominal);
  return out;
}

// a requirement in the report: `CONDITION`, or NAME (`CONDITION`) when it has a name of its own
std::string requirement_label(const DesignRequirement& r) {
  const std::string& text = r.condition.text();
  return r.name.empty() || r.name == text ? fmt::format("`{}`", text) : fmt::format("{} (`{}`)", r.name, text);
}

// a gnuplot single-quoted string's text
std::string gp(std::string text) {
  for (std::size_t k = text.find('\''); k != std::string::npos; k = text.find('\'', k + 2)) text.insert(k, "'");
  return text;
}

bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

double index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<double>(it - names.begin());
}

double lowest_wilson(const DesignSpec& spec, const Candidate& c) {
  double low = 1.0;
  for (std::size_t r = 0; r < spec.requirements.size(); ++r)
    low = std::min(low, sim::wilson_interval(c.passed[r], c.samples).low);
  return low;
}

// the requirement table of a point's samples
std::string rates_table(const DesignSpec& spec, const Candidate& c) {
  std::string out = "| # | requirement | passed | rate | Wilson 95 % | required |\n|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < spec.requirements.size(); ++r) {
    const sim::WilsonInterval w = sim::wilson_interval(c.passed[r], c.samples);
    out += fmt::format("| {} | {} | {} of {} | {} | [{}, {}] | {} |\n", r + 1, requirement_label(spec.requirements[r]),
                       c.passed[r], c.samples,
                       num(c.samples ? static_cast<double>(c.passed[r]) / static_cast<double>(c.samples) : NAN),
                       num(w.low), num(w.high), spec.requirements[r].probability);
  }
  return out;
}

}  // namespace

std::string condition_at(const Expression& condition, const DesignSpec& spec, const std::vector<std::string>& values,
                         const std::vector<std::string>& conditions) {
  const std::string& text = condition.text();
  auto replacement = [&](const std::string& name) -> std::optional<std::string> {
    std::string value;
    for (std::size_t p = 0; p < spec.parameters.size(); ++p)
      if (spec.parameters[p].name == name) value = values[p];
    for (std::size_t i = 0; i < spec.conditions.size(); ++i)
      if (spec.conditions[i].name == name) value = conditions[i];
    if (value.empty()) return std::nullopt;
    const double v = named_value(value);
    if (std::isnan(v)) return value;
    const std::string shown = value == "true" || value == "false" ? fmt::format("{}", v) : value;
    return shown.front() == '-' ? "(" + shown + ")" : shown;
  };
  // the spans to replace: by each reference's mark on the text's line, else by whole-word search
  std::vector<std::pair<std::size_t, std::size_t>> spans;  // (offset, length)
  std::vector<std::string> with;
  const SourceMark& start = condition.source().start;
  std::size_t search_from = 0;
  for (const ExpressionReference& ref : condition.references()) {
    if (ref.in_window) continue;
    const auto value = replacement(ref.name);
    if (!value) continue;
    std::size_t offset = std::string::npos;
    if (start.line > 0 && ref.mark.line == start.line && ref.mark.column >= start.column) {
      const auto o = static_cast<std::size_t>(ref.mark.column - start.column);
      if (text.compare(o, ref.name.size(), ref.name) == 0) offset = o;
    }
    for (std::size_t o = text.find(ref.name, search_from); offset == std::string::npos && o != std::string::npos;
         o = text.find(ref.name, o + 1)) {
      const bool before = o == 0 || !identifier_char(text[o - 1]);
      const bool after = o + ref.name.size() >= text.size() || !identifier_char(text[o + ref.name.size()]);
      if (before && after) offset = o;
    }
    if (offset == std::string::npos) continue;
    search_from = offset + ref.name.size();
    spans.emplace_back(offset, ref.name.size());
    with.push_back(*value);
  }
  std::string out = text;
  for (std::size_t k = spans.size(); k-- > 0;) out.replace(spans[k].first, spans[k].second, with[k]);
  return out;
}

std::string design_yaml(const FinishedDesign& d, const std::string& effective_yaml) {
  namespace fs = std::filesystem;
  const DesignSpec& spec = *d.spec;
  const Candidate& c = (*d.candidates)[static_cast<std::size_t>(d.chosen)];
  std::string header = fmt::format("# mvdc design {} (seed {}): point {} of {}, {}\n", spec.file, d.seed, c.point,
                                   d.candidates->size(), values_text(spec, c.values));
  if (!spec.conditions.empty()) header += fmt::format("# at the nominal conditions {}\n", conditions_text(spec));
  header += fmt::format("# objective: {} {} = {:.9g}\n", spec.objective.minimize ? "minimize" : "maximize",
                        spec.objective.expression.text(), c.objective);
  for (std::size_t r = 0; r < spec.requirements.size(); ++r) {
    const sim::WilsonInterval w = sim::wilson_interval(c.passed[r], c.samples);
    header += fmt::format("# requirement {}: {}: passed {} of {} samples, Wilson 95 % [{:.4g}, {:.4g}] >= {}\n", r + 1,
                          spec.requirements[r].condition.text(), c.passed[r], c.samples, w.low, w.high,
                          spec.requirements[r].probability);
  }
  YAML::Node root = YAML::Load(effective_yaml);
  // a robot file named relative to the scenario: made absolute, so that the file runs from its folder
  if (YAML::Node robot = root["robot"]; robot.IsMap() && robot["urdf"] && robot["urdf"].IsScalar()) {
    const fs::path urdf(robot["urdf"].Scalar());
    if (urdf.is_relative())
      robot["urdf"] = (fs::absolute(fs::path(spec.scenario).parent_path()) / urdf).lexically_normal().string();
  }
  YAML::Node expect(YAML::NodeType::Sequence);
  const std::vector<std::string> nominal = nominal_conditions(spec);
  for (const DesignRequirement& r : spec.requirements)
    expect.push_back(condition_at(r.condition, spec, c.values, nominal));
  root["expect"] = expect;
  YAML::Emitter e;
  e << root;
  return header + e.c_str() + "\n";
}

namespace {

// The title, the grid, the conditions, the requirements and the objective.
std::string report_header(const FinishedDesign& d) {
  const DesignSpec& spec = *d.spec;
  const std::vector<Candidate>& rows = *d.candidates;
  std::string out;
  out = fmt::format("# mvdc design {}\n\n", spec.file);
  out += fmt::format("Scenario `{}`{}, seed {}: {} points (", spec.scenario,
                     spec.case_name.empty() ? std::string() : fmt::format(", case `{}`", spec.case_name), d.seed,
                     rows.size());
  for (std::size_t p = 0; p < spec.parameters.size(); ++p)
    out += fmt::format("{}{} {}", p ? " x " : "", spec.parameters[p].values().size(), spec.parameters[p].name);
  out += ").\n";
  if (!spec.conditions.empty()) {
    out += "\n| condition | path | distribution | nominal |\n|---|---|---|---|\n";
    for (const auto& c : spec.conditions) {
      const std::string& t = c.distribution.text;
      out += fmt::format("| {} | {} | {} | {} |\n", c.name, c.distribution.path,
                         t.substr(std::min(t.size(), t.find('=') + 1)), c.nominal);
    }
  }
  out += "\n| # | requirement | probability |\n|---|---|---|\n";
  for (std::size_t r = 0; r < spec.requirements.size(); ++r)
    out += fmt::format("| {} | {} | {} |\n", r + 1, requirement_label(spec.requirements[r]),
                       spec.requirements[r].probability);
  out += fmt::format("\nObjective: {} `{}`.\n", spec.objective.minimize ? "minimize" : "maximize",
                     spec.objective.expression.text());
  return out;
}

// How many points ended at each stage, and what the design cost.
std::string report_stages(const FinishedDesign& d) {
  const DesignSpec& spec = *d.spec;
  const std::vector<Candidate>& rows = *d.candidates;
  std::string out;
  long stages[5] = {0, 0, 0, 0, 0};
  long samples = 0;
  for (const Candidate& c : rows) {
    ++stages[static_cast<int>(c.stage)];
    samples += c.samples;
  }
  out += "\n## Stages\n\n| stage | points |\n|---|---|\n";
  for (Stage s : {Stage::kScreenedOut, Stage::kNominalFailed, Stage::kRejected, Stage::kUndecided, Stage::kCertified})
    out += fmt::format("| {} | {} |\n", stage_name(s), stages[static_cast<int>(s)]);
  out += fmt::format(
      "\n{} simulations and {} analyses ({} Monte Carlo samples of the grid; certification in batches of "
      "{}, at most {} per point).\n",
      d.runs, d.analyses, samples, spec.batch, spec.max_samples);
  return out;
}

// No design: the requirement that ended the most points, and each one's count.
std::string report_no_design(const FinishedDesign& d) {
  const DesignSpec& spec = *d.spec;
  const std::vector<Candidate>& rows = *d.candidates;
  std::string out;
  out += "\n## Result\n\n**No point meets the requirements.**";
  std::vector<long> ended(spec.requirements.size(), 0);
  long other = 0;
  for (const Candidate& c : rows) {
    if (c.failed_requirement >= 0) ++ended[static_cast<std::size_t>(c.failed_requirement)];
    else ++other;
  }
  const auto most = std::max_element(ended.begin(), ended.end());
  if (most != ended.end() && *most > 0) {
    const auto r = static_cast<std::size_t>(most - ended.begin());
    out += fmt::format(" The requirement that ended the most points: {} {} ({} of {} points).\n", r + 1,
                       requirement_label(spec.requirements[r]), *most, rows.size());
  } else {
    out += "\n";
  }
  out += "\n| # | requirement | points it ended |\n|---|---|---|\n";
  for (std::size_t r = 0; r < spec.requirements.size(); ++r)
    out += fmt::format("| {} | {} | {} |\n", r + 1, requirement_label(spec.requirements[r]), ended[r]);
  if (other > 0)
    out += fmt::format(
        "\n{} point{} ended without a failed requirement (undecided, or no objective: see the note "
        "in candidates.csv).\n",
        other, other == 1 ? "" : "s");
  return out;
}

// The design: its point, its nominal values beside the baseline's, its pass rates.
std::string report_design(const FinishedDesign& d) {
  const DesignSpec& spec = *d.spec;
  const std::vector<Candidate>& rows = *d.candidates;
  std::string out;
  const Candidate& c = rows[static_cast<std::size_t>(d.chosen)];
  out += fmt::format("\n## Design\n\nPoint {}: {}; objective `{}` = {:.9g} at the nominal conditions{}.\n", c.point,
                     values_text(spec, c.values), spec.objective.expression.text(), c.objective,
                     spec.conditions.empty() ? "" : " (" + conditions_text(spec) + ")");
  out += "\n| nominal value | design |" + std::string(d.baseline ? " baseline |" : "") + "\n|---|---|" +
         (d.baseline ? "---|" : "") + "\n";
  const auto analysis_names = sim::analysis_metric_names();
  const auto metric_names = sim::summary_metric_names();
  auto nominal_row = [&](const std::string& name, double mine, double theirs) {
    if (!std::isfinite(mine) && !(d.baseline && std::isfinite(theirs))) return;
    out += fmt::format("| {} | {} |{}\n", name, num(mine), d.baseline ? fmt::format(" {} |", num(theirs)) : "");
  };
  for (std::size_t k = 0; k < analysis_names.size(); ++k)
    nominal_row(analysis_names[k], c.analysis[k], d.baseline ? d.baseline->analysis[k] : NAN);
  for (std::size_t k = 0; k < metric_names.size(); ++k)
    nominal_row(metric_names[k], c.metrics[k], d.baseline ? d.baseline->metrics[k] : NAN);
  out += fmt::format("\nPass rates over {} samples:\n\n", c.samples) + rates_table(spec, c);
  return out;
}

// The baseline at the nominal conditions, and beside the design on the same samples.
std::string report_baseline(const FinishedDesign& d) {
  const DesignSpec& spec = *d.spec;
  std::string out;
  if (d.baseline) {
    const Candidate& b = *d.baseline;
    out += fmt::format("\n## Baseline\n\n{}: at the nominal conditions {}{}.\n", values_text(spec, b.values),
                       b.failed_requirement >= 0
                           ? fmt::format("fails requirement {} ({})", b.failed_requirement + 1, b.note)
                           : std::string("meets every requirement"),
                       std::isfinite(b.objective)       ? fmt::format(", objective {}", num(b.objective))
                       : b.stage == Stage::kScreenedOut ? std::string(" (not simulated)")
                                                        : std::string(", no objective"));
  }
  if (d.comparison) {
    const Comparison& m = *d.comparison;
    out += fmt::format("\nThe design and the baseline on the same {} samples (0 to {}):\n\n", m.samples, m.samples - 1);
    out += "| # | requirement | design passed | baseline passed |\n|---|---|---|---|\n";
    for (std::size_t r = 0; r < spec.requirements.size(); ++r)
      out += fmt::format("| {} | {} | {} | {} |\n", r + 1, requirement_label(spec.requirements[r]), m.chosen_passed[r],
                         m.baseline_passed[r]);
    out += fmt::format("\nThe baseline meets every requirement on {} of the {} samples", m.baseline_ok, m.samples);
    if (m.both_measured > 0)
      out += fmt::format(
          "; over the {} of them where both have an objective, the mean `{}` is {} for the design and "
          "{} for the baseline.\n",
          m.both_measured, spec.objective.expression.text(), num(m.chosen_mean), num(m.baseline_mean));
    else out += ".\n";
  }
  return out;
}

// The best certified points.
std::string report_certified(const FinishedDesign& d) {
  const DesignSpec& spec = *d.spec;
  const std::vector<Candidate>& rows = *d.candidates;
  std::string out;
  std::vector<const Candidate*> certified;
  for (const Candidate& c : rows)
    if (c.stage == Stage::kCertified) certified.push_back(&c);
  std::stable_sort(certified.begin(), certified.end(), [&](const Candidate* a, const Candidate* b) {
    return spec.objective.minimize ? a->objective < b->objective : a->objective > b->objective;
  });
  if (!certified.empty()) {
    out += fmt::format("\n## Certified points ({} best of {})\n\n| point |",
                       std::min<std::size_t>(10, certified.size()), certified.size());
    for (const auto& p : spec.parameters) out += fmt::format(" {} |", p.name);
    out += " objective | samples | lowest Wilson low |\n|---|";
    for (std::size_t p = 0; p < spec.parameters.size(); ++p) out += "---|";
    out += "---|---|---|\n";
    for (std::size_t k = 0; k < certified.size() && k < 10; ++k) {
      const Candidate& c = *certified[k];
      out += fmt::format("| {} |", c.point);
      for (const auto& v : c.values) out += fmt::format(" {} |", v);
      out += fmt::format(" {} | {} | {} |\n", num(c.objective), c.samples, num(lowest_wilson(spec, c)));
    }
  }
  return out;
}

}  // namespace

std::string design_report(const FinishedDesign& d) {
  std::string out = report_header(d) + report_stages(d);
  out += d.chosen < 0 ? report_no_design(d) : report_design(d);
  return out + report_baseline(d) + report_certified(d);
}

bool draw_pareto(const FinishedDesign& d, const std::string& png, std::string& note) {
  namespace fs = std::filesystem;
  if (!sim::gnuplot_available()) {
    note = "gnuplot is not installed (apt-get install gnuplot-nox); no pareto.png";
    return false;
  }
  const DesignSpec& spec = *d.spec;
  const auto margin_at = static_cast<std::size_t>(index_of(sim::analysis_metric_names(), "delay_margin_s"));
  std::string data[5], marks;
  long drawn = 0;
  auto point_line = [&](const Candidate& c) -> std::string {
    const double x = c.analysis[margin_at] * 1e3;
    if (!std::isfinite(x) || !std::isfinite(c.objective)) return {};
    return fmt::format("{:.9g} {:.9g}\n", x, c.objective);
  };
  for (const Candidate& c : *d.candidates) {
    const std::string line = point_line(c);
    if (line.empty()) continue;
    data[static_cast<int>(c.stage)] += line;
    ++drawn;
  }
  if (drawn == 0) {
    note = "no point has both a nominal delay margin and an objective: no pareto.png";
    return false;
  }
  const std::string base = fmt::format("{}.tmp-{}", png, ::getpid());
  std::vector<std::string> files;
  const char* colours[5] = {"gray60", "orange", "red", "dark-violet", "dark-green"};
  const int types[5] = {1, 2, 6, 4, 7};
  std::string plot;
  for (int s = 0; s < 5; ++s) {
    if (data[s].empty()) continue;
    const std::string file = fmt::format("{}.{}", base, s);
    write_file_atomically(file, data[s]);
    files.push_back(file);
    plot += fmt::format("{}'{}' using 1:2 with points pt {} ps 1.2 lc '{}' title '{}'", plot.empty() ? "" : ", ", file,
                        types[s], colours[s], stage_name(static_cast<Stage>(s)));
  }
  auto mark = [&](const Candidate& c, const std::string& title, int type, const char* colour, int k) {
    const std::string line = point_line(c);
    if (line.empty()) return;
    const std::string file = fmt::format("{}.m{}", base, k);
    write_file_atomically(file, line);
    files.push_back(file);
    plot +=
        fmt::format(", '{}' using 1:2 with points pt {} ps 3 lw 2 lc '{}' title '{}'", file, type, colour, gp(title));
  };
  if (d.chosen >= 0) {
    const Candidate& c = (*d.candidates)[static_cast<std::size_t>(d.chosen)];
    mark(c, "chosen: " + values_text(spec, c.values), 3, "black", 0);
  }
  if (d.baseline) mark(*d.baseline, "baseline: " + values_text(spec, d.baseline->values), 12, "blue", 1);
  std::string script = "set terminal pngcairo noenhanced size 900,640 font 'Sans,10'\nset output out\nset grid\n";
  script += fmt::format("set title '{}: nominal delay margin against the objective'\n",
                        gp(fs::path(spec.file).filename().string()));
  script += fmt::format("set xlabel 'nominal delay margin (ms)'\nset ylabel '{} {}'\n",
                        spec.objective.minimize ? "minimize" : "maximize", gp(spec.objective.expression.text()));
  script += "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nset key top right box opaque\n";
  script += "plot " + plot + "\n";
  const bool ok = sim::plot_with_gnuplot(script, png, note, files);
  std::error_code ec;
  for (const auto& f : files) fs::remove(f, ec);
  return ok;
}

}  // namespace mvdc::design
