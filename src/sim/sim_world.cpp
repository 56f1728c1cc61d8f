#include "sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/sim_world_impl.h"

namespace sim {

using namespace detail;

namespace {
// a leg slower than this (m/s, rad/s) for 2 s falls asleep
constexpr double kLegSleepSpeed = 0.005, kLegSleepSpin = 0.05;
}  // namespace

Eigen::Isometry3d SceneSpec::rack_pose(int k) const {
  Eigen::Isometry3d X =
      translation(row_x, first_leg_y + leg_spacing * k, table_height + rack_height + leg_radius);
  X.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));  // axis z -> world x
  return X;
}

Eigen::Isometry3d SceneSpec::leg_rest_pose(int i) const {
  if (i < rack_slots) return rack_pose(i);
  const int k = i - rack_slots;
  Eigen::Isometry3d X = translation(shelf.x(), shelf.y() - 0.35 + 0.06 * k, shelf.z() + leg_radius);
  X.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  return X;
}

Eigen::Isometry3d SceneSpec::socket_pose(int k) const {
  const double sx = (k % 2 == 0 ? -1 : 1) * socket_offset,
               sy = (k / 2 == 0 ? -1 : 1) * socket_offset;
  // standing on the top's face, inside its socket ring
  return translation(table_top_center.x() + sx, table_top_center.y() + sy,
                     table_height + table_top_thickness + leg_length / 2);
}

Eigen::Vector3d SceneSpec::location(int j) const {
  const auto& l = locations.at(j);
  return {l.x(), l.y(), table_height};
}

SimWorld::SimWorld(const robot::RobotModel& model, const SceneSpec& scene,
                   const std::string& asset_root)
    : model_(model), scene_(scene), impl_(std::make_unique<Impl>()) {
  if (!(scene_.physics.rate_hz >= 30.0 && scene_.physics.rate_hz <= 10000.0))
    throw std::invalid_argument("physics.rate_hz: expected 30 to 10000");
  if (scene_.legs < 1 || scene_.legs > 12)
    throw std::invalid_argument("scene: the shelf and the rack hold 1 to 12 legs");
  auto& w = *impl_->world;
  w.setGravity(btVector3(0, 0, btScalar(-scene_.physics.gravity)));
  w.getSolverInfo().m_numIterations = scene_.physics.solver_iterations;
  w.getSolverInfo().m_leastSquaresResidualThreshold = btScalar(1e-7);
  impl_->meshes = std::make_unique<MeshLibrary>(asset_root);
  build_robot(*impl_->meshes);
  build_scene(*impl_->meshes);
}

SimWorld::~SimWorld() {
  auto& w = *impl_->world;
  detach_from_robot();
  carry_with_user_hand(-1);
  for (auto& m : impl_->motors) w.removeMultiBodyConstraint(m.get());
  for (auto& c : impl_->colliders) w.removeCollisionObject(c.get());
  for (auto& p : impl_->parts) w.removeMultiBody(p.get());
  for (auto& b : impl_->bodies) w.removeRigidBody(b.get());
}

btRigidBody* SimWorld::add_static(const std::string& name, const std::string& mesh,
                                  btCollisionShape* shape, const Eigen::Isometry3d& X,
                                  const Eigen::Vector3d& scale) {
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape);
  info.m_startWorldTransform = bt(X);
  info.m_friction = btScalar(0.8);
  btRigidBody* b = impl_->keep(std::make_unique<btRigidBody>(info), impl_->bodies);
  const int group = name == "floor" ? kFloor : name.rfind("user", 0) == 0 ? kUser : kStatic;
  impl_->world->addRigidBody(b, group, kAll);
  statics_.push_back({name, mesh, shape, b, scale});
  return b;
}

void SimWorld::build_scene(MeshLibrary& meshes) {
  auto& w = *impl_->world;
  auto box = [&](double sx, double sy, double sz) {
    return impl_->keep<btCollisionShape>(std::make_unique<btBoxShape>(btVector3(
                                             btScalar(sx / 2), btScalar(sy / 2), btScalar(sz / 2))),
                                         impl_->shapes);
  };
  const double h = scene_.table_height;
  const Eigen::Vector3d c = scene_.table_center;

  // the floor, and the table: a top and four legs (concave: decomposed into boxes). The floor
  // is a slab 10 x 10 x 1 m with its top at z = 0, not an infinite plane: a plane's bounding
  // box is infinite and paired it with every one of the acting arm's colliders, each pair a
  // narrow-phase test every step although the arm never comes near the floor (issue 16)
  add_static("floor", "", box(10.0, 10.0, 1.0), translation(0, 0, -0.5),
             Eigen::Vector3d::Ones());
  {
    auto table = std::make_unique<btCompoundShape>();
    table->addChildShape(bt(translation(0, 0, h - 0.02)), box(0.8, kTableLength, 0.04));
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        table->addChildShape(bt(translation(sx * 0.35, sy * (kTableLength / 2 - 0.05), (h - 0.04) / 2)),
                             box(0.05, 0.05, h - 0.04));
    btCollisionShape* s = impl_->keep<btCollisionShape>(std::move(table), impl_->shapes);
    // the compound is built in the table frame with the long side along y
    // the mesh is 1.2 m long: drawn stretched to the table's length
    add_static("table", "table.glb", s, translation(c.x(), c.y(), 0),
               Eigen::Vector3d(kTableLength / 1.2, 1, 1));
  }
  // the rack: two bars across the legs, 0.15 m either side of their middle
  const double y0 = scene_.first_leg_y - 0.06;
  const double y1 = scene_.first_leg_y + scene_.leg_spacing * (scene_.rack_slots - 1) + 0.06;
  for (int side : {-1, 1}) {
    const Eigen::Vector3d size(0.03, y1 - y0, scene_.rack_height);
    add_static(std::string("rack_") + (side < 0 ? "near" : "far"), "primitive:box",
               box(size.x(), size.y(), size.z()),
               translation(scene_.row_x + side * 0.15, (y0 + y1) / 2, h + scene_.rack_height / 2),
               size);
  }
  // the table top being assembled
  const double tt = scene_.table_top_thickness;
  add_static("table_top", "table_top.glb", box(scene_.table_top_size, scene_.table_top_size, tt),
             translation(scene_.table_top_center.x(), scene_.table_top_center.y(), h + tt / 2),
             Eigen::Vector3d::Ones());
  const Eigen::Vector3d stand(0.4, 0.4, h);
  add_static("user_stand", "primitive:box", box(stand.x(), stand.y(), stand.z()),
             translation(scene_.table_top_center.x(), scene_.table_top_center.y(), h / 2), stand);
  // the shelf behind Robin where the later tables' legs wait
  const Eigen::Vector3d shelf_size(0.5, 0.8, 0.04);
  add_static("shelf", "primitive:box", box(shelf_size.x(), shelf_size.y(), shelf_size.z()),
             translation(scene_.shelf.x(), scene_.shelf.y(), scene_.shelf.z() - 0.02), shelf_size);
  // the user's body, across the table
  add_static("user_body", "mannequin_torso.glb", box(0.3, 0.45, 1.5),
             translation(scene_.user_body.x(), scene_.user_body.y(), 0.75),
             Eigen::Vector3d::Ones());
  // whatever else the scenario puts on the work surface. A cylinder collides as a 32-gon hull:
  // a leg cylinder against a Bullet cylinder reported penetrations millimetres deep where a
  // hull reports none (docs/architecture.md)
  auto cylinder_hull = [&](const Eigen::Vector3d& size) -> btCollisionShape* {
    auto hull = std::make_unique<btConvexHullShape>();
    constexpr int kSides = 32;
    for (int end : {-1, 1})
      for (int k = 0; k < kSides; ++k) {
        const double a = 2.0 * M_PI * k / kSides;
        hull->addPoint(btVector3(btScalar(size.x() / 2 * std::cos(a)),
                                 btScalar(size.y() / 2 * std::sin(a)),
                                 btScalar(end * size.z() / 2)),
                       false);
      }
    hull->recalcLocalAabb();
    hull->setMargin(btScalar(0.001));
    return impl_->keep<btCollisionShape>(std::move(hull), impl_->shapes);
  };
  for (const Obstacle& o : scene_.obstacles) {
    Eigen::Isometry3d X = translation(o.position.x(), o.position.y(), o.position.z());
    X.rotate(Eigen::AngleAxisd(o.yaw_rad, Eigen::Vector3d::UnitZ()));
    // a cylinder's shape and mesh run along z: turned onto its axis
    X.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), o.axis.normalized()));
    btCollisionShape* shape =
        o.shape == Obstacle::Shape::box
            ? box(o.size.x(), o.size.y(), o.size.z())
            : cylinder_hull(o.size);
    add_static((o.user ? "user_obstacle:" : "obstacle:") + o.name,
               o.shape == Obstacle::Shape::box ? "primitive:box" : "primitive:cylinder", shape, X,
               o.size);
  }

  // legs: dynamic cylinders about the leg's centre (the mesh runs from its foot, z = 0, to the
  // leg's length). Bullet's cylinder has an exact support function, where the hull of the
  // mesh's 64 points in a one-child compound made every pair with a leg a compound pair and
  // cost most of the narrow phase while Robin handles legs (issue 16: the arm-with-leg step
  // 201 -> 162 us). Its margin lies inside its size, so it is the hull's size with the hull's
  // 2 mm margin around it: r 0.022, the ends 2 mm beyond the leg's
  {
    constexpr double kMargin = 0.002;
    auto cylinder = std::make_unique<btCylinderShapeZ>(
        btVector3(btScalar(scene_.leg_radius + kMargin), btScalar(scene_.leg_radius + kMargin),
                  btScalar(scene_.leg_length / 2 + kMargin)));
    leg_shape_ = impl_->keep<btCollisionShape>(std::move(cylinder), impl_->shapes);
  }
  for (int i = 0; i < scene_.legs; ++i) {
    btVector3 inertia;
    leg_shape_->calculateLocalInertia(btScalar(scene_.leg_mass), inertia);
    auto state = std::make_unique<btDefaultMotionState>(bt(scene_.leg_rest_pose(i)));
    btRigidBody::btRigidBodyConstructionInfo info(
        btScalar(scene_.leg_mass), impl_->keep<btMotionState>(std::move(state), impl_->states),
        leg_shape_, inertia);
    info.m_friction = btScalar(0.9 * scene_.physics.leg_friction_scale);
    // wood on wood: a leg put down does not roll away
    info.m_rollingFriction = btScalar(0.02);
    info.m_spinningFriction = btScalar(0.02);
    info.m_angularDamping = btScalar(0.3);
    // a leg at rest sleeps (issue 16: 12 legs awake cost ~200 us a step): slower than this
    // for Bullet's deactivation time (2 s) it stops being simulated until something touches
    // it, it is moved or it is held
    info.m_linearSleepingThreshold = btScalar(kLegSleepSpeed);
    info.m_angularSleepingThreshold = btScalar(kLegSleepSpin);
    btRigidBody* b = impl_->keep(std::make_unique<btRigidBody>(info), impl_->bodies);
    w.addRigidBody(b, kLeg, kAll);
    legs_.push_back(b);
    leg_fixed_.push_back(false);
  }
  impl_->leg_probe = std::make_unique<btCollisionObject>();
  impl_->leg_probe->setCollisionShape(leg_shape_);

  // the user's hand: kinematic, palm up at its rest pose
  {
    auto compound = std::make_unique<btCompoundShape>();
    // the hand's frame is the palm's centre (the mesh's frame is at the wrist)
    compound->addChildShape(bt(palm_mesh_in_hand()),
                            meshes.hull("assets/meshes/hand_palm.glb", Eigen::Vector3d::Ones()));
    btCollisionShape* s = impl_->keep<btCollisionShape>(std::move(compound), impl_->shapes);
    auto state = std::make_unique<btDefaultMotionState>(bt(translation(
        scene_.user_hand_rest.x(), scene_.user_hand_rest.y(), scene_.user_hand_rest.z())));
    btRigidBody::btRigidBodyConstructionInfo info(
        0, impl_->keep<btMotionState>(std::move(state), impl_->states), s);
    user_hand_ = impl_->keep(std::make_unique<btRigidBody>(info), impl_->bodies);
    user_hand_->setCollisionFlags(user_hand_->getCollisionFlags() |
                                  btCollisionObject::CF_KINEMATIC_OBJECT);
    user_hand_->setActivationState(DISABLE_DEACTIVATION);
    // it meets Robin, the legs and the planner's queries; its pairs with the user's body, the
    // table and the floor (a kinematic body against static ones) were tests for nothing
    w.addRigidBody(user_hand_, kUser, kRobot | kLeg | kQuery);
  }
}

void SimWorld::step() {
  impl_->world->stepSimulation(btScalar(dt()), 0, btScalar(dt()));
  // Bullet's cached link transforms follow the collider update of the step
  update_robot_transforms(false);
  ++steps_;
  count_contacts();
  regrip_if_slipped();
  check_user_grip();
}

void SimWorld::regrip_if_slipped() {
  // friction holds at most grasp_hold_n: a row of the grasp at its limit means the leg slid
  // in the fingers, and the grip holds it on where it now is (it does not spring back)
  btMultiBodyFixedConstraint* g = impl_->grasp.get();
  if (!g) return;
  const btScalar limit = g->getMaxAppliedImpulse() * btScalar(0.999);
  bool saturated = false;
  for (int r = 0; r < g->getNumRows(); ++r)
    if (std::abs(g->getAppliedImpulse(r)) >= limit) saturated = true;
  if (!saturated) return;
  X_LLeg_ = link_pose(held_link_).inverse() * leg_pose(held_leg_);
  const Eigen::Isometry3d X_BLeg = link_ref_[held_link_].X_BL * X_LLeg_;  // in Bullet's link
  g->setPivotInA(bt(Eigen::Vector3d(X_BLeg.translation())));
  g->setFrameInA(btMatrix3x3(bt(Eigen::Quaterniond(X_BLeg.linear()))));
  ++grip_slips_;
}

void SimWorld::count_contacts() {
  bool table = false, user = false, self = false;
  auto& d = impl_->dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    // deeper than 1 mm: not a resting or grazing touch (with the table or the user); Robin's
    // links against each other: any contact (they never rest on each other)
    bool touching = false, contact = false;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btScalar depth = pm->getContactPoint(k).getDistance();
      if (depth < btScalar(-0.001)) touching = true;
      if (depth < btScalar(0)) contact = true;
    }
    if (!contact) continue;
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    const bool ra = btMultiBodyLinkCollider::upcast(a) != nullptr;
    const bool rb = btMultiBodyLinkCollider::upcast(b) != nullptr;
    // two robot colliders: only the self-collision pairs make manifolds (sim_world_impl.h)
    if (ra && rb) self = true;
    if (ra == rb || !touching) continue;
    const btCollisionObject* other = ra ? b : a;
    for (const auto& s : statics_) {
      if (s.body != other) continue;
      if (s.name == "table" || s.name.rfind("rack", 0) == 0 || s.name == "table_top" ||
          s.name.rfind("obstacle:", 0) == 0)
        table = true;
      if (s.name == "user_body" || s.name.rfind("user_obstacle:", 0) == 0) user = true;
    }
    if (other == user_hand_) user = true;
  }
  contacts_table_ += table;
  contacts_user_ += user;
  contacts_self_ += self;
}

Eigen::Isometry3d SimWorld::leg_pose(int i) const { return eig(legs_.at(i)->getWorldTransform()); }

Eigen::Vector3d SimWorld::leg_velocity(int i) const {
  return eig(legs_.at(i)->getLinearVelocity());
}

void SimWorld::attach_to_robot(int leg, int model_link) {
  detach_from_robot();
  const LinkRef& r = link_ref_.at(model_link);
  const Eigen::Isometry3d X_WL = link_pose(model_link);
  X_LLeg_ = X_WL.inverse() * leg_pose(leg);
  const Eigen::Isometry3d X_BLeg = r.X_BL * X_LLeg_;  // in Bullet's link frame
  impl_->grasp = std::make_unique<btMultiBodyFixedConstraint>(
      parts_[r.part], r.link, legs_[leg], bt(Eigen::Vector3d(X_BLeg.translation())),
      btVector3(0, 0, 0), btMatrix3x3(bt(Eigen::Quaterniond(X_BLeg.linear()))),
      btMatrix3x3::getIdentity());
  // held by friction and grip force, not welded: a leg jerked or pushed harder slips
  impl_->grasp->setMaxAppliedImpulse(btScalar(scene_.physics.grasp_hold_n * dt()));
  impl_->world->addMultiBodyConstraint(impl_->grasp.get());
  // the held leg no longer collides with the hand holding it; it stays awake while held
  impl_->world->removeRigidBody(legs_[leg]);
  impl_->world->addRigidBody(legs_[leg], kLeg, kAll & ~kRobot);
  legs_[leg]->forceActivationState(DISABLE_DEACTIVATION);
  held_leg_ = leg;
  held_link_ = model_link;
}

void SimWorld::detach_from_robot() {
  if (!impl_->grasp) return;
  impl_->world->removeMultiBodyConstraint(impl_->grasp.get());
  impl_->grasp.reset();
  impl_->world->removeRigidBody(legs_[held_leg_]);
  impl_->world->addRigidBody(legs_[held_leg_], kLeg, kAll);
  if (held_leg_ != carried_leg_) legs_[held_leg_]->forceActivationState(ACTIVE_TAG);
  held_leg_ = held_link_ = -1;
}

bool SimWorld::touches(int leg, int model_link) const {
  const btCollisionObject* col = link_colliders_.at(model_link);
  if (!col) return false;
  auto& d = impl_->dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const bool pair = (pm->getBody0() == col && pm->getBody1() == legs_[leg]) ||
                      (pm->getBody1() == col && pm->getBody0() == legs_[leg]);
    if (!pair) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k)
      if (pm->getContactPoint(k).getDistance() < btScalar(0.002)) return true;
  }
  return false;
}

void SimWorld::insert_in_socket(int leg, const Eigen::Isometry3d& X) {
  if (held_leg_ == leg) detach_from_robot();
  if (carried_leg_ == leg) carry_with_user_hand(-1);
  btRigidBody* b = legs_.at(leg);
  impl_->world->removeRigidBody(b);
  b->setMassProps(0, btVector3(0, 0, 0));
  b->setLinearVelocity(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
  b->setWorldTransform(bt(X));
  b->getMotionState()->setWorldTransform(bt(X));
  b->setCollisionFlags(b->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  impl_->world->addRigidBody(b, kLeg, kAll);
  leg_fixed_[leg] = true;
}

void SimWorld::place_leg(int leg, const Eigen::Isometry3d& X) {
  btRigidBody* b = legs_.at(leg);
  b->setWorldTransform(bt(X));
  b->getMotionState()->setWorldTransform(bt(X));
  b->setLinearVelocity(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
  b->clearForces();
  b->activate(true);
}

void SimWorld::push_leg(int leg, const Eigen::Vector3d& impulse) {
  legs_.at(leg)->activate(true);
  legs_.at(leg)->applyCentralImpulse(bt(impulse));
}

std::vector<BodyPose> SimWorld::snapshot() const {
  std::vector<BodyPose> out;
  const auto X_WL = model_.link_poses(joint_positions());
  for (int l = 0; l < model_.num_links(); ++l) {
    const robot::LinkGeometry& g = model_.geometry(l);
    if (g.mesh.empty()) continue;
    out.push_back({model_.link_name(l), g.mesh, X_WL[l] * g.X_LG, g.scale, std::nullopt, std::nullopt});
  }
  for (const auto& s : statics_) {
    if (s.name == "floor") continue;
    Eigen::Isometry3d X = eig(s.body->getWorldTransform());
    if (s.name == "table") X.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
    // the table top lies upside down, its sockets (under the mesh's top face) facing up
    if (s.name == "table_top") X.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
    if (s.name == "user_body") {
      // the mannequin: its mesh frame is at the waist, 1 m up, facing +x: turned to Robin
      X = translation(scene_.user_body.x(), scene_.user_body.y(), 1.0);
      X.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
      out.push_back({"user_body", s.mesh, X, s.scale, std::nullopt, std::nullopt});
      out.push_back({"user_head", "mannequin_head.glb", X * translation(0, 0, 0.5), s.scale,
                     std::nullopt, user_skin_});
      continue;
    }
    out.push_back({s.name, s.mesh, X, s.scale, std::nullopt, std::nullopt});
  }
  for (size_t i = 0; i < legs_.size(); ++i) {
    Eigen::Isometry3d X = leg_pose(static_cast<int>(i));
    X.translate(Eigen::Vector3d(0, 0, -scene_.leg_length / 2));  // the mesh starts at the end
    out.push_back({"leg" + std::to_string(i), "leg.glb", X, Eigen::Vector3d::Ones(), std::nullopt, std::nullopt});
  }
  if (user_hand_shape_)
    out.insert(out.end(), user_hand_shape_->begin(), user_hand_shape_->end());
  else
    out.push_back(
        {"user_hand", "hand_palm.glb", user_hand() * palm_mesh_in_hand(), Eigen::Vector3d::Ones(),
         std::nullopt, std::nullopt});
  return out;
}

std::string SimWorld::snapshot_json(const std::string& event) const {
  std::string s;
  char buf[160];
  std::snprintf(buf, sizeof buf, "{\"t\": %.6f, \"step\": %ld, \"event\": \"", time(), steps_);
  s += buf;
  for (char ch : event) s += (ch == '"' || ch == '\\') ? ' ' : ch;
  s += "\", \"q\": [";
  const Eigen::VectorXd q = joint_positions();
  for (int d = 0; d < q.size(); ++d) {
    std::snprintf(buf, sizeof buf, "%s%.6f", d ? ", " : "", q[d]);
    s += buf;
  }
  s += "], \"bodies\": [";
  bool first = true;
  auto body = [&](const std::string& name, const Eigen::Isometry3d& X) {
    const Eigen::Quaterniond r(X.linear());
    std::snprintf(
        buf, sizeof buf,
        "%s{\"name\": \"%s\", \"p\": [%.6f, %.6f, %.6f], \"q\": [%.6f, %.6f, %.6f, %.6f]}",
        first ? "" : ", ", name.c_str(), X.translation().x(), X.translation().y(),
        X.translation().z(), r.w(), r.x(), r.y(), r.z());
    s += buf;
    first = false;
  };
  for (size_t i = 0; i < legs_.size(); ++i)
    body("leg" + std::to_string(i), leg_pose(static_cast<int>(i)));
  body("user_hand", user_hand());
  const int grasp = model_.link("left_grasp");
  body("left_grasp", model_.link_poses(q)[grasp]);
  s += "]}";
  return s;
}

}  // namespace sim
