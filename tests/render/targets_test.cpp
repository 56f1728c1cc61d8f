// The renderer's offscreen images and shadow maps kept by size (issue 16, src/render/
// targets.h): the viewer draws a reduced image with a coarser shadow map while its view moves
// and the full one once it rests, so a renderer that alternates between two sizes allocates
// each once, and a shadow map of an unchanged scene is drawn once per size, not at every
// change back. A colour-only image (the viewer's, only blitted) is the lit image's colour.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>

#include "perception/scene_view.h"
#include "physical/physical_world.h"
#include "render/context.h"
#include "render/renderer.h"
#include "robot/robot_model.h"
#include "sim/sim_world.h"
#include "task/table_assembly.h"
#include "task/task_vocabulary.h"

namespace {

struct Scene {
  robot::RobotModel model =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  sim::SceneSpec spec;
  sim::SimWorld sim{model, spec, PILSIM_SOURCE_DIR};
  physical::PhysicalWorld world{
      task::TableAssembly(task::TaskVocabulary::paper(), task::TaskLayout{}), sim, {}};
  std::vector<render::Body> bodies = perception::to_bodies(sim.snapshot());
};

render::Camera overview(int w, int h) {
  return perception::overview_camera(render::Intrinsics::from_hfov(w, h, 65.0));
}

double differing(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::countNonZero(d.reshape(1));
}

TEST(RendererTargets, TwoSizesInTurnAreEachAllocatedOnce) {
  const auto ctx = render::HeadlessContext::create();
  Scene s;
  render::Renderer r(PILSIM_SOURCE_DIR);
  EXPECT_EQ(r.drawn_width(), 0);
  const render::Frame full = r.render(s.bodies, overview(320, 240));
  r.options().shadow_map_size = 512;  // the viewer's reduced draw: a coarser map too
  const render::Frame small = r.render(s.bodies, overview(160, 120));
  EXPECT_EQ(small.rgb.cols, 160);
  EXPECT_EQ(r.drawn_width(), 160);
  EXPECT_EQ(r.drawn_height(), 120);
  for (int i = 0; i < 3; ++i) {
    r.options().shadow_map_size = 1024;
    const render::Frame again = r.render(s.bodies, overview(320, 240));
    EXPECT_EQ(differing(again.rgb, full.rgb), 0) << "the kept map and image give the same picture";
    r.options().shadow_map_size = 512;
    EXPECT_EQ(differing(r.render(s.bodies, overview(160, 120)).rgb, small.rgb), 0);
  }
  EXPECT_EQ(r.targets_allocated(), 2);
  EXPECT_EQ(r.shadow_maps_allocated(), 2);
  // nothing moved: each map was drawn once, and reused at every change back
  EXPECT_EQ(r.shadow_passes(), 2);
  EXPECT_EQ(r.shadow_passes_reused(), 6);

  // a caster moves: the map in use is drawn again, and the other one when it is used next
  for (render::Body& b : s.bodies)
    if (b.name == "user_body") b.X_WB.translation().y() += 0.3;
  r.render(s.bodies, overview(160, 120));
  EXPECT_EQ(r.shadow_passes(), 3);
  r.options().shadow_map_size = 1024;
  const render::Frame moved = r.render(s.bodies, overview(320, 240));
  EXPECT_EQ(r.shadow_passes(), 4);
  render::Renderer fresh(PILSIM_SOURCE_DIR);
  EXPECT_EQ(differing(moved.rgb, fresh.render(s.bodies, overview(320, 240)).rgb), 0);

  // only the last two sizes are kept: a third drops the least recently used
  r.render(s.bodies, overview(200, 150));
  EXPECT_EQ(r.targets_allocated(), 3);
  r.render(s.bodies, overview(320, 240));  // still kept
  EXPECT_EQ(r.targets_allocated(), 3);
  r.render(s.bodies, overview(160, 120));  // dropped: made again
  EXPECT_EQ(r.targets_allocated(), 4);
}

TEST(RendererTargets, AColourOnlyImageIsTheLitColour) {
  const auto ctx = render::HeadlessContext::create();
  Scene s;
  render::Renderer all(PILSIM_SOURCE_DIR);
  render::RenderOptions o;
  o.colour_only = true;
  render::Renderer colour(PILSIM_SOURCE_DIR, "", o);
  const render::Frame a = all.render(s.bodies, overview(320, 240));
  const render::Frame c = colour.render(s.bodies, overview(320, 240));
  EXPECT_TRUE(c.depth.empty());
  EXPECT_TRUE(c.ids.empty());
  ASSERT_EQ(c.rgb.size(), a.rgb.size());
  EXPECT_EQ(differing(c.rgb, a.rgb), 0);
  EXPECT_GT(cv::countNonZero(a.ids), a.ids.total() / 2) << "the scene was drawn";
}

// the scene pass draws near bodies first (the rasterizer then skips shading what they hide):
// the order the bodies come in does not change the picture, nor which body a pixel shows
TEST(RendererTargets, TheDrawOrderDoesNotChangeThePicture) {
  const auto ctx = render::HeadlessContext::create();
  Scene s;
  render::Renderer r(PILSIM_SOURCE_DIR);
  const render::Frame f = r.render(s.bodies, overview(320, 240));
  std::vector<render::Body> reversed(s.bodies.rbegin(), s.bodies.rend());
  const render::Frame g = r.render(reversed, overview(320, 240));
  EXPECT_LE(differing(f.rgb, g.rgb), 10);  // coplanar faces may tie on a few pixels
  int same_body = 0;
  for (int v = 0; v < f.ids.rows; ++v)
    for (int u = 0; u < f.ids.cols; ++u) {
      const int i = f.ids.at<int>(v, u), j = g.ids.at<int>(v, u);
      same_body += (i == 0 && j == 0) ||
                   (i > 0 && j > 0 && f.names[i - 1] == g.names[j - 1]);
    }
  EXPECT_GE(same_body, static_cast<int>(f.ids.total()) - 10);
}

}  // namespace
