#include "tools/check_signs.h"

#include <cmath>

#include <fmt/format.h>

#include "framework/controller.h"

namespace mvdc::sim {

namespace {

using Verdict = AxisSignCheck::Verdict;

std::string signed_axis(double correlation, const std::string& axis) { return (correlation < 0.0 ? "-" : "+") + axis; }

}  // namespace

bool SignCheck::right() const {
  bool pushed = false;
  for (const auto& a : axes) {
    if (a.verdict == Verdict::kNotPushed) continue;
    pushed = true;
    if (a.verdict != Verdict::kRight) return false;
  }
  return pushed;
}

SignCheck check_signs(const ReplayLog& log, std::shared_ptr<const Graph> graph_ptr) {
  const Graph& graph = *graph_ptr;
  std::vector<int> columns;  // the graph axes checked: x, y, z
  SignCheck check;
  for (int i = 0; i < graph.axes(); ++i) {
    const std::string& name = graph.axis_names()[static_cast<std::size_t>(i)];
    if (name != "x" && name != "y" && name != "z") continue;
    columns.push_back(i);
    check.axes.push_back(AxisSignCheck{name});
  }
  const std::size_t n = columns.size();

  Controller controller(graph_ptr, log.joints());
  RobotState robot;
  robot.resize(graph.axes(), log.joints());
  SensorSignals sensors(graph.axes());
  log.fill(0, robot, sensors);
  try {
    controller.reset(robot);
  } catch (const std::invalid_argument& e) {
    throw LogError(fmt::format("{}:{}: error: the controller cannot start at the first row: {}", log.path(),
                               log.line(0), e.what()));
  }
  // sums over the rows after the tare: f_a dx_b, f_a^2, dx_b^2
  std::vector<double> cross(n * n, 0.0), force_squares(n, 0.0), push_squares(n, 0.0);
  AxisVector start;
  bool started = false;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (r > 0) log.fill(r, robot, sensors);
    controller.step(robot, sensors, graph.control_period());
    if (controller.taring()) continue;
    const AxisVector& f = controller.force();
    if (!f.allFinite()) continue;
    if (!started) {
      start = robot.x;
      started = true;
    }
    ++check.rows;
    for (std::size_t a = 0; a < n; ++a) {
      const double fa = f[columns[a]], dxa = robot.x[columns[a]] - start[columns[a]];
      force_squares[a] += fa * fa;
      push_squares[a] += dxa * dxa;
      check.axes[a].push = std::max(check.axes[a].push, std::abs(dxa));
      check.axes[a].largest_force = std::max(check.axes[a].largest_force, std::abs(fa));
      for (std::size_t b = 0; b < n; ++b) cross[a * n + b] += fa * (robot.x[columns[b]] - start[columns[b]]);
    }
  }
  auto correlation = [&](std::size_t a, std::size_t b) {
    const double d = std::sqrt(force_squares[a] * push_squares[b]);
    return d > 0.0 ? cross[a * n + b] / d : 0.0;
  };
  for (std::size_t a = 0; a < n; ++a) {
    AxisSignCheck& c = check.axes[a];
    c.correlation = correlation(a, a);
    if (c.push < kMinPush) continue;  // kNotPushed
    if (c.largest_force < kMinPushForce) {
      c.verdict = Verdict::kNoForce;
      continue;
    }
    std::size_t best = a;
    for (std::size_t b = 0; b < n; ++b) {
      if (check.axes[b].push >= kMinPush && std::abs(correlation(a, b)) > std::abs(correlation(a, best))) best = b;
    }
    const double cb = correlation(a, best);
    if (std::abs(cb) < kMinCorrelation) c.verdict = Verdict::kUnclear;
    else if (best != a) {
      c.verdict = Verdict::kOtherAxis;
      c.follows = static_cast<int>(best);
      c.follows_correlation = cb;
    } else c.verdict = cb > 0.0 ? Verdict::kRight : Verdict::kWrongSign;
  }
  return check;
}

std::string sign_check_report(const std::string& log, const SignCheck& check) {
  std::string out =
      fmt::format("{}: {} rows after the tare; the force the controller used against the push\n", log, check.rows);
  int wrong_sign = 0, pushed = 0;
  std::vector<std::string> rotated;
  for (const auto& a : check.axes) {
    std::string verdict;
    switch (a.verdict) {
      case Verdict::kRight: verdict = "right: the force follows the push, the graph yields to it"; break;
      case Verdict::kWrongSign:
        verdict = "WRONG SIGN: the force points against the push, the graph would push back harder";
        ++wrong_sign;
        break;
      case Verdict::kOtherAxis: {
        const auto& other = check.axes[static_cast<std::size_t>(a.follows)];
        verdict = fmt::format("FRAME: the force follows the push along {} (correlation {:+.2f})",
                              signed_axis(a.follows_correlation, other.axis), a.follows_correlation);
        rotated.push_back(a.axis + " <- " + signed_axis(a.follows_correlation, other.axis));
        break;
      }
      case Verdict::kNoForce:
        verdict = fmt::format("NO FORCE: pushed, but |f| stays below {:g} N (is the axis read at all?)", kMinPushForce);
        break;
      case Verdict::kUnclear:
        verdict = fmt::format(
            "UNCLEAR: the force follows no single push (|correlation| < {:g}); push along one axis "
            "at a time",
            kMinCorrelation);
        break;
      case Verdict::kNotPushed:
        verdict = fmt::format("not pushed (less than {:g} mm): push the tool along {} too", kMinPush * 1e3, a.axis);
        break;
    }
    if (a.verdict != Verdict::kNotPushed) ++pushed;
    out += fmt::format("  {}: push {:.1f} mm, largest |f| {:.2f} N, correlation {:+.2f}: {}\n", a.axis, a.push * 1e3,
                       a.largest_force, a.correlation, verdict);
  }
  if (pushed == 0) {
    out += "likely mistake: none can be told: no axis was pushed\n";
  } else if (check.right()) {
    out += "signs and frame right on every pushed axis\n";
  } else if (!rotated.empty()) {
    std::string pairs;
    for (const auto& p : rotated) pairs += (pairs.empty() ? "" : ", ") + p;
    out += fmt::format(
        "likely mistake: a frame rotation ({}): the sensor frame (sensor.frame) or the frame of the robot's force "
        "estimate is turned against the tool frame\n",
        pairs);
  } else if (wrong_sign == pushed) {
    out +=
        "likely mistake: the sign, on every axis: sensor.sign (or the negation of the robot's force estimate, "
        "docs/conventions.md)\n";
  } else if (wrong_sign > 0) {
    out += "likely mistake: the sign of some axes only: a frame turned by 180 deg (sensor.frame)\n";
  } else {
    out += "likely mistake: unclear: log a slower push, one axis at a time, with the arm compliant\n";
  }
  return out;
}

}  // namespace mvdc::sim
