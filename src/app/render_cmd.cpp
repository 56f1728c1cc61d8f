#include "app/render_cmd.h"

#include <filesystem>
#include <iostream>

#include "app/factory.h"
#include "app/outputs.h"
#include "perception/scene_view.h"
#include "render/context.h"
#include "render/image_io.h"
#include "render/renderer.h"

namespace app {
namespace fs = std::filesystem;

render::Intrinsics intrinsics(const Scenario& sc) {
  return render::Intrinsics::from_hfov(sc.camera.width, sc.camera.height, sc.camera.hfov_deg);
}

struct ImageDumper::Impl {
  render::Intrinsics K;
  std::string dir;
  std::unique_ptr<render::HeadlessContext> context;
  std::unique_ptr<render::Renderer> renderer;
};

ImageDumper::ImageDumper(const Scenario& sc, std::string dir) : impl_(std::make_unique<Impl>()) {
  impl_->K = intrinsics(sc);
  impl_->dir = std::move(dir);
  impl_->context = render::HeadlessContext::create();
  impl_->renderer = std::make_unique<render::Renderer>(asset_root());
}

ImageDumper::~ImageDumper() = default;

const std::string& ImageDumper::driver() const { return impl_->context->description(); }

void ImageDumper::dump(const sim::SimWorld& world, const std::string& stem) {
  if (frames_ == 0) fs::create_directories(impl_->dir);
  const auto bodies = perception::to_bodies(world.snapshot());
  const std::string base = (fs::path(impl_->dir) / stem).string();
  render::write_frame(impl_->renderer->render(bodies, perception::head_camera(world, impl_->K)),
                      base + "_head");
  render::write_frame(impl_->renderer->render(bodies, perception::overview_camera(impl_->K)),
                      base + "_overview");
  ++frames_;
}

int cmd_render(const RenderArgs& a, const std::string& default_scenario) {
  const Scenario sc = load_scenario(a.scenario.empty() ? default_scenario : a.scenario);
  for (const auto& c : a.cameras)
    if (c != "head" && c != "overview")
      throw InputError("--camera: expected head or overview, got '" + c + "'");
  auto phys = make_physical(sc, nullptr);
  auto context = render::HeadlessContext::create();
  if (!a.quiet) std::cerr << "pilsim render: " << context->description() << "\n";
  render::Renderer renderer(asset_root());
  const auto bodies = perception::to_bodies(phys->sim->snapshot());
  const render::Intrinsics K = intrinsics(sc);
  // render everything before writing anything: a failure leaves no half-written folder
  std::vector<std::pair<std::string, render::Frame>> frames;
  for (const auto& c : a.cameras) {
    const render::Camera cam =
        c == "head" ? perception::head_camera(*phys->sim, K) : perception::overview_camera(K);
    frames.emplace_back(c, renderer.render(bodies, cam));
  }
  fs::create_directories(a.out);
  for (const auto& [c, f] : frames) {
    render::write_frame(f, (fs::path(a.out) / c).string());
    if (!a.quiet)
      std::cout << "  wrote " << (fs::path(a.out) / c).string()
                << "_{rgb,depth,ids}.png (" << f.rgb.cols << "x" << f.rgb.rows << ")\n";
  }
  return 0;
}

}  // namespace app
