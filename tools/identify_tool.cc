#include "tools/identify_tool.h"

#include <fmt/format.h>

#include "tools/replay_log.h"

namespace mvdc::sim {

ToolIdentificationResult identify_tool_from_log(const std::string& log, const Graph* graph) {
  StaticPoseOptions options;
  ToolIdentificationResult result;
  if (graph && graph->has_sensor()) {
    options.sensor_frame = graph->sensor().frame;
    options.sign = graph->sensor().sign;
    result.gravity = graph->sensor().gravity;
  }
  result.poses = find_static_poses(log, options);
  std::vector<StaticWrenchSample> samples;
  for (const auto& p : result.poses) samples.push_back(p.sample);
  try {
    result.estimate = identify_tool(samples, result.gravity);
  } catch (const IllPosedPoses& e) {
    throw IllPosedPoses(fmt::format("{}: error: {}", log, e.what()));
  }
  return result;
}

std::string tool_identification_report(const std::string& log, const ToolIdentificationResult& r) {
  const ToolEstimate& e = r.estimate;
  std::string out = fmt::format("{}: {} static poses, gravity ({:g}, {:g}, {:g}) m/s^2 (world)\n", log, r.poses.size(),
                                r.gravity.x(), r.gravity.y(), r.gravity.z());
  for (const auto& p : r.poses) {
    const Eigen::Vector3d down = p.sample.sensor_rotation.transpose() * r.gravity.normalized();
    out +=
        fmt::format("  lines {}-{}: gravity along ({:+.3f}, {:+.3f}, {:+.3f}) in the sensor frame, {} rows averaged\n",
                    p.first_line, p.last_line, down.x(), down.y(), down.z(), p.averaged);
  }
  out += fmt::format("mass {:.4f} kg, centre of mass ({:.4f}, {:.4f}, {:.4f}) m (sensor frame)\n", e.mass,
                     e.center_of_mass.x(), e.center_of_mass.y(), e.center_of_mass.z());
  out += fmt::format("bias ({:.4f}, {:.4f}, {:.4f}) N, ({:.5f}, {:.5f}, {:.5f}) N*m (sensor frame, after the sign)\n",
                     e.bias[0], e.bias[1], e.bias[2], e.bias[3], e.bias[4], e.bias[5]);
  out += fmt::format(
      "residual {:.3g} N, {:.3g} N*m rms; condition number {:.3g} (forces), {:.3g} (moments), "
      "at most {:g}\n",
      e.force_residual, e.moment_residual, e.force_condition, e.moment_condition, kMaxToolCondition);
  out += "paste into the graph's sensor: section (a tare: there replaces the bias):\n";
  out += fmt::format("  bias: [{:.4f}, {:.4f}, {:.4f}, {:.5f}, {:.5f}, {:.5f}]\n", e.bias[0], e.bias[1], e.bias[2],
                     e.bias[3], e.bias[4], e.bias[5]);
  out += fmt::format("  tool: {{mass: {:.4f}, center_of_mass: [{:.4f}, {:.4f}, {:.4f}]}}\n", e.mass,
                     e.center_of_mass.x(), e.center_of_mass.y(), e.center_of_mass.z());
  return out;
}

}  // namespace mvdc::sim
