// Whether a point lies inside one of the environment's shapes, exactly: a box (with its margin;
// Environment sets 0, the true faces) or a half-space. Shared by the contact-force evaluation at a
// control instant (Environment) and the proximity sensor's "touching" case.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "sim/bullet_config.h"

namespace mvdc::sim {

struct PointInside {
  double depth = 0.0;      ///< m (>= 0): distance below the nearest face
  Eigen::Vector3d normal;  ///< outward unit normal of that face, world
};

/// p: world, m. Inside or on the surface: the depth under the nearest face (the one Bullet's
/// sphere-box algorithm takes for a centre inside the box) and its outward normal. nullopt when p
/// lies outside, or for a shape that is neither a btBoxShape nor a btStaticPlaneShape.
std::optional<PointInside> point_inside(const btCollisionObject& object, const Eigen::Vector3d& p);

}  // namespace mvdc::sim
