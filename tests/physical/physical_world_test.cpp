// The physical world (issues 3 and 4): grasps that hold at full speed, legs knocked off the
// table, slips, a 3-table episode that ends with every leg in a socket; motions timed within
// the joint limits, blocked motions, re-planning when the scene changed, the user margin;
// the handover pose from the palm the robot's eyes saw (issue 6).
#include "physical/physical_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "loop/episode.h"
#include "physical/user_clearance.h"
#include "pil/policy.h"
#include "robot/robot_model.h"
#include "support.h"
#include "user/noisy_oracle.h"
#include "user/virtual_user.h"

namespace {

using physical_test::A;
using physical_test::robin;
const task::TaskVocabulary& kTV = physical_test::paper_vocabulary();

struct Rig {
  sim::SceneSpec scene{};
  sim::SimWorld sim{robin(), scene, PILSIM_SOURCE_DIR};
  physical::PhysicalWorld world;
  explicit Rig(physical::PhysicalOptions o = {})
      : world(task::TableAssembly(kTV, {3, 4, 2}), sim, o) {}
};

TEST(PhysicalWorld, AGraspedLegStaysInTheHandThroughFullSpeedMotions) {
  physical::PhysicalOptions o;
  o.speed_scale = 1.0;  // the joints' full speed limits
  Rig r(o);
  ASSERT_FALSE(r.world.execute(A("object")).failed);
  const auto grasp = r.world.execute(A("close"));
  ASSERT_FALSE(grasp.failed) << grasp.message;
  ASSERT_TRUE(grasp.effect.grasped);
  // to the user, to a location, back to the user: the leg must not move in the hand
  const int palm = robin().link("left_sdh_palm");
  for (const char* a : {"human", "location", "human"}) {
    if (std::string(a) == "location") r.world.point_at({task::Target::Kind::location, 1});
    const auto out = r.world.execute(A(a));
    ASSERT_FALSE(out.failed) << a << ": " << out.message;
    const Eigen::Isometry3d want = r.sim.link_pose(palm) * r.sim.held_offset();
    EXPECT_LT((want.translation() - r.sim.leg_pose(0).translation()).norm(), 0.005) << a;
  }
  EXPECT_LT(r.world.max_hold_error(), 0.005) << "worst offset of the held leg during motion";
  EXPECT_EQ(r.world.task().held_leg(), 0);
}

TEST(PhysicalWorld, ALegKnockedOffTheTableIsDetectedAndReported) {
  Rig r;
  // a push sends leg 3 (the last on the rack) off the table, away from the others
  r.sim.push_leg(3, Eigen::Vector3d(0.0, 1.2, 0.4));
  for (int s = 0; s < 480; ++s) r.sim.step();
  ASSERT_LT(r.sim.leg_pose(3).translation().z(), r.scene.table_height - 0.1);
  const auto out = r.world.execute(A("object"));
  EXPECT_NE(out.message.find("leg 3 fell off the table: lost"), std::string::npos) << out.message;
  EXPECT_EQ(r.world.task().legs_lost(), 1);
  EXPECT_EQ(r.world.task().leg(3), task::LegState::lost);
}

TEST(PhysicalWorld, ASlippedLegIsNoticedAndGraspedAgain) {
  Rig r;
  ASSERT_FALSE(r.world.execute(A("object")).failed);
  ASSERT_TRUE(r.world.execute(A("close")).effect.grasped);
  // the grasp gives way: the leg drops back onto the rack
  r.sim.detach_from_robot();
  // the next action finds the slip first, reports it and is not carried out
  const auto out = r.world.execute(A("human"));
  EXPECT_TRUE(out.failed);
  EXPECT_NE(out.message.find("leg 0 slipped"), std::string::npos) << out.message;
  EXPECT_EQ(r.world.task().held_leg(), -1);
  ASSERT_EQ(r.world.task().leg(0), task::LegState::stack) << "it landed within reach";
  // the user asks again: open, reach, grasp
  ASSERT_FALSE(r.world.execute(A("open")).failed);
  r.world.point_at({task::Target::Kind::object, 0});
  const auto reach = r.world.execute(A("object"));
  ASSERT_FALSE(reach.failed) << reach.message;
  const auto again = r.world.execute(A("close"));
  EXPECT_FALSE(again.failed) << again.message;
  EXPECT_TRUE(again.effect.grasped);
}

TEST(PhysicalWorld, AnUnreachableGoalIsRefusedAndNothingChanges) {
  // the user stands too far away: the hand cannot reach the handover pose
  sim::SceneSpec scene;
  scene.user_palm_handover = Eigen::Vector3d(2.2, 0.5, 0.9);
  sim::SimWorld w(robin(), scene, PILSIM_SOURCE_DIR);
  physical::PhysicalWorld world(task::TableAssembly(kTV, {3, 4, 2}), w);
  const std::string before = world.task().describe();
  const auto out = world.execute(A("human"));
  EXPECT_TRUE(out.failed);
  EXPECT_NE(out.message.find("cannot reach"), std::string::npos) << out.message;
  EXPECT_EQ(world.task().describe(), before);
}

TEST(PhysicalEpisode, ThreeTablesEndWithEveryLegInASocket) {
  Rig r;
  user::NoisyOracle oracle({}, kTV.vocab().num_gestures(), pil::Rng::derive(1, "detector"));
  user::VirtualUser person(kTV, {}, pil::Rng::derive(1, "user"));
  pil::RngChooser chooser(pil::Rng::derive(1, "policy"));
  auto policy = pil::make_policy("pil2", kTV.vocab(), chooser, user::paper_meanings(kTV));
  loop::Episode ep(kTV, r.world, oracle, person, *policy, {});
  const loop::EpisodeResult res = ep.run();
  ASSERT_TRUE(res.completed) << res.stop_reason;
  EXPECT_EQ(res.counters.legs_delivered, 12);
  EXPECT_EQ(res.counters.legs_lost, 0);
  // nothing lost: every leg stands in its socket (finished tables set aside with theirs)
  for (int leg = 0; leg < 12; ++leg) {
    const auto [table, socket] = r.world.placements()[leg];
    EXPECT_GE(table, 0) << "leg " << leg;
    const Eigen::Vector3d d =
        r.sim.leg_pose(leg).translation() - r.world.placement_pose(leg).translation();
    EXPECT_LT(d.norm(), 1e-6) << "leg " << leg;
  }
  // NT is measured in simulated time
  EXPECT_GT(res.counters.nt_s, 30.0);
  EXPECT_LE(res.counters.nt_s, r.sim.time());
  // NT splits into the planning (wall clock) and the motions and gazes (simulated time)
  EXPECT_NEAR(res.counters.nt_s, r.world.nt_plan_s() + r.world.nt_exec_s(), 1e-6);
  EXPECT_GT(r.world.nt_plan_s(), 0.0);
  EXPECT_LT(r.world.nt_plan_s(), 0.2 * res.counters.nt_s);
  EXPECT_EQ(r.sim.contacts_robot_user(), 0);
  EXPECT_EQ(r.sim.contacts_robot_table(), 0);
  EXPECT_EQ(r.world.plan_stats().blocked, 0);
  // issue 18: the inverse-dynamics model explains the free motions' joint torques (a leg
  // carried included), far below the collision threshold, so nothing free is taken for a hit
  EXPECT_LT(r.world.max_external_torque_share(), 0.5);
  EXPECT_GT(r.world.max_external_torque_share(), 0.0);
}

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

// the user's hand held up edgewise, a thin wall across the way the arm takes from its rest
// pose to leg 0, halfway between the lifted hand and the pose above the leg (and more than
// the margin from both)
Eigen::Isometry3d in_the_way() {
  Eigen::Isometry3d X = at({0.80, 0.18, 1.02});
  X.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  return X;
}

Eigen::VectorXd left_arm(const sim::SimWorld& /*world*/, const Eigen::VectorXd& q) {
  const robot::Chain arm(robin(), "torso", "left_grasp");
  return arm.gather(q);
}

TEST(PhysicalWorld, ArmMotionsFollowATimedPathWithinTheJointLimits) {
  physical::PhysicalOptions o;
  o.speed_scale = 1.0;  // the joints' full limits
  std::vector<Eigen::VectorXd> q, qd;
  o.on_arm_step = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    q.push_back(a);
    qd.push_back(b);
  };
  Rig r(o);
  // the limits in use: the model's speed limits, full speed within 0.25 s
  const robot::Chain arm(robin(), "torso", "left_grasp");
  const Eigen::VectorXd v = r.world.speed_limits(), a = r.world.acceleration_limits();
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(v[i], arm.limits(i).velocity);
    EXPECT_DOUBLE_EQ(a[i], arm.limits(i).velocity / 0.25);
  }
  // a reach, a grasp, a carry to the user and a handover with the hand taken away
  const Eigen::VectorXd start = left_arm(r.sim, r.sim.targets());
  ASSERT_FALSE(r.world.execute(A("object")).failed);
  ASSERT_FALSE(r.world.execute(A("close")).failed);
  const Eigen::VectorXd grasp = left_arm(r.sim, r.sim.targets());
  const size_t reach_steps = q.size();
  const auto out = r.world.execute(A("human"));
  ASSERT_FALSE(out.failed) << out.message;
  ASSERT_FALSE(r.world.execute(A("open")).failed);
  ASSERT_GT(q.size(), 200u);
  // the reference, step by step: speeds and accelerations within the limits, and the
  // positions move as the speeds say (from rest, to rest)
  const double dt = r.sim.dt();
  Eigen::VectorXd q_prev = start, qd_prev = Eigen::VectorXd::Zero(7);
  for (size_t k = 0; k < q.size(); ++k) {
    for (int i = 0; i < 7; ++i) {
      ASSERT_LE(std::abs(qd[k][i]), v[i] * (1 + 1e-9)) << "step " << k << " joint " << i;
      ASSERT_LE(std::abs(q[k][i] - q_prev[i]), v[i] * dt * (1 + 1e-6)) << "step " << k;
      ASSERT_LE(std::abs(qd[k][i] - qd_prev[i]), a[i] * dt * (1 + 1e-6) + 1e-9)
          << "step " << k << " joint " << i;
    }
    q_prev = q[k];
    qd_prev = qd[k];
  }
  EXPECT_LT(qd.back().norm(), 1e-9) << "at rest at the end";
  // the reach ends exactly at the grasp configuration
  EXPECT_LT((q[reach_steps - 1] - grasp).cwiseAbs().maxCoeff(), 1e-9);
  // the motors kept up with the reference, far below the blocked threshold
  EXPECT_LT(r.world.max_tracking_error(), 0.02);
  EXPECT_EQ(r.world.plan_stats().blocked, 0);
}

TEST(PhysicalWorld, AnObstacleTheChecksDoNotSeeBlocksTheArmWhichStopsAndReportsIt) {
  physical::PhysicalOptions o;
  o.watch_scene = false;  // the obstacle comes after planning and is not looked for
  Rig* rig = nullptr;
  o.after_planning = [&] {
    if (rig && rig->sim.user_hand().translation().x() > 1.0) rig->sim.set_user_hand(in_the_way());
  };
  Rig r(o);
  rig = &r;
  const std::string before = r.world.task().describe();
  const auto out = r.world.execute(A("object"));
  ASSERT_TRUE(out.failed);
  EXPECT_NE(out.message.find("blocked while moving"), std::string::npos) << out.message;
  EXPECT_EQ(r.world.plan_stats().blocked, 1);
  // issue 18: the joint torque sensors felt it (an external torque above a fifth of a joint's
  // rating) before any joint fell 0.05 rad behind: the arm stopped pressing, not stalled
  EXPECT_NE(out.message.find("an external torque of"), std::string::npos) << out.message;
  EXPECT_LT(r.world.max_tracking_error(), 0.05);
  EXPECT_EQ(r.world.task().describe(), before) << "a failed action changes nothing of the task";
  // it ran into the hand and stopped there, touching it
  physical::UserClearance c(robin(), r.scene, PILSIM_SOURCE_DIR, 0.0);
  EXPECT_LT(c.distance(robin().link_poses(r.sim.joint_positions()), r.sim.user_hand(), 1.0), 0.005)
      << out.message;
  // the arm stopped: it holds still where it is, its targets there
  const Eigen::VectorXd held = left_arm(r.sim, r.sim.joint_positions());
  EXPECT_LT((left_arm(r.sim, r.sim.targets()) - held).cwiseAbs().maxCoeff(), 0.02);
  for (int s = 0; s < 120; ++s) r.sim.step();
  EXPECT_LT((left_arm(r.sim, r.sim.joint_positions()) - held).cwiseAbs().maxCoeff(), 0.01);
  // the hand goes away: the next try reaches the leg and grasps it
  r.sim.set_user_hand(at(r.scene.user_hand_rest));
  rig = nullptr;
  const auto again = r.world.execute(A("object"));
  ASSERT_FALSE(again.failed) << again.message;
  EXPECT_TRUE(r.world.execute(A("close")).effect.grasped);
}

// with the torque sensing off, the tracking error still stops the arm (later, pressing harder)
TEST(PhysicalWorld, WithoutTorqueSensingTheTrackingErrorStillStopsTheArm) {
  physical::PhysicalOptions o;
  o.watch_scene = false;
  o.collision_torque_share = 0.0;
  Rig* rig = nullptr;
  o.after_planning = [&] {
    if (rig && rig->sim.user_hand().translation().x() > 1.0) rig->sim.set_user_hand(in_the_way());
  };
  Rig r(o);
  rig = &r;
  const auto out = r.world.execute(A("object"));
  ASSERT_TRUE(out.failed);
  EXPECT_NE(out.message.find("rad off its path"), std::string::npos) << out.message;
  EXPECT_EQ(r.world.max_external_torque_share(), 0.0);
  EXPECT_GT(r.world.max_tracking_error(), 0.05);
}

TEST(PhysicalWorld, TheUsersHandMovedIntoThePathAfterPlanningIsAvoidedByReplanning) {
  physical::PhysicalOptions o;
  Rig* rig = nullptr;
  o.after_planning = [&] {
    if (rig) rig->sim.set_user_hand(in_the_way());
  };
  Rig r(o);
  rig = &r;
  const auto out = r.world.execute(A("object"));
  rig = nullptr;
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_GE(r.world.plan_stats().rechecks, 1);
  EXPECT_GE(r.world.plan_stats().replans, 1);
  EXPECT_EQ(r.world.plan_stats().blocked, 0);
  EXPECT_EQ(r.sim.contacts_robot_user(), 0) << "the new path went round the hand";
  EXPECT_TRUE(r.world.execute(A("close")).effect.grasped) << "and reached the leg";
}

TEST(PhysicalWorld, AGoalTakenAfterPlanningFailsTheActionAndTheArmStops) {
  physical::PhysicalOptions o;
  Rig* rig = nullptr;
  Eigen::Vector3d goal;
  o.after_planning = [&] {
    if (rig) rig->sim.set_user_hand(at(goal));
  };
  Rig r(o);
  // the user's hand where the robot's hand is about to go: just above leg 0
  goal = r.sim.leg_pose(0).translation() + Eigen::Vector3d(0, 0, 0.12);
  rig = &r;
  const std::string before = r.world.task().describe();
  const auto out = r.world.execute(A("object"));
  rig = nullptr;
  ASSERT_TRUE(out.failed);
  EXPECT_NE(out.message.find("the scene changed after planning"), std::string::npos) << out.message;
  EXPECT_EQ(r.world.task().describe(), before);
  EXPECT_EQ(r.sim.contacts_robot_user(), 0);
}

TEST(PhysicalWorld, TheArmKeepsTheUserMarginFromTheUsersHand) {
  // handing over as low as 7 cm above the palm brings the fingers within 2 cm of the hand:
  // refused with a 3 cm margin, done without one
  for (double margin : {0.03, 0.0}) {
    physical::PhysicalOptions o;
    o.handover_height = 0.07;
    o.user_margin_m = margin;
    Rig r(o);
    ASSERT_FALSE(r.world.execute(A("object")).failed);
    ASSERT_TRUE(r.world.execute(A("close")).effect.grasped);
    const auto out = r.world.execute(A("human"));
    EXPECT_EQ(out.failed, margin > 0) << margin << ": " << out.message;
  }
  // the default handover keeps the margin all the way
  Rig r;
  physical::UserClearance c(robin(), r.scene, PILSIM_SOURCE_DIR, 0.0);
  ASSERT_FALSE(r.world.execute(A("object")).failed);
  ASSERT_TRUE(r.world.execute(A("close")).effect.grasped);
  const auto out = r.world.execute(A("human"));
  ASSERT_FALSE(out.failed) << out.message;
  const double d = c.distance(robin().link_poses(r.sim.targets()), r.sim.user_hand(), 1.0);
  EXPECT_GE(d, 0.03);
  EXPECT_LT(d, 0.06) << "close enough to hand the leg over";
  // a configuration too close to the hand is turned down, and says why
  const Eigen::VectorXd q = left_arm(r.sim, r.sim.targets());
  r.sim.set_user_hand(r.sim.user_hand() * at(Eigen::Vector3d(0, 0, 0.015)));
  const auto why = r.world.blocked_at(q, {});
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("of the user's hand"), std::string::npos) << *why;
}

TEST(PhysicalWorld, TheHandoverGoesToThePalmTheEyesSawNotToTheTrueOne) {
  // the user holds its hand 4 cm off the nominal point; the eyes see it 2 cm nearer the
  // robot than it is: the leg is lowered over the palm as seen, and handed over
  const Eigen::Vector3d nominal = sim::SceneSpec{}.user_palm_handover;
  const Eigen::Vector3d truth = nominal + Eigen::Vector3d(0.02, -0.03, 0.01);
  physical::PhysicalOptions o;
  o.user_palm = [&](int) { return truth; };
  Rig r(o);
  std::vector<Eigen::Vector3d> asked_near;
  Eigen::Vector3d bias(-0.02, 0, 0);
  bool blind = false;
  r.world.set_palm_eyes([&](const Eigen::Vector3d& held, const Eigen::Vector3d& expected)
                            -> std::optional<Eigen::Vector3d> {
    asked_near.push_back(expected);
    EXPECT_LT((r.sim.user_hand().translation() - held).norm(), 1e-6) << "the hand is out";
    if (blind) return std::nullopt;
    return held + bias;
  });
  const int grasp = robin().link("left_grasp");
  const Eigen::Vector3d up(0, 0, o.handover_height + o.grasp_depth);
  auto hand_at = [&] { return robin().link_poses(r.sim.targets())[grasp].translation(); };

  ASSERT_FALSE(r.world.execute(A("object")).failed);
  ASSERT_TRUE(r.world.execute(A("close")).effect.grasped);
  auto out = r.world.execute(A("human"));
  ASSERT_FALSE(out.failed) << out.message;
  ASSERT_EQ(asked_near.size(), 1u);
  EXPECT_LT((asked_near[0] - nominal).norm(), 1e-12) << "the first look: the nominal point";
  EXPECT_LT((hand_at() - (truth + bias + up)).norm(), 0.003) << "over the seen palm";
  EXPECT_GT((hand_at() - (truth + up)).norm(), 0.015) << "not over the true one";
  EXPECT_EQ(r.world.handover_stats().palms_seen, 1);
  EXPECT_NEAR(r.world.handover_stats().palm_error_max_m, 0.02, 1e-9);
  EXPECT_LT((r.world.handover_point() - (truth + bias)).norm(), 1e-12);
  out = r.world.execute(A("open"));
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_TRUE(out.effect.delivered);
  EXPECT_EQ(r.world.task().leg(0), task::LegState::delivered);

  // the next handover: the robot looks where it saw the palm last; seen 30 cm off, the
  // sighting is not taken; not seen at all, the leg goes where the robot expected the palm
  for (const bool no_eyes : {false, true}) {
    blind = no_eyes;
    bias = Eigen::Vector3d(0, 0.3, 0);
    ASSERT_FALSE(r.world.execute(A("object")).failed);
    ASSERT_TRUE(r.world.execute(A("close")).effect.grasped);
    out = r.world.execute(A("human"));
    ASSERT_FALSE(out.failed) << out.message;
    EXPECT_LT((asked_near.back() - (truth + Eigen::Vector3d(-0.02, 0, 0))).norm(), 1e-12);
    EXPECT_NE(out.effect.note.find(no_eyes ? "not seen" : "too far"), std::string::npos)
        << out.effect.note;
    EXPECT_LT((hand_at() - (truth + Eigen::Vector3d(-0.02, 0, 0) + up)).norm(), 0.003);
    ASSERT_TRUE(r.world.execute(A("open")).effect.delivered);
  }
  EXPECT_EQ(r.world.handover_stats().handovers, 3);
  EXPECT_EQ(r.world.handover_stats().palms_seen, 1);
  EXPECT_EQ(r.world.handover_stats().palms_missed, 2);
  EXPECT_EQ(r.sim.contacts_robot_user(), 0);
}

}  // namespace
