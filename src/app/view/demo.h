// pilsim demo gaze: an episode of a scenario's physical world rendered headless from the
// overview camera, one frame per pause of the protocol (the start, each gaze held, each row
// settled), each gaze cue drawn (ray, ring, lit target) and captioned, written as
// DIR/frames/NNNN.png and DIR/demo.avi (Motion JPEG) for slides (issue 7).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace app::view {

struct DemoArgs {
  std::string what = "gaze";
  std::string scenario;
  std::string out = "out/demo";
  std::string method;
  std::optional<std::uint64_t> seed;
  int steps = 10;            // trace rows to show (0: the whole episode)
  int width = 960, height = 720;
  double fps = 2.0;          // video frames per second (one frame per pause)
  bool alternate_face = false;
  std::string perception;    // "" = the scenario's; "oracle" or "camera"
  bool quiet = false;
};

struct DemoResult {
  int frames = 0;        // PNGs written, and video frames
  std::string video;     // DIR/demo.avi
  std::string frames_dir;
  std::string driver;    // the headless context
};

DemoResult run_demo(const DemoArgs& a, const std::string& default_scenario);
int cmd_demo(const DemoArgs& a, const std::string& default_scenario);

}  // namespace app::view
