#include "sim/tool_shape.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mvdc::sim {

std::vector<ToolContactPoint> tool_contact_points(const ToolShape& tool) {
  if (!(tool.radius >= 0.0) || !std::isfinite(tool.radius)) {
    throw std::invalid_argument("ToolShape: the radius must be >= 0 m, got " + std::to_string(tool.radius));
  }
  if (tool.point() != (tool.radius == 0.0)) {
    throw std::invalid_argument(tool.point()
                                    ? "ToolShape: a point tool has no radius, got " + std::to_string(tool.radius)
                                    : std::string("ToolShape: a disc or a ball needs a radius > 0 m"));
  }
  if (tool.kind != ToolKind::kDisc) return {ToolContactPoint{}};
  if (tool.ring_points < 3) {
    throw std::invalid_argument("ToolShape: a disc needs at least 3 rim points, got " +
                                std::to_string(tool.ring_points));
  }
  std::vector<ToolContactPoint> points;
  points.reserve(static_cast<std::size_t>(tool.ring_points) + 1);
  points.push_back({Eigen::Vector3d::Zero(), 0.5});
  const double rim_weight = 0.5 / tool.ring_points;
  for (int k = 0; k < tool.ring_points; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / tool.ring_points;  // rad, from the tool frame's x axis
    points.push_back({Eigen::Vector3d(tool.radius * std::cos(angle), tool.radius * std::sin(angle), 0.0), rim_weight});
  }
  return points;
}

}  // namespace mvdc::sim
