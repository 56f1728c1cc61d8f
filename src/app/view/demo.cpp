#include "app/view/demo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <filesystem>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/factory.h"
#include "app/view/session.h"
#include "perception/scene_view.h"
#include "render/context.h"
#include "render/renderer.h"

namespace app::view {
namespace {

namespace fs = std::filesystem;

cv::Scalar bgr(const Eigen::Vector3d& c) { return cv::Scalar(255 * c.z(), 255 * c.y(), 255 * c.x()); }

// a dark band with a line of text, at the top or the bottom of the image
void band(cv::Mat& img, const std::string& text, bool bottom, const cv::Scalar& colour,
          double scale) {
  if (text.empty()) return;
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const int thick = scale > 0.6 ? 2 : 1;
  int base = 0;
  cv::Size sz = cv::getTextSize(text, font, scale, thick, &base);
  if (sz.width > img.cols - 24) {  // a long line is set smaller, never cut off
    scale *= static_cast<double>(img.cols - 24) / sz.width;
    sz = cv::getTextSize(text, font, scale, thick, &base);
  }
  const int h = sz.height + base + 16;
  const cv::Rect r(0, bottom ? img.rows - h : 0, img.cols, h);
  cv::Mat roi = img(r);
  cv::Mat dark(roi.size(), roi.type(), cv::Scalar(20, 20, 20));
  cv::addWeighted(roi, 0.35, dark, 0.65, 0, roi);
  cv::putText(img, text, cv::Point(12, r.y + 8 + sz.height), font, scale, colour, thick,
              cv::LINE_AA);
}

// the row the picture belongs to, so that the count only moves forward: the row under way
// (announced, fed back, or about to be: the ready gaze before it), the row just settled at
// "end", and 0 at the start
int row_of(const Panel& p) {
  if (p.phase == "start") return 0;
  if (p.phase == "end" || p.phase == "done") return p.step;
  return p.step + 1;
}

std::string headline(const Panel& p, const pil::Vocabulary& v, int t) {
  char head[64];
  std::snprintf(head, sizeof head, "t = %d   %.1f s", t, p.time_s);
  std::string s = head;
  if (p.state)
    s += "   s_t = (" + v.gesture(p.state->g) + ", " + v.action(p.state->a) + ", " +
         v.hand_state(p.state->h) + ")";
  if (!p.hand.empty()) s += "   hand: " + p.hand;
  if (!p.hand.empty() && p.seen.views > 0) {
    char c[16];
    std::snprintf(c, sizeof c, " %.2f", p.seen.confidence);
    s += "   detected: " + p.seen.detected + c;
  }
  return s;
}

// the bottom caption follows the phase: the gaze held (what it announces, or ready), the
// feedback window, then what became of the row; its colour
std::pair<std::string, cv::Scalar> caption(const Panel& p, const pil::Vocabulary& v) {
  const cv::Scalar white(235, 235, 235), green(120, 220, 120), red(110, 110, 240);
  if (p.phase == "done")
    return {p.completed ? "every leg delivered: the episode is over"
                        : "the episode stopped: " + p.stop_reason,
            white};
  if (p.phase == "end" && !p.recent.empty()) {
    const loop::TraceRow& r = p.recent.back();
    const std::string a = "'" + v.action(r.action) + "'";
    if (r.note.rfind("failed: ", 0) == 0) return {a + " " + r.note, red};
    if (r.note.rfind("interrupted by ", 0) == 0)
      return {a + " dropped: the user showed another gesture (" + r.note.substr(15) + ")", red};
    if (!r.ok)
      return {a + " rejected" + (r.shown_feedback == 1 ? " (thumb_down)" : "") +
                  ": the robot will offer another action",
              red};
    return {a + " executed: " + r.note, green};
  }
  if (p.cue.valid) return {p.cue.caption, bgr(cue_colour(p.cue.gaze_name))};
  return {"", white};
}

// the head camera's view, drawn into the top right corner under the headline
void inset(cv::Mat& img, const cv::Mat& view, int top) {
  const int x = img.cols - view.cols - 12, y = top + 8;
  if (x < 0 || y + view.rows + 22 > img.rows) return;
  cv::rectangle(img, cv::Rect(x - 2, y - 2, view.cols + 4, view.rows + 4),
                cv::Scalar(235, 235, 235), 2);
  view.copyTo(img(cv::Rect(x, y, view.cols, view.rows)));
  cv::putText(img, "head camera", cv::Point(x, y + view.rows + 18), cv::FONT_HERSHEY_SIMPLEX,
              0.45 * std::max(1.0, img.cols / 960.0), cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
}

int band_height(const cv::Mat& /*img*/, double scale) {
  int base = 0;
  const int thick = scale > 0.6 ? 2 : 1;
  return cv::getTextSize("t", cv::FONT_HERSHEY_SIMPLEX, scale, thick, &base).height + base + 16;
}

// MPEG-4 where OpenCV's writer can encode it (H.264, else MPEG-4 part 2), else Motion JPEG
struct Codec {
  const char* ext;
  int fourcc;
  const char* name;
};

cv::VideoWriter open_video(const DemoArgs& a, DemoResult& res) {
  std::vector<Codec> codecs;
  if (a.video != "avi") {
    codecs.push_back({"mp4", cv::VideoWriter::fourcc('a', 'v', 'c', '1'), "H.264"});
    codecs.push_back({"mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v'), "MPEG-4 part 2"});
  }
  if (a.video != "mp4")
    codecs.push_back({"avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), "Motion JPEG"});
  // a codec the build lacks is no error: OpenCV's own complaint is kept off the terminal
  const auto level = cv::utils::logging::getLogLevel();
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  cv::VideoWriter video;
  for (const Codec& c : codecs) {
    const std::string file = (fs::path(a.out) / (std::string("demo.") + c.ext)).string();
    if (video.open(file, cv::CAP_FFMPEG, c.fourcc, a.fps, cv::Size(a.width, a.height)) ||
        video.open(file, c.fourcc, a.fps, cv::Size(a.width, a.height))) {
      res.video = file;
      res.codec = c.name;
      break;
    }
    std::error_code ec;
    fs::remove(file, ec);  // a file the failed writer may have left
  }
  cv::utils::logging::setLogLevel(level);
  if (!video.isOpened())
    throw std::runtime_error(fs::path(a.out).string() + ": OpenCV cannot write " +
                             (a.video == "mp4" ? "MPEG-4" : a.video == "avi" ? "MJPG" : "any") +
                             " video here");
  return video;
}

}  // namespace

DemoResult run_demo(const DemoArgs& a, const std::string& default_scenario) {
  if (a.what != "gaze") throw InputError("demo: expected 'gaze', got '" + a.what + "'");
  if (a.steps < 0) throw InputError("--steps: expected 0 or more");
  if (a.width < 64 || a.height < 48 || a.width > 4096 || a.height > 4096)
    throw InputError("--size: expected 64x48 to 4096x4096");
  if (!(a.fps > 0 && a.fps <= 120)) throw InputError("--fps: expected a rate in (0, 120]");
  if (a.video != "auto" && a.video != "mp4" && a.video != "avi")
    throw InputError("--video: expected auto, mp4 or avi, got '" + a.video + "'");
  const Scenario sc = load_scenario(a.scenario.empty() ? default_scenario : a.scenario);
  SessionOptions so;
  so.method = a.method;
  so.seed = a.seed;
  so.max_steps = a.steps;
  so.alternate_face = a.alternate_face;
  so.perception = a.perception;
  Session session(sc, so);
  auto context = render::HeadlessContext::create();  // fails here without EGL
  render::Renderer renderer(asset_root());
  const render::Camera cam =
      perception::overview_camera(render::Intrinsics::from_hfov(a.width, a.height, 60.0));
  const int inset_w = a.width / 4 / 2 * 2, inset_h = inset_w * 3 / 4;

  DemoResult res;
  res.driver = context->description();
  res.frames_dir = (fs::path(a.out) / "frames").string();
  fs::create_directories(res.frames_dir);
  cv::VideoWriter video = open_video(a, res);
  const pil::Vocabulary& v = session.vocab();
  const double scale = a.width / 1400.0;
  cv::Mat held;          // real-time pacing: the last picture, written once the next one comes
  double held_t = 0.0;
  int t_shown = 0;       // the step counter never goes back
  const auto emit = [&](const cv::Mat& img, int copies) {
    for (int i = 0; i < copies; ++i) video.write(img);
    res.video_frames += copies;
  };
  session.start();
  while (true) {
    const Panel p = session.panel();
    const Picture pic = session.picture();
    std::vector<render::Body> bodies = pic.bodies;
    highlight_target(p.cue, bodies);
    std::vector<render::Body> with_cue = bodies;
    for (render::Body& b : cue_bodies(p.cue)) with_cue.push_back(std::move(b));
    cv::Mat img = renderer.render(with_cue, cam).rgb;
    t_shown = std::max(t_shown, row_of(p));
    band(img, headline(p, v, t_shown), false, cv::Scalar(235, 235, 235), scale);
    if (a.inset && inset_w >= 32) {
      render::Camera head = pic.head;
      head.K = render::Intrinsics::from_hfov(inset_w, inset_h, pic.head.K.hfov_deg());
      inset(img, renderer.render(bodies, head).rgb, band_height(img, scale));
    }
    const auto [text, colour] = caption(p, v);
    if (!text.empty()) band(img, text, true, colour, scale * 1.2);
    res.rows.push_back(t_shown);
    res.phases.push_back(p.phase);
    res.captions.push_back(text);
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", res.frames);
    const std::string file = (fs::path(res.frames_dir) / name).string();
    if (!cv::imwrite(file, img)) throw std::runtime_error(file + ": cannot write");
    ++res.frames;
    if (a.real_time) {
      // the previous picture lasts until this one: the video runs in simulated time
      if (!held.empty())
        emit(held, std::max(1, static_cast<int>(std::lround((p.time_s - held_t) * a.fps))));
      held = img;
      held_t = p.time_s;
    } else {
      emit(img, 1);
    }
    if (session.finished()) break;
    session.release();
    session.wait_idle();
  }
  if (!held.empty()) emit(held, std::max(1, static_cast<int>(std::lround(a.fps))));
  video.release();
  res.video_s = res.video_frames / a.fps;
  if (!session.panel().error.empty())
    throw std::runtime_error("demo: the episode failed: " + session.panel().error);
  return res;
}

int cmd_demo(const DemoArgs& a, const std::string& default_scenario) {
  const DemoResult r = run_demo(a, default_scenario);
  if (!a.quiet) {
    std::cerr << "pilsim demo: " << r.driver << "\n";
    std::printf("  wrote %s (%s, %d frames at %g fps, %.1f s%s) and %d pictures in %s/\n",
                r.video.c_str(), r.codec.c_str(), r.video_frames, a.fps, r.video_s,
                a.real_time ? ", real time" : "", r.frames, r.frames_dir.c_str());
  }
  return 0;
}

}  // namespace app::view
