// The Bullet world: a btMultiBodyDynamicsWorld whose solveConstraints() runs the participants'
// contact hooks with the current manifolds, stepped with one internal step per stepSimulation call
// (docs/simulator.md §2, §3).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "sim/bullet_config.h"

namespace mvdc::sim {

/// Something that takes part in every physics step (a robot, the environment).
class StepParticipant {
 public:
  virtual ~StepParticipant() = default;
  /// Before each stepSimulation call of length h (s). Bullet clears joint torques and link forces at
  /// the end of every call, so held torques (zero-order hold) are re-applied here.
  virtual void before_physics_step(double h) { (void)h; }
  /// Inside solveConstraints() of that step, right after the narrow phase: contact manifolds are
  /// current. Forces added here act in this step.
  virtual void during_physics_step(double h) { (void)h; }
  /// After the step: the state has advanced by h.
  virtual void after_physics_step(double h) { (void)h; }
};

/// Owns Bullet's collision configuration, dispatcher, broadphase, multibody solver and dynamics
/// world. Robots, environment objects and sensors own their own Bullet objects and must be
/// destroyed before the World (Simulation declares them in that order).
class World {
 public:
  /// Contact manifolds and collision algorithms Bullet's pools hold before it allocates them one
  /// by one (correct either way; only the speed differs). A scenario has a robot of up to ~10
  /// links and a few objects, so a few dozen overlapping pairs at most. Bullet's default, 4096
  /// each, is ~5 MB written on every construction: ~11 % of a 3 s paper run.
  static constexpr int kCollisionPoolSize = 128;

  /// gravity: m/s^2, world frame. collision_pool_size: see kCollisionPoolSize.
  explicit World(const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81),
                 int collision_pool_size = kCollisionPoolSize);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  btMultiBodyDynamicsWorld& bullet();
  const btMultiBodyDynamicsWorld& bullet() const;
  Eigen::Vector3d gravity() const { return gravity_; }

  /// Participants run in registration order (register the robot before the environment).
  /// Non-owning; a participant removes itself before it dies.
  void add_participant(StepParticipant* p);
  void remove_participant(StepParticipant* p);

  /// One control period: `substeps` calls of stepSimulation(control_dt / substeps, 0), each one
  /// internal physics step, with the participants' hooks around each call.
  /// Throws std::invalid_argument if control_dt <= 0 or substeps < 1.
  void step(double control_dt, int substeps = 1);
  /// One physics step of h seconds (h > 0).
  void physics_step(double h);

  /// Refreshes every broadphase AABB (needed before ray queries after manual pose changes).
  void update_aabbs();

  /// Simulated time, s (sum of the physics steps taken).
  double time() const { return time_; }
  long physics_steps() const { return physics_steps_; }

 private:
  class HookWorld;
  void run_during_hooks(double h);

  Eigen::Vector3d gravity_;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<HookWorld> world_;
  std::vector<StepParticipant*> participants_;
  double time_ = 0.0;
  long physics_steps_ = 0;
};

}  // namespace mvdc::sim
