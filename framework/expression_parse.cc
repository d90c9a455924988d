// The expression language's lexer and recursive-descent parser: text -> Expression::Node tree,
// with the names read and the trace windows (Expression::parse). Evaluation: expression_evaluate.cc.
#include "framework/expression.h"

#include "framework/expression_node.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <optional>
#include <utility>

#include <fmt/format.h>

namespace mvdc {

namespace {

using Node = Expression::Node;

struct FunctionName {
  const char* name;
  Node::Function function;
};
constexpr FunctionName kFunctions[] = {{"abs", Node::Function::kAbs},          {"max", Node::Function::kMax},
                                       {"max_step", Node::Function::kMaxStep}, {"mean", Node::Function::kMean},
                                       {"min", Node::Function::kMin},          {"rms", Node::Function::kRms}};

std::vector<std::string> function_names() {
  std::vector<std::string> out;
  for (const auto& entry : kFunctions) out.emplace_back(entry.name);
  return out;
}

struct Token {
  enum class Kind { kNumber, kName, kOperator, kAssign, kDotDot, kOpen, kClose, kComma, kEnd };
  Kind kind = Kind::kEnd;
  std::string text;
  double number = 0.0;
  std::size_t begin = 0, end = 0;
};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

// recursive descent over the token list; the first error throws
class ExpressionParser {
 public:
  ExpressionParser(Expression& out, std::string_view text, const ExpressionSource& source)
      : out_(out), text_(text), source_(source) {}

  std::unique_ptr<Node> parse() {
    tokenize();
    if (tokens_.front().kind == Token::Kind::kEnd)
      fail(0, "empty expression; write a condition such as 'settling_time < 1'");
    auto root = parse_or();
    if (peek().kind != Token::Kind::kEnd)
      fail(peek().begin, fmt::format("unexpected {} after a complete expression", describe(peek())));
    return root;
  }

 private:
  [[noreturn]] void fail(std::size_t offset, std::string message) const {
    SourceMark mark = source_.start;
    if (mark.line > 0) mark.column += static_cast<int>(offset);
    throw ConfigError({Diagnostic{mark, source_.path, std::move(message)}});
  }

  std::string describe(const Token& t) const {
    if (t.kind == Token::Kind::kEnd) return "the end of the expression";
    return fmt::format("'{}'", t.text);
  }

  // lexer
  void tokenize() {
    std::size_t i = 0;
    while (i < text_.size()) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      Token t;
      t.begin = i;
      if (is_digit(c)) {
        std::size_t j = i;
        while (j < text_.size() && is_digit(text_[j])) ++j;
        // a '.' belongs to the number unless it starts '..' (a window's range)
        if (j < text_.size() && text_[j] == '.' && !(j + 1 < text_.size() && text_[j + 1] == '.')) {
          ++j;
          while (j < text_.size() && is_digit(text_[j])) ++j;
        }
        if (j < text_.size() && (text_[j] == 'e' || text_[j] == 'E')) {
          std::size_t k = j + 1;
          if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
          if (k < text_.size() && is_digit(text_[k])) {
            while (k < text_.size() && is_digit(text_[k])) ++k;
            j = k;
          } else {
            fail(j, "expected the exponent's digits after 'e'");
          }
        }
        if (j < text_.size() && is_name_start(text_[j]))
          fail(j, fmt::format("unexpected '{}' after the number '{}'", text_[j], text_.substr(i, j - i)));
        t.kind = Token::Kind::kNumber;
        t.text = std::string(text_.substr(i, j - i));
        t.number = std::strtod(t.text.c_str(), nullptr);
        i = j;
      } else if (is_name_start(c)) {
        // a name: identifiers joined by dots (f_ext.z, tau.0)
        std::size_t j = i;
        while (j < text_.size() && is_name_char(text_[j])) ++j;
        while (j + 1 < text_.size() && text_[j] == '.' && is_name_char(text_[j + 1])) {
          ++j;
          while (j < text_.size() && is_name_char(text_[j])) ++j;
        }
        if (j < text_.size() && text_[j] == '.' && !(j + 1 < text_.size() && text_[j + 1] == '.'))
          fail(j, fmt::format("a name cannot end with '.': '{}'", text_.substr(i, j + 1 - i)));
        t.kind = Token::Kind::kName;
        t.text = std::string(text_.substr(i, j - i));
        i = j;
      } else if (c == '.' && i + 1 < text_.size() && text_[i + 1] == '.') {
        t.kind = Token::Kind::kDotDot;
        t.text = "..";
        i += 2;
      } else if (c == '<' || c == '>' || c == '=' || c == '!') {
        const bool two = i + 1 < text_.size() && text_[i + 1] == '=';
        if (c == '!' && !two) fail(i, "unexpected character '!'; write 'not' for negation");
        t.text = std::string(text_.substr(i, two ? 2 : 1));
        t.kind = (c == '=' && !two) ? Token::Kind::kAssign : Token::Kind::kOperator;
        i += two ? 2 : 1;
      } else if (c == '+' || c == '-' || c == '*' || c == '/') {
        t.kind = Token::Kind::kOperator;
        t.text = std::string(1, c);
        ++i;
      } else if (c == '(' || c == ')' || c == ',') {
        t.kind = c == '(' ? Token::Kind::kOpen : c == ')' ? Token::Kind::kClose : Token::Kind::kComma;
        t.text = std::string(1, c);
        ++i;
      } else if (c == '&') {
        fail(i, "unexpected character '&'; write 'and'");
      } else if (c == '|') {
        fail(i, "unexpected character '|'; write 'or'");
      } else {
        fail(i, fmt::format("unexpected character '{}'", c));
      }
      t.end = i;
      tokens_.push_back(std::move(t));
    }
    Token end;
    end.begin = end.end = text_.size();
    tokens_.push_back(end);
  }

  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  const Token& next() {
    const Token& t = tokens_[pos_];
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return t;
  }
  bool at_keyword(std::string_view word) const { return peek().kind == Token::Kind::kName && peek().text == word; }
  bool at_operator(std::string_view op) const { return peek().kind == Token::Kind::kOperator && peek().text == op; }
  static bool is_keyword(const std::string& word) { return word == "and" || word == "or" || word == "not"; }

  std::string_view source_text(const Node& n) const { return text_.substr(n.begin, n.end - n.begin); }

  // operand type checks: conditions and numbers do not mix
  void require_number(const Node& n, std::string_view context) const {
    if (n.is_condition())
      fail(n.begin, fmt::format("{} needs a number, found the condition '{}'", context, source_text(n)));
  }
  void require_condition(const Node& n, std::string_view context) const {
    if (!n.is_condition())
      fail(n.begin, fmt::format("{} needs a condition (a comparison such as 'x < 1'), found the number '{}'", context,
                                source_text(n)));
  }

  std::unique_ptr<Node> make(Node::Kind kind, std::size_t begin, std::size_t end) {
    auto n = std::make_unique<Node>();
    n->kind = kind;
    n->begin = begin;
    n->end = end;
    return n;
  }

  std::unique_ptr<Node> logical(Node::Kind kind, std::unique_ptr<Node> lhs, std::unique_ptr<Node> rhs,
                                std::string_view word) {
    const std::string context = fmt::format("'{}'", word);
    require_condition(*lhs, context);
    require_condition(*rhs, context);
    auto n = make(kind, lhs->begin, rhs->end);
    n->children.push_back(std::move(lhs));
    n->children.push_back(std::move(rhs));
    return n;
  }

  std::unique_ptr<Node> parse_or() {
    auto lhs = parse_and();
    while (at_keyword("or")) {
      next();
      lhs = logical(Node::Kind::kOr, std::move(lhs), parse_and(), "or");
    }
    return lhs;
  }

  std::unique_ptr<Node> parse_and() {
    auto lhs = parse_not();
    while (at_keyword("and")) {
      next();
      lhs = logical(Node::Kind::kAnd, std::move(lhs), parse_not(), "and");
    }
    return lhs;
  }

  std::unique_ptr<Node> parse_not() {
    if (at_keyword("not")) {
      const std::size_t begin = next().begin;
      auto operand = parse_not();
      require_condition(*operand, "'not'");
      auto n = make(Node::Kind::kNot, begin, operand->end);
      n->children.push_back(std::move(operand));
      return n;
    }
    return parse_comparison();
  }

  std::unique_ptr<Node> parse_comparison() {
    auto lhs = parse_additive();
    if (peek().kind == Token::Kind::kAssign) fail(peek().begin, "'=' is not a comparison; write '=='");
    if (!(at_operator("<") || at_operator("<=") || at_operator(">") || at_operator(">=") || at_operator("==") ||
          at_operator("!=")))
      return lhs;
    const Token op = next();
    const std::string context = fmt::format("'{}'", op.text);
    require_number(*lhs, context);
    auto rhs = parse_additive();
    require_number(*rhs, context);
    if (at_operator("<") || at_operator("<=") || at_operator(">") || at_operator(">=") || at_operator("==") ||
        at_operator("!="))
      fail(peek().begin, "comparisons do not chain; write 'a < x and x < b'");
    auto n = make(Node::Kind::kCompare, lhs->begin, rhs->end);
    n->op = op.text;
    n->children.push_back(std::move(lhs));
    n->children.push_back(std::move(rhs));
    return n;
  }

  std::unique_ptr<Node> arithmetic(const std::string& op, std::unique_ptr<Node> lhs, std::unique_ptr<Node> rhs) {
    const std::string context = fmt::format("'{}'", op);
    require_number(*lhs, context);
    require_number(*rhs, context);
    auto n = make(Node::Kind::kArithmetic, lhs->begin, rhs->end);
    n->op = op;
    n->children.push_back(std::move(lhs));
    n->children.push_back(std::move(rhs));
    return n;
  }

  std::unique_ptr<Node> parse_additive() {
    auto lhs = parse_term();
    while (at_operator("+") || at_operator("-")) {
      const std::string op = next().text;
      lhs = arithmetic(op, std::move(lhs), parse_term());
    }
    return lhs;
  }

  std::unique_ptr<Node> parse_term() {
    auto lhs = parse_unary();
    while (at_operator("*") || at_operator("/")) {
      const std::string op = next().text;
      lhs = arithmetic(op, std::move(lhs), parse_unary());
    }
    return lhs;
  }

  std::unique_ptr<Node> parse_unary() {
    if (at_operator("-")) {
      const std::size_t begin = next().begin;
      auto operand = parse_unary();
      require_number(*operand, "'-'");
      auto n = make(Node::Kind::kNegate, begin, operand->end);
      n->children.push_back(std::move(operand));
      return n;
    }
    return parse_primary();
  }

  std::unique_ptr<Node> parse_primary() {
    const Token& t = peek();
    switch (t.kind) {
      case Token::Kind::kNumber: {
        next();
        auto n = make(Node::Kind::kNumber, t.begin, t.end);
        n->number = t.number;
        return n;
      }
      case Token::Kind::kOpen: {
        const std::size_t begin = next().begin;
        auto inner = parse_or();
        if (peek().kind != Token::Kind::kClose)
          fail(peek().begin, fmt::format("expected ')', found {}", describe(peek())));
        // the parentheses belong to the value's text
        inner->begin = begin;
        inner->end = next().end;
        return inner;
      }
      case Token::Kind::kName: {
        if (is_keyword(t.text)) fail(t.begin, fmt::format("expected a value before '{}'", t.text));
        if (peek(1).kind == Token::Kind::kOpen) return parse_call();
        next();
        auto n = make(Node::Kind::kName, t.begin, t.end);
        n->reference = out_.references_.size();
        out_.references_.push_back({t.text, mark_at(t.begin), false});
        return n;
      }
      default: fail(t.begin, fmt::format("expected a number, a name or '(', found {}", describe(t)));
    }
  }

  SourceMark mark_at(std::size_t offset) const {
    SourceMark mark = source_.start;
    if (mark.line > 0) mark.column += static_cast<int>(offset);
    return mark;
  }

  bool at_window() const {
    return peek().kind == Token::Kind::kName && peek().text == "t" && peek(1).kind == Token::Kind::kAssign;
  }

  std::unique_ptr<Node> parse_call() {
    const Token name = next();
    next();  // '('
    const auto* entry = std::find_if(std::begin(kFunctions), std::end(kFunctions),
                                     [&](const FunctionName& f) { return name.text == f.name; });
    if (entry == std::end(kFunctions)) {
      const std::string near = closest_name(name.text, function_names());
      fail(name.begin,
           fmt::format("unknown function '{}'{}; functions: {}", name.text,
                       near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near), join_names(function_names())));
    }
    const std::size_t first_reference = out_.references_.size();
    const std::size_t first_window = out_.windows_.size();
    std::vector<std::unique_ptr<Node>> args;
    std::optional<ExpressionWindow> window;
    std::size_t window_offset = 0;
    if (peek().kind == Token::Kind::kClose) fail(peek().begin, fmt::format("{}() needs an argument", name.text));
    while (true) {
      if (at_window()) {
        window_offset = peek().begin;
        window = parse_window();
        if (peek().kind != Token::Kind::kClose)
          fail(peek().begin, fmt::format("the window comes last: {}(EXPR, t=A..B)", name.text));
        break;
      }
      auto arg = parse_or();
      require_number(*arg, fmt::format("{}()", name.text));
      args.push_back(std::move(arg));
      if (peek().kind == Token::Kind::kComma) {
        next();
        continue;
      }
      if (peek().kind != Token::Kind::kClose)
        fail(peek().begin,
             fmt::format("expected ',' or ')' in the arguments of {}(), found {}", name.text, describe(peek())));
      break;
    }
    const std::size_t end = next().end;  // ')'

    auto n = make(Node::Kind::kCall, name.begin, end);
    n->function = entry->function;
    if (window) {
      if (entry->function == Node::Function::kAbs)
        fail(window_offset, "abs() has no window form; write e.g. max(abs(EXPR), t=A..B)");
      if (args.size() != 1)
        fail(window_offset, fmt::format("a window function reads one expression: {}(EXPR, t=A..B), found {} "
                                        "expressions before the window",
                                        name.text, args.size()));
      if (out_.windows_.size() != first_window) fail(window_offset, "a window cannot contain another window");
      for (std::size_t r = first_reference; r < out_.references_.size(); ++r) out_.references_[r].in_window = true;
      n->kind = Node::Kind::kWindowCall;
      n->window = out_.windows_.size();
      out_.windows_.push_back(*window);
    } else if (entry->function == Node::Function::kMaxStep) {
      fail(name.begin, "max_step() reads a trace window: max_step(EXPR, t=A..B)");
    } else if (entry->function == Node::Function::kAbs && args.size() != 1) {
      fail(name.begin, fmt::format("abs() takes one argument, found {}", args.size()));
    }
    n->children = std::move(args);
    return n;
  }

  // t=BEGIN..END with non-negative numbers, BEGIN < END
  ExpressionWindow parse_window() {
    const Token t = next();
    next();  // '='
    ExpressionWindow w;
    w.mark = mark_at(t.begin);
    if (peek().kind != Token::Kind::kNumber)
      fail(peek().begin, fmt::format("expected the window's start time in s after 't=', found {}", describe(peek())));
    w.begin = next().number;
    if (peek().kind != Token::Kind::kDotDot)
      fail(peek().begin,
           fmt::format("expected '..' between the window's start and end times, found {}", describe(peek())));
    next();
    if (peek().kind != Token::Kind::kNumber)
      fail(peek().begin, fmt::format("expected the window's end time in s after '..', found {}", describe(peek())));
    const Token end = next();
    w.end = end.number;
    if (!(w.begin < w.end))
      fail(t.begin, fmt::format("empty window t={}: the start must be before the end",
                                text_.substr(t.begin + 2, end.end - t.begin - 2)));
    return w;
  }

  Expression& out_;
  std::string_view text_;
  const ExpressionSource& source_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

Expression Expression::parse(std::string_view text, const ExpressionSource& source) {
  Expression e;
  e.text_ = std::string(text);
  e.source_ = source;
  ExpressionParser parser(e, e.text_, source);
  e.root_ = parser.parse();
  return e;
}

}  // namespace mvdc
