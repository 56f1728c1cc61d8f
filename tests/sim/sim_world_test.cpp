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
