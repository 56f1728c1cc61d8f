// OMPL planning of issue 4 (src/plan) over the Bullet world's collision queries.
#include "plan/arm_planner.h"

#include <gtest/gtest.h>

#include "physical/physical_world.h"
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
  ASSERT_FALSE(planner.path_valid({a, b}, 0.01)) << "the straight path should be blocked";
  const plan::PlanResult r = planner.plan(a, b);
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_FALSE(r.straight);
  EXPECT_LE(r.planning_s, 1.0 + 0.5);
  // densely: 0.01 rad per joint and 1 cm at the hand
  for (size_t k = 1; k < r.path.size(); ++k) {
    const Eigen::VectorXd d = r.path[k] - r.path[k - 1];
    const double hand = (w.arm.forward(r.path[k]).translation() -
                         w.arm.forward(r.path[k - 1]).translation()).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(
                                  d.cwiseAbs().maxCoeff() / 0.01, hand / 0.01))));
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
  plan::ArmPlanner planner(w.usable(), [&](const Eigen::VectorXd& q) { return w.free(q); }, o);
  const plan::PlanResult r = planner.plan(a, inside);
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.message.find("in collision"), std::string::npos) << r.message;
  EXPECT_LT(r.planning_s, o.time_budget_s);
}

TEST(ArmPlanner, UnknownPlannersAreRefused) {
  EXPECT_THROW(plan::ArmPlanner({}, [](const Eigen::VectorXd&) { return true; },
                                {"rrt_disconnect", 1.0, 0.02, true}),
               std::invalid_argument);
  EXPECT_TRUE(plan::ArmPlanner::known_planner("prm"));
}

}  // namespace
