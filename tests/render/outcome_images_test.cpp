// The pictures of docs/physical.md (issue 14): a leg held over the user's palm for the
// handover into it, and a leg that was let go beside the palm and lies on the table. The test checks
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

// Robin brings leg 0 to the user's palm, its eyes seeing the palm `off` metres away from
// where it is (across the leg, away from the rack), and renders the scene before and after
// it opens its hand
struct Handover {
  render::Frame before, after;
  task::ActionOutcome open;
  Eigen::Vector3d leg_at;
};

Handover hand_over(render::Renderer& renderer, double off) {
  static const robot::RobotModel model =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  sim::SceneSpec scene;
  sim::SimWorld sim(model, scene, PILSIM_SOURCE_DIR);
  physical::PhysicalWorld world(task::TableAssembly(kTV, {3, 4, 2}), sim);
  world.set_palm_eyes([&](const Eigen::Vector3d& held, const Eigen::Vector3d&) {
    const Eigen::Vector3d axis = sim.leg_pose(sim.held_leg()).linear().col(2);
    Eigen::Vector3d a = axis.cross(Eigen::Vector3d::UnitZ()).normalized();
    if (a.y() < 0) a = -a;
    return std::optional<Eigen::Vector3d>(held + off * a);
  });
  Handover h;
  for (const char* a : {"object", "close", "human"})
    if (world.execute(A(a)).failed) return h;
  // from the table's far corner, a little above the palm
  const auto K = render::Intrinsics::from_hfov(640, 480, 50.0);
  const Eigen::Vector3d palm = sim.user_hand().translation();
  const render::Camera cam = render::Camera::look_at(palm + Eigen::Vector3d(0.55, 0.55, 0.3),
                                                      palm + Eigen::Vector3d(-0.05, 0, 0.0), K);
  h.before = renderer.render(perception::to_bodies(sim.snapshot()), cam);
  // the user's grip is what the test is about: render right after the release, before the
  // user carries the leg away
  h.open = world.execute(A("open"));
  h.after = renderer.render(perception::to_bodies(sim.snapshot()), cam);
  h.leg_at = sim.leg_pose(0).translation();
  return h;
}

TEST(OutcomeImages, AHandoverIntoThePalmAndALegThatFellBesideIt) {
  const auto context = render::HeadlessContext::create();
  render::Renderer renderer(PILSIM_SOURCE_DIR);
  const Handover good = hand_over(renderer, 0.0);
  ASSERT_TRUE(good.open.effect.delivered) << good.open.effect.note;
  EXPECT_GT(pixels_of(good.before, "leg0"), 500) << "the held leg is in view";
  EXPECT_GT(pixels_of(good.before, "user_hand"), 300) << "and the palm under it";

  const Handover bad = hand_over(renderer, 0.12);
  ASSERT_TRUE(bad.open.effect.dropped) << bad.open.effect.note;
  EXPECT_GT(pixels_of(bad.after, "leg0"), 500) << "the leg that fell is in view";
  EXPECT_NEAR(bad.leg_at.z(), sim::SceneSpec{}.table_height + sim::SceneSpec{}.leg_radius, 0.01);

  if (const char* dir = std::getenv("PILSIM_DOC_IMAGES")) {
    fs::create_directories(dir);
    render::write_png(good.before.rgb, (fs::path(dir) / "handover_palm.png").string());
    render::write_png(bad.after.rgb, (fs::path(dir) / "dropped_leg.png").string());
  }
}

}  // namespace
