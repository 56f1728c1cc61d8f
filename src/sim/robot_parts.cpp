// SimWorld: Robin in Bullet (issue 16). The torso is fixed, so the branches it carries (the
// left arm and hand, the right arm and hand, the neck and head) are dynamically independent:
// a fixed base takes every reaction. Each branch is its own fixed-base btMultiBody, so a joint
// motor's or a contact's constraint row spans only its branch's dofs (at most 15, not 35),
// each branch is a simulation island of its own, and a branch at rest can sleep. Massless
// leaf frames (grasp, fingertip and camera frames: no geometry, no inertia, no children) are
// not Bullet links at all: their poses are their parent's times the fixed joint.
#include <map>

#include "sim/sim_world.h"
#include "sim/sim_world_impl.h"

namespace sim {

using namespace detail;

namespace {

// a multibody branch's squared joint speed (rad^2/s^2) below which it counts as at rest, and
// how long it must rest before it sleeps (its motors hold a constant target meanwhile)
constexpr double kPartSleepSpeed2 = 1e-6, kPartSleepAfterS = 0.5;

}  // namespace

void SimWorld::build_robot(MeshLibrary& meshes) {
  auto& w = *impl_->world;
  const auto& order = model_.joint_order();
  const int root = model_.root();
  std::vector<bool> has_child(model_.num_links(), false);
  for (int ji : order) has_child[model_.joints()[ji].parent_link] = true;
  // a fixed joint to a frame without geometry, mass or children: no Bullet link
  auto leaf_frame = [&](const robot::Joint& j) {
    const robot::LinkGeometry& g = model_.geometry(j.child_link);
    return j.type != robot::Joint::Type::revolute && g.mesh.empty() && g.mass <= 0.0 &&
           !has_child[j.child_link];
  };
  // the branch of each link (the torso's: -1), and the Bullet links per branch
  std::vector<int> part_of(model_.num_links(), -1);
  std::vector<int> links_in_part;
  for (int ji : order) {
    const robot::Joint& j = model_.joints()[ji];
    int part = part_of[j.parent_link];
    if (j.parent_link == root) {
      part = static_cast<int>(links_in_part.size());
      links_in_part.push_back(0);
    }
    part_of[j.child_link] = part;
    if (!leaf_frame(j)) ++links_in_part[part];
  }
  link_ref_.assign(model_.num_links(), LinkRef{});
  link_ref_[root] = LinkRef{0, -1, Eigen::Isometry3d::Identity()};
  for (int n : links_in_part) {
    auto mb = std::make_unique<btMultiBody>(n, btScalar(0), btVector3(0, 0, 0), true, true);
    mb->setBaseWorldTransform(btTransform::getIdentity());
    parts_.push_back(mb.get());
    impl_->parts.push_back(std::move(mb));
  }
  std::vector<int> next_link(parts_.size(), 0);

  // one multibody link per URDF joint, parents first; link frames = URDF link frames
  for (int ji : order) {
    const robot::Joint& j = model_.joints()[ji];
    const int part = part_of[j.child_link];
    const LinkRef& up = link_ref_.at(j.parent_link);
    if (leaf_frame(j)) {
      link_ref_[j.child_link] = LinkRef{up.part, up.link, up.X_BL * j.X_PJ};
      continue;
    }
    // the parent is the torso (each branch's base) or a link of the same branch
    const int parent = j.parent_link == root ? -1 : up.link;
    btMultiBody* mb = parts_[part];
    const int i = next_link[part]++;
    // Bullet's link frame is the link's centre of mass (the URDF's inertial origin), turned
    // as the URDF's link frame; the inertia is the URDF's, about that centre (issue 18). Its
    // axes are the link's: the URDF's inertial frames are not turned and its products of
    // inertia are zero (tools/gen_robin_urdf.py), so the diagonal is the whole tensor
    const robot::LinkGeometry& g = model_.geometry(j.child_link);
    const double mass = std::max(0.02, g.mass);
    const Eigen::Vector3d c = g.mass > 0.0 ? Eigen::Vector3d(g.X_LI.translation())
                                           : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d I = g.X_LI.linear() * g.inertia * g.X_LI.linear().transpose();
    const Eigen::Vector3d d = I.diagonal().cwiseMax(1e-6);
    const btVector3 inertia(btScalar(d.x()), btScalar(d.y()), btScalar(d.z()));
    const btQuaternion rot = bt(Eigen::Quaterniond(j.X_PJ.linear())).inverse();
    // from the parent's centre of mass (the torso's: its origin) to this joint, and on to
    // this link's centre of mass
    const btVector3 offset = bt(Eigen::Vector3d(up.X_BL * j.X_PJ.translation()));
    if (j.type == robot::Joint::Type::revolute)
      mb->setupRevolute(i, btScalar(mass), inertia, parent, rot, bt(j.axis), offset, bt(c), true);
    else
      mb->setupFixed(i, btScalar(mass), inertia, parent, rot, offset, bt(c), true);
    // the URDF link frame in Bullet's (centre-of-mass) link frame
    link_ref_[j.child_link] = LinkRef{part, i, Eigen::Isometry3d(Eigen::Translation3d(-c))};
  }
  for (btMultiBody* mb : parts_) {
    mb->finalizeMultiDof();
    mb->setLinearDamping(btScalar(0.04));
    mb->setAngularDamping(btScalar(0.04));
    mb->setSleepThreshold(btScalar(kPartSleepSpeed2));
    mb->setSleepTimeout(btScalar(kPartSleepAfterS));
    w.addMultiBody(mb);
  }

  // colliders from the links' meshes (convex hulls), in the robot's group; the torso is the
  // first branch's base collider
  link_colliders_.assign(model_.num_links(), nullptr);
  for (int l = 0; l < model_.num_links(); ++l) {
    const robot::LinkGeometry& g = model_.geometry(l);
    if (g.mesh.empty()) continue;
    const LinkRef& r = link_ref_[l];
    auto compound = std::make_unique<btCompoundShape>();
    compound->addChildShape(bt(r.X_BL * g.X_LG), meshes.hull(g.mesh, g.scale));
    btCollisionShape* shape = impl_->keep<btCollisionShape>(std::move(compound), impl_->shapes);
    btMultiBody* mb = parts_[r.part];
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, r.link);
    col->setCollisionShape(shape);
    btMultiBodyLinkCollider* c = impl_->keep(std::move(col), impl_->colliders);
    w.addCollisionObject(c, kRobot, collides_with(l));
    if (r.link < 0) {
      // the torso stands fixed: a static collider, so that the acting arm's pairs with it
      // (its self-collision) do not join the arm's simulation island with the branch whose
      // base it is (which could then not sleep)
      c->setCollisionFlags(c->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      mb->setBaseCollider(c);
    }
    else
      mb->getLink(r.link).m_collider = c;
    link_colliders_[l] = c;
    auto probe = std::make_unique<btCollisionObject>();
    probe->setCollisionShape(shape);
    impl_->probes.push_back(std::move(probe));
  }
  // Bullet solves a joint motor only in the simulation island of its link's or its parent's
  // collider: a motor between two links without geometry (the neck's roll and yaw, the eyes'
  // pans) was never solved and its joint never moved. Such links get a collider that
  // collides with nothing, so that their motors belong to their branch's island.
  for (btMultiBody* mb : parts_)
    for (int i = 0; i < mb->getNumLinks(); ++i) {
      if (mb->getLink(i).m_collider) continue;
      if (!impl_->no_geometry)
        impl_->no_geometry = impl_->keep<btCollisionShape>(
            std::make_unique<btSphereShape>(btScalar(0.001)), impl_->shapes);
      auto col = std::make_unique<btMultiBodyLinkCollider>(mb, i);
      col->setCollisionShape(impl_->no_geometry);
      btMultiBodyLinkCollider* c = impl_->keep(std::move(col), impl_->colliders);
      w.addCollisionObject(c, kRobot, 0);
      mb->getLink(i).m_collider = c;
    }
  update_robot_transforms(true);
  find_allowed_self_contacts();
  // the physics' self-collision: the pairs the planner checks (each branch a multibody of its
  // own; Bullet's check within one, the torso's with the left arm's, needs self-collision on)
  for (int l = 0; l < model_.num_links(); ++l) {
    if (!link_colliders_[l] || !acting_link(l) || model_.parent(l) == model_.root()) continue;
    for (const btCollisionObject* o : self_obstacles_) {
      const auto& allowed = self_allowed_[l];
      if (std::find(allowed.begin(), allowed.end(), o) != allowed.end()) continue;
      impl_->self_filter.pairs.insert({link_colliders_[l], o});
      impl_->self_filter.pairs.insert({o, link_colliders_[l]});
    }
  }
  for (btMultiBody* mb : parts_) mb->setHasSelfCollision(true);

  // a position motor per revolute joint; mimic joints follow their dof
  const double dt = 1.0 / scene_.physics.rate_hz;
  for (int ji : order) {
    const robot::Joint& j = model_.joints()[ji];
    if (j.type != robot::Joint::Type::revolute) continue;
    const LinkRef& r = link_ref_[j.child_link];
    // the joint's own effort from the URDF: 176 N m at the LWR's A1 and A2, 38 at A6 and
    // A7, 5 at the SDH-2's fingers, 1 at the eye pans (issue 18)
    const double effort = j.effort > 0.0 ? j.effort : scene_.physics.default_effort_nm;
    auto motor = std::make_unique<btMultiBodyJointMotor>(parts_[r.part], r.link, btScalar(0),
                                                         btScalar(effort * dt));
    Motor m;
    m.motor = impl_->keep(std::move(motor), impl_->motors);
    m.part = r.part;
    m.link = r.link;
    m.own_dof = j.dof >= 0;
    m.dof = j.dof >= 0 ? j.dof : j.mimic_dof;
    m.mult = j.dof >= 0 ? 1.0 : j.mimic_multiplier;
    m.off = j.dof >= 0 ? 0.0 : j.mimic_offset;
    w.addMultiBodyConstraint(m.motor);
    motors_.push_back(m);
  }
  target_q_ = target_qd_ = model_.zero();
  set_targets(model_.zero(), model_.zero());
}

int SimWorld::collides_with(int model_link) const {
  // the torso stands fixed among fixed things: only what moves can touch it; the right arm and
  // the head hold their poses above the table and cannot reach the floor: the floor plane's
  // pairs with them (every link's, its box being infinite) were work for nothing (issue 16)
  // (robot pairs: only those of the self-collision filter, sim_world_impl.h)
  if (model_link == model_.root()) return kRobot | kLeg | kUser | kQuery;
  if (!acting_link(model_link)) return kRobot | kStatic | kLeg | kUser | kQuery;
  return kRobot | kStatic | kLeg | kUser | kFloor | kQuery;
}

void SimWorld::update_robot_transforms(bool colliders) {
  auto& sq = impl_->scratch_q;
  auto& sm = impl_->scratch_v;
  for (btMultiBody* mb : parts_) {
    mb->forwardKinematics(sq, sm);
    if (colliders) mb->updateCollisionObjectWorldTransforms(sq, sm);
  }
}

void SimWorld::wake_part(int part) {
  btMultiBody* mb = parts_[part];
  mb->wakeUp();
  if (mb->getBaseCollider()) mb->getBaseCollider()->activate(true);
  for (int i = 0; i < mb->getNumLinks(); ++i)
    if (mb->getLink(i).m_collider) mb->getLink(i).m_collider->activate(true);
}

void SimWorld::set_targets(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  if (q.size() != model_.num_dofs() || qd.size() != model_.num_dofs())
    throw std::invalid_argument("set_targets: expected one value per dof");
  for (int d = 0; d < q.size(); ++d)
    if (!std::isfinite(q[d]) || !std::isfinite(qd[d]))
      throw std::invalid_argument("set_targets: a joint target is not finite");
  // a branch whose motors get a new target wakes (one at rest with a constant target sleeps)
  std::vector<bool> changed(parts_.size(), false);
  for (const Motor& m : motors_)
    if (q[m.dof] != target_q_[m.dof] || qd[m.dof] != target_qd_[m.dof]) changed[m.part] = true;
  target_q_ = q;
  target_qd_ = qd;
  for (const Motor& m : motors_) {
    m.motor->setPositionTarget(btScalar(m.mult * q[m.dof] + m.off), btScalar(0.3));
    m.motor->setVelocityTarget(btScalar(m.mult * qd[m.dof]), btScalar(1.0));
  }
  for (size_t p = 0; p < parts_.size(); ++p)
    if (changed[p]) wake_part(static_cast<int>(p));
}

void SimWorld::reset_joints(const Eigen::VectorXd& q) {
  for (const Motor& m : motors_) {
    parts_[m.part]->setJointPos(m.link, btScalar(m.mult * q[m.dof] + m.off));
    parts_[m.part]->setJointVel(m.link, btScalar(0));
  }
  update_robot_transforms(true);
  for (size_t p = 0; p < parts_.size(); ++p) wake_part(static_cast<int>(p));
  set_targets(q, model_.zero());
}

Eigen::VectorXd SimWorld::joint_positions() const {
  Eigen::VectorXd q = model_.zero();
  for (const Motor& m : motors_)
    if (m.own_dof) q[m.dof] = parts_[m.part]->getJointPos(m.link);
  return q;
}

Eigen::Isometry3d SimWorld::link_pose(int model_link) const {
  const LinkRef& r = link_ref_.at(model_link);
  if (r.link == -2) throw std::out_of_range("link_pose: no such link in the robot");
  const btMultiBody* mb = parts_[r.part];
  const btTransform& X = r.link < 0 ? mb->getBaseWorldTransform()
                                    : mb->getLink(r.link).m_cachedWorldTransform;
  return eig(X) * r.X_BL;
}

double SimWorld::motor_max_torque(int dof) const {
  for (const Motor& m : motors_)
    if (m.own_dof && m.dof == dof)
      return static_cast<double>(m.motor->getMaxAppliedImpulse()) * scene_.physics.rate_hz;
  return 0.0;
}

Eigen::VectorXd SimWorld::motor_torques() const {
  Eigen::VectorXd tau = model_.zero();
  for (const Motor& m : motors_)
    if (m.own_dof)
      tau[m.dof] = static_cast<double>(m.motor->getAppliedImpulse(0)) * scene_.physics.rate_hz;
  return tau;
}

}  // namespace sim
