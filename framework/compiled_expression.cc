#include "framework/compiled_expression.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "framework/expression.h"
#include "framework/expression_node.h"

namespace mvdc {

// walks the parsed tree once, children before their parent (postfix), tracking the stack depth
class ExpressionCompiler {
 public:
  using Op = CompiledExpression::Op;

  ExpressionCompiler(const Expression& expression, std::span<const std::string> slots)
      : expression_(expression), slots_(slots) {}

  CompiledExpression compile(const Expression::Node& root) {
    emit(root);
    return std::move(out_);
  }

 private:
  void push(CompiledExpression::Instruction instruction, int popped) {
    depth_ += 1 - popped;
    if (depth_ > CompiledExpression::kMaxDepth)
      throw ExpressionError(
          fmt::format("'{}' nests deeper than {} values", expression_.text(), CompiledExpression::kMaxDepth));
    out_.program_.push_back(instruction);
  }

  static Op comparison(const std::string& op) {
    if (op == "<") return Op::kLess;
    if (op == "<=") return Op::kLessEqual;
    if (op == ">") return Op::kGreater;
    if (op == ">=") return Op::kGreaterEqual;
    if (op == "==") return Op::kEqual;
    return Op::kNotEqual;
  }

  static Op arithmetic(const std::string& op) {
    if (op == "+") return Op::kAdd;
    if (op == "-") return Op::kSubtract;
    if (op == "*") return Op::kMultiply;
    return Op::kDivide;
  }

  void emit(const Expression::Node& n) {
    using Kind = Expression::Node::Kind;
    using Function = Expression::Node::Function;
    if (n.kind == Kind::kWindowCall)
      throw ExpressionError(fmt::format("'{}': trace windows are not available here", expression_.text()));
    for (const auto& c : n.children) emit(*c);
    const int arguments = static_cast<int>(n.children.size());
    switch (n.kind) {
      case Kind::kNumber: push({Op::kNumber, 0, n.number}, 0); break;
      case Kind::kName: {
        const std::string& name = expression_.references()[n.reference].name;
        const auto it = std::find(slots_.begin(), slots_.end(), name);
        if (it == slots_.end()) throw ExpressionError(fmt::format("'{}' has no value here", name));
        push({Op::kSlot, static_cast<int>(it - slots_.begin()), 0.0}, 0);
        break;
      }
      case Kind::kNegate: push({Op::kNegate, 0, 0.0}, 1); break;
      case Kind::kNot: push({Op::kNot, 0, 0.0}, 1); break;
      case Kind::kAnd: push({Op::kAnd, 0, 0.0}, 2); break;
      case Kind::kOr: push({Op::kOr, 0, 0.0}, 2); break;
      case Kind::kArithmetic: push({arithmetic(n.op), 0, 0.0}, 2); break;
      case Kind::kCompare: push({comparison(n.op), 0, 0.0}, 2); break;
      case Kind::kCall: {
        const Op op = n.function == Function::kAbs    ? Op::kAbs
                      : n.function == Function::kMin  ? Op::kMin
                      : n.function == Function::kMax  ? Op::kMax
                      : n.function == Function::kMean ? Op::kMean
                                                      : Op::kRms;
        push({op, arguments, 0.0}, arguments);
        break;
      }
      case Kind::kWindowCall: break;  // refused above
    }
  }

  const Expression& expression_;
  std::span<const std::string> slots_;
  CompiledExpression out_;
  int depth_ = 0;
};

CompiledExpression Expression::compile(std::span<const std::string> slots) const {
  if (!root_) throw ExpressionError("empty expression");
  return ExpressionCompiler(*this, slots).compile(*root_);
}

double CompiledExpression::evaluate(std::span<const double> slots) const {
  std::array<double, kMaxDepth> stack;
  int top = 0;  // values on the stack
  for (const Instruction& in : program_) {
    switch (in.op) {
      case Op::kNumber: stack[top++] = in.number; break;
      case Op::kSlot: stack[top++] = slots[static_cast<std::size_t>(in.count)]; break;
      case Op::kNegate: stack[top - 1] = -stack[top - 1]; break;
      case Op::kNot: stack[top - 1] = stack[top - 1] != 0.0 ? 0.0 : 1.0; break;
      case Op::kAbs: stack[top - 1] = std::abs(stack[top - 1]); break;
      case Op::kMin:
      case Op::kMax:
      case Op::kMean:
      case Op::kRms: {
        const int first = top - in.count;
        double v = in.op == Op::kMin || in.op == Op::kMax ? stack[first] : 0.0;
        for (int k = first; k < top; ++k) {
          const double a = stack[k];
          if (in.op == Op::kMin) v = a < v ? a : v;  // std::min_element: the first of equals
          else if (in.op == Op::kMax) v = v < a ? a : v;
          else if (in.op == Op::kMean) v += a;
          else v += a * a;
        }
        if (in.op == Op::kMean) v /= static_cast<double>(in.count);
        if (in.op == Op::kRms) v = std::sqrt(v / static_cast<double>(in.count));
        top = first;
        stack[top++] = v;
        break;
      }
      default: {
        const double b = stack[--top];
        const double a = stack[top - 1];
        double v = 0.0;
        switch (in.op) {
          case Op::kAnd: v = a != 0.0 && b != 0.0 ? 1.0 : 0.0; break;
          case Op::kOr: v = a != 0.0 || b != 0.0 ? 1.0 : 0.0; break;
          case Op::kAdd: v = a + b; break;
          case Op::kSubtract: v = a - b; break;
          case Op::kMultiply: v = a * b; break;
          case Op::kDivide: v = a / b; break;
          case Op::kLess: v = a < b ? 1.0 : 0.0; break;
          case Op::kLessEqual: v = a <= b ? 1.0 : 0.0; break;
          case Op::kGreater: v = a > b ? 1.0 : 0.0; break;
          case Op::kGreaterEqual: v = a >= b ? 1.0 : 0.0; break;
          case Op::kEqual: v = a == b ? 1.0 : 0.0; break;
          default: v = a != b ? 1.0 : 0.0; break;
        }
        stack[top - 1] = v;
      }
    }
  }
  return top > 0 ? stack[top - 1] : 0.0;
}

}  // namespace mvdc
