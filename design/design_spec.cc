// Reading a design spec's keys (the checks against its scenario: design_spec_scenario.cc).
#include "design/design_spec.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "design/design_keys.h"
#include "design/design_spec_parts.h"
#include "framework/csv_format.h"
#include "framework/param_decl.h"
#include "scenario/expectations.h"
#include "scenario/scenario_root.h"

namespace mvdc::design {

namespace {

namespace fs = std::filesystem;
using detail::check_own_name;
using detail::Located;
using detail::located;
using detail::number_text;
using detail::SpecMarks;

std::optional<Expression> parse_expression(const ConfigNode& node, const std::string& expected, Diagnostics& d) {
  if (!node.is_scalar() || node.text().empty()) {
    d.error(node.mark(), node.path(), fmt::format("expected {}, found {}", expected, node.describe()));
    return std::nullopt;
  }
  try {
    return Expression::parse(node.text(), ExpressionSource::yaml_scalar(node));
  } catch (const ConfigError& e) {
    for (const auto& diag : e.diagnostics()) d.error(diag.mark, diag.path, diag.message);
  }
  return std::nullopt;
}

void read_conditions(const ConfigNode& node, DesignSpec& spec, SpecMarks& marks, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  std::vector<std::string> parameters;
  for (const auto& p : spec.parameters) parameters.push_back(p.name);
  std::vector<std::string> names;
  for (const auto& [key, value] : node.entries()) {
    r.allow(key.text());
    check_own_name(key, "condition", parameters, d);
    if (std::find(names.begin(), names.end(), key.text()) != names.end()) continue;
    names.push_back(key.text());
    const std::size_t before = d.size();
    DesignCondition c;
    c.name = key.text();
    c.mark = key.mark();
    SpecMarks::Condition m;
    m.path = located(value);
    MappingReader cr(value, d);
    cr.declare_keys(design_keys::condition().names());
    const ParamValues v = read_params(design_keys::condition().keys, cr, 0, d);
    if (cr.ok()) {
      if (v.has("path")) m.path = Located{v.mark("path"), v.path("path")};
      if (v.has("dist")) m.dist = Located{v.mark("dist"), v.path("dist")};
      if (auto nominal = cr.take("nominal")) {
        c.nominal = detail::yaml_text(nominal->yaml());
        m.nominal = located(*nominal);
        m.has_nominal = true;
      }
      if (v.has("dist") && v.choice("dist").find('(') != std::string::npos &&
          v.choice("dist").find(')') == std::string::npos) {
        d.error(v.mark("dist"), v.path("dist"),
                fmt::format("'{}' ends at a comma: inside {{...}} quote the distribution, e.g. "
                            "dist: 'loguniform(1e4, 1e5)'",
                            v.choice("dist")));
      } else if (v.has("path") && v.has("dist")) {
        try {
          c.distribution = sim::parse_distribution(v.choice("path") + "=" + v.choice("dist"));
        } catch (const ConfigError& e) {
          for (const auto& diag : e.diagnostics()) d.error(v.mark("dist"), v.path("dist"), diag.message);
        }
      }
      cr.finish();
    }
    m.ok = d.size() == before;
    spec.conditions.push_back(std::move(c));
    marks.conditions.push_back(m);
  }
}

// Every path is written by one parameter or condition: a second one would overwrite the first.
void check_paths_once(const DesignSpec& spec, const SpecMarks& marks, Diagnostics& d) {
  std::vector<std::pair<std::string, std::string>> writers;  // (path, who)
  auto add = [&](const std::string& path, const Located& at, const std::string& who) {
    const auto it = std::find_if(writers.begin(), writers.end(), [&](const auto& w) { return w.first == path; });
    if (it != writers.end())
      d.error(at.mark, at.path,
              fmt::format("{} is also written by {}: give each path to one of them", path, it->second));
    else writers.emplace_back(path, who);
  };
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const auto& paths = marks.parameters[i].paths;
    for (std::size_t k = 0; k < paths.size() && k < spec.parameters[i].paths.size(); ++k)
      add(spec.parameters[i].paths[k], paths[k], "parameters." + spec.parameters[i].name);
  }
  for (std::size_t i = 0; i < spec.conditions.size(); ++i) {
    if (!spec.conditions[i].distribution.path.empty())
      add(spec.conditions[i].distribution.path, marks.conditions[i].path, "conditions." + spec.conditions[i].name);
  }
}

void read_requirements(const ConfigNode& node, DesignSpec& spec, Diagnostics& d) {
  if (!node.is_sequence()) {
    d.error(node.mark(), node.path(),
            fmt::format("expected a list of {{condition: ..., probability: ...}}, found {}", node.describe()));
    return;
  }
  if (node.size() == 0) d.error(node.mark(), node.path(), "an empty list; give at least one requirement");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const ConfigNode entry = node.at(i);
    MappingReader r(entry, d);
    r.declare_keys(design_keys::requirement().names());
    const ParamValues v = read_params(design_keys::requirement().keys, r, 0, d);
    const auto condition = r.require("condition");
    r.finish();
    if (!r.ok()) continue;
    DesignRequirement q;
    if (v.has("probability")) {
      q.probability = v.number("probability");
      if (!(q.probability > 0.0 && q.probability < 1.0)) {
        d.error(v.mark("probability"), v.path("probability"),
                fmt::format("must be between 0 and 1 (both excluded), found {}", number_text(q.probability)));
      } else if (q.probability < 0.5) {
        d.warning(v.mark("probability"), v.path("probability"),
                  fmt::format("{} is below 0.5: the requirement may fail more often than it holds",
                              number_text(q.probability)));
      }
    }
    if (!condition) continue;
    auto e = parse_expression(*condition, "a condition such as 'settling_time < 1'", d);
    if (!e) continue;
    e->check_is_condition(d);
    q.name = v.given("name") && v.has("name") ? v.choice("name") : e->text();
    q.condition = std::move(*e);
    spec.requirements.push_back(std::move(q));
  }
}

void read_objective(const ConfigNode& node, DesignSpec& spec, Diagnostics& d) {
  MappingReader r(node, d);
  r.declare_keys(design_keys::objective().names());
  const auto minimize = r.take("minimize");
  const auto maximize = r.take("maximize");
  r.finish();
  if (!r.ok()) return;
  if (minimize && maximize) {
    d.error(maximize->mark(), maximize->path(), "give `minimize` or `maximize`, not both");
    return;
  }
  if (!minimize && !maximize) {
    d.error(node.mark(), node.path(), "give `minimize` or `maximize` (an expression such as 'settling_time')");
    return;
  }
  auto e = parse_expression(minimize ? *minimize : *maximize, "an expression such as 'settling_time'", d);
  if (!e) return;
  spec.objective.expression = std::move(*e);
  spec.objective.minimize = static_cast<bool>(minimize);
}

void read_baseline(const ConfigNode& node, DesignSpec& spec, SpecMarks& marks, Diagnostics& d) {
  const std::size_t before = d.size();
  MappingReader r(node, d);
  if (!r.ok()) return;
  std::vector<std::string> values;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const DesignParameter& p = spec.parameters[i];
    const auto v = r.take(p.name);
    if (!v) {
      d.error(node.mark(), node.child_path(p.name), "missing required key (every parameter needs a baseline value)");
      continue;
    }
    marks.baseline.push_back(located(*v));
    if (p.scale == DesignParameter::Scale::kChoice) {
      const std::string text = detail::yaml_text(v->yaml());
      if (marks.parameters[i].ok && std::find(p.choices.begin(), p.choices.end(), text) == p.choices.end())
        d.error(v->mark(), v->path(), fmt::format("'{}' is not one of the choices {}", text, join_names(p.choices)));
      values.push_back(text);
    } else if (p.scale == DesignParameter::Scale::kInteger) {
      if (read_integer(*v, d)) values.push_back(detail::yaml_text(v->yaml()));
    } else if (read_number(*v, d)) {
      values.push_back(detail::yaml_text(v->yaml()));
    }
  }
  r.finish();
  if (d.size() == before && values.size() == spec.parameters.size()) {
    spec.baseline = std::move(values);
    marks.baseline_ok = true;
  }
}

}  // namespace

namespace detail {

Located located(const ConfigNode& n) { return Located{n.mark(), n.path()}; }

static bool is_expression_name(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// The names a parameter or a condition must not take: the metrics' and the analysis values'.
void check_own_name(const ConfigNode& key, const char* what, const std::vector<std::string>& taken, Diagnostics& d) {
  const std::string name = key.text();
  if (!is_expression_name(name)) {
    d.error(
        key.mark(), key.path(),
        fmt::format("'{}' is not a name expressions can read: letters, digits and _, not starting with a digit", name));
    return;
  }
  const std::vector<std::string> metrics = sim::summary_metric_names();
  const std::vector<std::string> analysis = sim::analysis_metric_names();
  if (std::find(metrics.begin(), metrics.end(), name) != metrics.end())
    d.error(key.mark(), key.path(), fmt::format("'{}' is a metric's name: name the {} otherwise", name, what));
  else if (std::find(analysis.begin(), analysis.end(), name) != analysis.end())
    d.error(key.mark(), key.path(), fmt::format("'{}' is an analysis value's name: name the {} otherwise", name, what));
  else if (std::find(taken.begin(), taken.end(), name) != taken.end())
    d.error(key.mark(), key.path(), fmt::format("'{}' is also a parameter's name: name the {} otherwise", name, what));
}

std::string number_text(double v) {
  char buf[kMaxCsvNumberChars];
  return std::string(buf, write_csv_number(buf, v));
}

std::string yaml_text(const YAML::Node& value) {
  if (value.IsScalar() && value.Tag() != "!") return value.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  if (value.IsScalar()) e << YAML::DoubleQuoted << value.Scalar();
  else e << value;
  return e.c_str();
}

void read_spec_keys(const ConfigNode& root, DesignSpec& spec, SpecMarks& marks, Diagnostics& d) {
  marks.root = Located{root.mark(), root.path()};
  MappingReader r(root, d);
  r.declare_keys(design_keys::top_level().names());
  const ParamValues v = read_params(design_keys::top_level().keys, r, 0, d);
  if (!r.ok()) return;
  if (v.has("scenario")) {
    marks.scenario = Located{v.mark("scenario"), v.path("scenario")};
    fs::path p(v.choice("scenario"));
    if (p.is_relative()) p = fs::path(spec.file).parent_path() / p;
    spec.scenario = p.lexically_normal().string();
  }
  if (v.given("case") && v.has("case")) {
    spec.case_name = v.choice("case");
    marks.case_value = Located{v.mark("case"), v.path("case")};
  }
  if (auto set = r.take("set")) {
    MappingReader sr(*set, d);
    if (sr.ok()) {
      for (const auto& [key, value] : set->entries()) {
        sr.allow(key.text());
        // the value as the spec parsed it; the --set text of it only names it in messages
        const std::string argument = key.text() + "=" + yaml_text(value.yaml());
        try {
          spec.sets.push_back(make_override(key.text(), value.yaml(), "--set " + argument));
          spec.sets.back().argument = argument;
          marks.sets.push_back(Located{key.mark(), key.path()});
        } catch (const ConfigError& e) {
          for (const Diagnostic& diag : e.diagnostics()) d.error(key.mark(), key.path(), diag.message);
        }
      }
    }
  }
  if (auto parameters = r.require("parameters")) read_parameters(*parameters, spec, marks, d);
  if (auto conditions = r.take("conditions")) read_conditions(*conditions, spec, marks, d);
  check_paths_once(spec, marks, d);
  if (auto requirements = r.require("requirements")) read_requirements(*requirements, spec, d);
  if (auto objective = r.require("objective")) read_objective(*objective, spec, d);
  if (auto certify = r.take("certify")) {
    MappingReader cr(*certify, d);
    cr.declare_keys(design_keys::certify().names());
    const ParamValues c = read_params(design_keys::certify().keys, cr, 0, d);
    cr.finish();
    if (c.has("max_samples")) spec.max_samples = c.integer("max_samples");
    if (c.has("batch")) spec.batch = c.integer("batch");
    if (c.given("batch") && spec.batch > spec.max_samples)
      d.error(c.mark("batch"), c.path("batch"),
              fmt::format("a batch of {} is more than max_samples = {}", spec.batch, spec.max_samples));
  }
  if (auto compare = r.take("compare")) {
    MappingReader cr(*compare, d);
    cr.declare_keys(design_keys::compare().names());
    const ParamValues c = read_params(design_keys::compare().keys, cr, 0, d);
    cr.finish();
    if (c.has("samples")) spec.compare_samples = c.integer("samples");
  }
  if (auto baseline = r.take("baseline")) read_baseline(*baseline, spec, marks, d);
  r.finish();
}

}  // namespace detail

ExpressionNames design_expression_names(const DesignSpec& spec) {
  ExpressionNames names;
  names.value_kind = "name";
  names.values = sim::summary_metric_names();
  for (const auto& n : sim::analysis_metric_names()) names.values.push_back(n);
  for (const auto& p : spec.parameters) names.values.push_back(p.name);
  for (const auto& c : spec.conditions) names.values.push_back(c.name);
  return names;
}

DesignSpec load_design_spec(const std::string& path, std::vector<Diagnostic>* warnings) {
  const ConfigNode root = load_yaml_file(path);  // a missing file, a syntax error: thrown here
  DesignSpec spec;
  spec.file = path;
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    spec.text = text.str();
  }
  Diagnostics d;
  // a scenario or a graph given where a spec belongs: one error, not one per key the spec misses
  if (root.is_map() && !root.find("requirements")) {
    const bool scenario = sim::is_scenario_root(root);
    if (scenario || root.find("nodes")) {
      const auto first = root.entries();
      d.error(first.empty() ? root.mark() : first.front().first.mark(), "",
              scenario ? "a scenario, not a design spec: a spec names its scenario as `scenario:` beside its "
                         "`parameters:`, `requirements:` and `objective:` (docs/design.md)"
                       : "a controller graph, not a design spec: a spec names a scenario as `scenario:` beside its "
                         "`parameters:`, `requirements:` and `objective:` (docs/design.md)");
      d.throw_if_any();
    }
  }
  detail::SpecMarks marks;
  detail::read_spec_keys(root, spec, marks, d);
  detail::check_against_scenario(spec, marks, d);
  std::vector<Diagnostic> unique;
  for (const auto& diag : d.list()) {
    const std::string text = diag.to_string();
    if (std::none_of(unique.begin(), unique.end(), [&](const Diagnostic& u) { return u.to_string() == text; }))
      unique.push_back(diag);
  }
  if (!unique.empty()) throw ConfigError(std::move(unique));
  if (warnings) {
    for (const auto& w : d.warnings()) warnings->push_back(w);
  }
  return spec;
}

}  // namespace mvdc::design
