// pilsim view and pilsim demo gaze (issue 7), run under Xvfb (tests/CMakeLists.txt wraps
// this program in xvfb-run): the window starts, runs scripted frames, its screenshot shows
// the scene with the robot where an ids render of the same camera puts it, a keyed gesture
// goes through the camera perception (posed, rendered from the head camera on the worker's
// own GL context, detected) and becomes the state the panel shows, the face-gaze cue points
// where the ready gaze looks, and the demo video has the frames written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <set>

#include "app/factory.h"
#include "loop/trace.h"
#include "app/scenario.h"
#include "app/view/cue.h"
#include "app/view/demo.h"
#include "app/view/viewer.h"
#include "app/view/window_pacing.h"
#include "perception/gesture_view.h"
#include "perception/scene_view.h"
#include "render/context.h"
#include "render/renderer.h"

namespace fs = std::filesystem;
using namespace app::view;

namespace {

// the folders the tests write into, removed when the test program ends (each run used to
// leave ten behind in the temporary folder); PILSIM_KEEP_TEST_DIRS=1 keeps them to look at
struct TmpDirs {
  std::vector<fs::path> made;
  ~TmpDirs() {
    if (std::getenv("PILSIM_KEEP_TEST_DIRS")) return;
    for (const fs::path& d : made) {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  }
};
TmpDirs& tmp_dirs() {
  static TmpDirs dirs;
  return dirs;
}

fs::path tmp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("pilsim_view_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  tmp_dirs().made.push_back(d);
  return d;
}

// one table: a short episode, the oracle perception
std::string one_table(const fs::path& dir) {
  const fs::path f = dir / "one.json";
  std::ofstream(f) << R"({"name": "one", "task": {"tables": 1}, "perception": "oracle"})";
  return f.string();
}

// one table with the camera perception (the default scenario's perception)
std::string one_table_camera(const fs::path& dir) {
  const fs::path f = dir / "camera.json";
  std::ofstream(f) << R"({"name": "camera", "task": {"tables": 1}, "world": "physical",
                          "perception": "camera"})";
  return f.string();
}

// some detection of a row reads as p... in the trace ("release@0.97")
bool has_prefix(const std::vector<loop::DetectedSign>& detected, const pil::Vocabulary& v,
                const std::string& p) {
  for (const loop::DetectedSign& d : detected)
    if (loop::detected_label(d, v).rfind(p, 0) == 0) return true;
  return false;
}

const std::string kDefault = std::string(PILSIM_SOURCE_DIR) + "/assets/scenes/table_assembly.json";

// the robot's pixels in the middle of a screenshot (between the panels on the left and
// those on the right) against a headless render of the same camera, the same scene (the start
// pose, Robin still) and the same cue: how many there are, how many differ from the
// background, and how many match the render's colour within 24
struct RobotPixels {
  int robot = 0, differs_from_bg = 0, matches_render = 0;
};

RobotPixels robot_pixels(const cv::Mat& shot, const ViewReport& rep, const std::string& scenario) {
  const app::Scenario sc = app::load_scenario(scenario);
  auto phys = app::make_physical(sc, nullptr);
  std::vector<render::Body> bodies = perception::to_bodies(phys->sim->snapshot());
  const Cue cue = make_cue(*phys->sim, phys->world->task(), sc.vocab.vocab().ready_gaze(), -1,
                           false);
  highlight_target(cue, bodies);
  for (auto& b : cue_bodies(cue)) bodies.push_back(b);
  auto ctx = render::HeadlessContext::create();
  render::Renderer r(app::asset_root());
  const render::Frame f = r.render(bodies, rep.camera);
  std::set<std::string> links;
  for (int l = 0; l < phys->model.num_links(); ++l) links.insert(phys->model.link_name(l));
  const int x0 = 410, x1 = rep.width - 440;
  const cv::Vec3b bg(static_cast<uchar>(0.86 * 255 + 0.5), static_cast<uchar>(0.83 * 255 + 0.5),
                     static_cast<uchar>(0.80 * 255 + 0.5));
  RobotPixels out;
  for (int v = 0; v < f.ids.rows; ++v)
    for (int u = x0; u < x1; ++u) {
      const int id = f.ids.at<int>(v, u);
      if (id <= 0 || !links.count(f.names[id - 1])) continue;
      ++out.robot;
      const cv::Vec3b s = shot.at<cv::Vec3b>(v, u), g = f.rgb.at<cv::Vec3b>(v, u);
      if (cv::norm(cv::Vec3i(s) - cv::Vec3i(bg)) > 30) ++out.differs_from_bg;
      if (cv::norm(cv::Vec3i(s) - cv::Vec3i(g)) < 24) ++out.matches_render;
    }
  return out;
}

}  // namespace

// the screenshot shows the scene, and the robot's pixels where an ids render of the same
// camera, the same scene (start pose) and the same cue puts the robot's links
TEST(Viewer, ScreenshotShowsTheRobotWhereItIs) {
  const fs::path d = tmp_dir("shot");
  ViewArgs a;
  a.scenario = one_table(d);
  a.frames = 3;
  a.paused = true;  // Robin stays at its start pose
  a.screenshot = (d / "shot.png").string();
  a.quiet = true;
  const ViewReport rep = run_viewer(a, kDefault);
  EXPECT_EQ(rep.frames, 3);
  const cv::Mat shot = cv::imread(a.screenshot, cv::IMREAD_COLOR);
  ASSERT_FALSE(shot.empty());
  ASSERT_EQ(shot.cols, rep.width);
  ASSERT_EQ(shot.rows, rep.height);
  cv::Scalar mean, sd;
  cv::meanStdDev(shot, mean, sd);
  EXPECT_GT(sd[0] + sd[1] + sd[2], 30.0) << "the screenshot is blank";

  const RobotPixels px = robot_pixels(shot, rep, a.scenario);
  const int robot = px.robot, differs_from_bg = px.differs_from_bg, matches_render = px.matches_render;
  ASSERT_GT(robot, 2000) << "the robot is not in the middle of the view";
  EXPECT_GT(differs_from_bg, 0.95 * robot);
  EXPECT_GT(matches_render, 0.95 * robot) << matches_render << " of " << robot;
}

// a keyed gesture goes through the camera perception: the hand is posed with it, the head
// camera renders it, the detector reads it, and what was detected becomes s_t; without the
// key the virtual user's own gesture is detected and stands
TEST(Viewer, KeyedGestureIsDetectedByTheCamera) {
  const fs::path d = tmp_dir("keys");
  ViewArgs a;
  a.scenario = one_table_camera(d);
  a.frames = 2;  // frame 0: the start's face gaze; frame 1: the first action gaze is held
  a.quiet = true;
  const ViewReport plain = run_viewer(a, kDefault);
  const pil::Vocabulary v = app::load_scenario(a.scenario).vocab.vocab();
  EXPECT_EQ(plain.panel.perception, "camera");
  ASSERT_TRUE(plain.panel.state);
  EXPECT_EQ(v.gesture(plain.panel.state->g), "pointing");
  EXPECT_EQ(plain.panel.phase, "gaze");
  EXPECT_EQ(plain.panel.hand, "pointing");
  EXPECT_GE(plain.panel.seen.views, 1);
  EXPECT_EQ(plain.panel.seen.detected, "pointing");

  a.keys = "0:4";  // key 4: the fourth gesture of G, release
  a.frames = 4;    // frame 2: the feedback face gaze; frame 3: the row is settled
  const ViewReport keyed = run_viewer(a, kDefault);
  const Panel& p = keyed.panel;
  EXPECT_EQ(p.phase, "end");
  ASSERT_TRUE(p.state);
  EXPECT_EQ(v.gesture(p.state->g), "release");
  EXPECT_EQ(p.counters.instruction_gestures, 1);
  // what the detector saw: the keyed sign, shown, rendered and read as release
  EXPECT_EQ(p.seen.shown, "release");
  EXPECT_EQ(p.seen.detected, "release");
  EXPECT_GE(p.seen.confidence, 0.6);
  EXPECT_EQ(p.seen.taken, "release");
  ASSERT_FALSE(p.seen.rgb.empty());
  EXPECT_EQ(p.seen.rgb.cols, 640);
  // the trace's row: g_t is the detected release, its detected column says so
  ASSERT_EQ(p.recent.size(), 1u);
  EXPECT_EQ(v.gesture(p.recent[0].s.g), "release");
  EXPECT_TRUE(has_prefix(p.recent[0].detected, v, "release@")) << p.recent[0].detected.size();

  // --perception oracle on the same scenario: the hand is posed, no camera, the key stands
  a.perception = "oracle";
  a.frames = 2;
  const ViewReport oracle = run_viewer(a, kDefault);
  EXPECT_EQ(oracle.panel.perception, "oracle");
  ASSERT_TRUE(oracle.panel.state);
  EXPECT_EQ(v.gesture(oracle.panel.state->g), "release");
  EXPECT_EQ(oracle.panel.hand, "release");
  EXPECT_EQ(oracle.panel.seen.views, 0);
}

// with the camera the ready gaze looks between the face and the hand (PhysicalOptions::
// ready_gaze_target), and the head looks back there for the feedback: the face-gaze cue
// points there, and the feedback face gaze is its own pause with its caption
TEST(Viewer, FaceCueLooksWhereTheReadyGazeLooks) {
  const fs::path d = tmp_dir("face");
  ViewArgs a;
  a.scenario = one_table_camera(d);
  a.frames = 3;  // frame 2: the face gaze after the first action gaze
  a.quiet = true;
  a.detector_inset = true;  // the inset shows the frame the detector saw
  a.screenshot = (d / "shot.png").string();
  const ViewReport r = run_viewer(a, kDefault);
  const app::Scenario sc = app::load_scenario(a.scenario);
  auto phys = app::make_physical(sc, nullptr, true);
  ASSERT_TRUE(phys->world->options().ready_gaze_target);
  const Eigen::Vector3d want = *phys->world->options().ready_gaze_target;
  EXPECT_LT((want - perception::gesture_gaze_point(phys->sim->scene())).norm(), 1e-12);
  const Cue& cue = r.panel.cue;
  EXPECT_EQ(r.panel.phase, "feedback");
  ASSERT_TRUE(cue.valid);
  EXPECT_EQ(cue.gaze_name, "face");
  EXPECT_TRUE(cue.after_action_gaze);
  EXPECT_NE(cue.caption.find("waiting for your feedback"), std::string::npos) << cue.caption;
  EXPECT_LT((cue.target - want).norm(), 1e-9);
  EXPECT_GT((cue.target - phys->sim->scene().user_face).norm(), 0.05);

  // the inset (320x240, 8 px from the top right) is the detector's frame, scaled
  const cv::Mat shot = cv::imread(a.screenshot, cv::IMREAD_COLOR);
  ASSERT_FALSE(shot.empty());
  ASSERT_FALSE(r.panel.seen.rgb.empty());
  cv::Mat seen, want_inset;
  cv::cvtColor(r.panel.seen.rgb, seen, cv::COLOR_RGB2BGR);
  cv::resize(seen, want_inset, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  const cv::Mat inset = shot(cv::Rect(shot.cols - 328, 8, 320, 240));
  cv::Mat diff;
  cv::absdiff(inset, want_inset, diff);
  const cv::Scalar m = cv::mean(diff);
  EXPECT_LT(m[0] + m[1] + m[2], 10.0) << "the inset is not the detector's frame";
}

// the person plays the user: the robot waits for the keys, learns from a thumb_down, and the
// same script gives the same panels
TEST(Viewer, PersonPlaysAndTheRobotLearnsFromIt) {
  const fs::path d = tmp_dir("person");
  ViewArgs a;
  a.scenario = one_table_camera(d);  // the thumbs too are shown to the head camera
  a.frames = 12;
  a.person = true;
  a.quiet = true;
  a.keys = "3:1,5:d,7:u";  // pointing; thumb_down on the first candidate; thumb_up on the next
  const ViewReport r1 = run_viewer(a, kDefault);
  const pil::Vocabulary v = app::load_scenario(a.scenario).vocab.vocab();
  ASSERT_GE(r1.panel.recent.size(), 2u);
  const loop::TraceRow& first = r1.panel.recent[0];
  EXPECT_EQ(v.gesture(first.s.g), "pointing");
  EXPECT_EQ(first.shown_feedback, 1);
  EXPECT_FALSE(first.ok);
  EXPECT_TRUE(has_prefix(first.detected, v, "thumb_down@"));
  const loop::TraceRow& second = r1.panel.recent[1];
  EXPECT_EQ(second.shown_feedback, 0);
  EXPECT_TRUE(second.ok);
  EXPECT_TRUE(has_prefix(second.detected, v, "thumb_up@"));
  EXPECT_EQ(r1.panel.counters.feedback_gestures, 2);
  EXPECT_EQ(r1.panel.counters.manipulations, 1);
  // complement feedback (equation 4) from the thumb_down, then the ok: T has cells
  EXPECT_FALSE(r1.panel.table.empty());

  const ViewReport r2 = run_viewer(a, kDefault);
  ASSERT_EQ(r2.panel.recent.size(), r1.panel.recent.size());
  for (std::size_t i = 0; i < r1.panel.recent.size(); ++i) {
    EXPECT_EQ(r2.panel.recent[i].action, r1.panel.recent[i].action);
    EXPECT_EQ(r2.panel.recent[i].ok, r1.panel.recent[i].ok);
    EXPECT_EQ(r2.panel.recent[i].detected, r1.panel.recent[i].detected);
  }
  EXPECT_EQ(r2.panel.seen.views, r1.panel.seen.views);
  EXPECT_EQ(r2.panel.seen.confidence, r1.panel.seen.confidence);
  EXPECT_EQ(r2.panel.phase, r1.panel.phase);
  EXPECT_EQ(r2.panel.counters.nt_s, r1.panel.counters.nt_s);
}

// the demo writes one PNG and one video frame per pause; the video opens with the frames
TEST(Demo, VideoHasTheFramesWritten) {
  const fs::path d = tmp_dir("demo");
  DemoArgs a;
  a.scenario = one_table_camera(d);  // the worker's context beside the demo's own
  a.out = (d / "out").string();
  a.steps = 4;
  a.width = 320;
  a.height = 240;
  a.quiet = true;
  const DemoResult r = run_demo(a, kDefault);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(r.frames_dir))
    if (e.path().extension() == ".png") ++pngs;
  EXPECT_EQ(pngs, r.frames);
  EXPECT_GE(r.frames, 2 * a.steps);
  cv::VideoCapture cap(r.video);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(r.video_frames, r.frames);  // one video frame per picture without --real-time
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)), r.frames);
  // issue 19: MP4 where OpenCV can write it, AVI otherwise, named by what it is
  EXPECT_TRUE((fs::path(r.video).extension() == ".mp4" && r.codec != "Motion JPEG") ||
              (fs::path(r.video).extension() == ".avi" && r.codec == "Motion JPEG"))
      << r.video << " " << r.codec;
  // the step counter only moves forward (it once went t = 1, 0, 2, 1, 2 on feedback frames),
  // and the captions follow the phase: no "waiting for your feedback" once the row settled
  ASSERT_EQ(r.rows.size(), static_cast<std::size_t>(r.frames));
  bool feedback_seen = false;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(r.rows[i], r.rows[i - 1]) << "picture " << i;
    }
    if (r.phases[i] == "feedback") {
      feedback_seen = true;
      EXPECT_NE(r.captions[i].find("waiting for your feedback"), std::string::npos) << i;
    }
    if (r.phases[i] == "end") {
      EXPECT_EQ(r.captions[i].find("waiting"), std::string::npos) << r.captions[i];
      EXPECT_EQ(r.rows[i], r.rows[i - 1]) << "the row settled is the one announced";
    }
  }
  EXPECT_TRUE(feedback_seen) << "the camera scenario looks back for the feedback";
  EXPECT_EQ(r.rows.back(), a.steps);
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH)), 320);
  cv::Mat first;
  ASSERT_TRUE(cap.read(first));
  EXPECT_EQ(first.rows, 240);
}

// issue 19: with real-time pacing each picture is held for the simulated time to the next
// pause, so the video lasts as long as the episode's simulated time (to a frame per pause)
TEST(Demo, RealTimePacingFollowsSimulatedTime) {
  const fs::path d = tmp_dir("demo_rt");
  DemoArgs a;
  a.scenario = one_table_camera(d);
  a.out = (d / "out").string();
  a.steps = 2;
  a.width = 160;
  a.height = 120;
  a.fps = 4;
  a.real_time = true;
  a.video = "avi";
  a.inset = false;
  a.quiet = true;
  const DemoResult r = run_demo(a, kDefault);
  EXPECT_EQ(fs::path(r.video).extension(), ".avi");
  EXPECT_EQ(r.codec, "Motion JPEG");
  EXPECT_GT(r.video_frames, 2 * r.frames);  // gazes and detections last seconds each
  cv::VideoCapture cap(r.video);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)), r.video_frames);
}

// issue 19: the head camera's view is drawn into the top right corner of every picture (and
// left out with --no-inset): there the pictures differ, below the inset they are the same
TEST(Demo, HeadCameraInsetInTheTopRightCorner) {
  const fs::path d = tmp_dir("demo_inset");
  DemoArgs a;
  a.scenario = one_table(d);
  a.steps = 1;
  a.width = 320;
  a.height = 240;
  a.video = "avi";
  a.quiet = true;
  a.out = (d / "with").string();
  const DemoResult with = run_demo(a, kDefault);
  a.inset = false;
  a.out = (d / "without").string();
  const DemoResult without = run_demo(a, kDefault);
  ASSERT_EQ(with.frames, without.frames);
  const cv::Mat w = cv::imread((fs::path(with.frames_dir) / "0001.png").string());
  const cv::Mat wo = cv::imread((fs::path(without.frames_dir) / "0001.png").string());
  ASSERT_FALSE(w.empty());
  ASSERT_EQ(w.size(), wo.size());
  const int iw = 320 / 4, ih = iw * 3 / 4;
  const cv::Rect corner(320 - iw - 12, 30, iw, ih);
  EXPECT_GT(cv::norm(w(corner), wo(corner), cv::NORM_L1) / corner.area(), 5.0)
      << "no inset drawn";
  const cv::Rect below(0, 120, 320, 80);  // the scene under the inset, above the caption
  EXPECT_EQ(cv::norm(w(below), wo(below), cv::NORM_L1), 0.0);
}

// issue 18: on a HiDPI display (a framebuffer of 2x2 pixels per screen unit) ImGui's panels
// are placed in screen units and the inset is blitted in pixels: it once put the panels at
// framebuffer coordinates, off the window's right half
TEST(ViewerLayout, HiDpiPlacesPanelsInScreenUnitsAndBlitsInPixels) {
  const WindowLayout lo = window_layout(1280, 800, 1280, 800, 320, 240);
  EXPECT_EQ(lo.inset_x, 1280 - 320 - 8);
  EXPECT_EQ(lo.blit_x, lo.inset_x);
  EXPECT_EQ(lo.blit_y, 800 - 240 - 8);  // GL's y runs bottom up
  EXPECT_EQ(lo.blit_w, 320);
  const WindowLayout hi = window_layout(1280, 800, 2560, 1600, 320, 240);
  EXPECT_DOUBLE_EQ(hi.scale_x, 2.0);
  EXPECT_EQ(hi.inset_x, 1280 - 320 - 8);  // the same place on the screen
  EXPECT_EQ(hi.inset_w, 320);
  EXPECT_EQ(hi.blit_x, 2 * (1280 - 320 - 8));
  EXPECT_EQ(hi.blit_y, 1600 - 2 * (240 + 8));
  EXPECT_EQ(hi.blit_w, 640);
  EXPECT_EQ(hi.blit_h, 480);
}

// issue 18: an idle window waits for events instead of spinning, and a minimised one too
TEST(ViewerPacing, QuietOrMinimisedWindowsWait) {
  PaceInput p;
  EXPECT_EQ(idle_wait_s(p), 0.0);  // just changed: draw at once
  p.quiet_frames = 5;
  EXPECT_GE(idle_wait_s(p), 0.1);  // paused and nothing moves
  p.playing = true;
  EXPECT_GT(idle_wait_s(p), 0.0);
  EXPECT_LE(idle_wait_s(p), 0.05);  // the worker's next pause shows within a frame or two
  p = PaceInput{};
  p.minimised = true;
  EXPECT_GE(idle_wait_s(p), 0.1);
}

// the same in the window: paused, with no input, 13 interactive frames take seconds (three at
// once, then up to 0.25 s each), not what a spinning loop takes (it ran as fast as frames
// draw: 10.8 fps under Xvfb on the loaded 2-core machine, 1.2 s for the 13)
TEST(Viewer, AnIdleWindowDoesNotSpin) {
  const fs::path d = tmp_dir("idle");
  ViewArgs a;
  a.scenario = one_table(d);
  a.frames = 0;  // interactive
  a.keys = "12:q";
  a.paused = true;
  a.quiet = true;
  const ViewReport rep = run_viewer(a, kDefault);
  EXPECT_EQ(rep.frames, 13);
  EXPECT_GT(rep.seconds, 2.0) << rep.fps << " fps";
  EXPECT_LT(rep.fps, 6.5);
}

// issue 16: a view that changes frame after frame is drawn reduced, a change after a still
// spell at full size at once, and a reduced image sharp once the view has rested kSettleS
TEST(ViewerPacing, AMovingViewIsDrawnReducedAndSharpOnceItRests) {
  SceneDrawInput in;
  in.changed = true;
  in.now_s = 5.0;
  EXPECT_EQ(scene_draw(in), SceneDraw::full);  // the first change after a still spell
  in.changed_before = true;
  EXPECT_EQ(scene_draw(in), SceneDraw::reduced);  // orbiting: it changed on the frame before
  in.changed_before = false;
  in.last_change_s = 5.0 - 0.05;
  EXPECT_EQ(scene_draw(in), SceneDraw::reduced);  // playing at speed 16: a pause every 0.05 s
  in.last_change_s = 5.0 - 0.2;
  EXPECT_EQ(scene_draw(in), SceneDraw::full);  // at speed 4, a pause every 0.2 s
  in.changes_soon = true;  // at speed 8 the next pause is due in 0.1 s: it cannot rest
  EXPECT_EQ(scene_draw(in), SceneDraw::reduced);
  in.changes_soon = false;
  in.rest = true;
  in.changed_before = true;
  EXPECT_EQ(scene_draw(in), SceneDraw::full);  // a scripted run's last frame
  in = SceneDrawInput{};
  in.now_s = 5.0;
  in.last_change_s = 5.0 - 0.1;
  in.shown_reduced = true;
  EXPECT_EQ(scene_draw(in), SceneDraw::keep);  // not rested long enough
  in.last_change_s = 5.0 - kSettleS;
  EXPECT_EQ(scene_draw(in), SceneDraw::full);  // rested: sharpened
  in.shown_reduced = false;
  EXPECT_EQ(scene_draw(in), SceneDraw::keep);  // already sharp: only blitted
  // an interactive window that waits for events wakes in time to sharpen
  PaceInput p;
  p.quiet_frames = 5;
  p.sharpen_in_s = 0.07;
  EXPECT_DOUBLE_EQ(idle_wait_s(p), 0.07);
}

// issue 16: the camera orbits for five frames (left arrow at frames 1-5), then rests. The
// moving frames are drawn at half the width and height, the frame 0.2 s (six scripted frames)
// after the last move at full size; the resting screenshot is the full render of the viewer's
// camera, and a screenshot taken while moving is the same scene, scaled up from a reduced image
TEST(Viewer, AnOrbitingViewIsDrawnReducedAndSharpAtRest) {
  const fs::path d = tmp_dir("orbit");
  ViewArgs a;
  a.scenario = one_table(d);
  a.frames = 16;
  a.paused = true;  // only the camera moves
  a.keys = "1:left,2:left,3:left,4:left,5:left";
  a.screenshot = (d / "rest.png").string();
  a.quiet = true;
  const ViewReport rest = run_viewer(a, kDefault);
  EXPECT_EQ(rest.draw_log, "Frrrrr.....F....");
  EXPECT_EQ(rest.reduced_draws, 5);
  EXPECT_EQ(rest.image_width, rest.width);  // the image shown at the end is the full one
  EXPECT_EQ(rest.image_height, rest.height);

  a.frames = 5;  // stop while moving, and keep the last frame as the motion drew it
  a.rest_at_last_frame = false;
  a.screenshot = (d / "moving.png").string();
  const ViewReport moving = run_viewer(a, kDefault);
  EXPECT_EQ(moving.draw_log, "Frrrr");
  EXPECT_EQ(moving.image_width, moving.width / kReducedDivisor);
  EXPECT_EQ(moving.image_height, moving.height / kReducedDivisor);
  a.rest_at_last_frame = true;  // the same run's last frame drawn at rest
  a.screenshot = (d / "stopped.png").string();
  EXPECT_EQ(run_viewer(a, kDefault).draw_log, "FrrrF");

  const cv::Mat r = cv::imread((d / "rest.png").string(), cv::IMREAD_COLOR);
  const cv::Mat m = cv::imread((d / "moving.png").string(), cv::IMREAD_COLOR);
  const cv::Mat st = cv::imread((d / "stopped.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(r.empty() || m.empty() || st.empty());
  ASSERT_EQ(m.size(), st.size());
  const RobotPixels sharp = robot_pixels(r, rest, a.scenario);
  ASSERT_GT(sharp.robot, 2000) << "the robot is not in the middle of the view";
  EXPECT_GT(sharp.matches_render, 0.95 * sharp.robot) << sharp.matches_render << " of " << sharp.robot;
  const RobotPixels stopped = robot_pixels(st, moving, a.scenario);
  EXPECT_GT(stopped.matches_render, 0.95 * stopped.robot);
  // moving: the robot where it is, its edges softer (half the pixels across, scaled up)
  const RobotPixels blurred = robot_pixels(m, moving, a.scenario);
  EXPECT_GT(blurred.differs_from_bg, 0.9 * blurred.robot);
  EXPECT_GT(blurred.matches_render, 0.6 * blurred.robot);
  EXPECT_LT(blurred.matches_render, stopped.matches_render);
  // the same view either way: the two differ little on the whole, most near edges
  cv::Mat diff;
  cv::absdiff(m, st, diff);
  const cv::Scalar md = cv::mean(diff);
  EXPECT_LT(md[0] + md[1] + md[2], 12.0);
  EXPECT_GT(md[0] + md[1] + md[2], 0.05) << "the moving frame was not reduced";
}

// issue 16: the head camera's inset follows the main view: drawn with the coarser shadow map
// while the episode plays frame after frame, and drawn again with the full one when the main
// view is sharpened at rest (paused at frame 3: its last change was frame 2, 0.2 s before 8)
TEST(Viewer, TheInsetIsDrawnAgainSharpWhenTheViewRests) {
  const fs::path d = tmp_dir("inset");
  ViewArgs a;
  a.scenario = one_table(d);
  a.frames = 10;
  a.keys = "3:space";
  a.quiet = true;
  const ViewReport r = run_viewer(a, kDefault);
  EXPECT_EQ(r.draw_log, "Frr.....F.");
  EXPECT_EQ(r.inset_log, "Fcc.....F.");
  EXPECT_EQ(r.inset_draws, 4);
}
