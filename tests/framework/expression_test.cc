// The expression language of `expect:` and `--criterion`: precedence, functions, trace windows,
// the measured/bound description, name checks with suggestions, and located errors.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/config_node.h"
#include "framework/expression.h"

namespace mvdc {
namespace {

// values by name; a trace of t = 0, 0.1, ..., 1.0 s with f = 10 t and g = 1
class TestContext : public ExpressionContext {
 public:
  TestContext() {
    for (int k = 0; k <= 10; ++k) {
      t_.push_back(k * 0.1);
      f_.push_back(10.0 * (k * 0.1));
      g_.push_back(1.0);
    }
  }
  std::optional<double> value(std::string_view name) const override {
    const auto it = values.find(std::string(name));
    if (it == values.end()) return std::nullopt;
    return it->second;
  }
  std::span<const double> times() const override { return t_; }
  std::span<const double> column(std::string_view name) const override {
    if (name == "f") return f_;
    if (name == "g.z") return g_;
    return {};
  }
  std::map<std::string, double> values{{"settling_time", 0.62},
                                       {"steady_state_error", -0.04},
                                       {"contact_losses", 0.0},
                                       {"f_ext.z", 10.0},
                                       {"tau.0", 2.0}};

 private:
  std::vector<double> t_, f_, g_;
};

ExpressionSource plain() { return ExpressionSource::command_line("--criterion", "x"); }

double eval(const std::string& text) { return Expression::parse(text, plain()).evaluate(TestContext()); }

// the first diagnostic of a parse error
std::string parse_error(const std::string& text, const ExpressionSource& source) {
  try {
    Expression::parse(text, source);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string criterion_error(const std::string& text) {
  return parse_error(text, ExpressionSource::command_line("--criterion", text));
}

TEST(Expression, ArithmeticFollowsUsualPrecedence) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("10 / 4 - 1"), 1.5);
  EXPECT_DOUBLE_EQ(eval("8 - 2 - 1"), 5.0);  // left to right
  EXPECT_DOUBLE_EQ(eval("-2 * -3"), 6.0);
  EXPECT_DOUBLE_EQ(eval("--2"), 2.0);
  EXPECT_DOUBLE_EQ(eval("1.5e-3 * 2E3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("1. + 2"), 3.0);  // "1." is a number, ".5" is not (see the errors)
}

TEST(Expression, ComparisonsAndLogicGiveOneOrZero) {
  EXPECT_EQ(eval("1 < 2"), 1.0);
  EXPECT_EQ(eval("2 < 2"), 0.0);
  EXPECT_EQ(eval("2 <= 2"), 1.0);
  EXPECT_EQ(eval("3 > 2"), 1.0);
  EXPECT_EQ(eval("2 >= 3"), 0.0);
  EXPECT_EQ(eval("0.1 + 0.2 == 0.3"), 0.0);  // exact, as doubles are
  EXPECT_EQ(eval("1 != 2"), 1.0);
  EXPECT_EQ(eval("1 < 2 and 2 < 1"), 0.0);
  EXPECT_EQ(eval("1 < 2 or 2 < 1"), 1.0);
  EXPECT_EQ(eval("not 2 < 1"), 1.0);
  // `and` binds tighter than `or`; `not` tighter than both
  EXPECT_EQ(eval("1 < 2 or 1 < 2 and 2 < 1"), 1.0);
  EXPECT_EQ(eval("(1 < 2 or 1 < 2) and 2 < 1"), 0.0);
  EXPECT_EQ(eval("not 1 < 2 or 1 < 2"), 1.0);
  EXPECT_TRUE(Expression::parse("a < 1", plain()).is_condition());
  EXPECT_FALSE(Expression::parse("abs(a)", plain()).is_condition());
}

TEST(Expression, ScalarFunctions) {
  EXPECT_DOUBLE_EQ(eval("abs(-2.5)"), 2.5);
  EXPECT_DOUBLE_EQ(eval("min(3, 1, 2)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("max(3, 1, 2)"), 3.0);
  EXPECT_DOUBLE_EQ(eval("mean(1, 2, 6)"), 3.0);
  EXPECT_DOUBLE_EQ(eval("rms(3, 4)"), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(eval("max(abs(-4), 1 + 2)"), 4.0);
}

TEST(Expression, NamesWithDotsReadTheContext) {
  const auto e = Expression::parse("abs(steady_state_error) < 0.1 and f_ext.z - tau.0 == 8", plain());
  EXPECT_EQ(e.evaluate(TestContext()), 1.0);
  ASSERT_EQ(e.references().size(), 3u);
  EXPECT_EQ(e.references()[0].name, "steady_state_error");
  EXPECT_EQ(e.references()[1].name, "f_ext.z");
  EXPECT_EQ(e.references()[2].name, "tau.0");
  EXPECT_FALSE(e.references()[1].in_window);
  EXPECT_TRUE(e.reads_value("tau.0"));
  EXPECT_FALSE(e.reads_value("tau"));
}

TEST(Expression, WindowsReduceATraceColumnOverInclusiveTimes) {
  // f = 10 t sampled at t = 0.2, 0.3, 0.4, 0.5 (0.3 = 3 * 0.1 is not exact in binary, still inside)
  EXPECT_DOUBLE_EQ(eval("max(f, t=0.2..0.5)"), 5.0);
  EXPECT_DOUBLE_EQ(eval("min(f, t=0.2..0.5)"), 2.0);
  EXPECT_DOUBLE_EQ(eval("mean(f, t=0.2..0.5)"), 3.5);
  EXPECT_DOUBLE_EQ(eval("rms(f, t=0.2..0.5)"), std::sqrt((4.0 + 9.0 + 16.0 + 25.0) / 4.0));
  EXPECT_DOUBLE_EQ(eval("max(abs(f - 4), t=0.2..0.5)"), 2.0);
  EXPECT_DOUBLE_EQ(eval("mean(f * g.z, t=0..1)"), 5.0);
  EXPECT_DOUBLE_EQ(eval("max(f, t=0.25..0.35)"), 3.0);
  // max_step: the largest change between consecutive samples, f^2 = 4, 9, 16, 25; one sample: 0
  EXPECT_DOUBLE_EQ(eval("max_step(f * f, t=0.2..0.5)"), 9.0);
  EXPECT_DOUBLE_EQ(eval("max_step(25 - f * f, t=0.2..0.5)"), 9.0);
  EXPECT_EQ(eval("max_step(f, t=0.25..0.35)"), 0.0);
  // a window inside a scalar call, names outside the window stay values
  const auto e = Expression::parse("max(settling_time, max(f, t=0..0.1)) == 1", plain());
  EXPECT_EQ(e.evaluate(TestContext()), 1.0);
  ASSERT_EQ(e.references().size(), 2u);
  EXPECT_FALSE(e.references()[0].in_window);
  EXPECT_TRUE(e.references()[1].in_window);
  EXPECT_FALSE(e.reads_value("f"));
  ASSERT_EQ(e.windows().size(), 1u);
  EXPECT_EQ(e.windows()[0].begin, 0.0);
  EXPECT_EQ(e.windows()[0].end, 0.1);
}

TEST(Expression, EvaluationErrorsSayWhatIsMissing) {
  TestContext context;
  context.values.erase("settling_time");
  const auto missing = Expression::parse("settling_time < 1", plain());
  EXPECT_THROW(
      {
        try {
          missing.evaluate(context);
        } catch (const ExpressionError& e) {
          EXPECT_STREQ(e.what(), "'settling_time' has no value in this run");
          throw;
        }
      },
      ExpressionError);
  const auto between = Expression::parse("max(f, t=0.31..0.39) < 1", plain());
  try {
    between.evaluate(context);
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_STREQ(e.what(), "no trace samples in t=0.31..0.39");
  }
  const auto column = Expression::parse("max(h, t=0..1) < 1", plain());
  try {
    column.evaluate(context);
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_STREQ(e.what(), "no trace column 'h' in this run");
  }
}

TEST(Expression, CheckDescribesMeasuredValueAndBound) {
  const TestContext context;
  auto outcome = Expression::parse("settling_time < 1.0", plain()).check(context);
  EXPECT_TRUE(outcome.pass);
  EXPECT_EQ(outcome.measured, "settling_time = 0.62, bound < 1.0");
  outcome = Expression::parse("0.7 < settling_time", plain()).check(context);
  EXPECT_FALSE(outcome.pass);
  EXPECT_EQ(outcome.measured, "settling_time = 0.62, bound > 0.7");
  outcome = Expression::parse("max(abs(f - 10), t=0.8..1) < 1.5 and contact_losses == 0", plain()).check(context);
  EXPECT_FALSE(outcome.pass);
  EXPECT_EQ(outcome.measured, "max(abs(f - 10), t=0.8..1) = 2, bound < 1.5; contact_losses = 0, bound == 0");
  outcome = Expression::parse("f_ext.z > tau.0 * 4", plain()).check(context);
  EXPECT_TRUE(outcome.pass);
  EXPECT_EQ(outcome.measured, "f_ext.z = 10, bound > tau.0 * 4 = 8");
  outcome = Expression::parse("abs(steady_state_error) < -(-0.05)", plain()).check(context);
  EXPECT_TRUE(outcome.pass);
  EXPECT_EQ(outcome.measured, "abs(steady_state_error) = 0.04, bound < -(-0.05)");
}

TEST(Expression, ErrorsInAYamlScalarPointAtTheCharacter) {
  const ConfigNode root = load_yaml_string(
      "expect:\n"
      "  - settling_time < 1 and\n"
      "  - 'max(f_ext.z, t=2..1) < 3'\n"
      "  - \"abs(x) <\"\n",
      "s.yaml");
  const ConfigNode list = *root.find("expect");
  EXPECT_EQ(parse_error(list.at(0).text(), ExpressionSource::yaml_scalar(list.at(0))),
            "s.yaml:2:26: error: expect[0]: expected a number, a name or '(', found the end of the expression");
  EXPECT_EQ(parse_error(list.at(1).text(), ExpressionSource::yaml_scalar(list.at(1))),
            "s.yaml:3:19: error: expect[1]: empty window t=2..1: the start must be before the end");
  EXPECT_EQ(parse_error(list.at(2).text(), ExpressionSource::yaml_scalar(list.at(2))),
            "s.yaml:4:14: error: expect[2]: expected a number, a name or '(', found the end of the expression");
}

TEST(Expression, SyntaxErrorsOnTheCommandLine) {
  const auto at = [](const std::string& text, int column, const std::string& message) {
    return "--criterion " + text + ":1:" + std::to_string(column) + ": error: " + message;
  };
  std::string t = "settling_time < 1 && x";
  EXPECT_EQ(criterion_error(t), at(t, 19, "unexpected character '&'; write 'and'"));
  t = "a || b";
  EXPECT_EQ(criterion_error(t), at(t, 3, "unexpected character '|'; write 'or'"));
  t = "!a";
  EXPECT_EQ(criterion_error(t), at(t, 1, "unexpected character '!'; write 'not' for negation"));
  t = "a = 1";
  EXPECT_EQ(criterion_error(t), at(t, 3, "'=' is not a comparison; write '=='"));
  t = "0 < a < 1";
  EXPECT_EQ(criterion_error(t), at(t, 7, "comparisons do not chain; write 'a < x and x < b'"));
  t = "(a < 1";
  EXPECT_EQ(criterion_error(t), at(t, 7, "expected ')', found the end of the expression"));
  t = "a < 1)";
  EXPECT_EQ(criterion_error(t), at(t, 6, "unexpected ')' after a complete expression"));
  t = "a b";
  EXPECT_EQ(criterion_error(t), at(t, 3, "unexpected 'b' after a complete expression"));
  t = "";
  EXPECT_EQ(criterion_error(t), at(t, 1, "empty expression; write a condition such as 'settling_time < 1'"));
  t = "a < 1 and";
  EXPECT_EQ(criterion_error(t), at(t, 10, "expected a number, a name or '(', found the end of the expression"));
  t = "and a";
  EXPECT_EQ(criterion_error(t), at(t, 1, "expected a value before 'and'"));
  t = "a < 1e";
  EXPECT_EQ(criterion_error(t), at(t, 6, "expected the exponent's digits after 'e'"));
  t = "a < 2ms";
  EXPECT_EQ(criterion_error(t), at(t, 6, "unexpected 'm' after the number '2'"));
  t = "f_ext. < 1";
  EXPECT_EQ(criterion_error(t), at(t, 6, "a name cannot end with '.': 'f_ext.'"));
  t = "a < .5";
  EXPECT_EQ(criterion_error(t), at(t, 5, "unexpected character '.'"));
  t = "a # b";
  EXPECT_EQ(criterion_error(t), at(t, 3, "unexpected character '#'"));
}

TEST(Expression, TypeErrorsBetweenNumbersAndConditions) {
  const auto at = [](const std::string& text, int column, const std::string& message) {
    return "--criterion " + text + ":1:" + std::to_string(column) + ": error: " + message;
  };
  std::string t = "a and b < 1";
  EXPECT_EQ(criterion_error(t),
            at(t, 1, "'and' needs a condition (a comparison such as 'x < 1'), found the number 'a'"));
  t = "a < 1 or b";
  EXPECT_EQ(criterion_error(t),
            at(t, 10, "'or' needs a condition (a comparison such as 'x < 1'), found the number 'b'"));
  t = "not a";
  EXPECT_EQ(criterion_error(t),
            at(t, 5, "'not' needs a condition (a comparison such as 'x < 1'), found the number 'a'"));
  t = "(a < 1) + 1 > 0";
  EXPECT_EQ(criterion_error(t), at(t, 1, "'+' needs a number, found the condition '(a < 1)'"));
  t = "-(a < 1)";
  EXPECT_EQ(criterion_error(t), at(t, 2, "'-' needs a number, found the condition '(a < 1)'"));
  t = "abs(a < 1) > 0";
  EXPECT_EQ(criterion_error(t), at(t, 5, "abs() needs a number, found the condition 'a < 1'"));
}

TEST(Expression, FunctionAndWindowErrors) {
  const auto at = [](const std::string& text, int column, const std::string& message) {
    return "--criterion " + text + ":1:" + std::to_string(column) + ": error: " + message;
  };
  std::string t = "maxx(a) < 1";
  EXPECT_EQ(criterion_error(t),
            at(t, 1, "unknown function 'maxx' (did you mean 'max'?); functions: abs, max, max_step, mean, min, rms"));
  t = "sqrt(a) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 1, "unknown function 'sqrt'; functions: abs, max, max_step, mean, min, rms"));
  t = "abs(a, b) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 1, "abs() takes one argument, found 2"));
  t = "max() < 1";
  EXPECT_EQ(criterion_error(t), at(t, 5, "max() needs an argument"));
  t = "max(a b) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 7, "expected ',' or ')' in the arguments of max(), found 'b'"));
  t = "abs(f, t=1..2) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 8, "abs() has no window form; write e.g. max(abs(EXPR), t=A..B)"));
  t = "max_step(f) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 1, "max_step() reads a trace window: max_step(EXPR, t=A..B)"));
  t = "max(f, g, t=1..2) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 11,
                                   "a window function reads one expression: max(EXPR, t=A..B), found 2 "
                                   "expressions before the window"));
  t = "max(t=1..2, f) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 11, "the window comes last: max(EXPR, t=A..B)"));
  t = "max(f, t=2..1) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 8, "empty window t=2..1: the start must be before the end"));
  t = "max(f, t=2..2) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 8, "empty window t=2..2: the start must be before the end"));
  t = "max(f, t=-1..2) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 10, "expected the window's start time in s after 't=', found '-'"));
  t = "max(f, t=1...2) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 13, "unexpected character '.'"));
  t = "max(f, t=1,2) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 11, "expected '..' between the window's start and end times, found ','"));
  t = "max(f, t=1..) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 13, "expected the window's end time in s after '..', found ')'"));
  t = "max(max(f, t=0..1), t=0..2) < 1";
  EXPECT_EQ(criterion_error(t), at(t, 21, "a window cannot contain another window"));
}

TEST(Expression, CheckNamesSuggestsTheClosest) {
  const ConfigNode root = load_yaml_string("expect: setling_time < 1 and max(f_ext.y, t=0..6) < 2\n", "s.yaml");
  const ConfigNode value = *root.find("expect");
  const auto e = Expression::parse(value.text(), ExpressionSource::yaml_scalar(value));
  ExpressionNames names;
  names.values = {"steady_state_error", "settling_time", "peak_force"};
  names.columns = std::vector<std::string>{"t", "f_ext.x", "f_ext.z"};
  Diagnostics diagnostics;
  e.check_names(names, diagnostics);
  e.check_windows(5.0, diagnostics);
  EXPECT_EQ(diagnostics.to_string(),
            "s.yaml:1:9: error: expect: unknown metric 'setling_time' (did you mean 'settling_time'?)\n"
            "s.yaml:1:34: error: expect: unknown trace column 'f_ext.y' (did you mean 'f_ext.x'?)\n"
            "s.yaml:1:43: error: expect: window t=0..6 ends after the run's duration (5 s)\n");

  // where there is no trace (a sweep's criterion), windows are errors
  ExpressionNames summary_only;
  summary_only.values = {"settling_time", "ripple"};
  Diagnostics d2;
  Expression::parse("settling_time < 1 and max(f, t=0..1) < 1 or overshoot > 2", plain()).check_names(summary_only, d2);
  EXPECT_EQ(d2.to_string(),
            "--criterion x:1:45: error: unknown metric 'overshoot'; metrics: ripple, settling_time\n"
            "--criterion x:1:30: error: trace windows are not available here, only metrics\n");
}

TEST(Expression, CheckIsCondition) {
  Diagnostics diagnostics;
  Expression::parse("abs(settling_time)", plain()).check_is_condition(diagnostics);
  Expression::parse("settling_time < 1", plain()).check_is_condition(diagnostics);
  EXPECT_EQ(diagnostics.to_string(),
            "--criterion x:1:1: error: expected a condition (a comparison such as 'settling_time < 1'), found the "
            "number 'abs(settling_time)'\n");
}

}  // namespace
}  // namespace mvdc
