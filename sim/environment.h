// Static environment objects touched by the robot's tool, with an own penalty contact model
// (docs/simulator.md §3, sim/contact_law.h): a linear spring-damper along the contact normal,
//   F_n = max(0, K * depth - D * v_n),
// plus regularised Coulomb friction (a stick-slip anchor spring capped at mu_s / mu_k F_n) in the
// tangent plane. depth = how far the TOOL POINT is inside the object's true geometry (m), with the
// outward normal of the nearest surface (on a box: the face nearest when the contact started),
// both in closed form (sim/point_inside.h: boxes of any
// orientation, half-spaces, spheres, cylinders with their end caps); v_n = tool-point velocity
// along that normal (m/s, > 0 when separating). Contact starts exactly when the tool point reaches
// the true surface.
//
// The force is computed inside World's solveConstraints() hook from the state at the start of the
// physics step, one spring per (tool point, object) pair, and applied to the tool link as link force
// + torque. A tool with extent (set_tool, sim/tool_shape.h) is a disc, sampled by several penalty
// points, each a pair of its own with its share of the stiffness and damping and its own friction
// anchor, or a ball, whose centre meets the objects grown by its radius; their forces sum to the
// contact force and their moments about the tool point (the ball's friction at its contact point)
// to the contact moment. Bullet's collision detection plays no part in it: the objects are Bullet collision
// objects only for the proximity sensor's ray casts, and carry CF_NO_CONTACT_RESPONSE so Bullet's
// solver never acts on them. Only the tool (its point, its disc's face, its ball) makes contact; robot links
// pass through.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/bullet_config.h"
#include "sim/contact_law.h"
#include "sim/robot_model.h"
#include "sim/tool_shape.h"
#include "sim/world.h"

namespace mvdc::sim {

class Environment final : public StepParticipant {
 public:
  using ObjectId = int;

  /// Registers with `world` (after the robot, so the robot's torques are applied first). The
  /// tool is a point until set_tool().
  Environment(World& world, RobotModel& robot);
  ~Environment() override;
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  /// A box: centre (m, world), half extents (m), orientation (world). Inserted immediately.
  ObjectId add_box(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents,
                   const ContactParams& contact = {},
                   const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity());
  /// An infinite half-space {p : n.p <= offset} (n: outward unit normal, world; offset in m).
  ObjectId add_plane(const Eigen::Vector3d& normal, double offset, const ContactParams& contact = {});
  /// A sphere: centre (m, world), radius (m, > 0).
  ObjectId add_sphere(const Eigen::Vector3d& center, double radius, const ContactParams& contact = {});
  /// A finite cylinder: centre (m, world), radius and length (m, > 0), axis (world direction, not
  /// zero; any length). Its surface is the side and the two flat end caps.
  ObjectId add_cylinder(const Eigen::Vector3d& center, double radius, double length, const Eigen::Vector3d& axis,
                        const ContactParams& contact = {});

  /// Removes an object from the world at run time (contact loss): its force is exactly 0 from the
  /// next physics step on (and its friction anchor is forgotten). insert() puts it back
  /// (re-contact). Both are no-ops when already so.
  void remove(ObjectId id);
  void insert(ObjectId id);
  bool inserted(ObjectId id) const;
  /// Moves a box, sphere or cylinder (m, world; for a cylinder the orientation takes its local z
  /// axis to the world axis). Works inserted or removed; a friction anchor moves with the object.
  void set_pose(ObjectId id, const Eigen::Vector3d& position,
                const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity());
  int size() const { return static_cast<int>(objects_.size()); }

  /// The tool's shape (sim/tool_shape.h); before the first physics step. Throws
  /// std::invalid_argument on a bad shape, or for a tool with extent on a robot that reports no
  /// orientation (RobotModel::tool_frame_world).
  void set_tool(const ToolShape& tool);

  /// Of the LAST physics step (computed from the penetration at its start):
  /// total force of the environment ON the tool, N, world frame;
  const Eigen::Vector3d& contact_force() const { return force_; }
  /// its moment about the tool point, N*m, world frame (0 for a point tool);
  const Eigen::Vector3d& contact_moment() const { return moment_; }
  /// its part tangential to the contact surfaces (Coulomb friction), N, world (0 when frictionless);
  const Eigen::Vector3d& friction_force() const { return friction_force_; }
  /// deepest tool-point penetration over all objects, m (0 without contact);
  double penetration() const { return penetration_; }
  bool in_contact() const { return in_contact_; }
  /// and per object (total, its friction part, whether the contact slid at one of the tool's
  /// points: false while sticking or without contact).
  const Eigen::Vector3d& contact_force(ObjectId id) const;
  const Eigen::Vector3d& friction_force(ObjectId id) const;
  double penetration(ObjectId id) const;
  bool sliding(ObjectId id) const;
  /// The friction state after the last physics step at the tool point (a disc's centre, a ball's
  /// contact point; inactive without contact there).
  const FrictionAnchor& friction_anchor(ObjectId id) const;

  /// The force (N, world) and its moment about the tool point (N*m, world) of the environment ON
  /// the tool at the robot's CURRENT state (the tool and its motion now): exactly what the next
  /// physics step applies, since a step's penalty comes from the state at its start: the same
  /// contact law on the same geometry from the stored friction anchors, which it leaves unchanged.
  struct Wrench3 {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  };
  Wrench3 contact_wrench_now() const;
  Eigen::Vector3d contact_force_now() const { return contact_wrench_now().force; }

  // StepParticipant
  void before_physics_step(double h) override;
  void during_physics_step(double h) override;

 private:
  // The state of one (tool point, object) pair between physics steps.
  struct PointContact {
    FrictionAnchor anchor;
    int face = -1;  // a box's face the point is under since it entered (point_inside.h); -1: outside
  };
  struct Object {
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btCollisionObject> body;
    ContactParams contact;
    bool inserted = false;
    std::vector<PointContact> points;                    // one per tool point, between physics steps
    Eigen::Vector3d force = Eigen::Vector3d::Zero();     // N, world, last step
    Eigen::Vector3d friction = Eigen::Vector3d::Zero();  // N, world, last step
    double penetration = 0.0;                            // m, the deepest tool point's, last step
  };
  // The tool now: its point (m, world) and velocity (m/s, world); with extent, its frame in the
  // world and its angular velocity (rad/s, world).
  struct ToolMotion {
    Eigen::Vector3d point;
    Eigen::Vector3d velocity;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  };
  ObjectId add_object(std::unique_ptr<btCollisionShape> shape, const btTransform& pose, const ContactParams& c);
  Object& object(ObjectId id);
  const Object& object(ObjectId id) const;
  ToolMotion tool_motion() const;
  /// The contact of the tool's point k with object o at the tool's motion `m`: its force into
  /// `force`, a disc's or ball's moment about the tool point added to `moment`, the pair's state after it
  /// into `next` (it may be `from`). Returns the point's depth, m (0 outside: `next` is then reset,
  /// `force` and `moment` untouched).
  double point_contact(const Object& o, const ToolMotion& m, std::size_t k, const PointContact& from,
                       PointContact& next, ContactForce& force, Eigen::Vector3d& moment) const;

  World& world_;
  RobotModel& robot_;
  std::vector<Object> objects_;
  ToolShape tool_;
  std::vector<ToolContactPoint> tool_points_ = tool_contact_points(ToolShape{});
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d friction_force_ = Eigen::Vector3d::Zero();
  double penetration_ = 0.0;
  bool in_contact_ = false;
  // What this stepSimulation call has already added to the tool link (forces persist across the
  // internal substeps of one call, so only the change is added).
  Eigen::Vector3d applied_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d applied_torque_ = Eigen::Vector3d::Zero();
};

}  // namespace mvdc::sim
