// How the viewer's window is laid out and paced, as plain functions of what the window
// reports (header only, no GLFW or ImGui): the screen coordinates ImGui places panels in
// against the framebuffer pixels GL draws in (HiDPI), and how long the loop may sleep in
// glfwWaitEventsTimeout when nothing changes (an idle or minimised window does not spin).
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
};

// seconds to wait for events before the next frame (0: poll and go on at once). A few quiet
// frames are drawn at full rate (ImGui settles hovers and animations over them); then the
// loop wakes for input, or often enough to see the worker's next pause
inline double idle_wait_s(const PaceInput& p) {
  if (p.minimised) return 0.25;
  if (p.quiet_frames < 3) return 0.0;
  if (p.playing || p.worker_busy) return 1.0 / 30.0;
  return 0.25;
}

}  // namespace app::view
