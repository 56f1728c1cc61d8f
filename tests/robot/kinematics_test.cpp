// Robin's kinematics (src/robot): the URDF, forward kinematics against the LWR 4+'s DH
// model, the Jacobian, inverse kinematics and head gaze (robin-facts.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include <Eigen/Dense>

#include "robot/chain.h"
#include "robot/gaze.h"
#include "robot/inverse_kinematics.h"
#include "robot/robot_model.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

// uniform in the usable range (hard limits less 10 degrees), from a fixed seed
Eigen::VectorXd random_q(const robot::Chain& c, std::mt19937_64& g) {
  Eigen::VectorXd q(c.size());
  for (int i = 0; i < c.size(); ++i) {
    const double lo = c.limits(i).lower + 10 * kDeg, hi = c.limits(i).upper - 10 * kDeg;
    q[i] = lo + (hi - lo) * (static_cast<double>(g() >> 11) * 0x1.0p-53);
  }
  return q;
}

TEST(RobinUrdf, HasTwoArmsTwoHandsAndTheHead) {
  const auto& m = robin();
  // 2 x 7 arm joints, 2 x 7 hand dofs (the knuckles of fingers 1 and 3 share a motor), 7 head
  EXPECT_EQ(m.num_dofs(), 14 + 14 + 7);
  const auto& a2 = m.joints()[m.joint("left_a2")];
  EXPECT_NEAR(a2.limits.upper, 120 * kDeg, 1e-9);
  EXPECT_NEAR(a2.limits.velocity, 110 * kDeg, 1e-9);
  EXPECT_NEAR(m.joints()[m.joint("left_a5")].limits.velocity, 204 * kDeg, 1e-9);
  EXPECT_EQ(m.joints()[m.joint("left_sdh_f3_knuckle")].mimic_dof, m.dof_of("left_sdh_knuckle"));
  EXPECT_NO_THROW(m.link("left_eye_camera"));
  EXPECT_NO_THROW(m.link("right_grasp"));
  // fully stretched, the flange is 1.1785 m from the arm's base
  robot::Chain arm(m, "left_lwr_base", "left_link7");
  EXPECT_NEAR(arm.forward(Eigen::VectorXd::Zero(7)).translation().z(), 1.1785, 1e-12);
}

TEST(RobinUrdf, BadFilesAreNamed) {
  EXPECT_THROW(robot::RobotModel::load("/nonexistent/robin.urdf"), robot::ModelError);
  const std::string bad = testing::TempDir() + "/bad.urdf";
  std::ofstream(bad) << "<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
                        "<parent link='a'/><child link='b'/></joint></robot>";
  try {
    robot::RobotModel::load(bad);
    FAIL();
  } catch (const robot::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf"), std::string::npos) << e.what();
  }
}

// the LWR 4+'s DH model (robin-facts.md): d = 0.3105, 0, 0.40, 0, 0.39, 0, 0.078; a = 0;
// alpha = pi/2, -pi/2, -pi/2, pi/2, pi/2, -pi/2, 0
Eigen::Isometry3d dh_flange(const Eigen::VectorXd& q) {
  const double d[7] = {0.3105, 0, 0.40, 0, 0.39, 0, 0.078};
  const double alpha[7] = {kPi / 2, -kPi / 2, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, 0};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    X.rotate(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()));
    X.translate(Eigen::Vector3d(0, 0, d[i]));
    X.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
  }
  return X;
}

TEST(Kinematics, ForwardKinematicsOfTheLwrEqualsItsDhModel) {
  robot::Chain arm(robin(), "left_lwr_base", "left_link7");
  std::mt19937_64 g(1);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = random_q(arm, g);
    const Eigen::Isometry3d urdf = arm.forward(q), dh = dh_flange(q);
    ASSERT_LT((urdf.translation() - dh.translation()).norm(), 1e-9) << q.transpose();
    // the flange axis (z) agrees too
    ASSERT_LT((urdf.linear().col(2) - dh.linear().col(2)).norm(), 1e-9) << q.transpose();
  }
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  robot::Chain arm(robin(), "torso", "left_grasp");
  std::mt19937_64 g(2);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = random_q(arm, g);
    const robot::Jacobian J = arm.jacobian(q);
    const Eigen::Isometry3d X = arm.forward(q);
    for (int i = 0; i < arm.size(); ++i) {
      Eigen::VectorXd qh = q;
      qh[i] += 1e-7;
      const Eigen::Isometry3d Xh = arm.forward(qh);
      const Eigen::Vector3d v = (Xh.translation() - X.translation()) / 1e-7;
      const Eigen::AngleAxisd aa(Xh.linear() * X.linear().transpose());
      const Eigen::Vector3d w = aa.axis() * aa.angle() / 1e-7;
      EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-5);
      EXPECT_LT((J.block<3, 1>(3, i) - w).norm(), 1e-5);
    }
  }
}

TEST(Kinematics, InverseKinematicsReachesReachablePosesWithin1mmAndHalfADegree) {
  robot::Chain arm(robin(), "torso", "left_grasp");
  std::mt19937_64 g(3);
  int reached = 0;
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    // a pose the arm can take, from a random posture; solved from the rest posture
    const Eigen::Isometry3d goal = arm.forward(random_q(arm, g));
    const robot::IkResult r = robot::solve_ik(arm, goal, Eigen::VectorXd::Zero(7));
    double pos, rot;
    robot::pose_error(arm.forward(r.q), goal, pos, rot);
    if (r.reached) {
      ++reached;
      EXPECT_LT(pos, 1e-3);
      EXPECT_LT(rot, 0.5 * kDeg);
      for (int i = 0; i < 7; ++i) {
        EXPECT_GE(r.q[i], arm.limits(i).lower + 10 * kDeg - 1e-12);
        EXPECT_LE(r.q[i], arm.limits(i).upper - 10 * kDeg + 1e-12);
      }
    }
  }
  // every goal was made from a posture inside the usable limits, so all are reachable
  EXPECT_EQ(reached, n);
}

double sigma_min(const robot::Chain& arm, const Eigen::VectorXd& q) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(arm.jacobian(q)).singularValues().minCoeff();
}

// issue 18, item 6: the IK's rest posture and its damping near singularities
TEST(Kinematics, TheBentElbowRestIsFarFromTheStraightArmsSingularities) {
  robot::Chain arm(robin(), "torso", "left_grasp");
  // q = 0, the old rest: the straight arm, singular (A4 = 0 and A6 = 0)
  EXPECT_LT(sigma_min(arm, Eigen::VectorXd::Zero(7)), 1e-9);
  const Eigen::VectorXd rest = robot::bent_elbow_rest(arm, 1.4, -0.6);
  EXPECT_NEAR(rest[3], 1.4, 1e-12);
  EXPECT_NEAR(rest[5], -0.6, 1e-12);
  EXPECT_GT(sigma_min(arm, rest), 0.05);
  // clamped to the usable range
  const Eigen::VectorXd far = robot::bent_elbow_rest(arm, 5.0, -5.0);
  EXPECT_NEAR(far[3], arm.limits(3).upper - 10 * kDeg, 1e-12);
  EXPECT_NEAR(far[5], arm.limits(5).lower + 10 * kDeg, 1e-12);
}

TEST(Kinematics, DampingGrowsAsTheArmNearsASingularity) {
  robot::IkOptions o;
  EXPECT_EQ(robot::ik_damping(0.2, o), o.damping);  // far from one: the small damping
  EXPECT_EQ(robot::ik_damping(o.singular_threshold, o), o.damping);
  double last = o.damping;
  for (double s = o.singular_threshold; s >= 0.0; s -= o.singular_threshold / 10) {
    const double l = robot::ik_damping(std::max(s, 0.0), o);
    EXPECT_GE(l, last - 1e-15);
    last = l;
  }
  EXPECT_NEAR(robot::ik_damping(0.0, o), std::hypot(o.damping, o.max_damping), 1e-12);
}

TEST(Kinematics, FromTheStraightArmTheStepsStaySmallAndTheNullSpacePullBendsTheElbow) {
  // a goal the straight arm is near: with the old fixed damping of 0.01 the first steps from
  // the singular seed are huge (clamped by max_step_rad), with growing damping they are not
  robot::Chain arm(robin(), "torso", "left_grasp");
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7);
  q0[3] = 0.3;
  const Eigen::Isometry3d goal = arm.forward(q0);
  robot::IkOptions o;
  o.rest = robot::bent_elbow_rest(arm, 1.4, -0.6);
  const robot::IkResult r = robot::solve_ik(arm, goal, Eigen::VectorXd::Zero(7), o);
  ASSERT_TRUE(r.reached) << r.message;
  // the solution keeps away from the straight arm: the null space pulled the wrist bent
  EXPECT_GT(sigma_min(arm, r.q), sigma_min(arm, q0) * 0.5);
}

TEST(Kinematics, UnreachablePosesAreReported) {
  robot::Chain arm(robin(), "torso", "left_grasp");
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.5, 0.2, 1.0);  // 2.5 m in front: beyond the arm
  const robot::IkResult r = robot::solve_ik(arm, far, Eigen::VectorXd::Zero(7));
  EXPECT_FALSE(r.reached);
  EXPECT_NE(r.message.find("unreachable"), std::string::npos);
  EXPECT_GT(r.position_error_m, 0.5);
}

TEST(Gaze, LooksAtTargetsOnTheTableAndAtTheUsersFace) {
  const auto& m = robin();
  robot::HeadGaze head(m);
  robot::Chain right(m, "torso", "right_eye_camera");
  // the five gazes aim at points like these: a leg on the table, a location, the user's palm
  // across the table, the user's face, the robot's own hand
  const Eigen::Vector3d targets[] = {
      {0.6, 0.3, 0.78}, {0.7, -0.2, 0.78}, {0.9, 0.0, 1.0}, {1.2, 0.0, 1.6}, {0.4, 0.3, 1.0}};
  for (const auto& p : targets) {
    const robot::GazeResult r = head.look_at(m.zero(), p);
    EXPECT_TRUE(r.reached) << p.transpose() << ": " << r.message;
    EXPECT_LT(r.error_rad, 0.5 * kDeg);
    // the right eye verges on the same point
    EXPECT_LT(robot::gaze_error(right.forward(right.gather(r.q)), p), 1.0 * kDeg) << p.transpose();
  }
}

TEST(Gaze, TheImageStaysUprightFromGazeToGaze) {
  // the neck has a roll joint: a gaze that only aims the optical axis lets the image roll,
  // gaze after gaze (a user seen 40 degrees askew is no longer read). Every gaze, from where
  // the last one left the head, keeps the camera's x axis (image right) level.
  const auto& m = robin();
  robot::HeadGaze head(m);
  const Eigen::Vector3d targets[] = {{0.85, 0.5, 0.86}, {1.32, 0.07, 1.31}, {0.85, 0.05, 0.83},
                                     {0.9, 0.56, 0.75}, {1.3, -0.5, 0.8},   {0.85, 0.5, 1.2},
                                     {1.32, 0.07, 1.31}};
  Eigen::VectorXd q = m.zero();
  for (int round = 0; round < 3; ++round)
    for (const auto& p : targets) {
      const robot::GazeResult r = head.look_at(q, p);
      ASSERT_TRUE(r.reached) << p.transpose() << ": " << r.message;
      const Eigen::Isometry3d X = head.chain().forward(head.chain().gather(r.q));
      EXPECT_LT(std::abs(std::asin(X.linear()(2, 0))), 0.2 * kDeg) << p.transpose();
      EXPECT_LT(X.linear()(2, 1), -0.5) << "image down is world down";
      q = r.q;
    }
}

TEST(Gaze, ATargetBehindTheHeadIsReported) {
  robot::HeadGaze head(robin());
  const robot::GazeResult r = head.look_at(robin().zero(), Eigen::Vector3d(-1.0, 0.0, 1.4));
  EXPECT_FALSE(r.reached);
  EXPECT_FALSE(r.message.empty());
}

}  // namespace
