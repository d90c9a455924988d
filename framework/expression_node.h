// The parsed tree of an Expression, shared by the parser (expression_parse.cc), the checks
// (expression.cc), the evaluator (expression_evaluate.cc) and the compiler
// (compiled_expression.cc). Private to those files.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "framework/expression.h"

namespace mvdc {

// immutable once parsed; offsets index the expression text
struct Expression::Node {
  enum class Kind { kNumber, kName, kNegate, kNot, kArithmetic, kCompare, kAnd, kOr, kCall, kWindowCall };
  enum class Function { kAbs, kMin, kMax, kMean, kRms, kMaxStep };

  Kind kind = Kind::kNumber;
  double number = 0.0;                 // kNumber
  std::size_t reference = 0;           // kName: index into references_
  std::string op;                      // kArithmetic: + - * /; kCompare: < <= > >= == !=
  Function function = Function::kAbs;  // kCall, kWindowCall
  std::size_t window = 0;              // kWindowCall: index into windows_
  std::vector<std::unique_ptr<Node>> children;
  std::size_t begin = 0, end = 0;  // text offsets [begin, end)

  bool is_condition() const {
    return kind == Kind::kNot || kind == Kind::kCompare || kind == Kind::kAnd || kind == Kind::kOr;
  }
  bool is_literal() const { return kind == Kind::kNumber || (kind == Kind::kNegate && children[0]->is_literal()); }
};

// a number in the expression's messages: 6 significant digits
inline std::string format_expression_value(double v) { return fmt::format("{:.6g}", v); }

}  // namespace mvdc
