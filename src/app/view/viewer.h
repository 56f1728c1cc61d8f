// pilsim view: a desktop window over a scenario's physical world (issue 7). GLFW with an
// OpenGL 4.3+ core context, the same renderer and shaders as headless; orbit, pan and zoom
// with the mouse; the head camera's view as an inset; Dear ImGui panels (play, pause, step,
// speed; s_t; the ranked candidates with P(a|s) and q_a; T; the prediction; the counters;
// the trace); the gaze cue drawn in the scene and captioned; a person in the loop by keys
// or buttons; with the camera perception, what the detector saw for the last sign (the
// gesture, its confidence, the frame). Scripted use: --frames N runs N frames (one pause of the episode per frame
// while playing), --keys feeds keys at given frames, --screenshot saves the last frame.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/view/session.h"
#include "render/camera.h"

namespace app::view {

// the viewer's camera: it orbits `target` at `distance`, `yaw` about world z (0: looking
// along +x), `pitch` down from the horizontal, both in radians
struct Orbit {
  Eigen::Vector3d target{0.8, 0.0, 0.75};
  double yaw = 0, pitch = 0, distance = 3;
  double hfov_deg = 60;
  // the overview camera's place (scene_view.h): eye (0.55, -2.6, 2.3) towards (0.8, 0, 0.75)
  static Orbit overview();
  Eigen::Vector3d eye() const;
  render::Camera camera(int width, int height) const;
  void rotate(double dyaw, double dpitch);
  void pan(double right, double up);  // in metres, in the view's plane
  void zoom(double factor);           // distance *= factor
};

struct ViewArgs {
  std::string scenario;
  std::string method;
  std::optional<std::uint64_t> seed;
  int width = 1280, height = 800;
  int frames = 0;            // 0: until the window is closed; else scripted, N frames
  // with frames: play as an interactive window does (the episode let go every 0.8 s / speed,
  // never waited for) instead of one pause per frame; measures the frame rate while playing
  bool realtime = false;
  std::string screenshot;    // the last frame's window image (PNG)
  std::string keys;          // scripted keys: "FRAME:KEY,..." e.g. "0:3,4:d,9:space"
  std::string report;        // a JSON summary of the run and the panels at the end
  bool paused = false;       // start paused
  bool person = false;       // the person plays the user (waits at every window)
  bool alternate_face = false;
  std::string perception;    // "" = the scenario's; "oracle" or "camera"
  bool detector_inset = false;  // the inset shows the frame the detector last saw
  int max_steps = 0;         // stop the episode after this many trace rows (0: all)
  double speed = 1.0;
  double noise_scale = -1;   // the head camera's sensor noise scale (< 0: the scenario's)
  bool quiet = false;
  // a scripted run's last frame is drawn at rest (the full-size image, as a window shows
  // once the view stops); false keeps it as the motion drew it (to look at a reduced image)
  bool rest_at_last_frame = true;
};

struct ViewReport {
  int frames = 0;
  double seconds = 0;  // wall-clock time of the frame loop
  double fps = 0;
  int scene_draws = 0;  // frames whose 3D scene was drawn anew (not only blitted again)
  int reduced_draws = 0;  // of those, drawn reduced while the view moved (window_pacing.h)
  // frame by frame in a scripted run (--frames): 'F' the scene drawn at full size, 'r'
  // reduced, '.' the last image kept (blitted again)
  std::string draw_log;
  int image_width = 0, image_height = 0;  // the scene image the last frame showed
  // the head camera's inset drawn anew, and frame by frame in a scripted run: 'c' with the
  // moving view's coarser shadow map, 'F' with the full one, '.' the last image kept
  int inset_draws = 0;
  std::string inset_log;
  int width = 0, height = 0;  // the framebuffer
  std::string gl;             // GL_VERSION | GL_RENDERER
  render::Camera camera;      // the main view's camera at the last frame
  Orbit orbit;
  Panel panel;                // what the panels showed at the last frame
};

// the keys a script may name, for --keys and docs: space, n (step), u, d, s, a, 1..9, tab,
// plus, minus, left, right, up, down, pageup, pagedown, q; returns false for another name
bool known_key(const std::string& name);

// runs the viewer; throws InputError for bad arguments and RenderError when no window or
// GL 4.3 context can be made
ViewReport run_viewer(const ViewArgs& a, const std::string& default_scenario);

int cmd_view(const ViewArgs& a, const std::string& default_scenario);

}  // namespace app::view
