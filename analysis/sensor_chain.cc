#include "analysis/sensor_chain.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "framework/graph.h"
#include "sim/urdf_chain.h"

namespace mvdc::analysis {

namespace {

// The controller reads the wrist sensor: a wrist sensor comes with a `sensor:` section (checked at load).
bool reads_wrist(const sim::ScenarioCase& c) { return c.wrist && c.graph && c.graph->has_sensor(); }

}  // namespace

std::string loop_sensor(const sim::ScenarioCase& c) { return reads_wrist(c) ? "wrist" : "force"; }

std::string loop_dead_time_key(const sim::ScenarioCase& c) { return "sensors." + loop_sensor(c) + ".dead_time"; }

double loop_sensor_dead_time(const sim::ScenarioCase& c) {
  return reads_wrist(c) ? c.wrist->dead_time : c.force_sensor.dead_time;
}

SensorChain sensor_chain(const sim::ScenarioCase& c) {
  SensorChain s;
  s.wrist = reads_wrist(c);
  s.dead_time_key = loop_dead_time_key(c);
  s.dead_time = loop_sensor_dead_time(c);
  s.dead_time_samples = static_cast<int>(std::lround(s.dead_time / c.control_period));
  if (s.wrist) {
    s.sensor_tau = c.wrist->time_constant;
    s.tool_mass = c.wrist->tool_mass;
    s.notes.push_back(fmt::format(
        "the controller reads the wrist sensor (sensors.wrist) through its `sensor:` section: the loop has the wrist's "
        "dead time {:.1f} ms and low-pass {}; sensors.force is not in the loop",
        s.dead_time * 1e3, s.sensor_tau > 0.0 ? fmt::format("tau = {:.3f} ms", s.sensor_tau * 1e3) : "none"));
    if (s.tool_mass > 0.0)
      s.notes.push_back(fmt::format(
          "the wrist reads the tool's inertial force -m a with the contact force (m = {:g} kg, the tool point's "
          "acceleration; the rotation's part is left out)",
          s.tool_mass));
    s.notes.push_back(
        "the wrist reading's bias, drift and the tool's weight are taken as conditioned away: the operating point's "
        "contact force is the force the controller regulates");
  } else {
    if (c.force_sensor.cutoff_hz > 0.0) s.sensor_tau = 1.0 / (2.0 * std::numbers::pi * c.force_sensor.cutoff_hz);
    if (c.force_sensor.time_constant > 0.0) s.sensor_tau = c.force_sensor.time_constant;
  }
  if (c.graph && c.graph->has_sensor()) {
    const SensorConditioning& k = c.graph->sensor();
    if (k.has_low_pass) {
      s.conditioning_tau = 1.0 / (2.0 * std::numbers::pi * k.cutoff_frequency);
      s.conditioning_alpha = k.alpha;
      s.notes.push_back(fmt::format(
          "the conditioning's low_pass ({:g} Hz, tau = {:.3f} ms) is a second first-order stage after the sensor's",
          k.cutoff_frequency, s.conditioning_tau * 1e3));
    }
  }
  return s;
}

AxisMatrix sensor_gain(const sim::ScenarioCase& c, const RobotAtPoint& robot, const AxisVector& sensed,
                       std::vector<std::string>& notes) {
  if (!c.graph || !c.graph->has_sensor()) return {};
  const SensorConditioning& k = c.graph->sensor();
  if (!k.has_deadband && k.sign > 0.0) return {};
  const Eigen::Index n = sensed.size();
  AxisMatrix G = AxisMatrix::Identity(n, n) * k.sign;
  if (!k.has_deadband) return G;
  // R_ws at the operating pose: the tool link's orientation (the base is not rotated) and the
  // section's sensor frame, as the conditioner turns the reading
  const Eigen::Matrix3d r_ws = c.robot.urdf.chain->tool_link_pose(robot.q).linear() * k.frame;
  const TaskFrame& frame = c.graph->task_frame();
  const AxisVector world = frame.to_world(sensed);  // graph axes, world frame
  Wrench w = Wrench::Zero();
  for (Eigen::Index a = 0; a < n; ++a) w[k.axis_component[static_cast<std::size_t>(a)]] = world[a];
  // the deadband's input c (sensor frame) is beyond the band where its output, the operating force, is not 0
  Eigen::Matrix<double, 6, 6> slope = Eigen::Matrix<double, 6, 6>::Zero();
  std::string outside, inside;
  bool moments = false;  // the graph has a moment axis (rx, ry, rz)
  for (int component : k.axis_component) moments = moments || component >= 3;
  for (int block = 0; block < (moments ? 2 : 1); ++block) {
    const Eigen::Vector3d local = r_ws.transpose() * w.segment<3>(3 * block);
    const double band = block == 0 ? k.deadband_force : k.deadband_moment;
    const double scale = std::max(1.0, local.norm());
    Eigen::Vector3d g;
    for (int i = 0; i < 3; ++i) {
      g[i] = band > 0.0 && std::abs(local[i]) <= 1e-9 * scale ? 0.0 : 1.0;
      std::string& list = g[i] > 0.0 ? outside : inside;
      list += fmt::format("{}{}{}", list.empty() ? "" : ", ", block ? "m" : "f", "xyz"[i]);
    }
    slope.block<3, 3>(3 * block, 3 * block) = r_ws * g.asDiagonal() * r_ws.transpose();
  }
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b)
      G(a, b) =
          k.sign * slope(k.axis_component[static_cast<std::size_t>(a)], k.axis_component[static_cast<std::size_t>(b)]);
  if (frame.rotated) G = frame.on_axes.transpose() * G * frame.on_axes;
  notes.push_back(fmt::format(
      "the conditioning's deadband ({:g} N, {:g} N*m) is linearised at the operating force: slope 1 outside the band "
      "(sensor frame {}), 0 inside ({}); its offset (the contact force exceeds the force read by the band) is not in "
      "the operating point",
      k.deadband_force, k.deadband_moment, outside.empty() ? "none" : outside, inside.empty() ? "none" : inside));
  return G;
}

}  // namespace mvdc::analysis
