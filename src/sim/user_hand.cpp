// SimWorld: the user's hand, a kinematic body, and its grip on a leg: made from contact,
// as strong as physics.user_grip_n, given way when pulled harder (sim_world.h).
#include "sim/sim_world.h"
#include "sim/sim_world_impl.h"

namespace sim {

using namespace detail;

void SimWorld::set_user_hand(const Eigen::Isometry3d& X) {
  user_hand_->getMotionState()->setWorldTransform(bt(X));
  user_hand_->setWorldTransform(bt(X));
}

Eigen::Isometry3d SimWorld::user_hand() const { return eig(user_hand_->getWorldTransform()); }

void SimWorld::carry_with_user_hand(int leg) {
  if (impl_->carry) {
    impl_->world->removeConstraint(impl_->carry.get());
    impl_->carry.reset();
    // a leg let go may fall asleep again once at rest
    if (carried_leg_ != held_leg_ && !leg_fixed_[carried_leg_])
      legs_[carried_leg_]->forceActivationState(ACTIVE_TAG);
  }
  carried_leg_ = leg;
  if (leg < 0) return;
  // the kinematic hand does not wake what it is joined to: the carried leg stays awake
  legs_[leg]->forceActivationState(DISABLE_DEACTIVATION);
  const btTransform X_HL =
      user_hand_->getWorldTransform().inverse() * legs_.at(leg)->getWorldTransform();
  impl_->carry = std::make_unique<btFixedConstraint>(*user_hand_, *legs_[leg], X_HL,
                                                     btTransform::getIdentity());
  // held by the user's grip: pulled harder than it holds, the leg falls from the hand
  impl_->carry->setBreakingImpulseThreshold(btScalar(scene_.physics.user_grip_n * dt()));
  impl_->world->addConstraint(impl_->carry.get(), true);
}

bool SimWorld::leg_touches_user_hand(int leg) const {
  auto& d = impl_->dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const bool pair = (pm->getBody0() == user_hand_ && pm->getBody1() == legs_.at(leg)) ||
                      (pm->getBody1() == user_hand_ && pm->getBody0() == legs_.at(leg));
    if (!pair) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k)
      if (pm->getContactPoint(k).getDistance() < btScalar(0.002)) return true;
  }
  return false;
}

void SimWorld::check_user_grip() {
  // a grip pulled beyond its strength gave way (Bullet disabled the constraint)
  if (!impl_->carry || impl_->carry->isEnabled()) return;
  impl_->world->removeConstraint(impl_->carry.get());
  impl_->carry.reset();
  if (carried_leg_ != held_leg_) legs_[carried_leg_]->forceActivationState(ACTIVE_TAG);
  carried_leg_ = -1;
  ++user_drops_;
}

void SimWorld::set_user_hand_shape(std::optional<std::vector<BodyPose>> bodies) {
  user_hand_shape_ = std::move(bodies);
}

}  // namespace sim
