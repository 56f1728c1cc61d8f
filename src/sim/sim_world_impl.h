// Internal to src/sim: the Bullet objects SimWorld owns and the conversions between Eigen and
// Bullet, shared by sim_world.cpp (the world and its bodies) and collision_query.cpp (the
// planner's collision queries). Not part of the layer's interface.
#pragma once

#include "sim/sim_world.h"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/ConstraintSolver/btFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <memory>
#include <set>
#include <utility>
#include <vector>

namespace sim {
namespace detail {

// collision groups; the floor is a group of its own (only what can reach it collides with
// it), and the planner's queries are in kQuery, which every mask lets through
constexpr int kRobot = 1 << 6, kStatic = 1 << 7, kLeg = 1 << 8, kUser = 1 << 9;
constexpr int kFloor = 1 << 10, kQuery = 1 << 11;
constexpr int kAll = kRobot | kStatic | kLeg | kUser | kFloor | kQuery;
// the assembly table: 0.8 m deep, this long along y
constexpr double kTableLength = 1.4;

inline btVector3 bt(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
inline Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btQuaternion bt(const Eigen::Quaterniond& q) {
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}
inline btTransform bt(const Eigen::Isometry3d& X) {
  return btTransform(bt(Eigen::Quaterniond(X.linear())), bt(Eigen::Vector3d(X.translation())));
}
inline Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  X.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  X.translation() = eig(t.getOrigin());
  return X;
}

inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

}  // namespace detail

// Robin's self-collision in the physics (issue 18): of the pairs of robot colliders, only the
// acting (left) arm's links against the torso, neck, head and right arm collide, less those
// an allowed-collision list lets touch (find_allowed_self_contacts); every other pair
// follows the collision groups as Bullet's default does
struct SelfCollisionFilter : btOverlapFilterCallback {
  std::set<std::pair<const void*, const void*>> pairs;  // both orders
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
    if (!(a->m_collisionFilterGroup & b->m_collisionFilterMask) ||
        !(b->m_collisionFilterGroup & a->m_collisionFilterMask))
      return false;
    using detail::kRobot;
    if (!(a->m_collisionFilterGroup & kRobot) || !(b->m_collisionFilterGroup & kRobot)) return true;
    return pairs.count({a->m_clientObject, b->m_clientObject}) > 0;
  }
};

// Bullet joins two bodies' simulation islands when their bounding boxes overlap. Robin's
// branches are multibodies of their own so that each may sleep (robot_parts.cpp); with the
// self-collision pairs, the acting hand's box overlapping the right arm's would keep the
// right arm awake and solved with it. This island manager joins two branches only when they
// touch (a contact point between them), as Bullet does for everything else
class RobinIslands : public btSimulationIslandManager {
 public:
  void updateActivationState(btCollisionWorld* world, btDispatcher* /*dispatcher*/) override {
    // as btSimulationIslandManager's: an island tag per body that moves
    int index = 0;
    for (int i = 0; i < world->getCollisionObjectArray().size(); ++i) {
      btCollisionObject* o = world->getCollisionObjectArray()[i];
      if (!o->isStaticOrKinematicObject()) o->setIslandTag(index++);
      o->setCompanionId(-1);
      o->setHitFraction(btScalar(1));
    }
    initUnionFind(index);
    btOverlappingPairCache* cache = world->getPairCache();
    btBroadphasePair* pairs = cache->getOverlappingPairArrayPtr();
    btManifoldArray manifolds;
    for (int i = 0; i < cache->getNumOverlappingPairs(); ++i) {
      const btBroadphasePair& p = pairs[i];
      auto* a = static_cast<btCollisionObject*>(p.m_pProxy0->m_clientObject);
      auto* b = static_cast<btCollisionObject*>(p.m_pProxy1->m_clientObject);
      if (!a || !b || !a->mergesSimulationIslands() || !b->mergesSimulationIslands()) continue;
      const auto* la = btMultiBodyLinkCollider::upcast(a);
      const auto* lb = btMultiBodyLinkCollider::upcast(b);
      if (la && lb && la->m_multiBody != lb->m_multiBody && !touching(p, manifolds)) continue;
      getUnionFind().unite(a->getIslandTag(), b->getIslandTag());
    }
  }

 private:
  static bool touching(const btBroadphasePair& p, btManifoldArray& manifolds) {
    if (!p.m_algorithm) return false;
    manifolds.resize(0);
    p.m_algorithm->getAllContactManifolds(manifolds);
    for (int m = 0; m < manifolds.size(); ++m)
      if (manifolds[m]->getNumContacts() > 0) return true;
    return false;
  }
};

// the dynamics world, with Robin's island manager
class RobinDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  RobinDynamicsWorld(btDispatcher* d, btBroadphaseInterface* b, btMultiBodyConstraintSolver* s,
                     btCollisionConfiguration* c)
      : btMultiBodyDynamicsWorld(d, b, s, c) {
    // the base class owns its island manager and frees it as Bullet allocated it
    m_islandManager->~btSimulationIslandManager();
    btAlignedFree(m_islandManager);
    m_islandManager = new (btAlignedAlloc(sizeof(RobinIslands), 16)) RobinIslands();
  }
};

struct SimWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  btCollisionShape* no_geometry = nullptr;  // links without geometry (see the constructor)
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::vector<std::unique_ptr<btMultiBody>> parts;  // Robin's branches (robot_parts.cpp)
  btAlignedObjectArray<btQuaternion> scratch_q;     // forward kinematics' scratch arrays
  btAlignedObjectArray<btVector3> scratch_v;
  std::unique_ptr<btMultiBodyFixedConstraint> grasp;
  std::unique_ptr<btFixedConstraint> carry;
  std::vector<std::unique_ptr<btCollisionObject>> probes;  // per model link, for queries
  std::unique_ptr<btCollisionObject> leg_probe;
  std::unique_ptr<MeshLibrary> meshes;  // owns the hull shapes: lives as long as the world
  SelfCollisionFilter self_filter;
  Impl() {
    world = std::make_unique<RobinDynamicsWorld>(&dispatcher, &broadphase, &solver, &config);
    world->getPairCache()->setOverlapFilterCallback(&self_filter);
  }
  template <class T>
  T* keep(std::unique_ptr<T> p, std::vector<std::unique_ptr<T>>& into) {
    T* raw = p.get();
    into.push_back(std::move(p));
    return raw;
  }
};

}  // namespace sim
