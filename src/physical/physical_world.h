// PhysicalWorld (a task::World): every PIL action becomes motion in the Bullet world, every
// gaze a head motion, and durations come from simulated time, so NT is measured. Arm motions
// go through waypoints (up, across above the goal, down), every move between them planned
// (OMPL when the straight path is blocked) before the arm starts, and the whole route timed
// within the joints' speed and acceleration limits. The joint motors track that timed path;
// a joint that falls too far behind means the arm is blocked: it stops where it is and the
// action fails. When the scene moved after planning, the rest of the route is checked again
// and planned anew from where the arm stopped. What happens to a leg the hand lets go is
// Bullet's to decide (docs/physical.md): the user's hand closes on a leg that lies on its
// palm within the fingers' reach, and a leg put down at a location counts as placed when it
// comes to rest there; any other leg falls where the simulation puts it, and lies on the
// table as a leg to fetch again, or is lost. The user stands delivered legs in the sockets of
// the current table top.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "plan/arm_planner.h"
#include "plan/trajectory.h"
#include "robot/chain.h"
#include "robot/gaze.h"
#include "sim/sim_world.h"
#include "pil/rng.h"
#include "task/world.h"

namespace physical {

// faults on purpose (the scenario's "faults" block, docs/scenario.md), each drawn from the
// episode's seed; grasp strength and friction scales act on the simulation (sim::PhysicsSettings)
struct FaultOptions {
  std::uint64_t seed = 0;
  double palm_away_prob = 0.0;  // the user's palm moves away as the robot lets go ...
  double palm_away_m = 0.1;     // ... this far, in a direction of its own
  double handover_error_m = 0.0;   // the palm the robot saw, off by up to this (m)
  double knock_over_prob = 0.0;    // a leg put out on the rack is knocked off it onto the table
};

// what became of the legs the hand let go and the legs that fell (metrics.json)
struct OutcomeStats {
  int handovers_failed = 0;   // let go over the palm and not taken by the user
  int placements_failed = 0;  // put down at a location and not at rest there
  int legs_dropped = 0;       // legs that fell where they were not meant to lie (all causes)
  int legs_regrasped = 0;     // of those, grasped again by the robot where they lay
  int legs_knocked = 0;       // knocked off the rack (a fault)
  int palms_moved_away = 0;   // handovers in which the user's palm moved away (a fault)
};

struct PhysicalOptions {
  double speed_scale = 0.5;        // share of the joints' speed limits used
  double grasp_depth = 0.0565;     // leg centre below the grasp frame (m)
  double approach_height = 0.08;   // approach poses above the goal (m)
  double handover_height = 0.09;   // leg centre above the user's palm (m)
  double place_height = 0.03;      // a leg put down is let go this high above the table (m)
  double slip_tolerance = 0.01;    // a held leg that moved this far in the hand slipped (m)
  // motions are checked so densely that no point of the arm, the hand or a held leg moves
  // more than this between two checks (m; the fingers are 20 mm wide, the legs 40 mm)
  double check_step_m = 0.005;
  // how far the hand reaches around the grasp frame (m): the fingers and palm
  double hand_reach_m = 0.2;
  // the LWR 4+ data give speed limits only: each joint may reach its speed limit in this time
  // (acceleration limit = speed limit / accel_time_s, both scaled by speed_scale)
  double accel_time_s = 0.25;
  // a joint this far from its reference while the arm moves means it is blocked (rad)
  double tracking_limit_rad = 0.05;
  // an external torque above this share of a joint's rated torque (its URDF effort) while
  // the arm moves means it ran into something: it stops (the LWR's collision detection, from
  // its joint torque sensors against the model); <= 0: off
  double collision_torque_share = 0.2;
  // while the arm moves, the rest of its route is checked again whenever a leg or the user's
  // hand moved, and planned anew when it is no longer free (off: for tests, an obstacle the
  // checks do not see)
  bool watch_scene = true;
  // the arm, the hand and a held leg keep this far from the user's body and hand (m)
  double user_margin_m = 0.03;
  // the folder assets/ is read from (the meshes for the user margin); "" = the working folder
  // when it has assets/, else the source tree
  std::string asset_root;
  std::ostream* dump = nullptr;  // --dump-state: one JSON line per action and gaze
  // where the ready ("face") gaze looks; nullopt = the user's face. The camera perception
  // sets a point between the face and the hand, so that the gestures are in view
  std::optional<Eigen::Vector3d> ready_gaze_target;
  // where this user holds out the open hand for its k-th handover (k = 0, 1, ...): the
  // user's own habit, which the robot does not know; empty: the scene's nominal handover point
  std::function<Eigen::Vector3d(int k)> user_palm;
  // a palm seen farther than this from where the robot expected it is not taken (m)
  double palm_search_m = 0.15;
  // the user's hand closes on a leg that touches its palm with its axis within this of the
  // palm's centre (m; the palm is 90 by 85 mm), and does so within take_window_s of the release
  double user_reach_m = 0.05;
  double take_window_s = 0.6;
  // a leg put down at a location is placed when it comes to rest on the table with its centre
  // within this of the location (m), lying or standing
  double place_tolerance_m = 0.06;
  FaultOptions faults;
  // before it hands over with its eyes on (set_palm_eyes), the arm with the leg waits this
  // high above where it expects the palm, out of the head camera's line of sight to it (m)
  double pre_handover_height = 0.12;
  // NT's planning part: 0 = the wall-clock time the planning took (machine-dependent); > 0:
  // a model of it, this many seconds per collision and margin check the planning made (so
  // that a sweep gives the same bytes on every machine and in every shard)
  double plan_check_cost_s = 0.0;
  // OMPL, for moves whose straight path is blocked; its seed is the episode's planning seed,
  // from which each query takes its own (so that the same episode plans the same paths)
  plan::PlannerOptions planner;
  // for tests: called once a motion is planned, before the arm starts (the scene may change)
  std::function<void()> after_planning;
  // for tests: called at every physics step of an arm motion with the arm's reference (chain
  // positions and velocities, braking included)
  std::function<void(const Eigen::VectorXd& q, const Eigen::VectorXd& qd)> on_arm_step;
};

// what planning cost (metrics.json)
struct PlanStats {
  int queries = 0;              // arm moves planned (re-plans included)
  int searches = 0;             // of those, the ones whose straight path was blocked
  int failures = 0;             // no path found
  int rechecks = 0;             // the rest of a route checked again because the scene moved
  int replans = 0;              // moves planned again from where the arm stopped
  int blocked = 0;              // motions stopped because a joint fell behind its reference
  double planning_s = 0.0;      // wall-clock time of all queries
  std::vector<double> query_s;  // each query's wall-clock time
};

// how the handovers went (metrics.json)
struct HandoverStats {
  int handovers = 0;             // moves to the user's palm
  int palms_seen = 0;            // of those, with the palm located by the robot's eyes
  int palms_missed = 0;          // not seen (or seen too far off): handed over where expected
  double palm_error_sum_m = 0;   // the seen palms' distance from the true one (evaluation only)
  double palm_error_max_m = 0;
};

class UserClearance;

class PhysicalWorld final : public task::World {
 public:
  PhysicalWorld(task::TableAssembly task, sim::SimWorld& sim, PhysicalOptions options = {});
  ~PhysicalWorld() override;

  const task::TableAssembly& task() const override { return task_; }
  void point_at(const task::Target& target) override { task_.point_at(target); }
  // The robot's eyes for a handover (the camera perception): with the user's open hand held
  // out at `held_at` and the head turned to `expected`, where the robot expects the palm,
  // returns the palm's centre as the detector sees it in the head camera, or nothing.
  // `held_at` is the simulator's truth, for drawing the hand only. Unset (the oracle
  // perception): the robot knows where the palm is.
  using PalmEyes = std::function<std::optional<Eigen::Vector3d>(const Eigen::Vector3d& held_at,
                                                                const Eigen::Vector3d& expected)>;
  void set_palm_eyes(PalmEyes eyes) { palm_eyes_ = std::move(eyes); }
  // where the robot expects the next handover: the palm it saw last, else the scene's nominal
  // handover point (where the palm gaze looks)
  Eigen::Vector3d handover_point() const;
  const HandoverStats& handover_stats() const { return handover_stats_; }
  const OutcomeStats& outcome_stats() const { return outcome_stats_; }
  // where the robot believes the user's hand is, for its margin: with eyes for the palm (the
  // camera perception), the palm it saw during a handover (where it expected it when it saw
  // none) and the scene's rest pose of the hand otherwise; without (the oracle perception,
  // an ideal sensor), where the hand is
  Eigen::Isometry3d believed_hand() const;
  task::ActionOutcome execute(int action) override;
  double gaze(int e) override;

  double sim_time() const { return sim_.time(); }
  // the largest distance a held leg moved in the hand during any arm motion (m)
  double max_hold_error() const { return max_hold_error_; }
  const PlanStats& plan_stats() const { return plan_stats_; }
  // NT split: the wall-clock time the robot spent planning its actions (IK, paths, checks and
  // re-plans) and the simulated time its actions and gazes took; the durations given to the
  // loop are their sum
  double nt_plan_s() const { return nt_plan_s_; }
  double nt_exec_s() const { return nt_exec_s_; }
  // the largest joint tracking error seen during arm motions (rad)
  double max_tracking_error() const { return max_tracking_error_; }
  // the left arm's external torques now (N m per chain joint): what its joint torque sensors
  // read beyond what the model (the URDF's masses and a held leg) needs to move at qd, qdd
  // (model dofs; zero: to hold still)
  Eigen::VectorXd external_torques(const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const;
  // the largest external torque seen during arm motions, as a share of its joint's limit
  // (PhysicalOptions::collision_torque_share); above 1 a motion was called blocked
  double max_external_torque_share() const { return max_external_share_; }
  // the arm's speed and acceleration limits in use (rad/s, rad/s^2)
  const Eigen::VectorXd& speed_limits() const { return vmax_; }
  const Eigen::VectorXd& acceleration_limits() const { return amax_; }
  // what the left arm at q (chain positions) would hit or come too close to, or nothing;
  // the present targets of the other joints, legs in `ignore` left out
  std::optional<std::string> blocked_at(const Eigen::VectorXd& q,
                                        const std::vector<int>& ignore) const;
  const sim::SimWorld& sim() const { return sim_; }
  const PhysicalOptions& options() const { return options_; }
  // where each delivered leg stands: its table and socket
  const std::vector<std::pair<int, int>>& placements() const { return placement_; }
  // the pose a delivered leg must have (in its socket, or set aside with its finished table)
  Eigen::Isometry3d placement_pose(int leg) const;

 private:
  // the planner options of the next query: the Cartesian check density, its own seed
  plan::PlannerOptions planner_options() const;
  // a collision-free path of the left arm from q0 to q1 (chain positions): the straight one
  // when free, else one OMPL finds; false with the reason when there is none
  bool plan_path(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                 const std::vector<int>& ignore, std::vector<Eigen::VectorXd>& path,
                 std::string& why);
  // the legs and the user's hand, where they are: a route is checked again when they moved
  struct SceneState {
    std::vector<Eigen::Isometry3d> legs;
    Eigen::Isometry3d hand;
  };
  SceneState scene_state() const;
  // a leg (not held, not in `ignore`) or the user's hand moved between the two
  bool moved(const SceneState& before, const SceneState& now, const std::vector<int>& ignore) const;
  // one planned move of a route: its path, the legs its check leaves out, the scene it was
  // last checked against
  struct Stretch {
    std::vector<Eigen::VectorXd> path;
    std::vector<int> ignore;
    SceneState seen;
  };
  enum class Tracked { done, blocked, changed };
  // the arm follows the route, timed as a whole; re-plans a stretch when the scene changed
  bool follow(std::vector<Stretch>& route, std::string& why);
  // the motors track one stretch's timed path; stops the arm when blocked or when the rest of
  // the path is no longer free
  Tracked track(Stretch& s, std::string& why);
  // brakes along the timed path from time t, at the acceleration limits, and holds there
  void brake(const plan::TimedPath& p, double t);
  // moves the grasp frame to X_W (via the approach pose above it when `approach`)
  bool move_hand(const Eigen::Isometry3d& X_W, bool approach, const std::vector<int>& ignore,
                 std::string& why);
  // the hand poses that grasp a leg at X_WLeg, best first: lying (on the rack or the table),
  // palm down with the fingers across it, as deep as the table lets them; standing, palm down
  // over its upper end
  std::vector<Eigen::Isometry3d> grasp_poses(const Eigen::Isometry3d& X_WLeg) const;
  // reaches for the leg: the first grasp pose the arm can get to
  bool reach_leg(int leg, std::string& why);
  // closes the fingers on the leg the hand is at (-1: none): false with the reason when they
  // missed it
  bool close_on(int leg, std::string& why);
  // a leg that fell and could not be grasped again: given up as lost when out of reach,
  // else after two misses; returns the note ("" while it is still tried)
  std::string give_up_on(int leg, bool out_of_reach);
  // could the arm grasp the leg where it lies (IK only)
  bool reachable(int leg) const;
  // a hand pose at p (palm down), oriented as now about the vertical
  Eigen::Isometry3d hand_pose_at(const Eigen::Vector3d& p) const;
  // IK for the grasp frame at X_W: a collision-free arm (legs in `ignore` left out), the
  // hand as given or turned half round about the vertical
  bool solve(const Eigen::Isometry3d& X_W, const Eigen::VectorXd& seed,
             const std::vector<int>& ignore, Eigen::VectorXd& q, std::string& why) const;
  void run_fingers(double proximal, double distal, bool stop_at_contact, int leg,
                   const std::function<void()>& each_step = {});
  void hold(double seconds);
  // the user's step: takes the delivered leg to the next free socket
  void user_assembles(int leg);
  void move_user_hand(const Eigen::Vector3d& to, double seconds);
  // turns the head to look at p within the neck's and eyes' speed limits; the time it took
  double look_at(const Eigen::Vector3d& p);
  // the handover: the user holds out its hand, the robot locates the palm (with its eyes, or
  // knowing it) and brings the leg above it; false with the reason when the arm cannot
  bool reach_palm(std::string& why, std::string& note);
  // the leg lies on the user's palm where the fingers can close on it
  bool within_reach_of_palm(int leg) const;
  // the hand lets the held leg go over the palm: the user takes it, or it falls
  task::Release hand_over(int leg);
  // the hand lets the held leg go at the location it was brought to: placed, or not
  task::Release put_down(int leg);
  // the leg fell: where it came to rest decides (on the table within reach: a leg again;
  // on the floor or out of reach: lost); `why` starts the note
  task::Release where_it_fell(int leg, const std::string& why);
  // steps until the leg is at rest (or max_s passed); its pose
  Eigen::Isometry3d settle(int leg, double max_s);
  // the fault: the leg put out on the rack is knocked over
  void maybe_knock(int leg);
  // slips and falls: updates the task, returns a note
  std::string check_legs();
  // on the table or the rack on it
  bool on_work_surface(const Eigen::Vector3d& p) const;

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
  std::optional<Eigen::Vector3d> seen_palm_;  // the palm the robot's eyes saw last
  PalmEyes palm_eyes_;
  Eigen::VectorXd home_;  // the left arm's rest pose (chain positions), an IK seed
  HandoverStats handover_stats_;
  OutcomeStats outcome_stats_;
  std::vector<bool> fell_;  // per leg: it fell and has not been grasped since
  std::vector<int> misses_;  // per leg: failed tries to grasp it where it fell
  pil::Rng fault_rng_;
  bool handing_over_ = false;  // the user's hand is held out, the robot believes at:
  Eigen::Vector3d palm_estimate_ = Eigen::Vector3d::Zero();
  double plan_wall_ = 0.0;  // wall-clock time spent planning, all actions so far
  mutable long checks_ = 0;  // collision and margin checks made (blocked_at), all so far
  double nt_plan_s_ = 0.0, nt_exec_s_ = 0.0;
  double max_tracking_error_ = 0.0;
  double max_external_share_ = 0.0;
  Eigen::VectorXd torque_limit_;            // per arm joint: an external torque above is a hit
  Eigen::VectorXd vmax_, amax_;             // the arm's limits in use
  std::vector<robot::JointLimits> usable_;  // the arm's usable range
  std::unique_ptr<UserClearance> clearance_;
  PlanStats plan_stats_;
};

}  // namespace physical
