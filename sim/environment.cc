#include "sim/environment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/point_inside.h"

namespace mvdc::sim {

namespace {

void check_contact(const ContactParams& c) {
  if (!(c.stiffness > 0.0) || !std::isfinite(c.stiffness)) {
    throw std::invalid_argument("Environment: contact stiffness must be > 0 N/m, got " + std::to_string(c.stiffness));
  }
  if (!(c.damping >= 0.0) || !std::isfinite(c.damping)) {
    throw std::invalid_argument("Environment: contact damping must be >= 0 N*s/m, got " + std::to_string(c.damping));
  }
  if (!(c.friction >= 0.0) || !std::isfinite(c.friction)) {
    throw std::invalid_argument("Environment: friction must be >= 0, got " + std::to_string(c.friction));
  }
  if (!std::isfinite(c.static_friction) || (c.static_friction >= 0.0 && c.static_friction < c.friction)) {
    throw std::invalid_argument("Environment: static friction must be >= friction (" + std::to_string(c.friction) +
                                "), got " + std::to_string(c.static_friction));
  }
}

btTransform make_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.normalized();
  return btTransform(btQuaternion(n.x(), n.y(), n.z(), n.w()), to_bt(p));
}

}  // namespace

Environment::Environment(World& world, RobotModel& robot) : world_(world), robot_(robot) {
  world_.add_participant(this);
}

Environment::~Environment() {
  world_.remove_participant(this);
  for (Object& o : objects_) {
    if (o.inserted) world_.bullet().removeCollisionObject(o.body.get());
  }
}

Environment::ObjectId Environment::add_box(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents,
                                           const ContactParams& contact, const Eigen::Quaterniond& orientation) {
  if (!(half_extents.minCoeff() > 0.0) || !half_extents.allFinite()) {
    throw std::invalid_argument("Environment::add_box: half extents must be > 0 m");
  }
  auto box = std::make_unique<btBoxShape>(to_bt(half_extents));
  box->setMargin(0.0);  // exact faces and edges (the default 0.04 m margin rounds the edges)
  return add_object(std::move(box), make_pose(center, orientation), contact);
}

Environment::ObjectId Environment::add_plane(const Eigen::Vector3d& normal, double offset,
                                             const ContactParams& contact) {
  if (!(normal.norm() > 0.0) || !normal.allFinite() || !std::isfinite(offset)) {
    throw std::invalid_argument("Environment::add_plane: the normal must be a finite non-zero vector");
  }
  auto plane = std::make_unique<btStaticPlaneShape>(to_bt(normal.normalized()), offset);
  btTransform pose;
  pose.setIdentity();
  return add_object(std::move(plane), pose, contact);
}

Environment::ObjectId Environment::add_sphere(const Eigen::Vector3d& center, double radius,
                                              const ContactParams& contact) {
  if (!(radius > 0.0) || !std::isfinite(radius) || !center.allFinite()) {
    throw std::invalid_argument("Environment::add_sphere: the radius must be > 0 m, got " + std::to_string(radius));
  }
  // a btSphereShape is a point with margin = radius: its surface is exact
  return add_object(std::make_unique<btSphereShape>(radius), make_pose(center, Eigen::Quaterniond::Identity()),
                    contact);
}

Environment::ObjectId Environment::add_cylinder(const Eigen::Vector3d& center, double radius, double length,
                                                const Eigen::Vector3d& axis, const ContactParams& contact) {
  if (!(radius > 0.0) || !std::isfinite(radius) || !(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument("Environment::add_cylinder: radius and length must be > 0 m, got " +
                                std::to_string(radius) + " and " + std::to_string(length));
  }
  if (!(axis.norm() > 0.0) || !axis.allFinite() || !center.allFinite()) {
    throw std::invalid_argument("Environment::add_cylinder: the axis must be a finite non-zero vector");
  }
  const btVector3 half(radius, radius, 0.5 * length);
  auto cylinder = std::make_unique<btCylinderShapeZ>(half);
  cylinder->setMargin(0.0);
  // setMargin re-derives the dimensions as (half - 0.04) + 0.04, which may round: set them exactly
  cylinder->setImplicitShapeDimensions(half);
  const Eigen::Quaterniond orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  return add_object(std::move(cylinder), make_pose(center, orientation), contact);
}

Environment::ObjectId Environment::add_object(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                                              const ContactParams& contact) {
  check_contact(contact);
  Object o;
  o.shape = std::move(shape);
  o.body = std::make_unique<btCollisionObject>();
  o.body->setCollisionShape(o.shape.get());
  o.body->setWorldTransform(pose);
  // Static, and no solver response: the penalty hook is the only contact force.
  o.body->setCollisionFlags(o.body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT |
                            btCollisionObject::CF_NO_CONTACT_RESPONSE);
  o.body->setUserPointer(this);
  o.body->setUserIndex(static_cast<int>(objects_.size()));
  o.contact = contact;
  o.points.resize(tool_points_.size());
  objects_.push_back(std::move(o));
  const ObjectId id = static_cast<ObjectId>(objects_.size()) - 1;
  insert(id);
  return id;
}

Environment::Object& Environment::object(ObjectId id) {
  if (id < 0 || id >= size()) {
    throw std::out_of_range("Environment: no object with id " + std::to_string(id));
  }
  return objects_[static_cast<std::size_t>(id)];
}

const Environment::Object& Environment::object(ObjectId id) const { return const_cast<Environment*>(this)->object(id); }

void Environment::remove(ObjectId id) {
  Object& o = object(id);
  if (!o.inserted) return;
  // Destroys the pair's manifold immediately (docs/simulator.md, contact loss).
  world_.bullet().removeCollisionObject(o.body.get());
  o.inserted = false;
  for (PointContact& pc : o.points) pc = PointContact{};
}

void Environment::insert(ObjectId id) {
  Object& o = object(id);
  if (o.inserted) return;
  world_.bullet().addCollisionObject(o.body.get(), btBroadphaseProxy::StaticFilter,
                                     btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  o.inserted = true;
}

bool Environment::inserted(ObjectId id) const { return object(id).inserted; }

void Environment::set_pose(ObjectId id, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  Object& o = object(id);
  const btTransform old_pose = o.body->getWorldTransform();
  const btTransform pose = make_pose(position, orientation);
  for (PointContact& pc : o.points) {
    if (pc.anchor.active) pc.anchor.point = to_eigen(pose * old_pose.invXform(to_bt(pc.anchor.point)));
  }
  o.body->setWorldTransform(pose);
  if (o.inserted) world_.bullet().updateSingleAabb(o.body.get());
}

const Eigen::Vector3d& Environment::contact_force(ObjectId id) const { return object(id).force; }

const Eigen::Vector3d& Environment::friction_force(ObjectId id) const { return object(id).friction; }

double Environment::penetration(ObjectId id) const { return object(id).penetration; }

bool Environment::sliding(ObjectId id) const {
  const Object& o = object(id);
  return std::any_of(o.points.begin(), o.points.end(),
                     [](const PointContact& pc) { return pc.anchor.active && pc.anchor.sliding; });
}

const FrictionAnchor& Environment::friction_anchor(ObjectId id) const { return object(id).points.front().anchor; }

void Environment::set_tool(const ToolShape& tool) {
  std::vector<ToolContactPoint> points = tool_contact_points(tool);
  if (!tool.point()) {
    Eigen::Matrix3d rotation;
    Eigen::Vector3d angular_velocity;
    try {
      robot_.tool_frame_world(rotation, angular_velocity);
    } catch (const std::logic_error&) {
      throw std::invalid_argument(
          "Environment::set_tool: a tool with extent needs a robot that reports its tool "
          "orientation (a URDF arm)");
    }
  }
  tool_ = tool;
  tool_points_ = std::move(points);
  for (Object& o : objects_) o.points.assign(tool_points_.size(), PointContact{});
}

Environment::ToolMotion Environment::tool_motion() const {
  ToolMotion m;
  m.point = robot_.tool_point_world();
  m.velocity = robot_.tool_jacobian_world() * robot_.joint_velocities();
  if (!tool_.point()) robot_.tool_frame_world(m.rotation, m.angular_velocity);
  return m;
}

double Environment::point_contact(const Object& o, const ToolMotion& m, std::size_t k, const PointContact& from,
                                  PointContact& next, ContactForce& force, Eigen::Vector3d& moment) const {
  // a point tool's one point is the tool point; a disc's are turned with the tool frame; a ball's
  // centre meets the object grown by its radius
  Eigen::Vector3d p = m.point, v = m.velocity, arm = Eigen::Vector3d::Zero();
  ContactParams c = o.contact;
  const bool ball = tool_.kind == ToolKind::kSphere;
  if (tool_.kind == ToolKind::kDisc) {
    const ToolContactPoint& t = tool_points_[k];
    arm = m.rotation * t.offset;
    p += arm;
    v += m.angular_velocity.cross(arm);
    c.stiffness *= t.weight;
    c.damping *= t.weight;
  }
  // The point's depth under the nearest surface of the true geometry, in closed form; on a box,
  // under the face it entered through for as long as it stays inside (no sideways push from a side
  // face near an edge). (The narrow phase of Bullet's sphere-box pair gives the nearest face for
  // boxes; for cylinders its GJK/EPA depth is not exact, and its manifolds keep stale points near
  // edges.)
  const std::optional<PointInside> in = point_inside(*o.body, p, from.face, ball ? tool_.radius : 0.0);
  if (!in || !(in->depth > 0.0)) {
    next = PointContact{};  // contact ended: the next contact starts a new anchor and face
    return 0.0;
  }
  if (ball) {  // the contact point: r under the centre along the normal, moving with the ball
    arm = -tool_.radius * in->normal;
    p += arm;
    v += m.angular_velocity.cross(arm);
  }
  next.face = in->face;
  force = contact_law(c, *in, p, v, from.anchor, next.anchor);
  if (!tool_.point()) moment += arm.cross(force.total());
  return in->depth;
}

Environment::Wrench3 Environment::contact_wrench_now() const {
  const ToolMotion m = tool_motion();
  Wrench3 w;
  for (const Object& o : objects_) {
    if (!o.inserted) continue;
    for (std::size_t k = 0; k < o.points.size(); ++k) {
      PointContact unused;  // the step advances the pair's state; this evaluation does not
      ContactForce f;
      // as in the step: a spring only while the point is inside
      if (point_contact(o, m, k, o.points[k], unused, f, w.moment) > 0.0) w.force += f.total();
    }
  }
  return w;
}

void Environment::before_physics_step(double h) {
  (void)h;
  // Bullet cleared all link forces at the end of the previous stepSimulation call.
  applied_force_.setZero();
  applied_torque_.setZero();
}

void Environment::during_physics_step(double h) {
  (void)h;
  force_.setZero();
  moment_.setZero();
  friction_force_.setZero();
  penetration_ = 0.0;
  in_contact_ = false;

  const ToolMotion m = tool_motion();
  for (Object& o : objects_) {
    o.force.setZero();
    o.friction.setZero();
    o.penetration = 0.0;
    if (!o.inserted) continue;
    bool touched = false;
    for (std::size_t k = 0; k < o.points.size(); ++k) {
      ContactForce f;
      const double depth = point_contact(o, m, k, o.points[k], o.points[k], f, moment_);
      if (!(depth > 0.0)) continue;
      // the first point's force as it is (a point tool's sums stay its one force, bit for bit)
      if (touched) {
        o.force += f.total();
        o.friction += f.friction;
      } else {
        o.force = f.total();
        o.friction = f.friction;
      }
      o.penetration = std::max(o.penetration, depth);
      touched = true;
    }
    if (!touched) continue;
    force_ += o.force;
    friction_force_ += o.friction;
    penetration_ = std::max(penetration_, o.penetration);
    in_contact_ = true;
  }

  // Apply at the tool point: link force plus the torque about the link COM (Bullet link frames are
  // COM frames), with a disc's moment about the tool point. Only the change relative to what this
  // stepSimulation call already added.
  btMultiBody* mb = robot_.multibody();
  const int link = robot_.tool_link();
  const Eigen::Vector3d com = to_eigen(mb->localPosToWorld(link, btVector3(0, 0, 0)));
  Eigen::Vector3d torque = (m.point - com).cross(force_);
  if (!tool_.point()) torque += moment_;
  mb->addLinkForce(link, to_bt(force_ - applied_force_));
  mb->addLinkTorque(link, to_bt(torque - applied_torque_));
  applied_force_ = force_;
  applied_torque_ = torque;
}

}  // namespace mvdc::sim
