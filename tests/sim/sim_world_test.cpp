// The Bullet world (src/sim): the scene at rest, grasps that hold, knocked legs, snapshots.
#include "sim/sim_world.h"

#include <gtest/gtest.h>

#include "physical/physical_world.h"
#include "robot/robot_model.h"

namespace {

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

TEST(SimWorld, LegsRestOnTheRack) {
  sim::SceneSpec scene;
  sim::SimWorld w(robin(), scene, PILSIM_SOURCE_DIR);
  // the physical world puts the arms at rest above the table
  physical::PhysicalWorld pw(task::TableAssembly(task::TaskVocabulary::paper(), {3, 4, 2}), w);
  for (int s = 0; s < 240; ++s) w.step();
  for (int i = 0; i < w.num_legs(); ++i) {
    const Eigen::Vector3d d = w.leg_pose(i).translation() - scene.leg_rest_pose(i).translation();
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
