// Static environment objects touched by the robot's tool point, with an own penalty contact model
// (docs/simulator.md §3): frictionless linear spring-damper along the contact normal,
//   f = max(0, K * depth - D * v_n),
// depth = how far the TOOL POINT is inside the object's true geometry (m), v_n = tool-point velocity
// along the outward normal (m/s, > 0 when separating). Bullet's manifold depth of the tip sphere is
// r + depth, so the environment subtracts the tip radius: contact starts exactly when the tool point
// reaches the true surface, and the boxes keep their true geometry for ray casts.
//
// The force is computed inside World's solveConstraints() hook from the current manifold, one
// aggregated spring per (tool, object) pair (its deepest point; the hook then clears the pair's
// manifold, so no stale points survive into the next step), and applied to the tool link as
// link force + torque. Near an edge the depth and normal are those of the nearest face (point-in-
// box penalty). Objects carry CF_NO_CONTACT_RESPONSE, so Bullet's solver never acts on them.
// Only the robot's tool collider makes contact; other robot links pass through.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/bullet_config.h"
#include "sim/robot_model.h"
#include "sim/world.h"

namespace mvdc::sim {

struct ContactParams {
  double stiffness = 5.0e4;  ///< K, N/m (> 0)
  double damping = 0.0;      ///< D, N*s/m (>= 0)
  double friction = 0.0;     ///< Coulomb coefficient while sliding, mu_k (>= 0; 0: frictionless)
  /// Coulomb coefficient while sticking, mu_s (>= friction); < 0: the same as `friction`.
  double static_friction = -1.0;
};

class Environment final : public StepParticipant {
 public:
  using ObjectId = int;

  /// Registers with `world` (after the robot, so the robot's torques are applied first).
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

  /// Removes an object from the world at run time (contact loss): its force is exactly 0 from the
  /// next physics step on. insert() puts it back (re-contact). Both are no-ops when already so.
  void remove(ObjectId id);
  void insert(ObjectId id);
  bool inserted(ObjectId id) const;
  /// Moves a box (m, world). Works inserted or removed.
  void set_pose(ObjectId id, const Eigen::Vector3d& position,
                const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity());
  int size() const { return static_cast<int>(objects_.size()); }

  /// Of the LAST physics step (computed from the penetration at its start):
  /// total force of the environment ON the tool, N, world frame;
  const Eigen::Vector3d& contact_force() const { return force_; }
  /// its part tangential to the contact surfaces (Coulomb friction), N, world (0 when frictionless);
  const Eigen::Vector3d& friction_force() const { return friction_force_; }
  /// deepest tool-point penetration over all objects, m (0 without contact);
  double penetration() const { return penetration_; }
  bool in_contact() const { return in_contact_; }
  /// and per object.
  const Eigen::Vector3d& contact_force(ObjectId id) const;
  double penetration(ObjectId id) const;

  /// The force of the environment ON the tool at the robot's CURRENT state (tool point and its
  /// velocity now), N, world: exactly the force the next physics step applies, since a step's
  /// penalty comes from the state at its start. Evaluated geometrically (boxes and half-spaces,
  /// sim/point_inside.h), without a narrow phase, so it changes no Bullet state.
  Eigen::Vector3d contact_force_now() const;

  // StepParticipant
  void before_physics_step(double h) override;
  void during_physics_step(double h) override;

 private:
  struct Object {
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btCollisionObject> body;
    ContactParams contact;
    bool inserted = false;
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    double penetration = 0.0;
  };
  ObjectId add_object(std::unique_ptr<btCollisionShape> shape, const btTransform& pose, const ContactParams& c);
  Object& object(ObjectId id);
  const Object& object(ObjectId id) const;

  World& world_;
  RobotModel& robot_;
  std::vector<Object> objects_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d friction_force_ = Eigen::Vector3d::Zero();
  double penetration_ = 0.0;
  bool in_contact_ = false;
  // What this stepSimulation call has already added to the tool link (forces persist across the
  // internal substeps of one call, so only the change is added).
  Eigen::Vector3d applied_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d applied_torque_ = Eigen::Vector3d::Zero();
};

}  // namespace mvdc::sim
