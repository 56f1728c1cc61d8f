// The Bullet world (src/sim): the scene at rest, grasps that hold, knocked legs, snapshots.
#include "sim/sim_world.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "physical/physical_world.h"
#include "robot/robot_model.h"

namespace {

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

// the default scene as the physical world starts it: the arms at rest above the table, the
// legs on the rack and the shelf
struct Workcell {
  sim::SceneSpec scene;
  sim::SimWorld w{robin(), scene, PILSIM_SOURCE_DIR};
  physical::PhysicalWorld pw{task::TableAssembly(task::TaskVocabulary::paper(), {3, 4, 2}), w};
};

// the joint targets with the left arm held out sideways, elbow and wrist bent, touching
// nothing (the right arm and the head as they are)
Eigen::VectorXd left_arm_held_out(Eigen::VectorXd q) {
  const double pose[7] = {0.4, -1.1, 0.3, 0.9, 0.2, -0.6, 0.0};
  for (int a = 0; a < 7; ++a) q[robin().dof_of("left_a" + std::to_string(a + 1))] = pose[a];
  return q;
}

TEST(SimWorld, LegsRestOnTheRack) {
  Workcell c;
  auto& w = c.w;
  for (int s = 0; s < 240; ++s) w.step();
  for (int i = 0; i < w.num_legs(); ++i) {
    const Eigen::Vector3d d = w.leg_pose(i).translation() - c.scene.leg_rest_pose(i).translation();
    EXPECT_LT(d.norm(), 0.003) << "leg " << i << " moved " << d.transpose();
  }
}

}  // namespace

namespace {

// every joint of the head follows its motor: a gaze to the side turns the neck and the eyes
// (the palm gaze of pil-spec.md looks 20 degrees to the left and down)
TEST(SimWorld, HeadJointsFollowTheirTargets) {
  sim::SceneSpec scene;
  sim::SimWorld w(robin(), scene, PILSIM_SOURCE_DIR);
  Eigen::VectorXd q = robin().zero();
  const char* dofs[] = {"neck_yaw", "neck_roll", "neck_pitch_lower", "eyes_tilt", "left_eye_pan",
                        "right_eye_pan"};
  for (const char* d : dofs) q[robin().dof_of(d)] = 0.2;
  w.set_targets(q, robin().zero());
  for (int s = 0; s < 480; ++s) w.step();
  const Eigen::VectorXd now = w.joint_positions();
  for (const char* d : dofs) EXPECT_NEAR(now[robin().dof_of(d)], 0.2, 0.01) << d;
  for (const char* d : dofs) {
    sim::SimWorld w1(robin(), scene, PILSIM_SOURCE_DIR);
    Eigen::VectorXd q1 = robin().zero();
    q1[robin().dof_of(d)] = 0.2;
    w1.set_targets(q1, robin().zero());
    for (int s = 0; s < 480; ++s) w1.step();
    EXPECT_NEAR(w1.joint_positions()[robin().dof_of(d)], 0.2, 0.01) << d << " alone";
  }
}

}  // namespace

namespace {

// issue 18, item 3: motors capped at the URDF's effort per joint (it was 250 N m for all)
TEST(SimWorld, EachMotorIsCappedAtItsJointsUrdfEffort) {
  sim::SceneSpec scene;
  sim::SimWorld w(robin(), scene, PILSIM_SOURCE_DIR);
  const auto& m = robin();
  EXPECT_NEAR(w.motor_max_torque(m.dof_of("left_a1")), 176.0, 1e-4);
  EXPECT_NEAR(w.motor_max_torque(m.dof_of("left_a4")), 100.0, 1e-4);
  EXPECT_NEAR(w.motor_max_torque(m.dof_of("left_a6")), 38.0, 1e-4);
  EXPECT_NEAR(w.motor_max_torque(m.dof_of("left_sdh_f1_proximal_joint")), 5.0, 1e-4);
  EXPECT_NEAR(w.motor_max_torque(m.dof_of("left_eye_pan")), 1.0, 1e-4);
  for (int d = 0; d < m.num_dofs(); ++d)
    EXPECT_NEAR(w.motor_max_torque(d), m.dof(d).effort, 1e-4) << m.dof(d).name;
}

// issue 18, item 4: Bullet's links carry the URDF's centres of mass and inertias, so the
// torques that hold the arm still are the ones the URDF's masses give (the LWR's joint
// torque sensors read them; PhysicalWorld's collision detection subtracts them). With the
// centres of mass on the joints, as before, A2 held about half the weight's moment
TEST(SimWorld, TheMotorsHoldTheArmWithTheTorquesOfTheUrdfsCentresOfMass) {
  Workcell c;
  auto& w = c.w;
  const auto& m = robin();
  // the right arm and the head at their rest, the left arm held out
  const Eigen::VectorXd q = left_arm_held_out(w.targets());
  ASSERT_FALSE(w.collision_at(q).has_value()) << *w.collision_at(q);
  w.reset_joints(q);
  for (int s = 0; s < 240; ++s) w.step();
  const Eigen::VectorXd held = w.motor_torques();
  const Eigen::VectorXd want = m.gravity_torques(w.joint_positions(), {0, 0, -9.81});
  double largest = 0.0;
  for (int a = 1; a <= 7; ++a) {
    const int d = m.dof_of("left_a" + std::to_string(a));
    largest = std::max(largest, std::abs(want[d]));
    EXPECT_NEAR(held[d], want[d], 0.3 + 0.02 * std::abs(want[d])) << "A" << a;
  }
  // the shoulder carries the weight of arm and hand: tens of newton metres
  EXPECT_GT(largest, 20.0);
}

// issue 16: the links on fixed joints are merged into their parents' Bullet bodies (the
// SDH-2's palm and finger base into link 7), whose frames turn onto the merged body's principal
// axes. A wrist swung fast, so that inertia and not gravity makes most of the torque, needs
// what the URDF's masses, centres and inertias give, joint by joint
TEST(SimWorld, AFastWristNeedsTheTorquesOfTheUrdfsInertias) {
  Workcell c;
  auto& w = c.w;
  const auto& m = robin();
  const Eigen::VectorXd q0 = left_arm_held_out(w.targets());
  w.reset_joints(q0);
  const int a5 = m.dof_of("left_a5"), a6 = m.dof_of("left_a6"), a7 = m.dof_of("left_a7");
  const double wt = 2.0 * M_PI * 1.5, amp = 0.5;
  Eigen::VectorXd q = q0, qd = m.zero(), qdd = m.zero();
  double worst = 0.0, largest_dynamic = 0.0;
  for (int s = 0; s < 480; ++s) {
    const double t = (s + 1) * w.dt();
    for (int d : {a5, a6, a7}) {
      q[d] = q0[d] + amp * std::sin(wt * t);
      qd[d] = amp * wt * std::cos(wt * t);
      qdd[d] = -amp * wt * wt * std::sin(wt * t);
    }
    w.set_targets(q, qd);
    w.step();
    if (s < 240) continue;  // past the start's transient
    const Eigen::VectorXd tau = w.motor_torques();
    const Eigen::VectorXd want = m.inverse_dynamics(w.joint_positions(), qd, qdd, {0, 0, -9.81});
    const Eigen::VectorXd still = m.gravity_torques(w.joint_positions(), {0, 0, -9.81});
    for (int d : {a5, a6, a7}) {
      worst = std::max(worst, std::abs(tau[d] - want[d]) - 0.05 * std::abs(want[d]));
      largest_dynamic = std::max(largest_dynamic, std::abs(want[d] - still[d]));
    }
  }
  // inertia matters here: the swing's own torque (2.7 N m at A6) is ten times the tolerance
  // below; and the motors apply what the model says within 0.25 N m and 5 % (0.16 N m
  // measured, the arm's lag behind the swing's reference)
  EXPECT_GT(largest_dynamic, 2.0);
  EXPECT_LT(worst, 0.25);
}

// issue 18, item 3: the grasp holds what friction and grip force hold (tens of newtons, it
// was a 4.8 kN weld): a leg jerked hard slips in the hand, a gentle push does not
TEST(SimWorld, AHeldLegSlipsWhenJerkedHarderThanTheGripHolds) {
  for (double impulse : {0.02, 2.0}) {
    Workcell c;
    auto& w = c.w;
    const int palm = robin().link("left_sdh_palm");
    // put leg 0 in the hand where the grasp would hold it, lying level (as grasped from the
    // rack), clear of the rack below, and hold it there
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = w.link_pose(robin().link("left_grasp")).translation();
    X.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
    w.place_leg(0, X);
    w.attach_to_robot(0, palm);
    const Eigen::Isometry3d held = w.held_offset();
    for (int s = 0; s < 60; ++s) w.step();
    const auto offset = [&]() -> Eigen::Vector3d {
      const Eigen::Isometry3d X_PL = w.link_pose(palm).inverse() * w.leg_pose(0);
      return X_PL.translation() - held.translation();
    };
    EXPECT_LT(offset().norm(), 0.005) << "the grasp holds the leg's weight";
    // 2 N s in one 1/240 s step is 480 N, far past the grip's 40 N; 0.02 N s is 4.8 N
    w.push_leg(0, Eigen::Vector3d(0, 0, impulse));
    for (int s = 0; s < 30; ++s) w.step();
    if (impulse > 1.0) {
      EXPECT_GT(offset().norm(), 0.01) << "a jerk past the grip slips";
      EXPECT_GT(w.grip_slips(), 0);
      EXPECT_LT((w.held_offset().translation() -
                 (w.link_pose(palm).inverse() * w.leg_pose(0)).translation())
                    .norm(),
                0.005)
          << "and the grip holds it where it slid to";
    } else {
      EXPECT_LT(offset().norm(), 0.005) << "a gentle push does not";
      EXPECT_EQ(w.grip_slips(), 0);
    }
  }
}

}  // namespace

namespace {

// issue 16: what has come to rest sleeps, and sleeping must not freeze anything that is
// asked to move: a branch of Robin left at rest for 3 s follows a new target, a leg asleep on
// the rack moves when pushed, and the leg the hand grasped after the rest moves with the arm
TEST(SimWorld, WhatSleptAtRestMovesAgainWhenAskedOrTouched) {
  Workcell c;
  auto& w = c.w;
  auto& pw = c.pw;
  for (int s = 0; s < 3 * 240; ++s) w.step();  // > 2 s: the legs and the branches sleep
  // the right arm (it stands still in every episode) and the head, after their rest
  Eigen::VectorXd q = w.targets();
  const int a1 = robin().dof_of("right_a1"), yaw = robin().dof_of("neck_yaw");
  q[a1] += 0.2;
  q[yaw] += 0.2;
  w.set_targets(q, Eigen::VectorXd::Zero(q.size()));
  for (int s = 0; s < 240; ++s) w.step();
  EXPECT_NEAR(w.joint_positions()[a1], q[a1], 0.01) << "the right arm woke and followed";
  EXPECT_NEAR(w.joint_positions()[yaw], q[yaw], 0.01) << "the head woke and followed";
  // a leg asleep on the rack, knocked up off it at 1 m/s: it rises ~5 cm and falls back
  const double z0 = w.leg_pose(3).translation().z();
  w.push_leg(3, Eigen::Vector3d(0, 0, 0.3));
  double top = z0;
  for (int s = 0; s < 60; ++s) {
    w.step();
    top = std::max(top, w.leg_pose(3).translation().z());
  }
  EXPECT_GT(top - z0, 0.03) << "the pushed leg flew";
  // the arm grasps leg 0 after all this rest and lifts it
  const task::TaskVocabulary tv = task::TaskVocabulary::paper();
  ASSERT_FALSE(pw.execute(tv.vocab().find_action("object")).failed);
  ASSERT_TRUE(pw.execute(tv.vocab().find_action("close")).effect.grasped);
  const Eigen::Vector3d grasped = w.leg_pose(0).translation();
  ASSERT_FALSE(pw.execute(tv.vocab().find_action("human")).failed);
  EXPECT_GT((w.leg_pose(0).translation() - grasped).norm(), 0.1) << "the held leg went along";
  const Eigen::Isometry3d want = w.link_pose(robin().link("left_sdh_palm")) * w.held_offset();
  EXPECT_LT((want.translation() - w.leg_pose(0).translation()).norm(), 0.005);
}

// issue 16: the massless leaf frames are no Bullet links: their poses are their parent's
// times the fixed joint, and agree with the model's forward kinematics
TEST(SimWorld, LeafFramesFollowTheirParents) {
  Workcell c;
  auto& w = c.w;
  for (int s = 0; s < 120; ++s) w.step();
  const auto X = robin().link_poses(w.joint_positions());
  for (const char* frame : {"left_grasp", "left_sdh_f1_tip", "left_eye_camera", "right_eye_camera"}) {
    const int l = robin().link(frame);
    EXPECT_LT((w.link_pose(l).translation() - X[l].translation()).norm(), 1e-5) << frame;
    EXPECT_LT((w.link_pose(l).linear() - X[l].linear()).norm(), 1e-5) << frame;
  }
}

}  // namespace

namespace {

// issue 18, item 1, in the physics: the acting arm driven straight into Robin's own body (no
// planner to stop it) is stopped by it, as a real arm is; it passed through before
TEST(SimWorld, TheLeftArmDrivenIntoRobinsBodyIsStoppedByIt) {
  Workcell c;
  auto& w = c.w;
  const Eigen::VectorXd rest = w.targets();
  ASSERT_FALSE(w.collision_at(rest).has_value());
  // the nearest single-joint turn from the rest that puts the arm into the torso, neck or
  // head, and 0.3 rad further on
  const auto& m = robin();
  Eigen::VectorXd inside;
  std::string what;
  for (double d = 0.05; d <= 3.0 && what.empty(); d += 0.05)
    for (const char* joint : {"left_a1", "left_a2", "left_a4", "left_a6"})
      for (double sign : {1.0, -1.0}) {
        Eigen::VectorXd q = rest;
        const int dof = m.dof_of(joint);
        q[dof] = m.dof(dof).limits.clamp(q[dof] + sign * d);
        const auto hit = w.collision_at(q);
        if (what.empty() && hit &&
            (hit->find("torso") != std::string::npos || hit->find("neck") != std::string::npos ||
             hit->find("head") != std::string::npos)) {
          what = *hit;
          q[dof] = m.dof(dof).limits.clamp(q[dof] + sign * 0.3);
          inside = q;
        }
      }
  ASSERT_FALSE(what.empty()) << "no turn folds the arm into Robin's body";
  SCOPED_TRACE(what);
  // driven there in 2 s, then held at the target for 1 s
  const Eigen::VectorXd v = (inside - rest) / 2.0;
  for (int s = 1; s <= 3 * 240; ++s) {
    const double t = std::min(1.0, s / 480.0);
    w.set_targets(rest + t * (inside - rest), s <= 480 ? v : Eigen::VectorXd(m.zero()));
    w.step();
  }
  EXPECT_GT(w.contacts_robot_self(), 0);
  // it stopped at the body: far from its target, not inside the body beyond the contact
  EXPECT_GT((w.joint_positions() - inside).cwiseAbs().maxCoeff(), 0.1);
  const auto now = w.collision_at(w.joint_positions());
  EXPECT_FALSE(now && (now->find("torso") != std::string::npos ||
                       now->find("neck") != std::string::npos ||
                       now->find("head") != std::string::npos))
      << *now;
}

}  // namespace
