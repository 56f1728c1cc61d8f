#include "physical/user_clearance.h"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <limits>

#include "sim/mesh_library.h"
#include "sim/sim_world.h"

namespace physical {

namespace {

btTransform bt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d p = X.translation();
  return btTransform(
      btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
      btVector3(btScalar(p.x()), btScalar(p.y()), btScalar(p.z())));
}

// the closest distance found below the threshold
struct Closest : btCollisionWorld::ContactResultCallback {
  double distance = std::numeric_limits<double>::infinity();
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    distance = std::min(distance, static_cast<double>(cp.getDistance()));
    return 0;
  }
};

}  // namespace

struct UserClearance::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  sim::MeshLibrary meshes;
  btBoxShape body_shape{btVector3(btScalar(kUserBodySize.x() / 2), btScalar(kUserBodySize.y() / 2),
                                  btScalar(kUserBodySize.z() / 2))};
  btCollisionObject body, hand, leg;
  Eigen::Isometry3d X_LegMesh = Eigen::Isometry3d::Identity();  // the leg mesh in the leg frame
  struct Probe {
    int link;
    std::string name;
    Eigen::Isometry3d X_LG;  // the hull in the link frame
    std::unique_ptr<btCollisionObject> object;
  };
  std::vector<Probe> probes;
  explicit Impl(const std::string& root) : meshes(root) {}

  // the distance between a and b when below `up_to`, else `up_to`
  double gap(btCollisionObject& a, btCollisionObject& b, double up_to) {
    // bounding boxes first: most links are far from the user
    btVector3 a0, a1, b0, b1;
    a.getCollisionShape()->getAabb(a.getWorldTransform(), a0, a1);
    b.getCollisionShape()->getAabb(b.getWorldTransform(), b0, b1);
    const btScalar u = static_cast<btScalar>(up_to);
    const btVector3 m{u, u, u};
    if (!TestAabbAgainstAabb2(a0 - m, a1 + m, b0, b1)) return up_to;
    Closest c;
    c.m_closestDistanceThreshold = btScalar(up_to);
    world.contactPairTest(&a, &b, c);
    return std::min(up_to, c.distance);
  }
};

UserClearance::UserClearance(const robot::RobotModel& model, const sim::SceneSpec& scene,
                             const std::string& asset_root, double margin_m)
    : impl_(std::make_unique<Impl>(asset_root)), margin_(margin_m) {
  Impl& m = *impl_;
  m.body.setCollisionShape(&m.body_shape);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() =
      Eigen::Vector3d(scene.user_body.x(), scene.user_body.y(), kUserBodySize.z() / 2);
  m.body.setWorldTransform(bt(X));
  m.hand.setCollisionShape(m.meshes.hull("assets/meshes/hand_palm.glb", Eigen::Vector3d::Ones()));
  // the leg mesh runs from the leg's end (z = 0) to its other end
  m.leg.setCollisionShape(m.meshes.hull("assets/meshes/leg.glb", Eigen::Vector3d::Ones()));
  m.X_LegMesh.translation() = Eigen::Vector3d(0, 0, -scene.leg_length / 2);
  for (int l = 0; l < model.num_links(); ++l) {
    const robot::LinkGeometry& g = model.geometry(l);
    const std::string& name = model.link_name(l);
    if (g.mesh.empty() || name.rfind("left_", 0) != 0) continue;
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(m.meshes.hull(g.mesh, g.scale));
    m.probes.push_back({l, name, g.X_LG, std::move(o)});
  }
}

UserClearance::~UserClearance() = default;

std::optional<std::string> UserClearance::violation(
    const std::vector<Eigen::Isometry3d>& X_WL, const Eigen::Isometry3d& X_WHand,
    const std::optional<Eigen::Isometry3d>& X_WLeg) const {
  // margin 0: touching only (half a millimetre)
  const double margin = std::max(margin_, 0.0005);
  Impl& m = *impl_;
  m.hand.setWorldTransform(bt(X_WHand * sim::palm_mesh_in_hand()));
  auto close = [&](btCollisionObject& o, const std::string& what) -> std::optional<std::string> {
    for (auto* user : {&m.body, &m.hand}) {
      if (user == &m.hand && &o == &m.leg) continue;  // a leg handed over rests on the palm
      if (m.gap(o, *user, margin) < margin)
        return what + " would come within " + std::to_string(margin).substr(0, 5) +
               " m of the user's " + (user == &m.body ? "body" : "hand");
    }
    return std::nullopt;
  };
  for (auto& p : m.probes) {
    p.object->setWorldTransform(bt(X_WL[p.link] * p.X_LG));
    if (auto v = close(*p.object, p.name)) return v;
  }
  if (X_WLeg) {
    m.leg.setWorldTransform(bt(*X_WLeg * m.X_LegMesh));
    if (auto v = close(m.leg, "the held leg")) return v;
  }
  return std::nullopt;
}

double UserClearance::distance(const std::vector<Eigen::Isometry3d>& X_WL,
                               const Eigen::Isometry3d& X_WHand, double up_to) const {
  Impl& m = *impl_;
  m.hand.setWorldTransform(bt(X_WHand * sim::palm_mesh_in_hand()));
  double d = up_to;
  for (auto& p : m.probes) {
    p.object->setWorldTransform(bt(X_WL[p.link] * p.X_LG));
    for (auto* user : {&m.body, &m.hand}) d = std::min(d, m.gap(*p.object, *user, d));
  }
  return d;
}

}  // namespace physical
