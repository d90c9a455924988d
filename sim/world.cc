#include "sim/world.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mvdc::sim {

// solveConstraints() runs right after the narrow phase of each internal step, so the manifold
// distances are those of the current transforms (docs/simulator.md §3: a penalty from stale manifolds
// is one step late and unstable at 1 ms).
class World::HookWorld : public btMultiBodyDynamicsWorld {
 public:
  HookWorld(World& owner, btDispatcher* d, btBroadphaseInterface* b, btMultiBodyConstraintSolver* s,
            btCollisionConfiguration* c)
      : btMultiBodyDynamicsWorld(d, b, s, c), owner_(owner) {}

  void solveConstraints(btContactSolverInfo& info) override {
    owner_.run_during_hooks(info.m_timeStep);
    btMultiBodyDynamicsWorld::solveConstraints(info);
  }

 private:
  World& owner_;
};

namespace {

btDefaultCollisionConstructionInfo collision_construction(int pool_size) {
  if (pool_size < 1)
    throw std::invalid_argument("World: collision_pool_size must be >= 1, got " + std::to_string(pool_size));
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = pool_size;
  info.m_defaultMaxCollisionAlgorithmPoolSize = pool_size;
  return info;
}

}  // namespace

World::World(const Eigen::Vector3d& gravity, int collision_pool_size)
    : gravity_(gravity),
      config_(std::make_unique<btDefaultCollisionConfiguration>(collision_construction(collision_pool_size))),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()), solver_(std::make_unique<btMultiBodyConstraintSolver>()) {
  world_ = std::make_unique<HookWorld>(*this, dispatcher_.get(), broadphase_.get(), solver_.get(), config_.get());
  // Multibodies get the WORLD gravity as link forces, once per stepSimulation call.
  world_->setGravity(to_bt(gravity_));
}

World::~World() = default;

btMultiBodyDynamicsWorld& World::bullet() { return *world_; }
const btMultiBodyDynamicsWorld& World::bullet() const { return *world_; }

void World::add_participant(StepParticipant* p) {
  if (p != nullptr && std::find(participants_.begin(), participants_.end(), p) == participants_.end()) {
    participants_.push_back(p);
  }
}

void World::remove_participant(StepParticipant* p) {
  participants_.erase(std::remove(participants_.begin(), participants_.end(), p), participants_.end());
}

void World::step(double control_dt, int substeps) {
  if (!(control_dt > 0.0)) {
    throw std::invalid_argument("World::step: control period must be > 0 s, got " + std::to_string(control_dt));
  }
  if (substeps < 1) {
    throw std::invalid_argument("World::step: substeps must be >= 1, got " + std::to_string(substeps));
  }
  const double h = control_dt / substeps;
  for (int i = 0; i < substeps; ++i) physics_step(h);
}

void World::physics_step(double h) {
  if (!(h > 0.0)) {
    throw std::invalid_argument("World::physics_step: step must be > 0 s, got " + std::to_string(h));
  }
  for (StepParticipant* p : participants_) p->before_physics_step(h);
  // maxSubSteps = 0: exactly one internal step of h (no fixed 1/60 s step, no interpolation).
  world_->stepSimulation(h, 0);
  time_ += h;
  ++physics_steps_;
  for (StepParticipant* p : participants_) p->after_physics_step(h);
}

void World::update_aabbs() { world_->updateAabbs(); }

void World::run_during_hooks(double h) {
  for (StepParticipant* p : participants_) p->during_physics_step(h);
}

}  // namespace mvdc::sim
