// A design spec checked against its scenario (design/design_spec.h): the case, the `set:`,
// every parameter and condition path, the nominals, the expressions' names and windows.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "design/design_spec_parts.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/distribution.h"

namespace mvdc::design::detail {

namespace {

// One value the spec writes into the scenario at a path, and where the spec says it: the errors
// about it (located at a --set-like argument named `tag`) are moved there.
struct Assignment {
  std::string path;
  std::string value;              ///< YAML text (unused for a `set:` entry)
  Located at;                     ///< the spec's value that asks for it
  bool shown = false;             ///< messages start with "PATH = VALUE NOTE: "
  std::string note = {};          ///< after the value: which value of the spec it is
  std::string hint = {};          ///< after the message: what may help
  const Override* set = nullptr;  ///< a `set:` entry: the override the spec read (its value as parsed)
};

// Loads the case with the assignments applied in order; nullopt (errors in `d`) when it fails.
std::optional<sim::ScenarioCase> load_case(sim::ScenarioSource& source, const std::string& case_name,
                                           const std::vector<Assignment>& assignments, Diagnostics& d,
                                           std::set<std::string>* seen = nullptr) {
  sim::ScenarioOptions options;
  options.cases = {case_name};
  std::vector<std::string> tags;
  std::vector<Diagnostic> errors;  // the values' own, then the load's (the others still load)
  for (std::size_t i = 0; i < assignments.size(); ++i) {
    const Assignment& a = assignments[i];
    tags.push_back(fmt::format("design spec value {} ({})", i, a.at.path));
    try {
      if (a.set) {
        options.params.push_back(*a.set);
        options.params.back().mark.file = std::make_shared<const std::string>(tags.back());
      } else {
        options.params.push_back(parse_override(a.path, a.value, tags.back()));
      }
    } catch (const ConfigError& e) {
      errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  try {
    std::vector<sim::ScenarioCase> cases = source.load(options);
    if (errors.empty()) return std::move(cases.front());
  } catch (const ConfigError& e) {
    errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
  for (const Diagnostic& diag : errors) {
    const auto tag = diag.mark.file ? std::find(tags.begin(), tags.end(), *diag.mark.file) : tags.end();
    if (tag == tags.end()) {
      d.error(diag.mark, diag.path, diag.message);
      continue;
    }
    const Assignment& a = assignments[static_cast<std::size_t>(tag - tags.begin())];
    // the same refusal at another value (a path that does not exist) is said once
    if (seen && !seen->insert(a.at.path + '\n' + diag.message).second) continue;
    d.error(a.at.mark, a.at.path,
            a.shown ? fmt::format("{} = {}{}: {}", a.path, a.value, a.note, diag.message) + a.hint : diag.message);
  }
  return std::nullopt;
}

enum class Draw { kLow, kHigh, kSample };

const char* draw_note(Draw which) {
  return which == Draw::kLow ? " (the distribution's low end)" : which == Draw::kHigh ? " (its high end)" : " (a draw)";
}

// A value the law gives: an end of its range (none for an untruncated normal), or the draw of
// sample 0 (seed 1).
std::optional<std::string> draw_of(const sim::Distribution& law, Draw which, std::size_t index) {
  using Kind = sim::Distribution::Kind;
  if (which == Draw::kSample) return sim::draw(law, 1, 0, index);
  const bool low = which == Draw::kLow;
  switch (law.kind) {
    case Kind::kUniform:
    case Kind::kLogUniform: return number_text(low ? law.a : law.b);
    case Kind::kNormal:
    case Kind::kLogNormal: {
      const double end = low ? law.min : law.max;
      if (!std::isfinite(end)) return std::nullopt;
      return number_text(end);
    }
    case Kind::kChoice: return low ? law.choices.front() : law.choices.back();
  }
  return std::nullopt;
}

// The value at a dotted key path ("sensors.force.dead_time", "events[0].time") of a tree.
std::optional<YAML::Node> value_at(const YAML::Node& root, const std::string& path) {
  YAML::Node node = root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::size_t bracket = part.find('[');
    const std::string key = part.substr(0, bracket);
    const YAML::Node& here = node;
    if (!here.IsMap() || !here[key]) return std::nullopt;
    YAML::Node child = here[key];
    node.reset(child);
    for (std::size_t at = bracket; at != std::string::npos && at < part.size();) {
      const std::size_t close = part.find(']', at);
      if (close == std::string::npos) return std::nullopt;
      const std::size_t i = std::strtoul(part.substr(at + 1, close - at - 1).c_str(), nullptr, 10);
      const YAML::Node& list = node;
      if (!list.IsSequence() || i >= list.size()) return std::nullopt;
      YAML::Node element = list[i];
      node.reset(element);
      at = close + 1 < part.size() ? close + 1 : std::string::npos;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

std::optional<double> number_of(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  const std::string& s = node.Scalar();
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::nullopt;
  return x;
}

// The case designed for: `case:`, or the scenario's only one.
std::optional<std::string> choose_case(const DesignSpec& spec, const SpecMarks& marks,
                                       const std::vector<std::string>& names, Diagnostics& d) {
  if (marks.case_value) {
    if (std::find(names.begin(), names.end(), spec.case_name) != names.end()) return spec.case_name;
    d.error(marks.case_value->mark, marks.case_value->path,
            fmt::format("unknown case '{}'{}; cases: {}", spec.case_name, did_you_mean(spec.case_name, names),
                        join_names(names)));
    return std::nullopt;
  }
  if (names.size() == 1) return names.front();
  d.error(marks.root.mark, "case",
          fmt::format("the scenario has {} cases: give `case:`, one of {}", names.size(), join_names(names)));
  return std::nullopt;
}

void check_expression(const Expression& e, const ExpressionNames& names, const std::optional<sim::ScenarioCase>& base,
                      Diagnostics& d) {
  if (base) {
    e.check_names(names, d);
    e.check_windows(base->duration, d);
    return;
  }
  // without the scenario no trace column is known: check the names outside windows only
  Diagnostics names_only;
  e.check_names(names, names_only);
  for (const auto& diag : names_only.list()) {
    if (diag.message.rfind("trace windows are not available", 0) != 0) d.error(diag.mark, diag.path, diag.message);
  }
}

// The scenario designed for, and its case (`case:`, or its only one); none (reported) when it
// does not load or is no scenario.
void open_scenario(DesignSpec& spec, const SpecMarks& marks, std::optional<sim::ScenarioSource>& source,
                   Diagnostics& d) {
  try {
    if (!sim::is_scenario_root(load_yaml_file(spec.scenario))) {
      d.error(marks.scenario.mark, marks.scenario.path,
              fmt::format("{} is not a scenario (it has neither robot: nor controller:)", spec.scenario));
    } else {
      source.emplace(spec.scenario);
      const std::vector<std::string> names = source->case_names();
      if (auto name = choose_case(spec, marks, names, d)) spec.case_name = *name;
      else source.reset();
    }
  } catch (const ConfigError& e) {
    for (const auto& diag : e.diagnostics()) {
      if (diag.mark.line > 0) d.error(diag.mark, diag.path, diag.message);
      else d.error(marks.scenario.mark, marks.scenario.path, fmt::format("{}: {}", spec.scenario, diag.message));
    }
    source.reset();
  }
}

// The scenario's own values: the conditions' nominals, the ranges that leave them outside.
void check_own_values(DesignSpec& spec, const SpecMarks& marks, const YAML::Node& effective, Diagnostics& d) {
  for (std::size_t i = 0; i < spec.conditions.size(); ++i) {
    DesignCondition& c = spec.conditions[i];
    const SpecMarks::Condition& m = marks.conditions[i];
    if (!m.ok || m.has_nominal) continue;
    if (auto own = value_at(effective, c.distribution.path)) {
      c.nominal = yaml_text(*own);
    } else {
      d.error(m.path.mark, m.path.path,
              fmt::format("the scenario leaves {} out (its default applies): give the condition a `nominal:`",
                          c.distribution.path));
    }
  }
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const DesignParameter& p = spec.parameters[i];
    const SpecMarks::Parameter& m = marks.parameters[i];
    if (!m.ok || p.scale == DesignParameter::Scale::kChoice) continue;
    for (const std::string& path : p.paths) {
      const auto own = value_at(effective, path);
      const auto x = own ? number_of(*own) : std::nullopt;
      if (x && (*x < p.low || *x > p.high))
        d.warning(m.grid.mark, m.grid.path,
                  fmt::format("the scenario's own {} = {} is outside the range [{}, {}]", path, own->Scalar(),
                              number_text(p.low), number_text(p.high)));
    }
  }
}

// The conditions at their nominals, as assignments.
std::vector<Assignment> nominal_assignments(const DesignSpec& spec, const SpecMarks& marks) {
  std::vector<Assignment> nominals;
  for (std::size_t i = 0; i < spec.conditions.size(); ++i) {
    const DesignCondition& c = spec.conditions[i];
    if (marks.conditions[i].ok && !c.nominal.empty())
      nominals.push_back(
          Assignment{c.distribution.path, c.nominal,
                     marks.conditions[i].has_nominal ? marks.conditions[i].nominal : marks.conditions[i].path, true});
  }
  return nominals;
}

// Every condition's law drawn one way (its low end, its high end, a sample), as assignments.
std::vector<Assignment> condition_draws(const DesignSpec& spec, const SpecMarks& marks, Draw which) {
  std::vector<Assignment> draws;
  for (std::size_t i = 0; i < spec.conditions.size(); ++i) {
    if (!marks.conditions[i].ok) continue;
    const sim::Distribution& law = spec.conditions[i].distribution;
    // a continuous uniform law may give what only a grid of values would fit (a dead time)
    const std::string hint = which == Draw::kSample && law.kind == sim::Distribution::Kind::kUniform && law.step == 0.0
                                 ? "; uniform(a, b, step=s) draws only a + k s"
                                 : "";
    if (auto value = draw_of(law, which, i))
      draws.push_back(Assignment{law.path, *value, marks.conditions[i].dist, true,
                                 law.kind == sim::Distribution::Kind::kChoice && which != Draw::kSample
                                     ? " (one of its choices)"
                                     : draw_note(which),
                                 hint});
  }
  return draws;
}

// Every path takes the grid's first and last values (and the baseline's), the conditions their
// nominals; every condition's law gives values the scenario takes: its ends and a draw.
void check_values_load(const DesignSpec& spec, const SpecMarks& marks, sim::ScenarioSource& source,
                       const std::vector<Assignment>& sets, Diagnostics& d) {
  const std::vector<Assignment> nominals = nominal_assignments(spec, marks);
  std::set<std::string> seen;
  auto load_with = [&](const std::vector<std::string>& values, const std::vector<Located>* at,
                       const std::vector<Assignment>& conditions) {
    std::vector<Assignment> all = sets;
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
      const SpecMarks::Parameter& m = marks.parameters[i];
      if (!m.ok) continue;
      for (std::size_t k = 0; k < spec.parameters[i].paths.size(); ++k)
        all.push_back(Assignment{spec.parameters[i].paths[k], values[i], at ? (*at)[i] : m.paths[k], true});
    }
    all.insert(all.end(), conditions.begin(), conditions.end());
    load_case(source, spec.case_name, all, d, &seen);
  };
  std::vector<std::string> first(spec.parameters.size()), last(spec.parameters.size());
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    if (!marks.parameters[i].ok) continue;
    std::tie(first[i], last[i]) = grid_ends(spec.parameters[i]);
  }
  load_with(first, nullptr, nominals);
  load_with(last, nullptr, nominals);
  if (marks.baseline_ok) load_with(spec.baseline, &marks.baseline, nominals);
  for (const Draw which : {Draw::kLow, Draw::kHigh, Draw::kSample}) {
    const std::vector<Assignment> draws = condition_draws(spec, marks, which);
    if (!draws.empty()) load_with(first, nullptr, draws);
  }
}

}  // namespace

void check_against_scenario(DesignSpec& spec, const SpecMarks& marks, Diagnostics& d) {
  std::optional<sim::ScenarioCase> base;
  std::optional<sim::ScenarioSource> source;
  if (!spec.scenario.empty()) open_scenario(spec, marks, source, d);
  std::vector<Assignment> sets;
  for (std::size_t i = 0; i < spec.sets.size(); ++i)
    sets.push_back(Assignment{spec.sets[i].path, {}, marks.sets[i], false, {}, {}, &spec.sets[i]});
  if (source) {
    base = load_case(*source, spec.case_name, sets, d);
    // a refused `set:` is reported; the checks below then go by the scenario without it
    if (!base && !sets.empty()) {
      Diagnostics ignored;
      base = load_case(*source, spec.case_name, {}, ignored);
    }
  }
  if (base) check_own_values(spec, marks, YAML::Load(base->effective_yaml), d);
  if (source) check_values_load(spec, marks, *source, sets, d);

  // the expressions' names and windows
  ExpressionNames names = design_expression_names(spec);
  if (base) names.columns = sim::expectable_trace_columns(*base);
  for (const DesignRequirement& r : spec.requirements) check_expression(r.condition, names, base, d);
  if (!spec.objective.expression.text().empty()) check_expression(spec.objective.expression, names, base, d);
}

}  // namespace mvdc::design::detail
