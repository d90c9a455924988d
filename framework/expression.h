// A small expression language over named values and trace windows, for pass/fail checks:
// `settling_time < 1 and abs(steady_state_error) < 0.1`, `max(abs(f_ext.z - 10), t=2..3) < 0.2`.
// Scenario `expect:` entries and `mvdc sweep --criterion` share it (docs/testing.md: the grammar).
//
// parse() turns text into an immutable tree and lists the names it reads, so the caller can
// check them against what exists (with a did-you-mean) before anything runs; evaluate() reads the
// values from an ExpressionContext. Parse errors are ConfigErrors located at the exact character.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "framework/compiled_expression.h"
#include "framework/config_node.h"
#include "framework/diagnostics.h"

namespace mvdc {

/// Where an expression's text sits: errors point at `start` advanced by the character's offset.
struct ExpressionSource {
  SourceMark start;  ///< position of the text's first character
  std::string path;  ///< key path reported with every error, e.g. "expect[2]" (may be empty)

  /// Text given as a command-line option: errors read `OPTION TEXT:1:COL: error: ...`, COL
  /// counting from the text's first character (as `--set` errors do).
  static ExpressionSource command_line(std::string_view option, std::string_view text);
  /// Text of a one-line YAML scalar, plain or quoted (a quote shifts the text by one column).
  static ExpressionSource yaml_scalar(const ConfigNode& node);
};

/// A name the expression reads: a named value outside a window, a trace column inside one.
struct ExpressionReference {
  std::string name;
  SourceMark mark;
  bool in_window = false;
};

/// A trace window `t=BEGIN..END` of a window function, s (samples with BEGIN <= t <= END).
struct ExpressionWindow {
  double begin = 0.0;
  double end = 0.0;
  SourceMark mark;  ///< position of the `t`
};

/// What names exist where an expression is used, for Expression::check_names.
struct ExpressionNames {
  std::vector<std::string> values;                  ///< names usable outside windows
  std::string value_kind = "metric";                ///< the word for them in messages
  std::optional<std::vector<std::string>> columns;  ///< trace columns; nullopt: no windows here
};

/// Supplies the values an expression reads.
class ExpressionContext {
 public:
  virtual ~ExpressionContext() = default;
  /// The named value; nullopt when it has none (e.g. a metric that does not apply).
  virtual std::optional<double> value(std::string_view name) const = 0;
  /// Trace sample times, s, non-decreasing (empty: no trace).
  virtual std::span<const double> times() const { return {}; }
  /// A trace column, one entry per entry of times() (empty: no such column).
  virtual std::span<const double> column(std::string_view /*name*/) const { return {}; }
};

/// Evaluation failed: a value without a value, a window without samples. what() says which.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The result of checking a condition, with what it measured.
struct ExpressionOutcome {
  bool pass = false;
  /// Per comparison, the measured side and the bound, e.g. "settling_time = 0.6213, bound < 1";
  /// several joined by "; ".
  std::string measured;
};

class Expression {
 public:
  struct Node;

  /// Parses `text`. Throws ConfigError at the offending character for a syntax error, an unknown
  /// function, a wrong argument count, a malformed or empty window.
  static Expression parse(std::string_view text, const ExpressionSource& source);

  const std::string& text() const { return text_; }
  /// Where the text sits (as given to parse()).
  const ExpressionSource& source() const { return source_; }
  /// True when the expression is true/false valued (a comparison, `and`, `or`, `not`).
  bool is_condition() const;
  /// Every name read, in text order (repeats included).
  const std::vector<ExpressionReference>& references() const { return references_; }
  /// Every trace window, in text order.
  const std::vector<ExpressionWindow>& windows() const { return windows_; }
  /// True when some name is read outside a window and is `name`.
  bool reads_value(std::string_view name) const;

  /// Reports to `diagnostics` every name that does not exist (with the closest one as a
  /// suggestion, else the list of names) and every window when windows are not available.
  void check_names(const ExpressionNames& names, Diagnostics& diagnostics) const;
  /// Reports every window that ends after `duration` (s).
  void check_windows(double duration, Diagnostics& diagnostics) const;
  /// Reports when the expression is a number rather than a condition.
  void check_is_condition(Diagnostics& diagnostics) const;

  /// The value (a condition gives 1 or 0). Throws ExpressionError.
  double evaluate(const ExpressionContext& context) const;
  /// Evaluates a condition and describes what each comparison measured. Throws ExpressionError.
  ExpressionOutcome check(const ExpressionContext& context) const;
  /// The expression as a flat program over numbered values, for evaluation without allocation
  /// (a phase's `until:` inside Controller::step). `slots`: the names it may read, each one's
  /// index being its slot. Throws ExpressionError for a trace window, a name not in `slots`, or a
  /// nesting deeper than CompiledExpression::kMaxDepth. Not real-time.
  CompiledExpression compile(std::span<const std::string> slots) const;

 private:
  std::string text_;
  ExpressionSource source_;
  std::shared_ptr<const Node> root_;
  std::vector<ExpressionReference> references_;
  std::vector<ExpressionWindow> windows_;

  friend class ExpressionParser;
};

}  // namespace mvdc
