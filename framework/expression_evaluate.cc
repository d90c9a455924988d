// Evaluating a parsed Expression: values by name, trace windows over the run's samples, and the
// measured side of each comparison for reports (Expression::evaluate, Expression::check).
#include "framework/expression.h"

#include "framework/expression_node.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace mvdc {

namespace {

using Node = Expression::Node;

// one evaluation: values by name, and inside a window the row being read
class Evaluator {
 public:
  Evaluator(const std::vector<ExpressionReference>& references, const std::vector<ExpressionWindow>& windows,
            const ExpressionContext& context)
      : references_(references), windows_(windows), context_(context), columns_(references.size()) {}

  double eval(const Node& n) {
    switch (n.kind) {
      case Node::Kind::kNumber: return n.number;
      case Node::Kind::kName: return name(n);
      case Node::Kind::kNegate: return -eval(*n.children[0]);
      case Node::Kind::kNot: return eval(*n.children[0]) != 0.0 ? 0.0 : 1.0;
      case Node::Kind::kAnd: {
        const bool a = eval(*n.children[0]) != 0.0;
        const bool b = eval(*n.children[1]) != 0.0;
        return a && b ? 1.0 : 0.0;
      }
      case Node::Kind::kOr: {
        const bool a = eval(*n.children[0]) != 0.0;
        const bool b = eval(*n.children[1]) != 0.0;
        return a || b ? 1.0 : 0.0;
      }
      case Node::Kind::kArithmetic: {
        const double a = eval(*n.children[0]);
        const double b = eval(*n.children[1]);
        if (n.op == "+") return a + b;
        if (n.op == "-") return a - b;
        if (n.op == "*") return a * b;
        return a / b;
      }
      case Node::Kind::kCompare: return compare(n.op, eval(*n.children[0]), eval(*n.children[1])) ? 1.0 : 0.0;
      case Node::Kind::kCall: {
        std::vector<double> values;
        for (const auto& c : n.children) values.push_back(eval(*c));
        return reduce(n.function, values);
      }
      case Node::Kind::kWindowCall: return window(n);
    }
    return 0.0;
  }

  static bool compare(const std::string& op, double a, double b) {
    if (op == "<") return a < b;
    if (op == "<=") return a <= b;
    if (op == ">") return a > b;
    if (op == ">=") return a >= b;
    if (op == "==") return a == b;
    return a != b;
  }

 private:
  double name(const Node& n) {
    const auto& r = references_[n.reference];
    if (r.in_window) return columns_[n.reference][row_];
    const auto v = context_.value(r.name);
    if (!v) throw ExpressionError(fmt::format("'{}' has no value in this run", r.name));
    return *v;
  }

  static double reduce(Node::Function f, const std::vector<double>& values) {
    switch (f) {
      case Node::Function::kAbs: return std::abs(values[0]);
      case Node::Function::kMax: return *std::max_element(values.begin(), values.end());
      case Node::Function::kMin: return *std::min_element(values.begin(), values.end());
      case Node::Function::kMean: {
        double sum = 0.0;
        for (double v : values) sum += v;
        return sum / static_cast<double>(values.size());
      }
      case Node::Function::kRms: {
        double sum = 0.0;
        for (double v : values) sum += v * v;
        return std::sqrt(sum / static_cast<double>(values.size()));
      }
      case Node::Function::kMaxStep: {  // between consecutive samples; 0 for a window of one
        double step = 0.0;
        for (std::size_t k = 1; k < values.size(); ++k) step = std::max(step, std::abs(values[k] - values[k - 1]));
        return step;
      }
    }
    return 0.0;
  }

  void bind_columns(const Node& n) {
    if (n.kind == Node::Kind::kName) {
      const auto& r = references_[n.reference];
      auto column = context_.column(r.name);
      if (column.size() != context_.times().size() || column.empty())
        throw ExpressionError(fmt::format("no trace column '{}' in this run", r.name));
      columns_[n.reference] = column;
    }
    for (const auto& c : n.children) bind_columns(*c);
  }

  double window(const Node& n) {
    const auto& w = windows_[n.window];
    const auto times = context_.times();
    if (times.empty()) throw ExpressionError("a trace window needs the run's trace, and none was recorded");
    bind_columns(*n.children[0]);
    // samples at the window's ends count (t = k * period is not exact in binary)
    const double slack = 1e-9 * std::max(1.0, std::abs(w.end));
    std::vector<double> values;
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (times[k] < w.begin - slack || times[k] > w.end + slack) continue;
      row_ = k;
      values.push_back(eval(*n.children[0]));
    }
    if (values.empty())
      throw ExpressionError(fmt::format("no trace samples in t={}..{}", format_expression_value(w.begin),
                                        format_expression_value(w.end)));
    return reduce(n.function, values);
  }

  const std::vector<ExpressionReference>& references_;
  const std::vector<ExpressionWindow>& windows_;
  const ExpressionContext& context_;
  std::vector<std::span<const double>> columns_;  // by reference index, inside windows
  std::size_t row_ = 0;
};

std::string flipped(const std::string& op) {
  if (op == "<") return ">";
  if (op == "<=") return ">=";
  if (op == ">") return "<";
  if (op == ">=") return "<=";
  return op;
}

void collect_comparisons(const Node& n, std::vector<const Node*>& out) {
  if (n.kind == Node::Kind::kCompare) {
    out.push_back(&n);
    return;
  }
  if (n.kind == Node::Kind::kNot || n.kind == Node::Kind::kAnd || n.kind == Node::Kind::kOr)
    for (const auto& c : n.children) collect_comparisons(*c, out);
}

}  // namespace

double Expression::evaluate(const ExpressionContext& context) const {
  if (!root_) throw ExpressionError("empty expression");
  Evaluator evaluator(references_, windows_, context);
  return evaluator.eval(*root_);
}

ExpressionOutcome Expression::check(const ExpressionContext& context) const {
  ExpressionOutcome outcome;
  outcome.pass = evaluate(context) != 0.0;
  std::vector<const Node*> comparisons;
  if (root_) collect_comparisons(*root_, comparisons);
  Evaluator evaluator(references_, windows_, context);
  const auto text_of = [&](const Node& n) { return std::string_view(text_).substr(n.begin, n.end - n.begin); };
  for (const Node* c : comparisons) {
    // the measured side is the one that is not a literal (the left when neither or both are)
    const bool left_measured = !c->children[0]->is_literal() || c->children[1]->is_literal();
    const Node& measured = *c->children[left_measured ? 0 : 1];
    const Node& bound = *c->children[left_measured ? 1 : 0];
    const std::string op = left_measured ? c->op : flipped(c->op);
    if (!outcome.measured.empty()) outcome.measured += "; ";
    outcome.measured +=
        fmt::format("{} = {}, bound {} ", text_of(measured), format_expression_value(evaluator.eval(measured)), op);
    if (bound.is_literal()) outcome.measured += text_of(bound);
    else outcome.measured += fmt::format("{} = {}", text_of(bound), format_expression_value(evaluator.eval(bound)));
  }
  return outcome;
}

}  // namespace mvdc
