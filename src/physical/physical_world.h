// PhysicalWorld (a task::World): every PIL action becomes motion in the Bullet world, every
// gaze a head motion, and durations come from simulated time, so NT is measured. Until the
// OMPL issue lands, arm motions are straight joint-space moves through an approach pose
// above the goal, each checked for collisions before it starts (a blocked move is refused
// and reported, the arm stays). The user's hand takes legs from the palm or from a location
// and stands them in the sockets of the current table top.
#pragma once

#include <Eigen/Geometry>
#include <ostream>
#include <string>
#include <vector>

#include "plan/arm_planner.h"
#include "robot/chain.h"
#include "robot/gaze.h"
#include "sim/sim_world.h"
#include "task/world.h"

namespace physical {

struct PhysicalOptions {
  double speed_scale = 0.5;       // share of the joints' speed limits used
  double grasp_depth = 0.04;      // leg centre below the grasp frame (m)
  double approach_height = 0.08;  // approach poses above the goal (m)
  double handover_height = 0.07;  // leg centre above the user's palm (m)
  double place_height = 0.03;     // a leg put down is let go this high above the table (m)
  double slip_tolerance = 0.01;   // a held leg that moved this far in the hand slipped (m)
  double check_step_rad = 0.03;   // straight moves are checked at this joint spacing
  std::ostream* dump = nullptr;   // --dump-state: one JSON line per action and gaze
  plan::PlannerOptions planner;   // OMPL, for moves whose straight path is blocked
};

// what planning cost (metrics.json)
struct PlanStats {
  int queries = 0;               // arm moves planned
  int searches = 0;              // of those, the ones whose straight path was blocked
  int failures = 0;              // no path found
  double planning_s = 0.0;       // wall-clock time of all queries
  std::vector<double> query_s;   // each query's wall-clock time
};

class PhysicalWorld final : public task::World {
 public:
  PhysicalWorld(task::TableAssembly task, sim::SimWorld& sim, PhysicalOptions options = {});

  const task::TableAssembly& task() const override { return task_; }
  void point_at(const task::Target& target) override { task_.point_at(target); }
  task::ActionOutcome execute(int action) override;
  double gaze(int e) override;

  double sim_time() const { return sim_.time(); }
  // the largest distance a held leg moved in the hand during any arm motion (m)
  double max_hold_error() const { return max_hold_error_; }
  const PlanStats& plan_stats() const { return plan_stats_; }
  const sim::SimWorld& sim() const { return sim_; }
  // where each delivered leg stands: its table and socket
  const std::vector<std::pair<int, int>>& placements() const { return placement_; }
  // the pose a delivered leg must have (in its socket, or set aside with its finished table)
  Eigen::Isometry3d placement_pose(int leg) const;

 private:
  // a collision-free path of the left arm from q0 to q1 (chain positions): the straight one
  // when free, else one OMPL finds; false with the reason when there is none
  bool plan_path(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                 const std::vector<int>& ignore, std::vector<Eigen::VectorXd>& path,
                 std::string& why);
  // moves the left arm straight to q1, in time with the joints' speed limits
  void run_arm(const Eigen::VectorXd& q1);
  // moves the grasp frame to X_W (via the approach pose above it when `approach`)
  bool move_hand(const Eigen::Isometry3d& X_W, bool approach, const std::vector<int>& ignore,
                 std::string& why);
  // the hand pose that grasps a leg lying at X_WLeg (palm down, fingers across the leg)
  Eigen::Isometry3d grasp_pose(const Eigen::Isometry3d& X_WLeg) const;
  // a hand pose at p (palm down), oriented as now about the vertical
  Eigen::Isometry3d hand_pose_at(const Eigen::Vector3d& p) const;
  // IK for the grasp frame at X_W: a collision-free arm (legs in `ignore` left out), the
  // hand as given or turned half round about the vertical
  bool solve(const Eigen::Isometry3d& X_W, const Eigen::VectorXd& seed,
             const std::vector<int>& ignore, Eigen::VectorXd& q, std::string& why) const;
  void run_fingers(double proximal, double distal, bool stop_at_contact, int leg);
  void hold(double seconds);
  // the user's step: takes the delivered leg to the next free socket
  void user_assembles(int leg);
  void move_user_hand(const Eigen::Vector3d& to, double seconds);
  // slips and falls: updates the task, returns a note
  std::string check_legs();
  // puts the next table's legs on the rack when no leg there is left to fetch
  void restock();
  void dump(const std::string& event);

  task::TableAssembly task_;
  sim::SimWorld& sim_;
  PhysicalOptions options_;
  robot::Chain arm_;
  robot::HeadGaze head_;
  std::vector<int> finger_prox_, finger_dist_;  // model dofs
  int grasp_link_, palm_link_;
  std::vector<std::pair<int, int>> placement_;  // per leg: (table, socket), or (-1, -1)
  std::vector<bool> on_rack_;                   // the leg lies (or lay) in a rack slot
  std::vector<bool> stocked_;                   // the leg has been put out for the robot
  int inserted_ = 0;
  double max_hold_error_ = 0.0;
  double user_time_ = 0.0;  // simulated time the user's hand moved (not the robot's NT)
  PlanStats plan_stats_;
};

}  // namespace physical
