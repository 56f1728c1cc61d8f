// SimWorld: Robin in Bullet (issue 16). The torso is fixed, so the branches it carries (the
// left arm and hand, the right arm and hand, the neck and head) are dynamically independent:
// a fixed base takes every reaction. Each branch is its own fixed-base btMultiBody, so a joint
// motor's or a contact's constraint row spans only its branch's dofs (at most 15, not 35),
// each branch is a simulation island of its own, and a branch at rest can sleep. Only
// revolute joints make Bullet links: massless leaf frames (grasp, fingertip and camera frames)
// are their parent's pose times the fixed joint, and links on fixed joints with geometry and
// mass are merged into their parent's body (docs/architecture.md).
#include <map>

#include <Eigen/Eigenvalues>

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
  // the branch of each link (the torso's: -1), the Bullet links per branch (one per revolute
  // joint), and the body each link is part of: a link on a fixed joint is merged into its
  // parent's body (issue 16: the LWR's base into the torso, the SDH-2's palm and its fixed
  // finger base into the arm's link 7, the neck's base into the torso), with X_OL its frame in
  // that body's link frame
  std::vector<int> part_of(model_.num_links(), -1), body_of(model_.num_links(), root);
  std::vector<Eigen::Isometry3d> X_OL(model_.num_links(), Eigen::Isometry3d::Identity());
  std::vector<int> links_in_part;
  for (int ji : order) {
    const robot::Joint& j = model_.joints()[ji];
    int part = part_of[j.parent_link];
    if (j.parent_link == root) {
      part = static_cast<int>(links_in_part.size());
      links_in_part.push_back(0);
    }
    part_of[j.child_link] = part;
    if (j.type == robot::Joint::Type::revolute) {
      ++links_in_part[part];
      body_of[j.child_link] = j.child_link;
    } else {
      body_of[j.child_link] = body_of[j.parent_link];
      X_OL[j.child_link] = X_OL[j.parent_link] * j.X_PJ;
    }
  }
  // each body's mass, centre of mass (in its link frame) and inertia about it, in its link
  // frame's axes: the sum over the links merged into it (parallel axes)
  std::vector<double> mass(model_.num_links(), 0.0);
  std::vector<Eigen::Vector3d> com(model_.num_links(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> inertia(model_.num_links(), Eigen::Matrix3d::Zero());
  for (int l = 0; l < model_.num_links(); ++l) {
    const robot::LinkGeometry& g = model_.geometry(l);
    if (g.mass <= 0.0) continue;
    mass[body_of[l]] += g.mass;
    com[body_of[l]] += g.mass * (X_OL[l] * g.X_LI.translation());
  }
  for (int l = 0; l < model_.num_links(); ++l)
    if (mass[l] > 0.0) com[l] /= mass[l];
  for (int l = 0; l < model_.num_links(); ++l) {
    const robot::LinkGeometry& g = model_.geometry(l);
    if (g.mass <= 0.0) continue;
    const int b = body_of[l];
    const Eigen::Matrix3d R = X_OL[l].linear() * g.X_LI.linear();
    const Eigen::Vector3d d = X_OL[l] * g.X_LI.translation() - com[b];
    inertia[b] += R * g.inertia * R.transpose() +
                  g.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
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

  // one multibody link per revolute joint, parents first
  for (int ji : order) {
    const robot::Joint& j = model_.joints()[ji];
    const int part = part_of[j.child_link];
    const LinkRef& up = link_ref_.at(j.parent_link);
    if (j.type != robot::Joint::Type::revolute) {
      // a leaf frame, or a link merged into its parent's body (on a branch's base: the torso)
      link_ref_[j.child_link] = LinkRef{part, up.link, up.X_BL * j.X_PJ};
      continue;
    }
    btMultiBody* mb = parts_[part];
    const int i = next_link[part]++;
    // Bullet's link frame is the body's centre of mass, on its principal axes, with its inertia
    // about it (issue 18). A URDF link alone is on its own axes (its inertial frames are not
    // turned and have no products of inertia, tools/gen_robin_urdf.py); a body of merged links
    // has products of inertia (the finger base 4 cm off link 7's axis: 6 % of the diagonal),
    // and its frame turns onto their principal axes
    const double m = std::max(0.02, mass[j.child_link]);
    const Eigen::Vector3d c = com[j.child_link];
    const Eigen::Matrix3d& I_L = inertia[j.child_link];
    Eigen::Matrix3d R_LB = Eigen::Matrix3d::Identity();  // the Bullet frame's axes
    Eigen::Vector3d d = I_L.diagonal();
    Eigen::Matrix3d off = I_L;
    off.diagonal().setZero();
    if (off.cwiseAbs().maxCoeff() > 1e-9 * std::max(1e-12, d.maxCoeff())) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig_I(I_L);
      R_LB = eig_I.eigenvectors();
      if (R_LB.determinant() < 0.0) R_LB.col(2) = -R_LB.col(2);
      d = eig_I.eigenvalues();
    }
    d = d.cwiseMax(1e-6);
    const btVector3 I(btScalar(d.x()), btScalar(d.y()), btScalar(d.z()));
    // from the parent's Bullet frame (the torso's: its origin) to this joint, and on to this
    // body's centre of mass, in Bullet's frame of this link
    const Eigen::Isometry3d X_BJ = up.X_BL * j.X_PJ;
    const btQuaternion rot = bt(Eigen::Quaterniond(X_BJ.linear() * R_LB)).inverse();
    const btVector3 offset = bt(Eigen::Vector3d(X_BJ.translation()));
    mb->setupRevolute(i, btScalar(m), I, up.link, rot, bt(Eigen::Vector3d(R_LB.transpose() * j.axis)),
                      offset, bt(Eigen::Vector3d(R_LB.transpose() * c)), true);
    // the URDF link frame in Bullet's (centre-of-mass, principal-axes) link frame
    Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
    X_BL.linear() = R_LB.transpose();
    X_BL.translation() = -(R_LB.transpose() * c);
    link_ref_[j.child_link] = LinkRef{part, i, X_BL};
  }
  for (btMultiBody* mb : parts_) {
    mb->finalizeMultiDof();
    mb->setLinearDamping(btScalar(0.04));
    mb->setAngularDamping(btScalar(0.04));
    mb->setSleepThreshold(btScalar(kPartSleepSpeed2));
    mb->setSleepTimeout(btScalar(kPartSleepAfterS));
    w.addMultiBody(mb);
  }

  // colliders from the links' meshes (convex hulls), in the robot's group: one per Bullet
  // link, a compound of the meshes of the links merged into it; on a branch's base (the torso,
  // the arms' and the neck's bases), one static collider per link, the torso being the first
  // branch's base collider. The planner's probes are one per link with a mesh
  link_colliders_.assign(model_.num_links(), nullptr);
  std::map<std::pair<int, int>, btMultiBodyLinkCollider*> body_collider;
  for (int l = 0; l < model_.num_links(); ++l) {
    const robot::LinkGeometry& g = model_.geometry(l);
    if (g.mesh.empty()) continue;
    const LinkRef& r = link_ref_[l];
    btConvexHullShape* hull = meshes.hull(g.mesh, g.scale);
    auto own = std::make_unique<btCompoundShape>();
    own->addChildShape(bt(r.X_BL * g.X_LG), hull);
    btCollisionShape* own_shape = impl_->keep<btCollisionShape>(std::move(own), impl_->shapes);
    auto probe = std::make_unique<btCollisionObject>();
    probe->setCollisionShape(own_shape);
    impl_->probes.push_back(std::move(probe));
    btMultiBody* mb = parts_[r.part];
    if (r.link >= 0) {
      if (auto it = body_collider.find({r.part, r.link}); it != body_collider.end()) {
        // a link merged into a body that has a collider: its mesh joins the body's compound
        static_cast<btCompoundShape*>(it->second->getCollisionShape())
            ->addChildShape(bt(r.X_BL * g.X_LG), hull);
        link_colliders_[l] = it->second;
        continue;
      }
      auto compound = std::make_unique<btCompoundShape>();
      compound->addChildShape(bt(r.X_BL * g.X_LG), hull);
      btCollisionShape* shape = impl_->keep<btCollisionShape>(std::move(compound), impl_->shapes);
      auto col = std::make_unique<btMultiBodyLinkCollider>(mb, r.link);
      col->setCollisionShape(shape);
      btMultiBodyLinkCollider* c = impl_->keep(std::move(col), impl_->colliders);
      w.addCollisionObject(c, kRobot, collides_with(l));
      mb->getLink(r.link).m_collider = c;
      body_collider[{r.part, r.link}] = c;
      link_colliders_[l] = c;
      continue;
    }
    // on the fixed base: static, so that the acting arm's pairs with it (its self-collision)
    // do not join the arm's simulation island with the branch whose base it is (which could
    // then not sleep)
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, -1);
    col->setCollisionShape(own_shape);
    col->setWorldTransform(btTransform::getIdentity());
    col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    btMultiBodyLinkCollider* c = impl_->keep(std::move(col), impl_->colliders);
    w.addCollisionObject(c, kRobot, collides_with(l));
    if (l == root) mb->setBaseCollider(c);
    link_colliders_[l] = c;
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
