#include "app/view/demo.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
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
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const int thick = scale > 0.6 ? 2 : 1;
  int base = 0;
  const cv::Size sz = cv::getTextSize(text, font, scale, thick, &base);
  const int h = sz.height + base + 16;
  const cv::Rect r(0, bottom ? img.rows - h : 0, img.cols, h);
  cv::Mat roi = img(r);
  cv::Mat dark(roi.size(), roi.type(), cv::Scalar(20, 20, 20));
  cv::addWeighted(roi, 0.35, dark, 0.65, 0, roi);
  cv::putText(img, text, cv::Point(12, r.y + 8 + sz.height), font, scale, colour, thick,
              cv::LINE_AA);
}

std::string headline(const Panel& p, const pil::Vocabulary& v) {
  // t of the row being shown: a held action gaze announces the next row
  const bool announcing = p.phase == "gaze" && p.cue.action >= 0;
  std::string s = "t = " + std::to_string(p.step + (announcing ? 1 : 0));
  if (p.state)
    s += "   s_t = (" + v.gesture(p.state->g) + ", " + v.action(p.state->a) + ", " +
         v.hand_state(p.state->h) + ")";
  if (!p.hand.empty()) s += "   hand: " + p.hand;
  if (!p.hand.empty() && p.seen.views > 0) {
    char c[16];
    std::snprintf(c, sizeof c, " %.2f", p.seen.confidence);
    s += "   detected: " + p.seen.detected + c;
  }
  if (p.phase == "end" && !p.recent.empty()) {
    const loop::TraceRow& r = p.recent.back();
    s += r.ok ? "   ok: " + (r.note.empty() ? v.action(r.action) : r.note)
              : "   not ok: " + v.action(r.action) + " rejected";
  }
  if (p.phase == "done") s += p.completed ? "   completed" : "   " + p.stop_reason;
  return s;
}

}  // namespace

DemoResult run_demo(const DemoArgs& a, const std::string& default_scenario) {
  if (a.what != "gaze") throw InputError("demo: expected 'gaze', got '" + a.what + "'");
  if (a.steps < 0) throw InputError("--steps: expected 0 or more");
  if (a.width < 64 || a.height < 48 || a.width > 4096 || a.height > 4096)
    throw InputError("--size: expected 64x48 to 4096x4096");
  if (!(a.fps > 0 && a.fps <= 120)) throw InputError("--fps: expected a rate in (0, 120]");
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

  DemoResult res;
  res.driver = context->description();
  res.frames_dir = (fs::path(a.out) / "frames").string();
  res.video = (fs::path(a.out) / "demo.avi").string();
  fs::create_directories(res.frames_dir);
  cv::VideoWriter video(res.video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), a.fps,
                        cv::Size(a.width, a.height));
  if (!video.isOpened()) throw std::runtime_error(res.video + ": OpenCV cannot write MJPG video");
  const pil::Vocabulary& v = session.vocab();
  session.start();
  while (true) {
    const Panel p = session.panel();
    const Picture pic = session.picture();
    std::vector<render::Body> bodies = pic.bodies;
    highlight_target(p.cue, bodies);
    for (render::Body& b : cue_bodies(p.cue)) bodies.push_back(std::move(b));
    cv::Mat img = renderer.render(bodies, cam).rgb;
    const double scale = a.width / 1400.0;
    band(img, headline(p, v), false, cv::Scalar(235, 235, 235), scale);
    if (p.cue.valid) band(img, p.cue.caption, true, bgr(cue_colour(p.cue.gaze_name)), scale * 1.2);
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", res.frames);
    const std::string file = (fs::path(res.frames_dir) / name).string();
    if (!cv::imwrite(file, img)) throw std::runtime_error(file + ": cannot write");
    video.write(img);
    ++res.frames;
    if (session.finished()) break;
    session.release();
    session.wait_idle();
  }
  video.release();
  if (!session.panel().error.empty())
    throw std::runtime_error("demo: the episode failed: " + session.panel().error);
  return res;
}

int cmd_demo(const DemoArgs& a, const std::string& default_scenario) {
  const DemoResult r = run_demo(a, default_scenario);
  if (!a.quiet) {
    std::cerr << "pilsim demo: " << r.driver << "\n";
    std::cout << "  wrote " << r.video << " and " << r.frames << " frames in " << r.frames_dir
              << "/\n";
  }
  return 0;
}

}  // namespace app::view
