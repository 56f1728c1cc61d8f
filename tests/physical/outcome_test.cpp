// The simulation decides (issue 14): a leg the hand lets go is Bullet's. Handed over near the
// palm the user's hand closes on it; aimed far from the palm it falls, lies on the table and
// is grasped again where it lies; put down at a location it counts only where it comes to
// rest; faults on purpose (a knocked leg, a palm that moves away) end with every leg
// accounted for; obstacles on the table make the planner search.
#include <gtest/gtest.h>

#include <cmath>

#include "physical/physical_world.h"
#include "robot/robot_model.h"
#include "support.h"

namespace {

using physical_test::A;
using physical_test::robin;
const task::TaskVocabulary& kTV = physical_test::paper_vocabulary();

struct Rig {
  sim::SceneSpec scene;
  sim::SimWorld sim;
  physical::PhysicalWorld world;
  explicit Rig(physical::PhysicalOptions o = {}, sim::SceneSpec s = {})
      : scene(s), sim(robin(), scene, PILSIM_SOURCE_DIR),
        world(task::TableAssembly(kTV, {3, 4, 2}), sim, o) {}
  // grasps leg `leg` (pointed at) and brings it to the user's palm
  void fetch_and_bring(int leg) {
    world.point_at({task::Target::Kind::object, leg});
    const auto reach = world.execute(A("object"));
    ASSERT_FALSE(reach.failed) << reach.message;
    const auto grasp = world.execute(A("close"));
    ASSERT_FALSE(grasp.failed) << grasp.message;
    ASSERT_TRUE(grasp.effect.grasped);
    const auto bring = world.execute(A("human"));
    ASSERT_FALSE(bring.failed) << bring.message;
  }
};

// a horizontal direction across the held leg (a handover error along the leg would still
// leave the leg lying over the palm)
// (the one away from Robin's rack, so that the leg falls onto the bare table)
Eigen::Vector3d across(const sim::SimWorld& w) {
  const Eigen::Vector3d axis = w.leg_pose(w.held_leg()).linear().col(2);
  const Eigen::Vector3d a = axis.cross(Eigen::Vector3d::UnitZ()).normalized();
  return a.y() >= 0 ? a : Eigen::Vector3d(-a);
}

TEST(Outcome, AHandoverAimedAtThePalmIsTakenByTheUsersHand) {
  // section 2.1: the robot delivers the leg into the user's palm; here the palm is where the
  // robot's eyes saw it, and the user's hand closes on the leg once it lies on the palm
  Rig r;
  r.world.set_palm_eyes([](const Eigen::Vector3d& held, const Eigen::Vector3d&) {
    return std::optional<Eigen::Vector3d>(held);
  });
  r.fetch_and_bring(0);
  int carried_during_open = -1;
  const auto out = r.world.execute(A("open"));
  carried_during_open = r.world.placements()[0].first;
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_TRUE(out.effect.delivered) << out.effect.note;
  EXPECT_FALSE(out.effect.dropped);
  EXPECT_EQ(r.world.task().leg(0), task::LegState::delivered);
  EXPECT_EQ(carried_during_open, 0) << "the user stood it in the first table's socket";
  EXPECT_EQ(r.world.outcome_stats().handovers_failed, 0);
  EXPECT_EQ(r.world.outcome_stats().legs_dropped, 0);
  EXPECT_EQ(r.sim.contacts_robot_user(), 0);
}

TEST(Outcome, AHandoverAimedFarFromThePalmFallsAndTheLegIsGraspedAgainWhereItLies) {
  // the eyes see the palm 12 cm off across the leg (within the 15 cm the robot accepts): the
  // leg is let go beside the palm, falls onto the table and is a leg to fetch again
  Rig r;
  Rig* rig = &r;
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  bool off = true;
  r.world.set_palm_eyes([&](const Eigen::Vector3d& held, const Eigen::Vector3d&) {
    if (off) bias = 0.12 * across(rig->sim);
    return std::optional<Eigen::Vector3d>(held + (off ? bias : Eigen::Vector3d::Zero()));
  });
  r.fetch_and_bring(0);
  const Eigen::Vector3d palm = r.sim.user_hand().translation();
  const auto out = r.world.execute(A("open"));
  ASSERT_FALSE(out.failed) << out.message;
  EXPECT_FALSE(out.effect.delivered) << out.effect.note;
  EXPECT_TRUE(out.effect.dropped);
  EXPECT_NE(out.effect.note.find("handover failed"), std::string::npos) << out.effect.note;
  EXPECT_NE(out.effect.note.find("fell onto the table"), std::string::npos) << out.effect.note;
  EXPECT_EQ(r.world.task().leg(0), task::LegState::stack) << "a leg again";
  EXPECT_EQ(r.world.task().legs_delivered(), 0);
  EXPECT_EQ(r.world.outcome_stats().handovers_failed, 1);
  EXPECT_EQ(r.world.outcome_stats().legs_dropped, 1);
  // it lies on the table, away from the palm, not in a socket
  const Eigen::Vector3d p = r.sim.leg_pose(0).translation();
  EXPECT_NEAR(p.z(), r.scene.table_height + r.scene.leg_radius, 0.01);
  EXPECT_GT((p - palm).head<2>().norm(), 0.06);
  EXPECT_EQ(r.world.placements()[0].first, -1);

  // the user points at it again: Robin grasps it where it lies and hands it over at the palm
  off = false;
  r.fetch_and_bring(0);
  EXPECT_EQ(r.world.outcome_stats().legs_regrasped, 1);
  const auto again = r.world.execute(A("open"));
  ASSERT_FALSE(again.failed) << again.message;
  EXPECT_TRUE(again.effect.delivered) << again.effect.note;
  EXPECT_EQ(r.world.task().leg(0), task::LegState::delivered);
  EXPECT_EQ(r.sim.contacts_robot_user(), 0);
}

// A palm seen 12 cm off once, and not seen at the next handover: the robot does not hand
// over where it saw it last (the leg would fall there again, at every try: seed 2's camera
// run once failed 490 handovers so), but where the user holds the hand out, and it is taken
TEST(Outcome, AfterAFailedHandoverThePalmLastSeenIsNotTrustedAgain) {
  Rig r;
  Rig* rig = &r;
  int looks = 0;
  r.world.set_palm_eyes([&](const Eigen::Vector3d& held, const Eigen::Vector3d&) {
    if (looks++ > 0) return std::optional<Eigen::Vector3d>();  // not seen again
    return std::optional<Eigen::Vector3d>(held + 0.12 * across(rig->sim));
  });
  r.fetch_and_bring(0);
  const auto out = r.world.execute(A("open"));
  ASSERT_FALSE(out.failed) << out.message;
  ASSERT_TRUE(out.effect.dropped) << out.effect.note;
  r.fetch_and_bring(0);
  const auto again = r.world.execute(A("open"));
  ASSERT_FALSE(again.failed) << again.message;
  EXPECT_TRUE(again.effect.delivered) << again.effect.note;
  EXPECT_EQ(looks, 2);
  EXPECT_EQ(r.world.handover_stats().palms_missed, 1);
  EXPECT_EQ(r.world.outcome_stats().handovers_failed, 1);
  EXPECT_EQ(r.world.task().leg(0), task::LegState::delivered);
}

TEST(Outcome, ALegPutDownCountsOnlyWhereItComesToRest) {
  // section 2.1: "place the leg in a location"; placed when at rest within the tolerance
  physical::PhysicalOptions o;
  Rig r(o);
  r.world.point_at({task::Target::Kind::object, 0});
  ASSERT_FALSE(r.world.execute(A("object")).failed);
  ASSERT_TRUE(r.world.execute(A("close")).effect.grasped);
  r.world.point_at({task::Target::Kind::location, 1});
  ASSERT_FALSE(r.world.execute(A("location")).failed);
  const auto put = r.world.execute(A("open"));
  ASSERT_FALSE(put.failed) << put.message;
  EXPECT_TRUE(put.effect.delivered) << put.effect.note;
  EXPECT_EQ(r.world.outcome_stats().placements_failed, 0);

  // the same put-down judged with a 1 mm tolerance: not where it was meant to be, it is a
  // leg on the table again (misplaced), not a delivery
  o.place_tolerance_m = 0.001;
  Rig strict(o);
  strict.world.point_at({task::Target::Kind::object, 0});
  ASSERT_FALSE(strict.world.execute(A("object")).failed);
  ASSERT_TRUE(strict.world.execute(A("close")).effect.grasped);
  strict.world.point_at({task::Target::Kind::location, 1});
  ASSERT_FALSE(strict.world.execute(A("location")).failed);
  const auto missed = strict.world.execute(A("open"));
  EXPECT_FALSE(missed.effect.delivered) << missed.effect.note;
  EXPECT_NE(missed.effect.note.find("placement failed"), std::string::npos) << missed.effect.note;
  EXPECT_EQ(strict.world.task().leg(0), task::LegState::stack);
  EXPECT_EQ(strict.world.outcome_stats().placements_failed, 1);
}

TEST(Outcome, ALegKnockedOffTheRackIsGraspedFromTheTable) {
  // the fault "knock_over_prob" at 1: every leg put out on the rack is knocked off it
  physical::PhysicalOptions o;
  o.faults.knock_over_prob = 1.0;
  o.faults.seed = 7;
  Rig r(o);
  EXPECT_EQ(r.world.outcome_stats().legs_knocked, 4);
  int on_table = 0;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d p = r.sim.leg_pose(leg).translation();
    if (r.world.task().leg(leg) == task::LegState::stack &&
        p.z() < r.scene.table_height + r.scene.rack_height)
      ++on_table;
  }
  ASSERT_GE(on_table, 1) << "off the rack's bars, on the table";
  // the first leg still in play: reached and grasped where it lies
  int leg = 0;
  while (leg < 4 && r.world.task().leg(leg) != task::LegState::stack) ++leg;
  ASSERT_LT(leg, 4);
  r.world.point_at({task::Target::Kind::object, leg});
  const auto reach = r.world.execute(A("object"));
  ASSERT_FALSE(reach.failed) << reach.message;
  const auto grasp = r.world.execute(A("close"));
  ASSERT_FALSE(grasp.failed) << grasp.message;
  EXPECT_TRUE(grasp.effect.grasped);
  EXPECT_EQ(r.world.outcome_stats().legs_regrasped, 1);
  EXPECT_EQ(r.sim.contacts_robot_table(), 0);
}

TEST(Outcome, AnObstacleOnTheTableMakesThePlannerSearchAndTheArmGoesRound) {
  // a bin between the rack and the user's palm: the straight path of the handover is blocked
  sim::SceneSpec s;
  sim::Obstacle bin;
  bin.name = "bin";
  bin.shape = sim::Obstacle::Shape::cylinder;
  bin.size = {0.12, 0.12, 0.3};
  bin.position = {0.62, 0.42, s.table_height + 0.15};
  s.obstacles.push_back(bin);
  Rig r({}, s);
  r.fetch_and_bring(0);
  EXPECT_GT(r.world.plan_stats().searches, 0) << "OMPL searched";
  EXPECT_EQ(r.world.plan_stats().failures, 0);
  EXPECT_TRUE(r.world.execute(A("open")).effect.delivered);
  EXPECT_EQ(r.sim.contacts_robot_table(), 0) << "the bin counts as the work surface";
  EXPECT_EQ(r.sim.contacts_robot_user(), 0);
}

}  // namespace
