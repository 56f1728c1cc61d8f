// The user's safety margin: the acting (left) arm, its hand and a held leg keep a distance
// from the user's body and hand. Bullet's closest points between the links' convex hulls and
// the user's shapes, in a small collision world of its own beside the simulation's (which
// only tells contact from no contact).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/robot_model.h"
#include "sim/scene.h"

namespace physical {

class UserClearance {
 public:
  // the user's body as the simulation builds it (a box on the floor at scene.user_body), the
  // hand's and the links' meshes read from `asset_root`; throws sim::MeshError
  UserClearance(const robot::RobotModel& model, const sim::SceneSpec& scene,
                const std::string& asset_root, double margin_m);
  ~UserClearance();
  UserClearance(const UserClearance&) = delete;
  UserClearance& operator=(const UserClearance&) = delete;

  double margin() const { return margin_; }
  // what of the left arm (every link at X_WL), its hand or the held leg (at X_WLeg, when one
  // is held) comes closer than the margin to the user's body or hand (at X_WHand), or nothing.
  // The held leg may come close to the user's hand: it is handed over into the palm
  std::optional<std::string> violation(const std::vector<Eigen::Isometry3d>& X_WL,
                                       const Eigen::Isometry3d& X_WHand,
                                       const std::optional<Eigen::Isometry3d>& X_WLeg) const;
  // the distance from the left arm and hand to the user's body and hand, up to `up_to` (the
  // held leg left out); `up_to` when nothing is closer
  double distance(const std::vector<Eigen::Isometry3d>& X_WL, const Eigen::Isometry3d& X_WHand,
                  double up_to) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double margin_;
};

// the user's body in the simulation: a box this size standing on the floor (sim_world.cpp)
inline const Eigen::Vector3d kUserBodySize{0.3, 0.45, 1.5};

}  // namespace physical
