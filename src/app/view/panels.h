// The viewer's panels (docs/viewer.md), drawn with Dear ImGui over the scene: the state, the
// candidates, T, the counters, the detector's inset and the gaze caption; and what the window
// keeps between frames. The UI thread only.
#pragma once

#define GLFW_INCLUDE_NONE
#include <imgui.h>

#include <cstdint>
#include <opencv2/core.hpp>

#include "app/view/session.h"
#include "app/view/viewer.h"
#include "render/gl.h"

namespace app::view {

// the viewer's state between frames
struct Ui {
  bool playing = true;
  bool step = false;
  double speed = 1.0;
  bool quit = false;
  bool show_cue = true;
  bool detector_inset = false;  // the inset shows the frame the detector last saw
};

// the frame the detector last saw, as a GL texture (UI thread)
struct SeenTexture {
  GLuint tex = 0;
  int views = -1;  // Seen::views uploaded
  int width = 0, height = 0;
  ~SeenTexture() {
    if (tex) glDeleteTextures(1, &tex);
  }
  void update(const Seen& s) {
    if (s.views == views || s.rgb.empty()) return;
    if (!tex) glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const cv::Mat rgb = s.rgb.isContinuous() ? s.rgb : s.rgb.clone();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, rgb.cols, rgb.rows, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 rgb.data);
    glBindTexture(GL_TEXTURE_2D, 0);
    views = s.views;
    width = rgb.cols;
    height = rgb.rows;
  }
  ImTextureID id() const { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(tex)); }
};

// fbw, fbh: the window in screen units (ImGui's coordinates), not framebuffer pixels
void draw_panels(const Panel& p, Session& s, Ui& ui, const ViewReport& rep, int fbw, int fbh,
                 int inset_w, int inset_h, const SeenTexture& seen);

}  // namespace app::view
