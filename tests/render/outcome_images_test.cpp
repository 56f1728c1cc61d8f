// The pictures of docs/physical.md (issue 14): a leg held over the user's palm for the
// handover, and a leg that was let go beside the palm and lies on the table. The test checks
// what they show (the leg in view, where the physics put it); with PILSIM_DOC_IMAGES=DIR it
// also writes them: PILSIM_DOC_IMAGES=docs/images build/test_render --gtest_filter=Outcome*
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "perception/scene_view.h"
#include "physical/physical_world.h"
#include "render/context.h"
#include "render/image_io.h"
#include "robot/robot_model.h"

namespace {

namespace fs = std::filesystem;

const task::TaskVocabulary kTV = task::TaskVocabulary::paper();
int A(const char* n) { return kTV.vocab().find_action(n); }

int pixels_of(const render::Frame& f, const std::string& name) {
  int n = 0;
  for (int r = 0; r < f.ids.rows; ++r)
    for (int c = 0; c < f.ids.cols; ++c)
      if (const int id = f.ids.at<int32_t>(r, c); id > 0 && f.names[id - 1] == name) ++n;
  return n;
}

TEST(OutcomeImages, AHandoverOverThePalmAndALegThatFellBesideIt) {
  const auto context = render::HeadlessContext::create();
  render::Renderer renderer(PILSIM_SOURCE_DIR);
  const robot::RobotModel model =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  sim::SceneSpec scene;
  sim::SimWorld sim(model, scene, PILSIM_SOURCE_DIR);
  physical::PhysicalWorld world(task::TableAssembly(kTV, {3, 4, 2}), sim);
  // the eyes see the palm 12 cm off, across the leg and away from the rack
  world.set_palm_eyes([&](const Eigen::Vector3d& held, const Eigen::Vector3d&) {
    const Eigen::Vector3d axis = sim.leg_pose(sim.held_leg()).linear().col(2);
    Eigen::Vector3d a = axis.cross(Eigen::Vector3d::UnitZ()).normalized();
    if (a.y() < 0) a = -a;
    return std::optional<Eigen::Vector3d>(held + 0.12 * a);
  });
  for (const char* a : {"object", "close", "human"}) ASSERT_FALSE(world.execute(A(a)).failed) << a;

  // close to the handover, from the side of the table, looking at the palm
  const auto K = render::Intrinsics::from_hfov(640, 480, 50.0);
  const Eigen::Vector3d palm = sim.user_hand().translation();
  const render::Camera cam = render::Camera::look_at(palm + Eigen::Vector3d(0.35, 0.9, 0.45),
                                                      palm + Eigen::Vector3d(-0.05, 0, -0.03), K);
  const render::Frame over = renderer.render(perception::to_bodies(sim.snapshot()), cam);
  EXPECT_GT(pixels_of(over, "leg0"), 500) << "the held leg is in view";
  EXPECT_GT(pixels_of(over, "user_hand"), 500) << "and the palm under it";

  const auto out = world.execute(A("open"));
  ASSERT_TRUE(out.effect.dropped) << out.effect.note;
  const render::Frame fell = renderer.render(perception::to_bodies(sim.snapshot()), cam);
  EXPECT_GT(pixels_of(fell, "leg0"), 500) << "the leg that fell is in view";
  EXPECT_NEAR(sim.leg_pose(0).translation().z(), scene.table_height + scene.leg_radius, 0.01);

  if (const char* dir = std::getenv("PILSIM_DOC_IMAGES")) {
    fs::create_directories(dir);
    render::write_png(over.rgb, (fs::path(dir) / "handover_palm.png").string());
    render::write_png(fell.rgb, (fs::path(dir) / "dropped_leg.png").string());
  }
}

}  // namespace
