// pilsim render: what a camera sees of a scenario's physical world at its start, as PNGs;
// and the per-step image dumps of pilsim run --dump-images.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "sim/sim_world.h"

namespace app {

struct RenderArgs {
  std::string scenario, out = "out/render";
  std::vector<std::string> cameras{"head"};
  bool quiet = false;
};

int cmd_render(const RenderArgs& a, const std::string& default_scenario);

render::Intrinsics intrinsics(const Scenario& sc);

// renders the head and overview views of a sim world into <dir>/<stem>_{head,overview}_*.png
// with a renderer whose context is current
class ImageDumper {
 public:
  ImageDumper(const Scenario& sc, render::Renderer& renderer, std::string dir);
  void dump(const sim::SimWorld& world, const std::string& stem);
  // writes an already rendered frame as <dir>/<stem>_{rgb,depth,ids}.png
  void dump_frame(const render::Frame& frame, const std::string& stem);
  int frames() const { return frames_; }

 private:
  render::Intrinsics K_;
  render::Renderer& renderer_;
  std::string dir_;
  int frames_ = 0;
};

}  // namespace app
