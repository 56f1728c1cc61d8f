// pilsim demo gaze: an episode of a scenario's physical world rendered headless from the
// overview camera, one frame per pause of the protocol (the start, each gaze held, each row
// settled), each gaze cue drawn (ray, ring, lit target) and captioned by the phase, with the
// head camera's view as an inset, written as DIR/frames/NNNN.png and a video for slides
// (issue 7): DIR/demo.mp4 where OpenCV's video writer can encode MPEG-4 (H.264 or MPEG-4
// part 2), else DIR/demo.avi (Motion JPEG). With real-time pacing each picture is held in the
// video for the simulated time until the next pause (issue 19).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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
  bool real_time = false;    // hold each picture for the simulated time to the next pause
  std::string video = "auto";  // auto (mp4, else avi), mp4 or avi
  bool inset = true;         // the head camera's view in a corner
  bool alternate_face = false;
  std::string perception;    // "" = the scenario's; "oracle" or "camera"
  bool quiet = false;
};

struct DemoResult {
  int frames = 0;        // PNGs written: one per pause
  int video_frames = 0;  // frames in the video (more than `frames` with real-time pacing)
  double video_s = 0;    // the video's length
  std::string video;     // DIR/demo.mp4 or DIR/demo.avi
  std::string codec;     // "H.264", "MPEG-4 part 2" or "Motion JPEG"
  std::string frames_dir;
  // per picture: the step counter shown (t), the phase and the bottom caption (for tests)
  std::vector<int> rows;
  std::vector<std::string> phases, captions;
  std::string driver;    // the headless context
};

DemoResult run_demo(const DemoArgs& a, const std::string& default_scenario);
int cmd_demo(const DemoArgs& a, const std::string& default_scenario);

}  // namespace app::view
