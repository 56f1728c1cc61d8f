#include "physical/physical_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "physical/internal.h"
#include "physical/user_clearance.h"
#include "robot/inverse_kinematics.h"

namespace physical {

using task::HandOp;
using task::Move;

using namespace detail;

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
      stocked_(task_.legs_total(), false),
      fell_(task_.legs_total(), false),
      misses_(task_.legs_total(), 0),
      fault_rng_(o.faults.seed) {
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
  torque_limit_.resize(arm_.size());
  for (int i = 0; i < arm_.size(); ++i) {
    const auto& l = arm_.limits(i);
    usable_.emplace_back(l.lower + 10.0 * kPi / 180.0, l.upper - 10.0 * kPi / 180.0, l.velocity);
    vmax_[i] = l.velocity * options_.speed_scale;
    amax_[i] = l.velocity / options_.accel_time_s * options_.speed_scale;
    const double effort = m.dof(arm_.dofs()[i]).effort;
    torque_limit_[i] = options_.collision_torque_share * (effort > 0.0 ? effort : 100.0);
  }
  {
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
    robot::IkOptions ik;
    ik.rest = robot::bent_elbow_rest(c, 1.4, -0.6);
    robot::IkResult r =
        robot::solve_ik(c, at(p, palm_down(Eigen::Vector3d::UnitX())), c.gather(q), ik);
    if (!r.reached)
      r = robot::solve_ik(c, at(p, palm_down(-Eigen::Vector3d::UnitX())), c.gather(q), ik);
    return r;
  };
  // (the grasp frame, high enough that the open fingertips clear the legs on the rack)
  const robot::IkResult left = rest(arm_, Eigen::Vector3d(0.8, 0.3, 0.99));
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
  for (int i = 0; i < task_.legs_total(); ++i)
    if (on_rack_[i]) maybe_knock(i);
  hold(0.5);
  dump("start");
}

PhysicalWorld::~PhysicalWorld() = default;

std::optional<std::string> PhysicalWorld::blocked_at(const Eigen::VectorXd& q,
                                                     const std::vector<int>& ignore) const {
  ++checks_;
  Eigen::VectorXd full = sim_.targets();
  arm_.scatter(q, full);
  if (auto hit = sim_.collision_at(full, ignore)) return hit;
  if (!clearance_) return std::nullopt;
  const std::vector<Eigen::Isometry3d> X_WL = sim_.model().link_poses(full);
  std::optional<Eigen::Isometry3d> leg;
  if (sim_.held_leg() >= 0) leg = X_WL[palm_link_] * sim_.held_offset();
  return clearance_->violation(X_WL, believed_hand(), leg);
}

void PhysicalWorld::dump(const std::string& event) {
  if (options_.dump) *options_.dump << sim_.snapshot_json(event) << '\n';
}

void PhysicalWorld::hold(double seconds) {
  const long n = std::lround(seconds / sim_.dt());
  for (long i = 0; i < n; ++i) sim_.step();
}

std::string PhysicalWorld::give_up_on(int leg, bool out_of_reach) {
  // a leg is given up as lost when the fingers (or the reach for it) missed it kMaxTries
  // times, and a leg that fell at once when no grasp of it can be reached where it lies
  constexpr int kMaxTries = 2;
  if (++misses_.at(leg) < kMaxTries && !(out_of_reach && fell_.at(leg))) return "";
  task_.lose(leg);
  fell_[leg] = false;
  return "; leg " + std::to_string(leg) +
         (out_of_reach ? " cannot be grasped where it lies"
                       : " could not be grasped where it lies after " +
                             std::to_string(kMaxTries) + " tries") +
         ": lost";
}

void PhysicalWorld::restock() {
  // the rack is empty of legs to fetch: the next table's legs come from the shelf
  const int slots = sim_.scene().rack_slots;
  for (int i = 0; i < task_.legs_total(); ++i)
    if (on_rack_[i] &&
        (task_.leg(i) == task::LegState::stack || task_.leg(i) == task::LegState::held))
      return;
  // whoever brings the next legs clears the work surface of the legs given up as lost
  // first, onto the floor behind Robin, so that they do not lie in the new legs' way
  for (int i = 0; i < task_.legs_total(); ++i)
    if (task_.leg(i) == task::LegState::lost && on_work_surface(sim_.leg_pose(i).translation())) {
      Eigen::Isometry3d X = sim_.scene().leg_rest_pose(0);
      X.translation() = Eigen::Vector3d(-0.6, 0.9 + 0.06 * i, sim_.scene().leg_radius);
      sim_.place_leg(i, X);
    }
  int slot = 0;
  for (int i = 0; i < task_.legs_total() && slot < slots; ++i)
    if (!on_rack_[i] && !stocked_[i] && task_.leg(i) == task::LegState::stack) {
      sim_.place_leg(i, sim_.scene().rack_pose(slot++));
      on_rack_[i] = stocked_[i] = true;
      maybe_knock(i);
    }
  if (slot > 0) hold(0.5);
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
  const long checks0 = checks_;
  auto nt = [&] {
    const double exec = sim_.time() - t0 - (user_time_ - user0);
    const double plan = options_.plan_check_cost_s > 0.0
                            ? static_cast<double>(checks_ - checks0) * options_.plan_check_cost_s
                            : plan_wall_ - wall0;
    nt_exec_s_ += exec;
    nt_plan_s_ += plan;
    out.wall_s = plan;
    return exec + plan;
  };
  const task::ActionEffect& e = task_.vocabulary().effect(action);
  std::string why, handover_note;
  bool ok = true;

  // the user holds its hand out only for a handover: when the robot goes elsewhere, it
  // takes it back to rest
  if ((e.move == Move::object || e.move == Move::location) &&
      (sim_.user_hand().translation() - sim_.scene().user_hand_rest).norm() > 0.01) {
    const double tu = sim_.time();
    move_user_hand(sim_.scene().user_hand_rest, 0.4);
    user_time_ += sim_.time() - tu;
    handing_over_ = false;
  }
  // the arm
  if (e.move == Move::object) {
    const int leg = task_.object_target();
    if (leg >= 0) {
      if (task_.held_leg() < 0 && !task_.hand_closed()) {
        ok = reach_leg(leg, why);
        if (!ok) why += give_up_on(leg, why.find("cannot reach") != std::string::npos);
      } else {
        // holding something: only above it
        Eigen::Isometry3d above = grasp_poses(sim_.leg_pose(leg)).front();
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

  // the hand; what becomes of a leg it lets go is the simulation's to say
  task::Release release;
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
    if (!close_on(leg, why)) {
      out.failed = true;
      out.message = why + (leg >= 0 ? give_up_on(leg, false) : "");
      task_.lose_place();  // the leg is not where the hand is: it must be reached again
      out.duration_s = nt();
      dump("grasp missed");
      return out;
    }
  } else if (e.hand == HandOp::open && task_.hand_closed()) {
    const int leg = task_.held_leg();
    const task::Place at_ = task_.place();
    if (leg >= 0 && at_ == task::Place::human)
      release = hand_over(leg);
    else if (leg >= 0 && at_ == task::Place::location)
      release = put_down(leg);
    else {
      sim_.detach_from_robot();
      run_fingers(kOpenProximal, kOpenDistal, false, -1);
    }
  }

  // the book of the task follows what happened
  const int held_before = task_.held_leg();
  out.effect = task_.apply(action, release);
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
