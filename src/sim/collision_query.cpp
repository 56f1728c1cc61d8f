// The planner's collision queries (issue 18): the acting arm, its hand and a held leg at a
// configuration against the scene and Robin's own body, with an allowed-contact list.
#include <algorithm>

#include "sim/sim_world.h"
#include "sim/sim_world_impl.h"

namespace sim {

using namespace detail;

void SimWorld::find_allowed_self_contacts() {
  // the planner's self-collision check (issue 18): the acting arm may not hit the robot's
  // other links, except those it touches anyway, as an allowed-collision matrix has it: its
  // nearest ancestor with geometry, and any link it is in contact with at q = 0 (the
  // shoulder's first link turns on the torso's flange)
  struct Touch : btCollisionWorld::ContactResultCallback {
    std::vector<const btCollisionObject*> found;
    const btCollisionObject* probe = nullptr;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      if (cp.getDistance() >= btScalar(-0.003)) return 0;
      const btCollisionObject* o = b->getCollisionObject();
      if (o == probe) o = a->getCollisionObject();
      if (std::find(found.begin(), found.end(), o) == found.end()) found.push_back(o);
      return 0;
    }
  };
  self_allowed_.assign(model_.num_links(), {});
  for (int l = 0; l < model_.num_links(); ++l)
    if (link_colliders_[l] && !acting_link(l) &&
        std::find(self_obstacles_.begin(), self_obstacles_.end(), link_colliders_[l]) ==
            self_obstacles_.end())
      self_obstacles_.push_back(link_colliders_[l]);  // (links merged into one body share one)
  for (int l = 0; l < model_.num_links(); ++l) {
    if (!link_colliders_[l] || !acting_link(l)) continue;
    int p = model_.parent(l);
    while (p >= 0 && !link_colliders_[p]) p = model_.parent(p);
    if (p >= 0) self_allowed_[l].push_back(link_colliders_[p]);
    Touch t;
    t.probe = link_colliders_[l];
    t.m_collisionFilterGroup = kQuery;
    t.m_collisionFilterMask = kRobot;
    impl_->world->contactTest(link_colliders_[l], t);
    for (const btCollisionObject* o : t.found)
      if (std::find(self_obstacles_.begin(), self_obstacles_.end(), o) != self_obstacles_.end())
        self_allowed_[l].push_back(o);
  }
}

bool SimWorld::acting_link(int model_link) const {
  // the left arm's base and everything below it
  static const std::string kBase = "left_lwr_base";
  for (int l = model_link; l >= 0; l = model_.parent(l))
    if (model_.link_name(l) == kBase) return true;
  return false;
}

std::optional<std::string> SimWorld::collision_at(const Eigen::VectorXd& q,
                                                  const std::vector<int>& ignore) const {
  struct Hit : btCollisionWorld::ContactResultCallback {
    const btCollisionObject* found = nullptr;
    std::vector<const btCollisionObject*> skip;
    // robot links that collide with the probe: not the acting arm's own (those stand at
    // their measured pose, not at q) and not those the probe's link may touch
    const std::vector<const btCollisionObject*>* obstacles = nullptr;
    const std::vector<const btCollisionObject*>* allowed = nullptr;
    // leaves out what cannot count before the narrow phase: the acting arm's own colliders
    // overlap their probes (GJK and EPA on every one made a check cost ~0.6 ms)
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      if (!ContactResultCallback::needsCollision(proxy)) return false;
      const auto* other = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      if (other == probe) return true;
      if (btMultiBodyLinkCollider::upcast(other) &&
          (std::find(obstacles->begin(), obstacles->end(), other) == obstacles->end() ||
           (allowed && std::find(allowed->begin(), allowed->end(), other) != allowed->end())))
        return false;
      for (auto* s : skip)
        if (s == other) return false;
      return true;
    }
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      // touching is not hitting: resting contact stays within a few millimetres
      if (cp.getDistance() >= btScalar(-0.003)) return 0;
      const btCollisionObject* other = b->getCollisionObject();
      if (other == probe) other = a->getCollisionObject();
      if (btMultiBodyLinkCollider::upcast(other) &&
          (std::find(obstacles->begin(), obstacles->end(), other) == obstacles->end() ||
           (allowed && std::find(allowed->begin(), allowed->end(), other) != allowed->end())))
        return 0;
      for (auto* s : skip)
        if (s == other) return 0;
      if (!found) found = other;
      return 0;
    }
    const btCollisionObject* probe = nullptr;
  };
  auto name_of = [&](const btCollisionObject* o) -> std::string {
    for (const auto& s : statics_)
      if (s.body == o) return s.name;
    for (size_t i = 0; i < legs_.size(); ++i)
      if (legs_[i] == o) return "leg " + std::to_string(i);
    if (o == user_hand_) return "the user's hand";
    for (int l = 0; l < model_.num_links(); ++l)
      if (link_colliders_[l] == o) return "Robin's " + model_.link_name(l);
    return "an object";
  };
  const std::vector<Eigen::Isometry3d> X_WL = model_.link_poses(q);
  Hit hit;
  // the query passes Bullet's group filter of every body it may hit (kQuery is in every
  // mask), the right arm's links included; the acting arm's own links are skipped above
  hit.m_collisionFilterGroup = kQuery;
  hit.m_collisionFilterMask = kAll;
  for (int leg : ignore) hit.skip.push_back(legs_.at(leg));
  // the user's hand is where the robot believes it (physical/user_clearance.h), not here
  hit.skip.push_back(user_hand_);
  // the acting (left) arm must not hit Robin's torso, neck, head or right arm (issue 18)
  hit.obstacles = &self_obstacles_;
  if (held_leg_ >= 0) hit.skip.push_back(legs_[held_leg_]);
  // the links of the acting arm and hand
  size_t probe_index = 0;
  for (int l = 0; l < model_.num_links(); ++l) {
    if (!link_colliders_[l]) continue;
    btCollisionObject* probe = impl_->probes[probe_index++].get();
    // (the arm's base is fixed to the torso: q does not move it)
    if (!acting_link(l) || model_.parent(l) == model_.root()) continue;
    // (the probe's shape is the collider's, in Bullet's centre-of-mass link frame)
    probe->setWorldTransform(bt(X_WL[l] * link_ref_[l].X_BL.inverse()));
    hit.probe = probe;
    hit.found = nullptr;
    hit.allowed = &self_allowed_[l];
    impl_->world->contactTest(probe, hit);
    if (hit.found) return model_.link_name(l) + " would hit " + name_of(hit.found);
  }
  hit.allowed = nullptr;
  // the held leg moves with the hand
  if (held_leg_ >= 0) {
    impl_->leg_probe->setWorldTransform(bt(X_WL[held_link_] * X_LLeg_));
    hit.probe = impl_->leg_probe.get();
    hit.found = nullptr;
    impl_->world->contactTest(impl_->leg_probe.get(), hit);
    if (hit.found) return "the held leg would hit " + name_of(hit.found);
  }
  return std::nullopt;
}

}  // namespace sim
