// A design spec's `parameters:`: reading them, and their grid values (design/design_spec.h).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "design/design_keys.h"
#include "design/design_spec_parts.h"
#include "framework/param_decl.h"

namespace mvdc::design {

namespace {

using detail::check_own_name;
using detail::Located;
using detail::located;
using detail::number_text;
using detail::SpecMarks;

constexpr double kMaxGridPoints = 100000;

// an interior grid value: the computed double rounded to 15 significant digits, so that the
// rounding error of the arithmetic does not show (0.1 + 0.2 = 0.3), as the --dist step grid does
double grid_value(double x) { return std::strtod(fmt::format("{:.15g}", x).c_str(), nullptr); }

// [low, high]
bool read_range(const ConfigNode& node, DesignParameter& p, Diagnostics& d) {
  if (!node.is_sequence() || node.size() != 2) {
    d.error(node.mark(), node.path(),
            fmt::format("expected a list of 2 numbers [low, high], found {}", node.describe()));
    return false;
  }
  auto low = read_number(node.at(0), d);
  auto high = read_number(node.at(1), d);
  if (!low || !high) return false;
  p.low = *low;
  p.high = *high;
  if (!(p.low < p.high)) {
    d.error(node.mark(), node.path(),
            fmt::format("needs low < high, found [{}, {}]", number_text(p.low), number_text(p.high)));
    return false;
  }
  return true;
}

void read_parameter(const ConfigNode& key, const ConfigNode& value, DesignSpec& spec, SpecMarks& marks,
                    Diagnostics& d) {
  const std::size_t before = d.size();
  DesignParameter p;
  p.name = key.text();
  p.mark = key.mark();
  SpecMarks::Parameter m;
  m.grid = located(value);
  MappingReader r(value, d);
  r.declare_keys(design_keys::parameter().names());
  const ParamValues v = read_params(design_keys::parameter().keys, r, 0, d);
  if (!r.ok()) {
    spec.parameters.push_back(std::move(p));
    marks.parameters.push_back(std::move(m));
    return;
  }
  // where the value goes
  const auto paths = r.take("paths");
  if (v.given("path") && paths) {
    d.error(paths->mark(), paths->path(), "give `path` or `paths`, not both");
  } else if (v.given("path")) {
    if (v.has("path")) {
      p.paths.push_back(v.choice("path"));
      m.paths.push_back(Located{v.mark("path"), v.path("path")});
    }
  } else if (paths) {
    if (!paths->is_sequence() || paths->size() == 0) {
      d.error(paths->mark(), paths->path(), fmt::format("expected a list of key paths, found {}", paths->describe()));
    } else {
      for (std::size_t i = 0; i < paths->size(); ++i) {
        const ConfigNode n = paths->at(i);
        if (auto s = read_string(n, d)) {
          p.paths.push_back(*s);
          m.paths.push_back(located(n));
        }
      }
    }
  } else {
    d.error(value.mark(), value.path(),
            "missing `path` or `paths` (the scenario key paths the parameter's value is written into)");
  }
  // its values
  const auto range = r.take("range");
  const auto choices = r.take("choices");
  const std::string scale = v.has("scale") ? v.choice("scale") : std::string("linear");
  if (range && choices) {
    d.error(choices->mark(), choices->path(), "give `range` or `choices`, not both");
  } else if (choices) {
    m.grid = located(*choices);
    p.scale = DesignParameter::Scale::kChoice;
    if (!choices->is_sequence() || choices->size() == 0) {
      d.error(choices->mark(), choices->path(),
              fmt::format("expected a list of at least one value, found {}", choices->describe()));
    } else {
      for (std::size_t i = 0; i < choices->size(); ++i) {
        const std::string text = detail::yaml_text(choices->at(i).yaml());
        if (std::find(p.choices.begin(), p.choices.end(), text) != p.choices.end())
          d.error(choices->at(i).mark(), choices->at(i).path(), fmt::format("'{}' is already a choice", text));
        p.choices.push_back(text);
      }
    }
    for (const char* k : {"scale", "levels"}) {
      if (v.given(k))
        d.error(v.mark(k), v.path(k), fmt::format("a choice list takes no `{}`: its values are the choices", k));
    }
  } else if (range) {
    m.grid = located(*range);
    p.scale = scale == "log"       ? DesignParameter::Scale::kLog
              : scale == "integer" ? DesignParameter::Scale::kInteger
                                   : DesignParameter::Scale::kLinear;
    if (read_range(*range, p, d)) {
      if (p.scale == DesignParameter::Scale::kLog && !(p.low > 0.0))
        d.error(range->mark(), range->path(), fmt::format("a log scale needs low > 0, found {}", number_text(p.low)));
      if (p.scale == DesignParameter::Scale::kInteger && (p.low != std::round(p.low) || p.high != std::round(p.high)))
        d.error(range->mark(), range->path(),
                fmt::format("an integer scale needs integer ends, found [{}, {}]", number_text(p.low),
                            number_text(p.high)));
    }
    if (v.given("levels")) {
      if (v.has("levels")) {
        if (v.integer("levels") < 2) {
          d.error(v.mark("levels"), v.path("levels"),
                  fmt::format("at least 2 grid values (the ends), found {}", v.integer("levels")));
        } else {
          p.levels = static_cast<int>(std::min<long>(v.integer("levels"), 1000000000L));
        }
      }
    } else if (p.scale == DesignParameter::Scale::kInteger) {
      p.levels = static_cast<int>(std::min(p.high - p.low + 1.0, 1e9));  // every integer of the range
    } else {
      d.error(value.mark(), v.path("levels"), "missing required key (the number of grid values, ends included)");
    }
  } else {
    d.error(value.mark(), value.path(), "missing `range` or `choices` (the parameter's values)");
  }
  r.finish();
  m.ok = d.size() == before;
  spec.parameters.push_back(std::move(p));
  marks.parameters.push_back(std::move(m));
}

// the grid's size without making it (a parameter's levels may be huge): a rounded grid with
// steps of at most 1 hits every integer of the range, one with longer steps never repeats
double grid_points(const DesignParameter& p) {
  if (p.scale == DesignParameter::Scale::kChoice) return static_cast<double>(p.choices.size());
  if (p.scale == DesignParameter::Scale::kInteger) return std::min<double>(p.levels, p.high - p.low + 1.0);
  return p.levels;
}

}  // namespace

namespace detail {

void read_parameters(const ConfigNode& node, DesignSpec& spec, SpecMarks& marks, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  if (node.size() == 0) {
    d.error(node.mark(), node.path(), "no parameters: give at least one (name: {path: ..., range: [low, high]})");
    return;
  }
  std::vector<std::string> names;
  for (const auto& [key, value] : node.entries()) {
    r.allow(key.text());
    check_own_name(key, "parameter", {}, d);
    if (std::find(names.begin(), names.end(), key.text()) != names.end()) continue;  // a duplicate: reported
    names.push_back(key.text());
    read_parameter(key, value, spec, marks, d);
  }
  double points = 1.0;
  std::string factors;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    if (!marks.parameters[i].ok) continue;
    const double n = grid_points(spec.parameters[i]);
    points *= n;
    factors += fmt::format("{}{} {:.0f}", factors.empty() ? "" : " x ", spec.parameters[i].name, n);
  }
  if (points > kMaxGridPoints)
    d.error(node.mark(), node.path(),
            fmt::format("the grid has {:.0f} points ({}): at most {:.0f}", points, factors, kMaxGridPoints));
}

std::pair<std::string, std::string> grid_ends(const DesignParameter& p) {
  if (p.scale == DesignParameter::Scale::kChoice) return {p.choices.front(), p.choices.back()};
  return {number_text(p.low), number_text(p.high)};  // values() ends exactly there
}

}  // namespace detail

std::vector<std::string> DesignParameter::values() const {
  if (scale == Scale::kChoice) return choices;
  std::vector<std::string> out;
  const int n = std::max(levels, 1);
  double previous = NAN;
  for (int k = 0; k < n; ++k) {
    const double t = n == 1 ? 0.0 : static_cast<double>(k) / (n - 1);
    double x = k == 0 ? low : k == n - 1 ? high : 0.0;
    if (k > 0 && k < n - 1) {
      // geometric: low (high / low)^t; linear: low + t (high - low), as (high - low) k / (n - 1)
      x = scale == Scale::kLog ? grid_value(low * std::pow(high / low, t))
                               : grid_value(low + (high - low) * k / (n - 1));
    }
    if (scale == Scale::kInteger) {
      x = std::round(x) + 0.0;  // + 0.0: never "-0"
      if (x == previous) continue;
      previous = x;
    }
    out.push_back(number_text(x));
  }
  return out;
}

}  // namespace mvdc::design
