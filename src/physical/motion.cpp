// PhysicalWorld: arm motions: IK goals, planned paths (straight or OMPL), the motors tracking
// the timed route, braking, and re-planning when the scene moved.
#include "physical/physical_world.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "robot/inverse_kinematics.h"
#include "physical/internal.h"

namespace physical {

using namespace detail;
using task::HandOp;
using task::Move;

bool PhysicalWorld::solve(const Eigen::Isometry3d& X_W, const Eigen::VectorXd& seed,
                          const std::vector<int>& ignore, Eigen::VectorXd& q,
                          std::string& why) const {
  // a palm-down hand holds a leg as well turned half round about the vertical: try both
  Eigen::Isometry3d turned = X_W;
  turned.rotate(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()));
  // several seeds in turn, until a solution leaves the arm free of collisions
  robot::IkOptions o;
  o.rest = home_;  // the rest pose: elbow and wrist bent (see the constructor)
  o.accept = [&](const Eigen::VectorXd& qa) { return !blocked_at(qa, ignore); };
  robot::IkResult r = robot::solve_ik(arm_, X_W, seed, o);
  if (!r.reached) r = robot::solve_ik(arm_, turned, seed, o);
  // when the arm's present configuration leads nowhere (a local minimum of the IK), from
  // the arm's rest pose
  if (!r.reached) r = robot::solve_ik(arm_, X_W, home_, o);
  if (!r.reached) r = robot::solve_ik(arm_, turned, home_, o);
  if (!r.reached) {
    why = "the hand cannot reach the goal: " + r.message;
    return false;
  }
  q = r.q;
  return true;
}

plan::PlannerOptions PhysicalWorld::planner_options() const {
  plan::PlannerOptions o = options_.planner;
  // checked in Cartesian terms: the hand, and a held leg from its holding frame to its far
  // end (held near its middle: half its length and its radius beyond its centre)
  double tool = options_.hand_reach_m;
  if (sim_.held_leg() >= 0)
    tool = std::max(tool, sim_.held_offset().translation().norm() +
                              sim_.scene().leg_length / 2 + sim_.scene().leg_radius);
  o.reach_m = arm_.reach_bounds(tool);
  o.check_step_m = options_.check_step_m;
  // each query its own stream of the episode's planning seed
  std::uint64_t z = options_.planner.seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(
                                                  plan_stats_.queries + plan_stats_.rechecks + 1));
  z = (z ^ (z >> 31)) * 0xBF58476D1CE4E5B9ull;
  o.seed = z ^ (z >> 29);
  return o;
}

bool PhysicalWorld::plan_path(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                              const std::vector<int>& ignore, std::vector<Eigen::VectorXd>& path,
                              std::string& why) {
  // the arm is valid where the Bullet world finds nothing in the way and the user is clear
  plan::PlannerOptions o = planner_options();
  std::string hit;
  // an arm that starts against a leg (one that fell onto the hand, or that a grasp pushed)
  // may move away from it: the legs it touches now are left out of this query
  std::vector<int> skip = ignore;
  if (blocked_at(q0, skip))
    for (int leg = 0; leg < sim_.num_legs(); ++leg) {
      std::vector<int> more = skip;
      more.push_back(leg);
      if (std::find(skip.begin(), skip.end(), leg) == skip.end() && !blocked_at(q0, more)) {
        skip = more;
        break;
      }
    }
  const plan::ArmPlanner planner(
      usable_,
      [&](const Eigen::VectorXd& q) {
        auto h = blocked_at(q, skip);
        if (h) hit = *h;
        return !h;
      },
      o);
  const plan::PlanResult r = planner.plan(q0, q1);
  ++plan_stats_.queries;
  plan_stats_.searches += r.straight ? 0 : 1;
  plan_stats_.planning_s += r.planning_s;
  plan_stats_.query_s.push_back(r.planning_s);
  if (!r.solved) {
    ++plan_stats_.failures;
    why = r.message + (hit.empty() ? "" : " (" + hit + ")");
    return false;
  }
  path = r.path;
  return true;
}

PhysicalWorld::SceneState PhysicalWorld::scene_state() const {
  SceneState s;
  for (int i = 0; i < sim_.num_legs(); ++i) s.legs.push_back(sim_.leg_pose(i));
  s.hand = believed_hand();  // the robot watches the hand it sees, not the simulation's
  return s;
}

bool PhysicalWorld::moved(const SceneState& a, const SceneState& b,
                          const std::vector<int>& ignore) const {
  // a leg is a cylinder: turning about its own axis changes nothing (legs lying on the rack
  // do so slowly), so only its centre and its axis count
  auto differ = [](const Eigen::Isometry3d& x, const Eigen::Isometry3d& y, bool about_z) {
    if ((x.translation() - y.translation()).norm() > kMovedM) return true;
    if (about_z) return x.linear().col(2).dot(y.linear().col(2)) < std::cos(kMovedRad);
    return Eigen::AngleAxisd(x.linear().transpose() * y.linear()).angle() > kMovedRad;
  };
  if (differ(a.hand, b.hand, false)) return true;
  for (size_t i = 0; i < a.legs.size() && i < b.legs.size(); ++i)
    if (static_cast<int>(i) != sim_.held_leg() &&
        std::find(ignore.begin(), ignore.end(), static_cast<int>(i)) == ignore.end() &&
        differ(a.legs[i], b.legs[i], true))
      return true;
  return false;
}

void PhysicalWorld::brake(const plan::TimedPath& p, double t) {
  Eigen::VectorXd full = sim_.targets();
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(full.size());
  const double T = p.braking_time(t);
  const long n = std::lround(std::ceil(T / sim_.dt()));
  for (long s = 1; s <= n; ++s) {
    const plan::TrajectorySample r = p.braking(t, std::min(T, static_cast<double>(s) * sim_.dt()));
    arm_.scatter(r.q, full);
    arm_.scatter(r.qd, qd);
    sim_.set_targets(full, qd);
    if (options_.on_arm_step) options_.on_arm_step(r.q, r.qd);
    sim_.step();
  }
  sim_.set_targets(full, Eigen::VectorXd::Zero(full.size()));
  hold(0.1);
}

PhysicalWorld::Tracked PhysicalWorld::track(Stretch& st, std::string& why) {
  Eigen::VectorXd full = sim_.targets();
  const plan::TimedPath p(st.path, vmax_, amax_);
  const long n = std::lround(std::ceil(p.duration() / sim_.dt() - 1e-9));
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(full.size());
  Eigen::VectorXd qd_before = Eigen::VectorXd::Zero(arm_.size());
  std::array<double, kTorqueSteps> recent{};  // the last steps' external torque shares
  double t = 0.0;
  for (long s = 1; s <= n; ++s) {
    // the scene moved since this stretch was checked: is the rest of it still free?
    if (const SceneState now = options_.watch_scene ? scene_state() : st.seen;
        moved(st.seen, now, st.ignore)) {
      st.seen = now;
      ++plan_stats_.rechecks;
      bool free = true;
      {
        WallTimer timer(plan_wall_);
        const plan::ArmPlanner checker(
            usable_, [&](const Eigen::VectorXd& q) { return !blocked_at(q, st.ignore); },
            planner_options());
        free = checker.path_valid(p.remaining(t));
      }
      if (!free) {
        brake(p, t);
        return Tracked::changed;
      }
    }
    t = std::min(p.duration(), static_cast<double>(s) * sim_.dt());
    const plan::TrajectorySample r = p.sample(t);
    arm_.scatter(r.q, full);
    arm_.scatter(r.qd, qd);
    sim_.set_targets(full, qd);
    if (options_.on_arm_step) options_.on_arm_step(r.q, r.qd);
    sim_.step();
    // what the joint torque sensors read beyond what the model needs for the motion: a
    // torque above a joint's limit for kTorqueSteps steps in a row is something the arm ran
    // into (one step or two above it: the weight of a leg just lifted, a motor waking). The
    // model's acceleration is the one the motors were asked for in this step (the
    // reference's velocity change: the trapezoid's own jumps at its phase changes)
    Eigen::VectorXd qdd = Eigen::VectorXd::Zero(full.size());
    arm_.scatter((r.qd - qd_before) / sim_.dt(), qdd);
    qd_before = r.qd;
    std::string stop;
    const bool sensing = options_.collision_torque_share > 0.0;
    const Eigen::VectorXd ext =
        sensing ? external_torques(qd, qdd) : Eigen::VectorXd::Zero(arm_.size());
    int hit_joint = 0;
    const double share =
        sensing ? (ext.cwiseAbs().array() / torque_limit_.array()).maxCoeff(&hit_joint) : 0.0;
    // what the last kTorqueSteps steps all read
    recent[static_cast<size_t>(s % kTorqueSteps)] = share;
    const double sustained = s >= kTorqueSteps ? *std::min_element(recent.begin(), recent.end())
                                               : 0.0;
    max_external_share_ = std::max(max_external_share_, sustained);
    if (sustained > 1.0)
      stop = "an external torque of " + fixed1(ext[hit_joint]) + " N m at " +
             arm_.joint_name(hit_joint) + " (its limit " + fixed1(torque_limit_[hit_joint]) + ")";
    // the motors track the reference: a joint far behind it means something holds the arm
    const Eigen::VectorXd err = arm_.gather(sim_.joint_positions()) - r.q;
    int worst = 0;
    const double e = err.cwiseAbs().maxCoeff(&worst);
    max_tracking_error_ = std::max(max_tracking_error_, e);
    if (stop.empty() && e > options_.tracking_limit_rad)
      stop = arm_.joint_name(worst) + " was " + rad(e) + " rad off its path";
    if (!stop.empty()) {
      // stop where the arm is and hold it there
      const Eigen::VectorXd here = sim_.joint_positions();
      arm_.scatter(arm_.gather(here), full);
      sim_.set_targets(full, Eigen::VectorXd::Zero(full.size()));
      hold(0.2);
      ++plan_stats_.blocked;
      const auto hit = sim_.collision_at(sim_.targets());
      why = "blocked while moving: " + stop + (hit ? " (" + *hit + ")" : "") +
            "; the arm stopped there";
      return Tracked::blocked;
    }
    if (sim_.held_leg() >= 0) {
      const Eigen::Isometry3d want = sim_.link_pose(palm_link_) * sim_.held_offset();
      max_hold_error_ =
          std::max(max_hold_error_,
                   (want.translation() - sim_.leg_pose(sim_.held_leg()).translation()).norm());
    }
  }
  sim_.set_targets(full, Eigen::VectorXd::Zero(full.size()));
  return Tracked::done;
}

bool PhysicalWorld::follow(std::vector<Stretch>& route, std::string& why) {
  for (Stretch& st : route) {
    for (int replans = 0;; ++replans) {
      const Tracked r = track(st, why);
      if (r == Tracked::done) break;
      if (r == Tracked::blocked) return false;
      // the scene changed under the plan: the arm stopped on its path; plan again from there
      if (replans == kMaxReplans) {
        why = "the scene kept changing: " + std::to_string(kMaxReplans) +
              " plans in a row were blocked; the arm stopped";
        return false;
      }
      const Eigen::VectorXd here = arm_.gather(sim_.targets());
      std::vector<Eigen::VectorXd> path;
      std::string no;
      ++plan_stats_.replans;
      bool planned = false;
      {
        WallTimer timer(plan_wall_);
        planned = plan_path(here, st.path.back(), st.ignore, path, no);
      }
      if (!planned) {
        why = "the scene changed after planning and the arm stopped: " + no;
        return false;
      }
      st.path = path;
      st.seen = scene_state();
    }
    hold(0.1);
  }
  return true;
}

Eigen::VectorXd PhysicalWorld::external_torques(const Eigen::VectorXd& qd,
                                                const Eigen::VectorXd& qdd) const {
  robot::PointLoad leg;
  if (sim_.held_leg() >= 0)
    leg = {palm_link_, sim_.held_offset().translation(), sim_.scene().leg_mass};
  const Eigen::Vector3d g(0.0, 0.0, -sim_.scene().physics.gravity);
  const Eigen::VectorXd model =
      sim_.model().inverse_dynamics(sim_.joint_positions(), qd, qdd, g, leg);
  return arm_.gather(sim_.motor_torques() - model);
}

Eigen::Isometry3d PhysicalWorld::hand_pose_at(const Eigen::Vector3d& p) const {
  const Eigen::Isometry3d now = sim_.model().link_poses(sim_.targets())[grasp_link_];
  return at(p, palm_down(now.linear().col(1)));
}

bool PhysicalWorld::move_hand(const Eigen::Isometry3d& X_W, bool approach,
                              const std::vector<int>& ignore, std::string& why) {
  const Eigen::Vector3d up(0, 0, options_.approach_height);
  // up from where the hand is, across above the goal, then down to it
  Eigen::Isometry3d lift = sim_.model().link_poses(sim_.targets())[grasp_link_];
  lift.translation() += up;
  Eigen::Isometry3d above = X_W;
  above.translation() += up;
  std::vector<Eigen::Isometry3d> waypoints{lift, above};
  if (!approach)
    waypoints.back() = X_W;
  else
    waypoints.push_back(X_W);
  // a hand already as high as where it goes next needs no lift (after a handover, the hand
  // taken away is near the top of the arm's reach)
  const bool lifted = lift.translation().z() - up.z() < waypoints[1].translation().z();
  if (!lifted) waypoints.erase(waypoints.begin());
  // every waypoint solved and every segment checked before the arm moves: a refused move
  // leaves the arm where it is
  std::vector<Stretch> route;
  {
    WallTimer timer(plan_wall_);
    const SceneState seen = scene_state();
    Eigen::VectorXd from = arm_.gather(sim_.targets());
    for (size_t k = 0; k < waypoints.size(); ++k) {
      Eigen::VectorXd q;
      // the lift and the final descent may touch the leg the hand leaves or goes for
      const std::vector<int> skip =
          ((lifted && k == 0) || k + 1 == waypoints.size()) ? ignore : std::vector<int>{};
      if (!solve(waypoints[k], from, skip, q, why)) return false;
      std::vector<Eigen::VectorXd> path;
      if (!plan_path(from, q, skip, path, why)) return false;
      route.push_back({path, skip, seen});
      from = q;
    }
  }
  if (options_.after_planning) options_.after_planning();
  return follow(route, why);
}

}  // namespace physical
