// The physical world (issue 3): grasps that hold at full speed, legs knocked off the table,
// slips, and a 3-table episode that ends with every leg in a socket.
#include "physical/physical_world.h"

#include <gtest/gtest.h>

#include "loop/episode.h"
#include "pil/policy.h"
#include "robot/robot_model.h"
#include "user/noisy_oracle.h"
#include "user/virtual_user.h"

namespace {

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

const task::TaskVocabulary kTV = task::TaskVocabulary::paper();
int A(const char* n) { return kTV.vocab().find_action(n); }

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
  EXPECT_NE(out.message.find("leg 3 fell off the table: lost"), std::string::npos)
      << out.message;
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
}

}  // namespace
