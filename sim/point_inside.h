// Whether a point lies inside one of the environment's shapes, exactly, and how deep under which
// face: a box (with its margin; Environment sets 0, the true faces), a half-space, a sphere, or a
// finite cylinder (side and end caps). Closed forms on the shape's own parameters, shared by the
// penalty contact (Environment: depth and normal of every physics step and of contact_force_now),
// the proximity sensor's "touching" case and the scenario checks (runner/).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "sim/bullet_config.h"

namespace mvdc::sim {

struct PointInside {
  double depth = 0.0;                                 ///< m (>= 0): distance below the nearest surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward unit normal of that surface
  int face = -1;  ///< a box's face it is under: 2 * axis + (1 on the + side), 0..5; -1 for other shapes
};

// The closed forms, in the shape's own frame (p and the normal in that frame). Inside or on the
// surface: the depth under the nearest surface and its outward normal; nullopt outside.

/// Box centred at the origin with half extents `half` (m): under `face` (PointInside::face) when
/// it is 0..5, else under the nearest face. The penalty contact keeps the face a point entered
/// through for as long as it stays inside, so that a tool sliding over an edge is pushed out of
/// the face it presses until it leaves the box, never sideways by the side face it nears.
std::optional<PointInside> inside_box(const Eigen::Vector3d& p, const Eigen::Vector3d& half, int face = -1);
/// Sphere of `radius` (m) about the origin: depth = radius - |p|, normal = p / |p| (+z at the centre).
std::optional<PointInside> inside_sphere(const Eigen::Vector3d& p, double radius);
/// Cylinder about the z axis, |z| <= half_length, x^2 + y^2 <= radius^2 (m): the nearer of the side
/// (depth radius - rho, normal radial; +x on the axis) and the end cap (depth half_length - |z|,
/// normal +-z).
std::optional<PointInside> inside_cylinder(const Eigen::Vector3d& p, double radius, double half_length);
/// Half-space {p : n.p <= offset} (n: outward unit normal): depth offset - n.p.
std::optional<PointInside> inside_half_space(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double offset);

/// p: world, m; the normal in world. For a btBoxShape, btStaticPlaneShape, btSphereShape or
/// btCylinderShape (any up axis) placed by the object's world transform; nullopt outside, or for
/// any other shape (the robot's compound tip, for instance). `box_face`: a box's face to stay
/// under (inside_box), -1 for the nearest.
/// `grown` (m, >= 0): the object grown by it, for the centre of a ball of that radius (a box and a
/// cylinder grown as a box and a cylinder: exact on their faces and curved sides, with square edges
/// where the ball's sum with them is rounded, within `grown` of an edge).
std::optional<PointInside> point_inside(const btCollisionObject& object, const Eigen::Vector3d& p, int box_face = -1,
                                        double grown = 0.0);

}  // namespace mvdc::sim
