// How the viewer's window is laid out and paced, as plain functions of what the window
// reports (header only, no GLFW or ImGui): the screen coordinates ImGui places panels in
// against the framebuffer pixels GL draws in (HiDPI), how long the loop may sleep in
// glfwWaitEventsTimeout when nothing changes (an idle or minimised window does not spin),
// and whether the scene is drawn reduced while the view moves or sharp once it rests.
#pragma once

#include <algorithm>

namespace app::view {

// the window in screen coordinates (GLFW's window size, ImGui's DisplaySize) and in
// framebuffer pixels; on a HiDPI display a screen unit is scale_x by scale_y pixels
struct WindowLayout {
  int window_w = 0, window_h = 0;
  int fb_w = 0, fb_h = 0;
  double scale_x = 1, scale_y = 1;
  // the head camera's inset, at the top right, 8 screen units from the edges: in screen
  // units (for ImGui) and in framebuffer pixels (for the blit, whose y runs bottom up)
  int inset_w = 0, inset_h = 0;  // screen units
  int inset_x = 0, inset_y = 0;  // screen units, top left corner
  int blit_x = 0, blit_y = 0, blit_w = 0, blit_h = 0;
};

inline WindowLayout window_layout(int window_w, int window_h, int fb_w, int fb_h, int inset_w,
                                  int inset_h) {
  WindowLayout L;
  L.window_w = std::max(window_w, 1);
  L.window_h = std::max(window_h, 1);
  L.fb_w = fb_w;
  L.fb_h = fb_h;
  L.scale_x = static_cast<double>(fb_w) / L.window_w;
  L.scale_y = static_cast<double>(fb_h) / L.window_h;
  L.inset_w = inset_w;
  L.inset_h = inset_h;
  L.inset_x = L.window_w - inset_w - 8;
  L.inset_y = 8;
  L.blit_w = static_cast<int>(inset_w * L.scale_x + 0.5);
  L.blit_h = static_cast<int>(inset_h * L.scale_y + 0.5);
  L.blit_x = static_cast<int>(L.inset_x * L.scale_x + 0.5);
  L.blit_y = fb_h - static_cast<int>(L.inset_y * L.scale_y + 0.5) - L.blit_h;
  return L;
}

// what the interactive loop knows at the top of a frame
struct PaceInput {
  bool minimised = false;    // iconified, or a framebuffer of zero size
  int quiet_frames = 0;      // frames in a row that drew nothing new and had no input
  bool playing = false;      // the episode plays: the worker may move on by itself
  bool worker_busy = false;  // the worker is between pauses
  // a reduced image is shown and is to be drawn sharp in this many seconds (< 0: none is)
  double sharpen_in_s = -1;
};

// seconds to wait for events before the next frame (0: poll and go on at once). A few quiet
// frames are drawn at full rate (ImGui settles hovers and animations over them); then the
// loop wakes for input, often enough to see the worker's next pause, and in time to draw a
// reduced image sharp (scene_draw below)
inline double idle_wait_s(const PaceInput& p) {
  if (p.minimised) return 0.25;
  if (p.quiet_frames < 3) return 0.0;
  const double wait = p.playing || p.worker_busy ? 1.0 / 30.0 : 0.25;
  // a view that stopped moving is sharpened when it is due, not up to 0.25 s later
  return p.sharpen_in_s >= 0 ? std::min(wait, p.sharpen_in_s) : wait;
}

// how the main view's scene is drawn this frame (issue 16). On a software rasterizer a full
// draw at 1280x800 takes about 50 ms, too long for 30 frames per second when the view
// changes every frame (the camera orbits, the episode plays at speed 16). A view that changed
// on the frame before too, or again within kMotionS of its last change, or that is due to
// change again before it could rest (the episode plays at more than speed 4: a pause every
// 0.8 s / speed), is moving: it is drawn reduced (half the width and height, a coarser
// shadow map) and scaled up. A change after a still spell is drawn at full
// size at once (playing at speed 4 or less, a click), and a reduced image is drawn again at
// full size once the view has rested kSettleS, so a view that stops is sharp.
enum class SceneDraw { keep, reduced, full };

inline constexpr double kReleaseEveryS = 0.8;  // playing lets the episode go once per this / speed
inline constexpr double kMotionS = 0.1;  // changes closer than this are motion
inline constexpr double kSettleS = 0.2;  // a reduced image is sharpened after this still
inline constexpr int kReducedDivisor = 2;    // a reduced image: width / 2 x height / 2
inline constexpr int kReducedShadowMap = 512;  // and its shadow map's side (full: 1024)

struct SceneDrawInput {
  bool changed = false;        // the scene or the camera differ from the image shown
  double now_s = 0;            // the loop's clock (a scripted run counts frames of 1/30 s)
  double last_change_s = -1e9; // when the view last changed before this frame
  bool changed_before = false; // it changed on the frame before as well
  bool changes_soon = false;   // it is due to change again within kSettleS (playing fast)
  bool shown_reduced = false;  // the image shown now is a reduced one
  bool rest = false;           // the view rests now whatever the clock says (a run's last frame)
};

inline SceneDraw scene_draw(const SceneDrawInput& in) {
  const double still = in.now_s - in.last_change_s;
  const bool moving = in.changed_before || in.changes_soon || still < kMotionS;
  if (in.changed) return !in.rest && moving ? SceneDraw::reduced : SceneDraw::full;
  // (a scripted run's clock counts thirtieths: 1e-9 keeps 6/30 s from falling short of 0.2)
  if (in.shown_reduced && (in.rest || still + 1e-9 >= kSettleS)) return SceneDraw::full;
  return SceneDraw::keep;
}

}  // namespace app::view
