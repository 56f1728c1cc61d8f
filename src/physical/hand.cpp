// PhysicalWorld: the SDH-2 hand: grasp poses, the fingers closing on a leg and opening, and
// legs that slipped from the hand or fell.
#include "physical/physical_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physical/internal.h"

namespace physical {

using namespace detail;
using task::HandOp;
using task::Move;

std::vector<Eigen::Isometry3d> PhysicalWorld::grasp_poses(const Eigen::Isometry3d& X_WLeg) const {
  const Eigen::Vector3d axis = X_WLeg.linear().col(2);
  const Eigen::Vector3d c = X_WLeg.translation();
  const Eigen::Isometry3d now = sim_.model().link_poses(sim_.targets())[grasp_link_];
  std::vector<Eigen::Isometry3d> out;
  if (std::abs(axis.z()) > 0.7) {
    // standing: palm down over the upper end, the fingers round it below the palm
    const Eigen::Vector3d top = c + (axis.z() > 0 ? axis : Eigen::Vector3d(-axis)) *
                                        (sim_.scene().leg_length / 2);
    const Eigen::Matrix3d R = palm_down(now.linear().col(1));
    for (const double below : {0.03, 0.05}) out.push_back(at(top - Eigen::Vector3d(0, 0, below), R));
    return out;
  }
  // lying: across the leg, the palm's y along its axis, either way round (the one closer to
  // the hand's present heading); on the rack the fingers reach under it, on the table top as
  // deep as the table lets them (the lower the leg lies, the higher the hand)
  const Eigen::Vector3d along = now.linear().col(1).dot(axis) >= 0 ? axis : Eigen::Vector3d(-axis);
  const Eigen::Matrix3d R = palm_down(along);
  // the closing fingertips sweep down to about 75 mm below the grasp frame: a leg lying on
  // the table is grasped with the frame at least 60 mm above its centre
  const auto& sc = sim_.scene();
  const bool low = c.z() < sc.table_height + sc.rack_height;
  const double d0 = low ? std::max(options_.grasp_depth, 0.0765) : options_.grasp_depth;
  for (const double depth : {d0, d0 + 0.01, d0 + 0.02})
    out.push_back(at(c + Eigen::Vector3d(0, 0, depth) + R.col(0) * kGraspShiftX, R));
  return out;
}

bool PhysicalWorld::reach_leg(int leg, std::string& why) {
  // a leg lying on the table (not raised on the rack's bars) is reached with the fingers
  // spread wide, so that they come down on both sides of it and not on it
  const auto& sc = sim_.scene();
  const bool low = sim_.leg_pose(leg).translation().z() < sc.table_height + sc.rack_height;
  if (low) run_fingers(kWideProximal, kWideDistal, false, -1);
  // the first grasp pose the arm can take; a failure once it moves is the motion's to report
  const std::vector<Eigen::Isometry3d> poses = grasp_poses(sim_.leg_pose(leg));
  const Eigen::Isometry3d* goal = &poses.front();
  {
    WallTimer timer(plan_wall_);
    for (const Eigen::Isometry3d& X : poses) {
      Eigen::VectorXd q;
      std::string no;
      if (solve(X, arm_.gather(sim_.targets()), {leg}, q, no)) {
        goal = &X;
        break;
      }
    }
  }
  if (move_hand(*goal, true, {leg}, why)) return true;
  if (low) run_fingers(kOpenProximal, kOpenDistal, false, -1);
  return false;
}

bool PhysicalWorld::reachable(int leg) const {
  for (const Eigen::Isometry3d& X : grasp_poses(sim_.leg_pose(leg))) {
    Eigen::VectorXd q;
    std::string why;
    if (solve(X, arm_.gather(sim_.targets()), {leg}, q, why)) return true;
  }
  return false;
}

bool PhysicalWorld::close_on(int leg, std::string& why) {
  run_fingers(kClosedProximal, kClosedDistal, true, leg);
  if (leg < 0) return true;
  int touching = 0;
  for (int f = 1; f <= 3; ++f) {
    const std::string p = "left_sdh_f" + std::to_string(f) + "_";
    touching += sim_.touches(leg, sim_.model().link(p + "distal")) ||
                sim_.touches(leg, sim_.model().link(p + "proximal"));
  }
  const double dist =
      (sim_.leg_pose(leg).translation() -
       sim_.model().link_poses(sim_.joint_positions())[grasp_link_].translation())
          .norm();
  if (touching >= 2 && dist < options_.grasp_depth + 0.06) {
    sim_.attach_to_robot(leg, palm_link_);
    if (fell_[leg]) {
      fell_[leg] = false;
      ++outcome_stats_.legs_regrasped;
    }
    return true;
  }
  run_fingers(kOpenProximal, kOpenDistal, false, -1);
  char b[160];
  std::snprintf(b, sizeof b, "the fingers missed leg %d (%d touching, %.3f m away)", leg, touching,
                dist);
  why = b;
  return false;
}

Eigen::Isometry3d PhysicalWorld::settle(int leg, double max_s) {
  // at rest: slower than 1 cm/s for a tenth of a second
  const long n = std::lround(max_s / sim_.dt()), quiet = std::lround(0.1 / sim_.dt());
  long still = 0;
  for (long s = 0; s < n && still < quiet; ++s) {
    sim_.step();
    still = sim_.leg_velocity(leg).norm() < 0.01 ? still + 1 : 0;
  }
  return sim_.leg_pose(leg);
}

task::Release PhysicalWorld::where_it_fell(int leg, const std::string& why) {
  ++outcome_stats_.legs_dropped;
  const Eigen::Vector3d p = settle(leg, 3.0).translation();
  char at_[96];
  std::snprintf(at_, sizeof at_, "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  task::Release r;
  if (!on_work_surface(p)) {
    r.kind = task::Release::Kind::lost;
    r.note = why + ": leg " + std::to_string(leg) + " fell " +
             (p.z() < 0.1 ? "to the floor" : "off the work surface") + " at " + at_ + ": lost";
  } else if (!reachable(leg)) {
    r.kind = task::Release::Kind::lost;
    r.note = why + ": leg " + std::to_string(leg) + " fell onto the table at " + at_ +
             ", out of Robin's reach: lost";
  } else {
    r.kind = task::Release::Kind::on_table;
    r.note = why + ": leg " + std::to_string(leg) + " fell onto the table at " + at_;
    fell_[leg] = true;
  }
  return r;
}

void PhysicalWorld::maybe_knock(int leg) {
  if (!(options_.faults.knock_over_prob > 0.0) || fault_rng_.uniform() >= options_.faults.knock_over_prob)
    return;
  // a bump from the side rolls it off the rack's bars onto the table
  const double side = fault_rng_.uniform() < 0.5 ? -1.0 : 1.0;
  sim_.push_leg(leg, Eigen::Vector3d(0, side * fault_rng_.uniform(0.25, 0.45), 0.1));
  ++outcome_stats_.legs_knocked;
  ++outcome_stats_.legs_dropped;
  fell_[leg] = true;
}

void PhysicalWorld::run_fingers(double proximal, double distal, bool stop_at_contact, int leg,
                                const std::function<void()>& each_step) {
  // about 90 deg/s per finger joint, each finger stopping when it touches the leg
  const auto& m = sim_.model();
  Eigen::VectorXd q = sim_.targets();
  const double rate = 90.0 * kPi / 180.0 * sim_.dt();
  std::vector<bool> stopped(3, false);
  for (int s = 0; s < 2000; ++s) {
    bool moving = false;
    for (int f = 0; f < 3; ++f) {
      if (stopped[f]) continue;
      if (stop_at_contact && leg >= 0) {
        const std::string p = "left_sdh_f" + std::to_string(f + 1) + "_";
        if (sim_.touches(leg, m.link(p + "distal")) || sim_.touches(leg, m.link(p + "proximal"))) {
          stopped[f] = true;
          continue;
        }
      }
      auto toward = [&](int dof, double goal) {
        const double d = std::clamp(goal - q[dof], -rate, rate);
        q[dof] += d;
        if (std::abs(d) > 1e-9) moving = true;
      };
      toward(finger_prox_[f], proximal);
      toward(finger_dist_[f], distal);
    }
    sim_.set_targets(q, Eigen::VectorXd::Zero(q.size()));
    sim_.step();
    if (each_step) each_step();
    if (!moving) break;
  }
  hold(0.1);
}

std::string PhysicalWorld::check_legs() {
  std::string notes;
  auto add = [&](const std::string& n) { notes += (notes.empty() ? "" : "; ") + n; };
  for (int i = 0; i < task_.legs_total(); ++i) {
    const task::LegState st = task_.leg(i);
    if (st == task::LegState::delivered || st == task::LegState::lost || !stocked_[i]) continue;
    const Eigen::Vector3d p = sim_.leg_pose(i).translation();
    if (st == task::LegState::held) {
      // a held leg must stay where the hand holds it
      const Eigen::Isometry3d want = sim_.link_pose(palm_link_) * sim_.held_offset();
      if (sim_.held_leg() == i && (want.translation() - p).norm() <= options_.slip_tolerance)
        continue;
      sim_.detach_from_robot();
      const task::Release r = where_it_fell(i, "leg " + std::to_string(i) + " slipped from the hand");
      if (r.kind == task::Release::Kind::lost)
        task_.lose(i);
      else
        task_.slipped(i);
      add(r.note);
      continue;
    }
    // on the stack: still on the table?
    if (!on_work_surface(p)) {
      task_.lose(i);
      add("leg " + std::to_string(i) + " fell off the table: lost");
    }
  }
  return notes;
}

bool PhysicalWorld::on_work_surface(const Eigen::Vector3d& p) const {
  // on the table (0.8 by 1.4 m) or on the rack on it
  const auto& sc = sim_.scene();
  return p.z() > sc.table_height - 0.02 && std::abs(p.x() - sc.table_center.x()) < 0.4 &&
         std::abs(p.y() - sc.table_center.y()) < 0.7;
}

}  // namespace physical
