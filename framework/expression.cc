// Expression sources and the static checks of a parsed Expression (names, windows, condition).
// Parsing: expression_parse.cc; evaluation: expression_evaluate.cc.
#include "framework/expression.h"

#include "framework/expression_node.h"

#include <algorithm>

#include <fmt/format.h>

namespace mvdc {

ExpressionSource ExpressionSource::command_line(std::string_view option, std::string_view text) {
  ExpressionSource s;
  s.start = SourceMark{std::make_shared<const std::string>(fmt::format("{} {}", option, text)), 1, 1};
  return s;
}

ExpressionSource ExpressionSource::yaml_scalar(const ConfigNode& node) {
  ExpressionSource s;
  s.start = node.mark();
  s.path = node.path();
  // yaml-cpp tags quoted scalars "!" and plain ones "?": a quote precedes the text
  if (node.yaml().Tag() == "!" && s.start.line > 0) s.start.column += 1;
  return s;
}

bool Expression::is_condition() const { return root_ && root_->is_condition(); }

bool Expression::reads_value(std::string_view name) const {
  return std::any_of(references_.begin(), references_.end(),
                     [&](const ExpressionReference& r) { return !r.in_window && r.name == name; });
}

void Expression::check_names(const ExpressionNames& names, Diagnostics& diagnostics) const {
  for (const auto& r : references_) {
    if (r.in_window) {
      if (!names.columns) continue;  // reported once per window below
      const auto& columns = *names.columns;
      if (std::find(columns.begin(), columns.end(), r.name) != columns.end()) continue;
      const std::string near = closest_name(r.name, columns);
      diagnostics.error(r.mark, source_.path,
                        fmt::format("unknown trace column '{}'{}", r.name,
                                    near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
      continue;
    }
    if (std::find(names.values.begin(), names.values.end(), r.name) != names.values.end()) continue;
    const std::string near = closest_name(r.name, names.values);
    std::string message = fmt::format("unknown {} '{}'", names.value_kind, r.name);
    if (!near.empty()) {
      message += fmt::format(" (did you mean '{}'?)", near);
    } else {
      std::vector<std::string> sorted = names.values;
      std::sort(sorted.begin(), sorted.end());
      message += fmt::format("; {}s: {}", names.value_kind, join_names(sorted));
    }
    diagnostics.error(r.mark, source_.path, message);
  }
  if (!names.columns)
    for (const auto& w : windows_)
      diagnostics.error(w.mark, source_.path,
                        fmt::format("trace windows are not available here, only {}s", names.value_kind));
}

void Expression::check_windows(double duration, Diagnostics& diagnostics) const {
  for (const auto& w : windows_)
    if (w.end > duration * (1.0 + 1e-12))
      diagnostics.error(
          w.mark, source_.path,
          fmt::format("window t={}..{} ends after the run's duration ({} s)", format_expression_value(w.begin),
                      format_expression_value(w.end), format_expression_value(duration)));
}

void Expression::check_is_condition(Diagnostics& diagnostics) const {
  if (root_ && !root_->is_condition())
    diagnostics.error(source_.start, source_.path,
                      fmt::format("expected a condition (a comparison such as 'settling_time < 1'), found the "
                                  "number '{}'",
                                  text_));
}

}  // namespace mvdc
