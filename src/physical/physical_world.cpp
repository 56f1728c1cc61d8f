#include "physical/physical_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "physical/user_clearance.h"
#include "robot/inverse_kinematics.h"

namespace physical {

using task::HandOp;
using task::Move;

namespace {

constexpr double kPi = 3.14159265358979323846;

// finger poses of the SDH-2 (rad): open wide, and closed as far as it goes
constexpr double kOpenProximal = -0.3, kOpenDistal = 0.3;
// the leg sits midway between finger 2 and fingers 1 and 3 when the hand is this far along
// the palm's x from it (finger 2 is on the palm's -x side, 1 and 3 on its +x side)
constexpr double kGraspShiftX = 0.0147;
constexpr double kClosedProximal = 0.9, kClosedDistal = 0.8;
// a stretch whose rest is blocked by a change of the scene is planned again at most so often
constexpr int kMaxReplans = 3;
// a leg or the user's hand that moved this far since a route was checked: check it again
constexpr double kMovedM = 0.002, kMovedRad = 0.02;

// adds the wall-clock time of its scope to a sum: the robot's planning time
class WallTimer {
 public:
  explicit WallTimer(double& sum) : sum_(sum), t0_(std::chrono::steady_clock::now()) {}
  ~WallTimer() {
    sum_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  WallTimer(const WallTimer&) = delete;
  WallTimer& operator=(const WallTimer&) = delete;

 private:
  double& sum_;
  std::chrono::steady_clock::time_point t0_;
};

std::string rad(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", x);
  return b;
}

Eigen::Isometry3d at(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// palm down (z to -z of the world), the palm's y along `along` (horizontal)
Eigen::Matrix3d palm_down(const Eigen::Vector3d& along) {
  Eigen::Vector3d y(along.x(), along.y(), 0.0);
  if (y.norm() < 1e-6) y = Eigen::Vector3d::UnitY();
  y.normalize();
  const Eigen::Vector3d z(0, 0, -1);
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

}  // namespace

PhysicalWorld::PhysicalWorld(task::TableAssembly task, sim::SimWorld& sim, PhysicalOptions o)
    : task_(std::move(task)),
      sim_(sim),
      options_(o),
      arm_(sim.model(), sim.model().link_name(sim.model().root()), "left_grasp"),
      head_(sim.model()),
      grasp_link_(sim.model().link("left_grasp")),
      palm_link_(sim.model().link("left_sdh_palm")),
      placement_(task_.legs_total(), {-1, -1}),
      on_rack_(task_.legs_total(), false),
      stocked_(task_.legs_total(), false) {
  for (int i = 0; i < task_.legs_total() && i < sim.scene().rack_slots; ++i)
    on_rack_[i] = stocked_[i] = true;
  const auto& m = sim.model();
  for (int f = 1; f <= 3; ++f) {
    const std::string p = "left_sdh_f" + std::to_string(f) + "_";
    finger_prox_.push_back(m.dof_of(p + "proximal_joint"));
    finger_dist_.push_back(m.dof_of(p + "distal_joint"));
  }
  if (task_.legs_total() > sim.num_legs())
    throw std::invalid_argument("the physical scene has " + std::to_string(sim.num_legs()) +
                                " legs, the task needs " + std::to_string(task_.legs_total()));
  if (task_.layout().locations > static_cast<int>(sim.scene().locations.size()))
    throw std::invalid_argument("the physical scene has fewer locations than the task");
  if (!(options_.accel_time_s > 0.0)) throw std::invalid_argument("accel_time_s must be > 0");
  if (!(options_.user_margin_m >= 0.0)) throw std::invalid_argument("user_margin_m must be >= 0");
  // the arm's limits: the usable range, 10 deg inside the hard one; speeds from the model
  vmax_.resize(arm_.size());
  amax_.resize(arm_.size());
  for (int i = 0; i < arm_.size(); ++i) {
    const auto& l = arm_.limits(i);
    usable_.emplace_back(l.lower + 10.0 * kPi / 180.0, l.upper - 10.0 * kPi / 180.0, l.velocity);
    vmax_[i] = l.velocity * options_.speed_scale;
    amax_[i] = l.velocity / options_.accel_time_s * options_.speed_scale;
  }
  if (options_.user_margin_m > 0.0) {
    std::string root = options_.asset_root;
    if (root.empty())
      root = std::filesystem::exists("assets/robots/robin.urdf") ? "." : PILSIM_SOURCE_DIR;
    clearance_ = std::make_unique<UserClearance>(m, sim.scene(), root, options_.user_margin_m);
  }

  // the start: both arms at rest (hands above the table's near edge), hands open, head level
  Eigen::VectorXd q = m.zero();
  for (const char* side : {"left", "right"})
    for (int f = 1; f <= 3; ++f) {
      const std::string p = std::string(side) + "_sdh_f" + std::to_string(f) + "_";
      q[m.dof_of(p + "proximal_joint")] = kOpenProximal;
      q[m.dof_of(p + "distal_joint")] = kOpenDistal;
    }
  // the IK's null space pulls towards a bent elbow and wrist, not the straight arm (q = 0,
  // singular at the elbow and the wrist)
  auto rest = [&](const robot::Chain& c, const Eigen::Vector3d& p) {
    robot::IkOptions o;
    o.rest = robot::bent_elbow_rest(c, 1.4, -0.6);
    robot::IkResult r =
        robot::solve_ik(c, at(p, palm_down(Eigen::Vector3d::UnitX())), c.gather(q), o);
    if (!r.reached)
      r = robot::solve_ik(c, at(p, palm_down(-Eigen::Vector3d::UnitX())), c.gather(q), o);
    return r;
  };
  const robot::IkResult left = rest(arm_, Eigen::Vector3d(0.8, 0.3, 0.97));
  robot::Chain right(m, m.link_name(m.root()), "right_grasp");
  const robot::IkResult r = rest(right, Eigen::Vector3d(0.3, -0.62, 1.08));
  if (!left.reached) throw std::invalid_argument("the left arm's rest pose: " + left.message);
  if (!r.reached) throw std::invalid_argument("the right arm's rest pose: " + r.message);
  arm_.scatter(left.q, q);
  right.scatter(r.q, q);
  home_ = left.q;
  if (auto hit = sim_.collision_at(q))
    throw std::invalid_argument("the rest pose collides: " + *hit);
  if (clearance_)
    if (auto v = clearance_->violation(m.link_poses(q), sim_.user_hand(), std::nullopt))
      throw std::invalid_argument("the rest pose is too close to the user: " + *v);
  sim_.reset_joints(q);
  hold(0.5);
  dump("start");
}

PhysicalWorld::~PhysicalWorld() = default;

std::optional<std::string> PhysicalWorld::blocked_at(const Eigen::VectorXd& q,
                                                     const std::vector<int>& ignore) const {
  Eigen::VectorXd full = sim_.targets();
  arm_.scatter(q, full);
  if (auto hit = sim_.collision_at(full, ignore)) return hit;
  if (!clearance_) return std::nullopt;
  const std::vector<Eigen::Isometry3d> X_WL = sim_.model().link_poses(full);
  std::optional<Eigen::Isometry3d> leg;
  if (sim_.held_leg() >= 0) leg = X_WL[palm_link_] * sim_.held_offset();
  return clearance_->violation(X_WL, sim_.user_hand(), leg);
}

void PhysicalWorld::dump(const std::string& event) {
  if (options_.dump) *options_.dump << sim_.snapshot_json(event) << '\n';
}

void PhysicalWorld::hold(double seconds) {
  const long n = std::lround(seconds / sim_.dt());
  for (long i = 0; i < n; ++i) sim_.step();
}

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
  const plan::ArmPlanner planner(
      usable_,
      [&](const Eigen::VectorXd& q) {
        auto h = blocked_at(q, ignore);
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
  s.hand = sim_.user_hand();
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
    // the motors track the reference: a joint far behind it means something holds the arm
    const Eigen::VectorXd err = arm_.gather(sim_.joint_positions()) - r.q;
    int worst = 0;
    const double e = err.cwiseAbs().maxCoeff(&worst);
    max_tracking_error_ = std::max(max_tracking_error_, e);
    if (e > options_.tracking_limit_rad) {
      // stop where the arm is and hold it there
      const Eigen::VectorXd here = sim_.joint_positions();
      arm_.scatter(arm_.gather(here), full);
      sim_.set_targets(full, Eigen::VectorXd::Zero(full.size()));
      hold(0.2);
      ++plan_stats_.blocked;
      const auto hit = sim_.collision_at(sim_.targets());
      why = "blocked while moving: " + arm_.joint_name(worst) + " was " + rad(e) +
            " rad off its path" + (hit ? " (" + *hit + ")" : "") + "; the arm stopped there";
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

Eigen::Isometry3d PhysicalWorld::hand_pose_at(const Eigen::Vector3d& p) const {
  const Eigen::Isometry3d now = sim_.model().link_poses(sim_.targets())[grasp_link_];
  return at(p, palm_down(now.linear().col(1)));
}

Eigen::Isometry3d PhysicalWorld::grasp_pose(const Eigen::Isometry3d& X_WLeg) const {
  // across the leg: the palm's y along the leg's axis, either way round; take the one
  // closer to the hand's present heading
  const Eigen::Vector3d axis = X_WLeg.linear().col(2);
  const Eigen::Vector3d p = X_WLeg.translation() + Eigen::Vector3d(0, 0, options_.grasp_depth);
  const Eigen::Isometry3d now = sim_.model().link_poses(sim_.targets())[grasp_link_];
  const Eigen::Vector3d along = now.linear().col(1).dot(axis) >= 0 ? axis : Eigen::Vector3d(-axis);
  const Eigen::Matrix3d R = palm_down(along);
  return at(p + R.col(0) * kGraspShiftX, R);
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

void PhysicalWorld::run_fingers(double proximal, double distal, bool stop_at_contact, int leg) {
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
    if (!moving) break;
  }
  hold(0.1);
}

void PhysicalWorld::restock() {
  // the rack is empty of legs to fetch: the next table's legs come from the shelf
  const int slots = sim_.scene().rack_slots;
  for (int i = 0; i < task_.legs_total(); ++i)
    if (on_rack_[i] &&
        (task_.leg(i) == task::LegState::stack || task_.leg(i) == task::LegState::held))
      return;
  int slot = 0;
  for (int i = 0; i < task_.legs_total() && slot < slots; ++i)
    if (!on_rack_[i] && !stocked_[i] && task_.leg(i) == task::LegState::stack) {
      sim_.place_leg(i, sim_.scene().rack_pose(slot++));
      on_rack_[i] = stocked_[i] = true;
    }
  if (slot > 0) hold(0.3);
}

task::ActionOutcome PhysicalWorld::execute(int action) {
  restock();
  task::ActionOutcome out;
  // a slip or a fall since the last action changes what can be done: report it first
  if (const std::string faults = check_legs(); !faults.empty()) {
    out.failed = true;
    out.message = faults;
    dump("fault: " + faults);
    return out;
  }
  // NT: the simulated time of the robot's motions (the user's moves left out) and the wall
  // time it spent planning them
  const double t0 = sim_.time(), user0 = user_time_, wall0 = plan_wall_;
  auto nt = [&] {
    const double exec = sim_.time() - t0 - (user_time_ - user0), plan = plan_wall_ - wall0;
    nt_exec_s_ += exec;
    nt_plan_s_ += plan;
    out.wall_s = plan;
    return exec + plan;
  };
  const task::ActionEffect& e = task_.vocabulary().effect(action);
  std::string why, handover_note;
  bool ok = true;

  // the arm
  if (e.move == Move::object) {
    const int leg = task_.object_target();
    if (leg >= 0) {
      const Eigen::Isometry3d X = grasp_pose(sim_.leg_pose(leg));
      if (task_.held_leg() < 0 && !task_.hand_closed())
        ok = move_hand(X, true, {leg}, why);
      else {
        // holding something: only above it
        Eigen::Isometry3d above = X;
        above.translation().z() += options_.approach_height;
        ok = move_hand(above, false, {}, why);
      }
    }
  } else if (e.move == Move::human) {
    ok = reach_palm(why, handover_note);
  } else if (e.move == Move::location) {
    const Eigen::Vector3d p =
        sim_.scene().location(task_.location_target()) +
        Eigen::Vector3d(0, 0,
                        sim_.scene().leg_radius + options_.place_height + options_.grasp_depth);
    ok = move_hand(hand_pose_at(p), true, {}, why);
  }
  if (!ok) {
    out.failed = true;
    out.message = why;
    out.duration_s = nt();
    dump(std::string("failed: ") + task_.vocabulary().vocab().action(action));
    return out;
  }

  // the hand
  if (e.hand == HandOp::close && !task_.hand_closed()) {
    // the leg the hand is at, if any: the one just reached, or the one it stands at
    int leg = -1;
    if (task_.held_leg() < 0) {
      if (e.move == Move::object)
        leg = task_.object_target();
      else if (e.move == Move::none && task_.place() == task::Place::object &&
               task_.place_id() >= 0 && task_.leg(task_.place_id()) == task::LegState::stack)
        leg = task_.place_id();
    }
    run_fingers(kClosedProximal, kClosedDistal, true, leg);
    if (leg >= 0) {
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
      if (touching >= 2 && dist < 0.08) {
        sim_.attach_to_robot(leg, palm_link_);
      } else {
        run_fingers(kOpenProximal, kOpenDistal, false, -1);
        out.failed = true;
        out.message = "the fingers missed leg " + std::to_string(leg) + " (" +
                      std::to_string(touching) + " touching, " + std::to_string(dist) + " m away)";
        out.duration_s = nt();
        dump("grasp missed");
        return out;
      }
    }
  } else if (e.hand == HandOp::open && task_.hand_closed()) {
    sim_.detach_from_robot();
    run_fingers(kOpenProximal, kOpenDistal, false, -1);
  }

  // the book of the task follows what happened
  const int held_before = task_.held_leg();
  out.effect = task_.apply(action);
  if (out.effect.delivered) {
    // the robot takes its hand away before the user reaches for the leg
    Eigen::Isometry3d up = sim_.model().link_poses(sim_.targets())[grasp_link_];
    up.translation().z() += 2 * options_.approach_height;
    Eigen::VectorXd q;
    std::string ignored;
    const Eigen::VectorXd now = arm_.gather(sim_.targets());
    std::vector<Eigen::VectorXd> path;
    bool planned = false;
    {
      WallTimer timer(plan_wall_);
      planned = solve(up, now, {}, q, ignored) && plan_path(now, q, {}, path, ignored);
    }
    if (planned) {
      std::vector<Stretch> away{{path, {}, scene_state()}};
      follow(away, ignored);
    }
    user_assembles(held_before);
  } else if (out.effect.returned) {
    hold(0.5);  // the leg lands where the hand let it go
  }
  for (const std::string& n : {handover_note, check_legs()})
    if (!n.empty()) out.effect.note += (out.effect.note.empty() ? "" : "; ") + n;
  out.duration_s = nt();
  dump(task_.vocabulary().vocab().action(action) + ": " + out.effect.note);
  return out;
}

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

std::string PhysicalWorld::check_legs() {
  std::string notes;
  const auto& sc = sim_.scene();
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
      hold(1.0);
      const Eigen::Vector3d q = sim_.leg_pose(i).translation();
      if (q.z() > sc.table_height - 0.05) {
        task_.slipped(i);
        notes += "leg " + std::to_string(i) + " slipped from the hand onto the table";
      } else {
        task_.lose(i);
        notes += "leg " + std::to_string(i) + " slipped and fell: lost";
      }
      continue;
    }
    // on the stack: still on the table, within reach?
    const bool on_table = p.z() > sc.table_height - 0.05 &&
                          std::abs(p.x() - sc.table_center.x()) < 0.45 &&
                          std::abs(p.y() - sc.table_center.y()) < 0.75;
    if (!on_table) {
      task_.lose(i);
      notes += (notes.empty() ? "" : "; ") + std::string("leg ") + std::to_string(i) +
               " fell off the table: lost";
    }
  }
  return notes;
}

Eigen::Vector3d PhysicalWorld::handover_point() const {
  return seen_palm_.value_or(sim_.scene().user_palm_handover);
}

bool PhysicalWorld::reach_palm(std::string& why, std::string& note) {
  const Eigen::Vector3d up(0, 0, options_.handover_height + options_.grasp_depth);
  // where the user likes to take this leg; a hand already held out there (the handover
  // before did not end in a release) stays where it is
  const int k = handover_stats_.handovers++;
  Eigen::Vector3d held =
      options_.user_palm ? options_.user_palm(k) : sim_.scene().user_palm_handover;
  const bool out = (sim_.user_hand().translation() - held).norm() < 0.1;
  if (out) held = sim_.user_hand().translation();
  // where the robot expects the palm: the one it saw last (it looks again below), or, when
  // it has no eyes for it (the oracle perception), where the palm is
  const Eigen::Vector3d expected = palm_eyes_ ? handover_point() : held;

  // the arm brings the leg over the expected palm and waits there, as high as it reaches up
  // to pre_handover_height: clear of the user's hand and of the head camera's line of sight
  for (const double f : {1.0, 0.6, 0.3}) {
    const Eigen::Vector3d wait =
        expected + up + Eigen::Vector3d(0, 0, f * options_.pre_handover_height);
    std::string ignored;
    if (move_hand(hand_pose_at(wait), false, {}, ignored)) break;
  }
  // the user holds out the open hand, palm up, under the leg
  if (!out) {
    const double tu = sim_.time();
    move_user_hand(held, 0.5);
    user_time_ += sim_.time() - tu;
  }
  Eigen::Vector3d palm = held;
  if (palm_eyes_) {
    // the robot looks before it hands over: the head turns to the expected palm and the
    // camera locates it; only what was seen goes into the handover pose
    look_at(expected);
    const std::optional<Eigen::Vector3d> seen = palm_eyes_(held, expected);
    palm = expected;
    if (seen && (*seen - expected).norm() <= options_.palm_search_m) {
      palm = *seen;
      seen_palm_ = palm;
      ++handover_stats_.palms_seen;
      const double err = (palm - held).norm();  // evaluation only
      handover_stats_.palm_error_sum_m += err;
      handover_stats_.palm_error_max_m = std::max(handover_stats_.palm_error_max_m, err);
    } else {
      ++handover_stats_.palms_missed;
      note = seen ? "the palm was seen too far from where it was expected: handed over there"
                  : "the palm was not seen: handed over where it was expected";
    }
  }
  // and lowers the leg onto it
  return move_hand(hand_pose_at(palm + up), false, {}, why);
}

double PhysicalWorld::look_at(const Eigen::Vector3d& target) {
  const double t0 = sim_.time();
  const Eigen::VectorXd qnow = sim_.targets();
  // head motion within the neck's and eyes' speed limits
  const robot::GazeResult g = head_.look_at(qnow, target);
  const Eigen::VectorXd dq = g.q - qnow;
  double T = 0.15;
  for (int d = 0; d < dq.size(); ++d)
    if (std::abs(dq[d]) > 0)
      T = std::max(T, 1.5 * std::abs(dq[d]) / sim_.model().dof(d).limits.velocity);
  const long n = std::lround(std::ceil(T / sim_.dt()));
  for (long s = 1; s <= n; ++s) {
    const double tau = static_cast<double>(s) / static_cast<double>(n);
    sim_.set_targets(qnow + dq * (tau * tau * (3 - 2 * tau)), Eigen::VectorXd::Zero(dq.size()));
    sim_.step();
  }
  return sim_.time() - t0;
}

double PhysicalWorld::gaze(int e) {
  // the next table's legs are put out before the robot looks for one
  restock();
  const double t0 = sim_.time();
  const std::string& name = task_.vocabulary().vocab().gaze(e);
  const auto& sc = sim_.scene();
  Eigen::Vector3d target = options_.ready_gaze_target.value_or(sc.user_face);
  const Eigen::VectorXd qnow = sim_.targets();
  if (name == "hand") {
    target = sim_.model().link_poses(qnow)[grasp_link_].translation();
  } else if (name == "object") {
    const int leg = task_.object_target();
    if (leg >= 0) target = sim_.leg_pose(leg).translation();
  } else if (name == "palm") {
    target = handover_point();
  } else if (name == "position") {
    target = sc.location(task_.location_target());
  }
  look_at(target);
  dump("gaze " + name);
  nt_exec_s_ += sim_.time() - t0;
  return sim_.time() - t0;
}

}  // namespace physical
