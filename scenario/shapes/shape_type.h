// One shape of a scenario's environment objects (box, plane, sphere, cylinder): everything the
// runner and the analysis know of it in one table, one file per shape (scenario/shapes/<shape>.cc,
// its geometry and keys in <shape>.h), registered by its place in ShapeGeometry
// (shape_geometry.h). The closed forms themselves are sim/point_inside.h's, shared with the simulator.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "scenario/scenario.h"
#include "sim/environment.h"
#include "sim/point_inside.h"

namespace mvdc::sim {

/// A normal component below this pushes nothing (rounding of a rotation about a world axis is ~1e-16).
constexpr double kShapeFacing = 1e-9;

/// Whether the tool could be pushed along `push` (world, unit): the tool point q and the push e in
/// the shape's own frame, and the tool's depth and outward normal (world) when it starts inside.
struct PushQuery {
  Eigen::Vector3d q;
  Eigen::Vector3d e;
  Eigen::Vector3d push;
  std::optional<PointInside> in;
};

/// A flat face offered to the linear analysis: world-aligned, n.p <= offset inside.
struct AlignedFace {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< world, outward
  double offset = 0.0;                                ///< m
  int axis = -1;                                      ///< the face's world axis (-1: a plane)
};

/// Points (m) in a plane of two world axes, in order around an outline.
using Outline = std::vector<std::pair<double, double>>;

/// Each function is handed an object of this shape (ObjectSpec::geometry holds its geometry).
struct ShapeType {
  const char* name;               ///< its `type:` under environment.objects
  std::vector<std::string> keys;  ///< its own shape keys (the common ones: scenario_keys::object())
  /// Whether it has a pose (center, frame); false: its keys are world coordinates (a plane), and
  /// its own frame is the world's.
  bool placed;
  /// Reads its shape keys from the object's mapping into o, every error to d.
  void (*read)(MappingReader& r, ObjectSpec& o, Diagnostics& d);
  /// Its own frame: p_world = origin + frame * p_local (placed shapes).
  Eigen::Vector3d (*origin)(const ObjectSpec& o);
  Eigen::Matrix3d (*frame)(const ObjectSpec& o);
  /// Depth (m) and outward normal (own frame) of the point `local` (own frame); nullopt outside.
  std::optional<PointInside> (*inside)(const ObjectSpec& o, const Eigen::Vector3d& local);
  /// Whether the ray q + t e (own frame, t >= 0, any length) from a point q outside meets it.
  bool (*ray_meets)(const ObjectSpec& o, const Eigen::Vector3d& q, const Eigen::Vector3d& e);
  /// Whether its contact force can push the tool along PushQuery::push (the outward normal of a
  /// part of its surface the tool starts in front of, or the way out when inside).
  bool (*can_push)(const ObjectSpec& o, const PushQuery& query);
  /// The largest |cos| between a unit direction (world) and a flat face normal; nullopt for a
  /// round shape (a normal in every direction).
  std::optional<double> (*face_alignment)(const ObjectSpec& o, const Eigen::Vector3d& direction);
  /// The face the point p (world, m) presses, of the faces whose normal lies along a world axis
  /// with world_in_task[axis], least depth first; nullopt outside or for a shape the linear
  /// analysis does not model this way.
  std::optional<AlignedFace> (*aligned_face)(const ObjectSpec& o, const Eigen::Vector3d& p,
                                             const std::vector<bool>& world_in_task);
  /// Whether the point p (world, m) lies within the edges of the face aligned_face() gave on
  /// world axis `axis` (a plane's face has none).
  bool (*within_face)(const ObjectSpec& o, int axis, const Eigen::Vector3d& p);
  /// How the stability analysis's refusal names it ("a sphere", "a rotated box"): it models only
  /// the faces aligned_face() gives; nullptr for an object it models.
  const char* (*unmodelled)(const ObjectSpec& o);
  /// Its outline in the plane of world axes h (horizontal) and v, for the path plot and the view;
  /// empty for none.
  Outline (*outline)(const ObjectSpec& o, int h, int v);
  /// Puts it into the simulated environment.
  Environment::ObjectId (*add)(Environment& env, const ObjectSpec& o);
  /// Grows it by `by` m (>= 0) as sim/point_inside.h does for a ball tool's centre: its faces and
  /// curved sides moved out by `by` (a box's and a cylinder's edges stay square).
  void (*grow)(ObjectSpec& o, double by);
};

/// Every shape, in ShapeGeometry's order (the order the messages list them).
const std::vector<const ShapeType*>& shape_types();
/// The shape of an object: the entry at its geometry's index.
const ShapeType& shape_type(const ObjectSpec& o);

/// The geometry of an object of shape G (the shape's own functions; std::bad_variant_access otherwise).
template <class G>
const G& geometry(const ObjectSpec& o) {
  return std::get<G>(o.geometry);
}

/// The objects as the tool's contact point meets them: grown by a ball tool's radius (ShapeType::grow),
/// as they are for a point or a disc.
std::vector<ObjectSpec> objects_for_tool(const std::vector<ObjectSpec>& objects, const ToolShape& tool);

/// Depth (m) and outward normal (world) of the world point p under the object's nearest surface; nullopt outside.
std::optional<PointInside> object_inside(const ObjectSpec& o, const Eigen::Vector3d& p);

/// The face a round shape (sphere, cylinder) offers the linear analysis at the world point p (m):
/// the plane tangent to the surface nearest to p, with its outward normal (world); nullopt outside.
std::optional<AlignedFace> tangent_face(const ObjectSpec& o, const Eigen::Vector3d& p);

/// The parameter interval [t0, t1] where lo <= p + t d <= hi along one coordinate (t0 > t1: none).
std::pair<double, double> slab(double p, double d, double lo, double hi);

}  // namespace mvdc::sim
