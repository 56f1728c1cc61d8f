#include "app/render_cmd.h"

#include <filesystem>
#include <iostream>

#include "app/factory.h"
#include "app/figure.h"
#include "app/outputs.h"
#include "app/strict_parse.h"
#include "perception/scene_view.h"
#include "render/context.h"
#include "render/image_io.h"
#include "render/renderer.h"

namespace app {
namespace fs = std::filesystem;

render::Intrinsics intrinsics(const Scenario& sc) {
  return render::Intrinsics::from_hfov(sc.camera.width, sc.camera.height, sc.camera.hfov_deg);
}

ImageDumper::ImageDumper(const Scenario& sc, render::Renderer& renderer, std::string dir)
    : K_(intrinsics(sc)), renderer_(renderer), dir_(std::move(dir)) {}

void ImageDumper::dump(const sim::SimWorld& world, const std::string& stem) {
  if (frames_ == 0) fs::create_directories(dir_);
  const auto bodies = perception::to_bodies(world.snapshot());
  const std::string base = (fs::path(dir_) / stem).string();
  render::write_frame(renderer_.render(bodies, perception::head_camera(world, K_)),
                      base + "_head");
  render::write_frame(renderer_.render(bodies, perception::overview_camera(K_)),
                      base + "_overview");
  ++frames_;
}

void ImageDumper::dump_frame(const render::Frame& frame, const std::string& stem) {
  fs::create_directories(dir_);
  render::write_frame(frame, (fs::path(dir_) / stem).string());
}

namespace {

FileWriter png_writer(cv::Mat image) {
  return [image = std::move(image)](const std::string& path) { return write_png_as(image, path); };
}

}  // namespace

int cmd_render(const RenderArgs& a, const std::string& default_scenario) {
  const Scenario sc = load_scenario(a.scenario.empty() ? default_scenario : a.scenario);
  for (const auto& c : a.cameras)
    if (c != "head" && c != "overview")
      throw InputError("--camera: expected head or overview, got '" + c + "'");
  check_out_dir(a.out, "--out");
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
  // all the PNGs together, to temporary names first (outputs.h)
  std::vector<std::pair<std::string, FileWriter>> files;
  for (const auto& [c, f] : frames) {
    files.emplace_back(c + "_rgb.png", png_writer(f.rgb));
    files.emplace_back(c + "_depth.png", png_writer(render::depth_to_mm16(f.depth)));
    files.emplace_back(c + "_ids.png", png_writer(render::ids_to_colour(f.ids)));
  }
  write_outputs(a.out, files);
  for (const auto& [c, f] : frames) {
    if (!a.quiet)
      std::cout << "  wrote " << (fs::path(a.out) / c).string()
                << "_{rgb,depth,ids}.png (" << f.rgb.cols << "x" << f.rgb.rows << ")\n";
  }
  return 0;
}

}  // namespace app
