// OMPL planning of issue 4 (src/plan) over the Bullet world's collision queries.
#include "plan/arm_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
#include <iostream>
#include <optional>

#include "physical/physical_world.h"
#include "plan/trajectory.h"
#include "robot/inverse_kinematics.h"
#include "robot/robot_model.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

struct World {
  sim::SceneSpec scene;
  sim::SimWorld sim{robin(), scene, PILSIM_SOURCE_DIR};
  physical::PhysicalWorld pw{task::TableAssembly(task::TaskVocabulary::paper(), {3, 4, 2}), sim};
  robot::Chain arm{robin(), "torso", "left_grasp"};
  std::vector<robot::JointLimits> usable() const {
    std::vector<robot::JointLimits> u;
    for (int i = 0; i < arm.size(); ++i)
      u.emplace_back(arm.limits(i).lower + 10 * kPi / 180, arm.limits(i).upper - 10 * kPi / 180,
                     arm.limits(i).velocity);
    return u;
  }
  bool free(const Eigen::VectorXd& q) const {
    Eigen::VectorXd full = sim.targets();
    arm.scatter(q, full);
    return !sim.collision_at(full);
  }
  // the arm configuration that puts the palm-down hand at p
  Eigen::VectorXd at(const Eigen::Vector3d& p) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    X.translation() = p;
    const auto r = robot::solve_ik(arm, X, arm.gather(sim.targets()));
    EXPECT_TRUE(r.reached) << p.transpose();
    return r.q;
  }
};

TEST(ArmPlanner, APathAroundTheRackIsCheckedDenselyAndFoundFree) {
  World w;
  // low beside the rack on one side to low beside it on the other: the straight path sweeps
  // the fingers through all four legs
  const Eigen::VectorXd a = w.at({0.85, -0.06, 0.90}), b = w.at({0.85, 0.46, 0.90});
  ASSERT_TRUE(w.free(a));
  ASSERT_TRUE(w.free(b));
  plan::ArmPlanner planner(w.usable(), [&](const Eigen::VectorXd& q) { return w.free(q); }, {});
  ASSERT_FALSE(planner.path_valid({a, b})) << "the straight path should be blocked";
  const std::clock_t c0 = std::clock();
  const plan::PlanResult r = planner.plan(a, b);
  const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_FALSE(r.straight);
  // within the budget and a little for the checks and the simplification; in CPU time, as
  // the wall clock of a loaded machine runs ahead of the work
  EXPECT_LE(cpu_s, 1.0 + 0.5) << "wall clock " << r.planning_s << " s";
  // densely: 0.01 rad per joint and 1 cm at the hand
  for (size_t k = 1; k < r.path.size(); ++k) {
    const Eigen::VectorXd d = r.path[k] - r.path[k - 1];
    const double hand =
        (w.arm.forward(r.path[k]).translation() - w.arm.forward(r.path[k - 1]).translation())
            .norm();
    const int n = std::max(
        1, static_cast<int>(std::ceil(std::max(d.cwiseAbs().maxCoeff() / 0.01, hand / 0.01))));
    for (int s = 0; s <= n; ++s)
      ASSERT_TRUE(w.free(r.path[k - 1] + d * (static_cast<double>(s) / n)))
          << "segment " << k << " sample " << s;
  }
}

TEST(ArmPlanner, AGoalInsideAnObstacleFailsWithinTheBudget) {
  World w;
  const Eigen::VectorXd a = w.at({0.8, 0.3, 0.97});
  // the hand inside the table top
  const Eigen::VectorXd inside = w.at({0.85, 0.5, 0.74});
  ASSERT_FALSE(w.free(inside));
  plan::PlannerOptions o;
  o.time_budget_s = 0.5;
  plan::ArmPlanner planner(
      w.usable(), [&](const Eigen::VectorXd& q) { return w.free(q); }, o);
  const plan::PlanResult r = planner.plan(a, inside);
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.message.find("in collision"), std::string::npos) << r.message;
  EXPECT_LT(r.planning_s, o.time_budget_s);
}

// the LWR 4+ speed limits (rad/s) and the acceleration limits pilsim assumes (full speed in
// 0.25 s)
Eigen::VectorXd lwr_speeds() {
  Eigen::VectorXd v(7);
  v << 110, 110, 128, 128, 204, 184, 184;
  return v * kPi / 180.0;
}
Eigen::VectorXd lwr_accelerations() { return lwr_speeds() / 0.25; }

Eigen::VectorXd joints(std::initializer_list<double> v) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

TEST(TimedPath, ASingleSegmentTakesTheAnalyticTrapezoidTime) {
  const Eigen::VectorXd v = lwr_speeds(), a = lwr_accelerations();
  // a long move of joint 1 alone: accelerate 0.25 s, cruise, decelerate 0.25 s
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7), q1 = joints({2.0, 0, 0, 0, 0, 0, 0});
  const plan::TimedPath p({q0, q1}, v, a);
  EXPECT_NEAR(p.duration(), 2.0 / v[0] + v[0] / a[0], 1e-12);
  EXPECT_NEAR(p.duration(), plan::TimedPath::segment_time(q1 - q0, v, a), 1e-12);
  // a short one never reaches full speed: a triangle, 2 sqrt(d / a)
  const Eigen::VectorXd q2 = joints({0, 0, 0, 0, 0.1, 0, 0});
  const plan::TimedPath s({q0, q2}, v, a);
  EXPECT_NEAR(s.duration(), 2.0 * std::sqrt(0.1 / a[4]), 1e-12);
  EXPECT_LT(s.sample(s.duration() / 2).qd.cwiseAbs().maxCoeff(), v[4]);
  // several joints: the one that needs longest sets the time, the others follow in step
  const Eigen::VectorXd q3 = joints({0.5, -1.0, 0.2, 0, 1.5, 0, 0});
  const plan::TimedPath m({q0, q3}, v, a);
  double slowest = 0;
  for (int i = 0; i < 7; ++i) {
    if (q3[i] == 0) continue;
    const double d = std::abs(q3[i]);
    slowest = std::max(
        slowest, d / v[i] >= v[i] / a[i] ? d / v[i] + v[i] / a[i] : 2.0 * std::sqrt(d / a[i]));
  }
  EXPECT_NEAR(m.duration(), slowest, 1e-12);
}

TEST(TimedPath, StaysWithinTheSpeedAndAccelerationLimitsAndHitsEveryWaypoint) {
  const Eigen::VectorXd v = lwr_speeds(), a = lwr_accelerations();
  const std::vector<Eigen::VectorXd> path{
      joints({0, 0, 0, 0, 0, 0, 0}), joints({0.4, -0.8, 0.1, 1.2, 0, 0.3, -0.2}),
      joints({0.4, -0.8, 0.1, 1.2, 0, 0.3, -0.2}),  // repeated: dropped
      joints({-1.0, 0.2, 0.9, 0.4, 1.7, -0.6, 0.8}),
      joints({-1.02, 0.2, 0.9, 0.4, 1.7, -0.6, 0.8})};
  const plan::TimedPath p(path, v, a);
  ASSERT_EQ(p.waypoints().size(), 4u);
  // the endpoints and every waypoint, at rest
  EXPECT_LT((p.sample(0).q - path.front()).norm(), 1e-12);
  EXPECT_LT((p.sample(p.duration()).q - path.back()).norm(), 1e-12);
  for (int k = 0; k < 4; ++k) {
    const plan::TrajectorySample s = p.sample(p.arrival(k));
    EXPECT_LT((s.q - p.waypoints()[k]).norm(), 1e-12) << k;
    EXPECT_LT(s.qd.norm(), 1e-12) << k;
  }
  EXPECT_NEAR(p.arrival(3), p.duration(), 1e-12);
  // sampled at 1 ms: within the limits, and the finite differences agree
  const double dt = 1e-3;
  plan::TrajectorySample prev = p.sample(0);
  double total = 0;
  for (int k = 1; k < 4; ++k)
    total += plan::TimedPath::segment_time(p.waypoints()[k] - p.waypoints()[k - 1], v, a);
  EXPECT_NEAR(p.duration(), total, 1e-12) << "rest to rest at each waypoint, no slack";
  for (double t = dt; t <= p.duration() + dt; t += dt) {
    const plan::TrajectorySample s = p.sample(t);
    for (int i = 0; i < 7; ++i) {
      ASSERT_LE(std::abs(s.qd[i]), v[i] * (1 + 1e-9)) << "t " << t << " joint " << i;
      ASSERT_LE(std::abs(s.qdd[i]), a[i] * (1 + 1e-9)) << "t " << t << " joint " << i;
      // speeds from positions, accelerations from speeds
      ASSERT_LE(std::abs(s.q[i] - prev.q[i]), v[i] * dt * (1 + 1e-9)) << t;
      ASSERT_LE(std::abs(s.qd[i] - prev.qd[i]), a[i] * dt * (1 + 1e-9)) << t;
    }
    prev = s;
  }
}

TEST(TimedPath, BrakingStopsOnThePathWithinTheAccelerationLimit) {
  const Eigen::VectorXd v = lwr_speeds(), a = lwr_accelerations();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7), q1 = joints({1.5, -1.0, 0, 0.5, 0, 0, 0});
  const plan::TimedPath p({q0, q1}, v, a);
  const double tb = p.duration() * 0.4;  // cruising
  const double stop = p.braking_time(tb);
  ASSERT_GT(stop, 0.0);
  EXPECT_LT(stop, p.duration() - tb);
  plan::TrajectorySample prev = p.braking(tb, 0);
  EXPECT_LT((prev.q - p.sample(tb).q).norm(), 1e-12);
  EXPECT_LT((prev.qd - p.sample(tb).qd).norm(), 1e-12);
  for (double tau = 1e-3; tau <= stop + 0.01; tau += 1e-3) {
    const plan::TrajectorySample s = p.braking(tb, tau);
    for (int i = 0; i < 7; ++i) ASSERT_LE(std::abs(s.qdd[i]), a[i] * (1 + 1e-9));
    // on the segment from q0 to q1, going forward
    const double u = (s.q - q0).dot(q1 - q0) / (q1 - q0).squaredNorm();
    ASSERT_LT((q0 + (q1 - q0) * u - s.q).norm(), 1e-9);
    ASSERT_GE(u + 1e-12, (prev.q - q0).dot(q1 - q0) / (q1 - q0).squaredNorm());
    prev = s;
  }
  EXPECT_LT(prev.qd.norm(), 1e-12) << "at rest after braking";
  EXPECT_LT((prev.q - q1).norm(), (p.sample(tb).q - q1).norm());
}

TEST(ArmPlanner, UnknownPlannersAreRefused) {
  plan::PlannerOptions o;
  o.planner = "rrt_disconnect";
  EXPECT_THROW(plan::ArmPlanner({}, [](const Eigen::VectorXd&) { return true; }, o),
               std::invalid_argument);
  // PRM grows its roadmap on a second thread: it cannot replay, so it is not offered
  EXPECT_FALSE(plan::ArmPlanner::known_planner("prm"));
  EXPECT_TRUE(plan::ArmPlanner::known_planner("kpiece"));
}

// issue 18, item 2: checks bounded in Cartesian terms
TEST(ArmPlanner, ChecksAreSpacedSoThatNoPointMovesMoreThanTheStep) {
  World w;
  plan::PlannerOptions o;
  o.reach_m = w.arm.reach_bounds(0.2);
  o.check_step_m = 0.005;
  plan::ArmPlanner planner(w.usable(), [](const Eigen::VectorXd&) { return true; }, o);
  const Eigen::VectorXd a = w.at({0.8, 0.3, 0.97}), b = w.at({0.7, -0.1, 1.1});
  const int n = planner.checks_between(a, b);
  // the fingertips (0.2 m around the grasp frame) and the hand move at most 5 mm per check
  const robot::Chain tip{robin(), "torso", "left_sdh_f1_tip"};
  for (int k = 1; k <= n; ++k) {
    const Eigen::VectorXd q0 = a + (b - a) * (static_cast<double>(k - 1) / n);
    const Eigen::VectorXd q1 = a + (b - a) * (static_cast<double>(k) / n);
    // (sub-sampled inside the step: the motion between two checks, not only its ends)
    for (int m = 1; m <= 4; ++m) {
      const Eigen::VectorXd qm = q0 + (q1 - q0) * (m / 4.0);
      EXPECT_LE((w.arm.forward(qm).translation() - w.arm.forward(q0).translation()).norm(),
                0.005 + 1e-9);
    }
  }
  // the reach bounds are upper bounds: the grasp frame's distance from each joint's origin
  const auto reach = w.arm.reach_bounds(0.0);
  ASSERT_EQ(reach.size(), 7u);
  for (size_t i = 1; i < reach.size(); ++i) EXPECT_LE(reach[i], reach[i - 1]);
  EXPECT_GT(reach[0], 0.5);  // the LWR 4+ from its base: 0.31 + 0.4 + 0.39 m and the hand
}

TEST(ArmPlanner, AThinObstacleTheOldJointSpacingSteppedOverIsFound) {
  // the shoulder turns 0.6 rad with the hand held out: the old checks, every 0.03 rad of the
  // largest joint change, are 20 along the arc and 13 mm apart at the hand; a 1 cm slab
  // across the arc between two of them is stepped over. 5 mm Cartesian checks find it.
  World w;
  const Eigen::VectorXd a = w.at({0.75, 0.0, 1.05});
  Eigen::VectorXd b = a;
  b[0] += 0.6;
  auto hand = [&](double f) { return Eigen::Vector3d(w.arm.forward(a + (b - a) * f).translation()); };
  const Eigen::Vector3d P = hand(0.525), n = (hand(0.526) - hand(0.524)).normalized();
  ASSERT_GT((hand(0.55) - hand(0.5)).norm(), 0.011) << "two old checks lie either side of the slab";
  auto valid = [&](const Eigen::VectorXd& q) {
    return std::abs((w.arm.forward(q).translation() - P).dot(n)) >= 0.005;
  };
  plan::PlannerOptions old_spacing;
  old_spacing.resolution_rad = 0.03;
  plan::PlannerOptions bounded;
  bounded.reach_m = w.arm.reach_bounds(0.2);
  bounded.check_step_m = 0.005;
  const plan::ArmPlanner coarse(w.usable(), valid, old_spacing), fine(w.usable(), valid, bounded);
  EXPECT_EQ(coarse.checks_between(a, b), 20);
  EXPECT_TRUE(coarse.path_valid({a, b})) << "the old spacing steps over the slab";
  EXPECT_FALSE(fine.path_valid({a, b}));
}

// issue 18, item 7: planning replays within one process
TEST(ArmPlanner, TheSameQueryWithTheSameSeedGivesTheSamePathTwiceInOneProcess) {
  // a wall the hand has to get round (cheap to check, so that the test is quick): the grasp
  // frame may not be within 4 cm of the plane y = 0.2 below 1.25 m
  World w;
  const Eigen::VectorXd a = w.at({0.75, 0.0, 1.0}), b = w.at({0.75, 0.4, 1.0});
  auto valid = [&](const Eigen::VectorXd& q) {
    const Eigen::Vector3d p = w.arm.forward(q).translation();
    return !(std::abs(p.y() - 0.2) < 0.04 && p.z() < 1.25);
  };
  plan::PlannerOptions o;
  o.reach_m = w.arm.reach_bounds(0.2);
  o.seed = 42;
  o.time_budget_s = 60.0;  // a safety net only: the iterations end the search
  const plan::ArmPlanner planner(w.usable(), valid, o);
  const plan::PlanResult first = planner.plan(a, b);
  ASSERT_TRUE(first.solved) << first.message;
  ASSERT_FALSE(first.straight);
  EXPECT_FALSE(first.time_capped);
  EXPECT_GT(first.iterations, 0);
  EXPECT_TRUE(planner.path_valid(first.path)) << "OMPL's motions are checked as densely";
  // other queries in between draw from OMPL's process-wide generator
  o.seed = 7;
  const plan::PlanResult other = plan::ArmPlanner(w.usable(), valid, o).plan(a, b);
  ASSERT_TRUE(other.solved) << other.message;
  const plan::PlanResult again = planner.plan(a, b);
  ASSERT_EQ(again.path.size(), first.path.size());
  for (size_t k = 0; k < first.path.size(); ++k)
    EXPECT_EQ(again.path[k], first.path[k]) << "waypoint " << k;
  EXPECT_EQ(again.iterations, first.iterations);
  // and another seed searches differently
  bool differs = other.path.size() != first.path.size();
  for (size_t k = 0; !differs && k < first.path.size(); ++k)
    differs = other.path[k] != first.path[k];
  EXPECT_TRUE(differs);
}

}  // namespace

namespace {

// issue 18, item 1: the acting arm against Robin's own torso, neck, head and right arm
TEST(ArmPlanner, APathThatFoldsTheArmThroughTheTorsoIsRefused) {
  World w;
  const Eigen::VectorXd rest = w.arm.gather(w.sim.targets());
  ASSERT_TRUE(w.free(rest)) << "the rest pose touches only the shoulder's own flange";
  // turn the arm in towards the body: somewhere the hand or forearm meets the torso (the
  // right arm counted before; the torso, neck and head did not)
  std::optional<Eigen::VectorXd> inside;
  std::string what;
  for (double d = 0.05; d <= 3.0 && !inside; d += 0.05)
    for (int j : {0, 1, 3, 5})
      for (double sign : {1.0, -1.0}) {
        Eigen::VectorXd q = rest;
        q[j] = w.arm.limits(j).clamp(q[j] + sign * d);
        Eigen::VectorXd full = w.sim.targets();
        w.arm.scatter(q, full);
        const auto hit = w.sim.collision_at(full);
        if (!inside && hit && (hit->find("Robin's torso") != std::string::npos ||
                               hit->find("Robin's neck") != std::string::npos ||
                               hit->find("Robin's head") != std::string::npos)) {
          inside = q;
          what = *hit;
        }
      }
  ASSERT_TRUE(inside.has_value()) << "no configuration folds the arm into Robin's body";
  SCOPED_TRACE(what);  // e.g. "left_link2 would hit Robin's torso"
  plan::PlannerOptions o;
  o.reach_m = w.arm.reach_bounds(0.2);
  const plan::ArmPlanner planner(w.usable(), [&](const Eigen::VectorXd& q) { return w.free(q); }, o);
  EXPECT_FALSE(planner.path_valid({rest, *inside})) << what;
  const plan::PlanResult r = planner.plan(rest, *inside);
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.message.find("in collision"), std::string::npos) << r.message;
}

}  // namespace
