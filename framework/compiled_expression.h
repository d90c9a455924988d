// A condition or value of the expression language compiled to a flat postfix program, evaluated
// without allocation inside Controller::step (a phase's `until:`). Made by Expression::compile.
#pragma once

#include <span>
#include <vector>

namespace mvdc {

/// An Expression compiled by Expression::compile: a postfix program evaluated on a fixed stack.
/// evaluate() allocates nothing and gives the value Expression::evaluate gives for the same
/// values (both sides of `and` / `or` are evaluated, as there).
class CompiledExpression {
 public:
  static constexpr int kMaxDepth = 32;  ///< the most values the program keeps at once

  /// The value (a condition gives 1 or 0); `slots[i]` is the value of the i-th name given to compile().
  double evaluate(std::span<const double> slots) const;

 private:
  enum class Op : unsigned char {
    kNumber,
    kSlot,
    kNegate,
    kNot,
    kAnd,
    kOr,
    kAdd,
    kSubtract,
    kMultiply,
    kDivide,
    kLess,
    kLessEqual,
    kGreater,
    kGreaterEqual,
    kEqual,
    kNotEqual,
    kAbs,
    kMin,
    kMax,
    kMean,
    kRms
  };
  struct Instruction {
    Op op = Op::kNumber;
    int count = 0;        // kSlot: the slot; kMin..kRms: the argument count
    double number = 0.0;  // kNumber
  };
  std::vector<Instruction> program_;

  friend class Expression;
  friend class ExpressionCompiler;
};

}  // namespace mvdc
