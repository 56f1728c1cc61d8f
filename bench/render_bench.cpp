// The renderer's frame rate: the default scene at the start of an episode, 640x480, one pass
// filling RGB + linear depth + instance ids, read back into OpenCV matrices. Reports frames
// per second and the driver (llvmpipe on a machine without a GPU). The still scene's frames
// reuse their shadow map (issue 16); the *Moving variants draw it every frame.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "perception/scene_view.h"
#include "physical/physical_world.h"
#include "render/context.h"
#include "render/renderer.h"
#include "robot/robot_model.h"
#include "sim/sim_world.h"
#include "task/table_assembly.h"
#include "task/task_vocabulary.h"

namespace {

// moving: Robin's left forearm turns a little every frame, so the shadow map is drawn every
// time (a still scene reuses it: issue 16); geometry: depth and ids only (the self-filter)
void render_frames(benchmark::State& st, bool head, bool moving = false,
                   render::Shading shading = render::Shading::lit) {
  auto context = render::HeadlessContext::create();
  st.SetLabel(context->renderer());
  const robot::RobotModel model =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  sim::SceneSpec spec;
  sim::SimWorld sim(model, spec, PILSIM_SOURCE_DIR);
  physical::PhysicalWorld world(
      task::TableAssembly(task::TaskVocabulary::paper(), task::TaskLayout{}), sim, {});
  render::Renderer renderer(PILSIM_SOURCE_DIR);
  const auto K = render::Intrinsics::from_hfov(640, 480, 65.0);
  auto bodies = perception::to_bodies(sim.snapshot());
  const render::Camera cam = head ? perception::head_camera(sim, K) : perception::overview_camera(K);
  renderer.render(bodies, cam, shading);  // meshes uploaded once, outside the timing
  auto forearm = std::find_if(bodies.begin(), bodies.end(),
                              [](const render::Body& b) { return b.name == "left_link5"; });
  long n = 0;
  for (auto _ : st) {
    if (moving && forearm != bodies.end())
      forearm->X_WB.rotate(Eigen::AngleAxisd((++n % 2 ? 1 : -1) * 0.01, Eigen::Vector3d::UnitZ()));
    render::Frame f = renderer.render(bodies, cam, shading);
    benchmark::DoNotOptimize(f.ids.data);
  }
  st.counters["shadow_passes"] = renderer.shadow_passes();
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()),
                                          benchmark::Counter::kIsRate);
  st.counters["bodies"] = static_cast<double>(bodies.size());
}

void BM_RenderOverview640x480(benchmark::State& st) { render_frames(st, false); }
void BM_RenderHead640x480(benchmark::State& st) { render_frames(st, true); }
BENCHMARK(BM_RenderOverview640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderHead640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_RenderHead640x480Moving(benchmark::State& st) { render_frames(st, true, true); }
void BM_RenderOverview640x480Moving(benchmark::State& st) { render_frames(st, false, true); }
void BM_RenderHeadGeometry640x480(benchmark::State& st) {
  render_frames(st, true, true, render::Shading::geometry);
}
BENCHMARK(BM_RenderHead640x480Moving)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderOverview640x480Moving)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderHeadGeometry640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
