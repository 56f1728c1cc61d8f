// PhysicalWorld: the user's own steps: moving its hand, taking a delivered leg to the table
// top's next socket, finished tables set aside.
#include "physical/physical_world.h"

#include <algorithm>
#include <cmath>
#include "physical/internal.h"

namespace physical {

using namespace detail;
using task::HandOp;
using task::Move;

void PhysicalWorld::move_user_hand(const Eigen::Vector3d& to, double seconds) {
  // a kinematic body moved step by step, so what it touches is pushed, not struck
  const Eigen::Vector3d from = sim_.user_hand().translation();
  const long n = std::max(1L, std::lround(seconds / sim_.dt()));
  for (long s = 1; s <= n; ++s) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = from + (to - from) * (static_cast<double>(s) / static_cast<double>(n));
    sim_.set_user_hand(X);
    sim_.step();
  }
}

void PhysicalWorld::user_assembles(int leg) {
  const double t0 = sim_.time();
  // the user takes the leg: from the palm, or picks it up where it was put down
  hold(0.3);
  const Eigen::Vector3d p = sim_.leg_pose(leg).translation();
  // from the user's side, just above the leg, then down onto it, so the hand does not push
  // the leg before it holds it; away again the same way
  const Eigen::Vector3d side = p + Eigen::Vector3d(0.35, 0, 0.06);
  if (task_.place() == task::Place::location) {
    move_user_hand(side, 0.6);
    move_user_hand(p + Eigen::Vector3d(0, 0, 0.06), 0.4);
    move_user_hand(p + Eigen::Vector3d(0, 0, 0.035), 0.2);
  }
  Eigen::Isometry3d grip = sim_.user_hand();
  sim_.carry_with_user_hand(leg);
  move_user_hand(side, 0.4);
  grip = sim_.user_hand();
  // ... lifts it clear of everything and carries it over the current table top ...
  const int table = inserted_ / 4, socket = inserted_ % 4;
  const Eigen::Isometry3d goal = sim_.scene().socket_pose(socket);
  const Eigen::Vector3d start = side;
  const Eigen::Vector3d up(start.x(), start.y(), 1.45);
  const Eigen::Vector3d over = goal.translation() + Eigen::Vector3d(0, 0, 0.5);
  const Eigen::Vector3d path[][2] = {{start, up}, {up, over}};
  for (const auto& seg : path) {
    const long n = std::lround(0.4 / sim_.dt());
    for (long s = 1; s <= n; ++s) {
      Eigen::Isometry3d X = grip;
      X.translation() =
          seg[0] + (seg[1] - seg[0]) * (static_cast<double>(s) / static_cast<double>(n));
      sim_.set_user_hand(X);
      sim_.step();
    }
  }
  // ... and stands it in the socket
  sim_.insert_in_socket(leg, goal);
  placement_[leg] = {table, socket};
  ++inserted_;
  move_user_hand(sim_.scene().user_hand_rest, 0.4);
  user_time_ += sim_.time() - t0;
  // a finished table is set aside with its legs, and the next top takes its place
  if (inserted_ % 4 == 0)
    for (int l = 0; l < static_cast<int>(placement_.size()); ++l)
      if (placement_[l].first == table) sim_.insert_in_socket(l, placement_pose(l));
}

Eigen::Isometry3d PhysicalWorld::placement_pose(int leg) const {
  const auto [table, socket] = placement_.at(leg);
  Eigen::Isometry3d X = sim_.scene().socket_pose(socket);
  const bool finished = (table + 1) * 4 <= inserted_;
  // finished tables stand aside, 2 m to the robot's right, one after another
  // finished tables stand aside on the floor, 1.5 m and more to Robin's right
  if (finished)
    X.translation() += Eigen::Vector3d(0, -1.5 - 0.7 * table, -sim_.scene().table_height);
  return X;
}

}  // namespace physical
