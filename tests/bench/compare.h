// Runs the configured graph and its hand-written twin on the same inputs and compares every output
// bit for bit, step by step; counts the heap allocations of Controller::step on the way.
#pragma once

#include <cstdio>
#include <string>

#include "tests/bench/fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc::bench {

struct CompareResult {
  long steps = 0;
  std::uint64_t allocations = 0;  ///< operator new calls inside Controller::step, all steps
  std::string mismatch;           ///< empty when every output matched
};

inline std::string hex(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a (%.17g)", v, v);
  return buffer;
}

/// `vary_dt`: some steps are missed cycles (2 periods) or bad periods (1.5 periods).
template <int N, int J, class Hand>
CompareResult compare_with_hand(const std::shared_ptr<const Graph>& graph, Hand& hand,
                                const std::vector<Sample<N, J>>& samples, long steps, bool vary_dt) {
  CompareResult r;
  Controller controller(graph, J);
  controller.reset(samples.front().robot);
  hand.reset(samples.front().hand);
  const Graph& g = *graph;
  const int approach = g.find("approach"), force_control = g.find("force_control"), admittance = g.find("admittance");
  std::vector<int> integral_at(N, -1), active_at(N, -1);
  for (std::size_t k = 0; k < g.observable_names().size(); ++k) {
    for (int a = 0; a < N; ++a) {
      const std::string axis = g.axis_names()[static_cast<std::size_t>(a)];
      if (g.observable_names()[k] == "force_control.force_error_integral.integral." + axis)
        integral_at[a] = static_cast<int>(k);
      if (g.observable_names()[k] == "force_control.force_error_integral.active." + axis)
        active_at[a] = static_cast<int>(k);
    }
  }
  auto fail = [&r](long step, const std::string& what, double framework, double hand_value) {
    r.mismatch = "step " + std::to_string(step) + ": " + what + ": graph " + hex(framework) + ", hand-written " +
                 hex(hand_value);
  };
  auto check = [&](long step, const std::string& what, const auto& framework, const auto& hand_value) {
    for (Eigen::Index i = 0; i < hand_value.size(); ++i) {
      if (framework.size() != hand_value.size() || !same_bits(framework[i], hand_value[i])) {
        fail(step, what + "[" + std::to_string(i) + "]", framework.size() > i ? framework[i] : 0.0, hand_value[i]);
        return false;
      }
    }
    return true;
  };
  auto check_motion = [&](long step, const char* name, int node, const auto& hand_motion) {
    if (node < 0) return true;
    const NodeMotion& m = controller.motion(node);
    return check(step, std::string(name) + ".x", m.x, hand_motion.x) &&
           check(step, std::string(name) + ".dx", m.dx, hand_motion.dx) &&
           check(step, std::string(name) + ".ddx", m.ddx, hand_motion.ddx);
  };
  for (long k = 0; k < steps; ++k) {
    const Sample<N, J>& s = samples[static_cast<std::size_t>(k) % samples.size()];
    double dt = 0.001;
    if (vary_dt && k % 50 == 49) dt = 0.002;
    if (vary_dt && k % 211 == 210) dt = 0.0015;
    const std::uint64_t before = mvdc::test::operator_new_calls();
    const ControlOutput& out = controller.step(s.robot, s.sensors, dt);
    r.allocations += mvdc::test::operator_new_calls() - before;
    const auto& h = hand.step(s.hand, dt);
    r.steps = k + 1;
    if (out.faults != h.faults) {
      r.mismatch = "step " + std::to_string(k) + ": faults: graph " + std::to_string(out.faults) + ", hand-written " +
                   std::to_string(h.faults);
      return r;
    }
    if (!check(k, "torque", out.torque, h.torque) || !check(k, "task_force", out.task_force, h.task_force)) return r;
    if (!check_motion(k, "approach", approach, hand.approach()) ||
        !check_motion(k, "force_control", force_control, hand.force_control()) ||
        !check_motion(k, "admittance", admittance, hand.admittance())) {
      return r;
    }
    for (int a = 0; a < N; ++a) {
      const auto& obs = controller.state().observables;
      if (!same_bits(obs[static_cast<std::size_t>(integral_at[a])], hand.integral()[a])) {
        fail(k, "integral", obs[static_cast<std::size_t>(integral_at[a])], hand.integral()[a]);
        return r;
      }
      if (!same_bits(obs[static_cast<std::size_t>(active_at[a])], hand.active()[a])) {
        fail(k, "active", obs[static_cast<std::size_t>(active_at[a])], hand.active()[a]);
        return r;
      }
    }
  }
  return r;
}

}  // namespace mvdc::bench
