#include "app/view/viewer.h"
#include "app/view/panels.h"
#include "app/view/window_pacing.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <tuple>

#include "loop/trace.h"
#include "app/factory.h"
#include "render/context.h"
#include "render/gl.h"
#include "render/gl_object.h"
#include "render/renderer.h"

namespace app::view {
namespace {

namespace fs = std::filesystem;

const std::map<int, std::string>& key_names() {
  static const std::map<int, std::string> m = {
      {GLFW_KEY_SPACE, "space"},     {GLFW_KEY_N, "n"},          {GLFW_KEY_U, "u"},
      {GLFW_KEY_D, "d"},             {GLFW_KEY_S, "s"},          {GLFW_KEY_A, "a"},
      {GLFW_KEY_1, "1"},             {GLFW_KEY_2, "2"},          {GLFW_KEY_3, "3"},
      {GLFW_KEY_4, "4"},             {GLFW_KEY_5, "5"},          {GLFW_KEY_6, "6"},
      {GLFW_KEY_7, "7"},             {GLFW_KEY_8, "8"},          {GLFW_KEY_9, "9"},
      {GLFW_KEY_TAB, "tab"},         {GLFW_KEY_EQUAL, "plus"},   {GLFW_KEY_KP_ADD, "plus"},
      {GLFW_KEY_MINUS, "minus"},     {GLFW_KEY_KP_SUBTRACT, "minus"},
      {GLFW_KEY_LEFT, "left"},       {GLFW_KEY_RIGHT, "right"},  {GLFW_KEY_UP, "up"},
      {GLFW_KEY_DOWN, "down"},       {GLFW_KEY_PAGE_UP, "pageup"},
      {GLFW_KEY_PAGE_DOWN, "pagedown"}, {GLFW_KEY_Q, "q"},       {GLFW_KEY_ESCAPE, "q"}};
  return m;
}

// what the window's callbacks collect between frames
struct Input {
  std::vector<std::string> keys;
  bool dragging_orbit = false, dragging_pan = false;
  double last_x = 0, last_y = 0;
  double scroll = 0;
  Orbit* orbit = nullptr;
  int events = 0;  // input events seen (ImGui's own included): the frame is not quiet
};

Input* input_of(GLFWwindow* w) { return static_cast<Input*>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow* w, int key, int, int action, int) {
  ++input_of(w)->events;
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
  const auto it = key_names().find(key);
  if (it != key_names().end()) input_of(w)->keys.push_back(it->second);
}

void on_button(GLFWwindow* w, int button, int action, int) {
  Input& in = *input_of(w);
  ++in.events;
  const bool down = action == GLFW_PRESS;
  if (down && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
  glfwGetCursorPos(w, &in.last_x, &in.last_y);
  if (button == GLFW_MOUSE_BUTTON_LEFT) in.dragging_orbit = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE)
    in.dragging_pan = down;
}

void on_cursor(GLFWwindow* w, double x, double y) {
  Input& in = *input_of(w);
  ++in.events;
  const double dx = x - in.last_x, dy = y - in.last_y;
  in.last_x = x;
  in.last_y = y;
  if (in.dragging_orbit) in.orbit->rotate(-dx * 0.005, dy * 0.005);
  if (in.dragging_pan) in.orbit->pan(-dx * 0.002 * in.orbit->distance, dy * 0.002 * in.orbit->distance);
}

void on_scroll(GLFWwindow* w, double, double dy) {
  ++input_of(w)->events;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) return;
  input_of(w)->orbit->zoom(std::pow(0.9, dy));
}

// "FRAME:KEY,..." -> frame -> keys
std::multimap<int, std::string> parse_keys(const std::string& s) {
  std::multimap<int, std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto colon = item.find(':');
    int frame = -1;
    try {
      if (colon != std::string::npos) frame = std::stoi(item.substr(0, colon));
    } catch (const std::exception&) {
      frame = -1;
    }
    const std::string key = colon == std::string::npos ? "" : item.substr(colon + 1);
    if (frame < 0 || !known_key(key))
      throw InputError("--keys: expected FRAME:KEY items (KEY one of space, n, u, d, s, a, 1-9, "
                       "tab, plus, minus, left, right, up, down, pageup, pagedown, q), got '" +
                       item + "'");
    out.emplace(frame, key);
  }
  return out;
}

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}


}  // namespace

bool known_key(const std::string& name) {
  for (const auto& [k, n] : key_names())
    if (n == name) return true;
  return false;
}

Orbit Orbit::overview() {
  Orbit o;
  const Eigen::Vector3d eye(0.55, -2.6, 2.3);
  o.target = Eigen::Vector3d(0.8, 0.0, 0.75);
  const Eigen::Vector3d d = o.target - eye;
  o.distance = d.norm();
  o.yaw = std::atan2(d.y(), d.x());
  o.pitch = std::asin(-d.z() / o.distance);
  return o;
}

Eigen::Vector3d Orbit::eye() const {
  const Eigen::Vector3d d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                          -std::sin(pitch));
  return target - distance * d;
}

render::Camera Orbit::camera(int width, int height) const {
  return render::Camera::look_at(eye(), target,
                                 render::Intrinsics::from_hfov(width, height, hfov_deg));
}

void Orbit::rotate(double dyaw, double dpitch) {
  yaw += dyaw;
  pitch = std::clamp(pitch + dpitch, -1.45, 1.45);
}

void Orbit::pan(double right, double up) {
  const Eigen::Vector3d z = (target - eye()).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = x.cross(z);
  target += right * x + up * y;
}

void Orbit::zoom(double f) { distance = std::clamp(distance * f, 0.3, 20.0); }

namespace {

void apply_key(const std::string& k, Ui& ui, Orbit& orbit, Session& s) {
  const pil::Vocabulary& v = s.vocab();
  if (k == "space") ui.playing = !ui.playing;
  else if (k == "n") ui.step = true;
  else if (k == "u") s.key_feedback(0);
  else if (k == "d") s.key_feedback(1);
  else if (k == "s") s.key_silence();
  else if (k == "a") s.key_pass();
  else if (k.size() == 1 && k[0] >= '1' && k[0] <= '9') {
    const int g = k[0] - '1';
    if (g < v.num_gestures()) s.key_instruction(g);
  } else if (k == "tab") s.set_person_plays(!s.person_plays());
  else if (k == "plus") ui.speed = std::min(16.0, ui.speed * 2);
  else if (k == "minus") ui.speed = std::max(0.125, ui.speed / 2);
  else if (k == "left") orbit.rotate(0.15, 0);
  else if (k == "right") orbit.rotate(-0.15, 0);
  else if (k == "up") orbit.rotate(0, 0.1);
  else if (k == "down") orbit.rotate(0, -0.1);
  else if (k == "pageup") orbit.zoom(0.85);
  else if (k == "pagedown") orbit.zoom(1.0 / 0.85);
  else if (k == "q") ui.quit = true;
}

nlohmann::json report_json(const ViewReport& r, const pil::Vocabulary& v) {
  nlohmann::json j;
  j["frames"] = r.frames;
  j["seconds"] = r.seconds;
  j["fps"] = r.fps;
  j["width"] = r.width;
  j["height"] = r.height;
  j["gl"] = r.gl;
  j["scene_draws"] = r.scene_draws;
  j["reduced_draws"] = r.reduced_draws;
  j["draw_log"] = r.draw_log;
  j["scene_image"] = {r.image_width, r.image_height};
  j["inset_draws"] = r.inset_draws;
  j["inset_log"] = r.inset_log;
  const Eigen::Vector3d e = r.orbit.eye();
  j["camera"] = {{"eye", {e.x(), e.y(), e.z()}},
                 {"target", {r.orbit.target.x(), r.orbit.target.y(), r.orbit.target.z()}},
                 {"hfov_deg", r.orbit.hfov_deg}};
  const Panel& p = r.panel;
  nlohmann::json pj;
  pj["phase"] = p.phase;
  pj["step"] = p.step;
  pj["finished"] = p.finished;
  if (p.state)
    pj["state"] = {v.gesture(p.state->g), v.action(p.state->a), v.hand_state(p.state->h)};
  pj["prediction"] = p.prediction ? v.gesture(*p.prediction) : "";
  pj["hand"] = p.hand;
  pj["perception"] = p.perception;
  if (p.seen.views > 0)
    pj["seen"] = {{"views", p.seen.views},         {"shown", p.seen.shown},
                  {"detected", p.seen.detected},   {"best", p.seen.best},
                  {"confidence", p.seen.confidence}, {"taken", p.seen.taken}};
  if (!p.recent.empty()) {
    std::vector<std::string> labels;
    for (const loop::DetectedSign& d : p.recent.back().detected)
      labels.push_back(loop::detected_label(d, v));
    pj["last_row_detected"] = labels;
  }
  pj["caption"] = p.cue.caption;
  pj["gaze"] = p.cue.gaze_name;
  nlohmann::json cands = nlohmann::json::array();
  for (const Candidate& c : p.candidates)
    cands.push_back({{"action", v.action(c.action)}, {"p", c.p}, {"q", c.q}, {"score", c.score},
                     {"chosen", c.chosen}, {"rejected", c.rejected}, {"candidate", c.candidate}});
  pj["candidates"] = cands;
  pj["table_cells"] = p.table.size();
  const loop::Counters& c = p.counters;
  pj["counters"] = {{"instruction_gestures", c.instruction_gestures},
                    {"feedback_gestures", c.feedback_gestures},
                    {"manipulations", c.manipulations},
                    {"action_gazes", c.action_gazes},
                    {"face_gazes", c.face_gazes},
                    {"robot_actions", c.robot_actions()},
                    {"legs_delivered", c.legs_delivered}};
  j["panel"] = pj;
  return j;
}

}  // namespace

ViewReport run_viewer(const ViewArgs& a, const std::string& default_scenario) {
  const auto keys = parse_keys(a.keys);
  if (a.width < 320 || a.height < 240 || a.width > 8192 || a.height > 8192)
    throw InputError("--size: expected a window of 320x240 to 8192x8192");
  if (a.realtime && a.frames <= 0)
    throw InputError("--realtime: expected --frames N as well (an open window plays in real time)");
  Scenario sc = load_scenario(a.scenario.empty() ? default_scenario : a.scenario);
  if (a.noise_scale >= 0) sc.camera.sensor.noise_scale = a.noise_scale;
  SessionOptions so;
  so.method = a.method;
  so.seed = a.seed;
  so.max_steps = a.max_steps;
  so.alternate_face = a.alternate_face;
  so.person_plays = a.person;
  so.perception = a.perception;
  Session session(sc, so);  // the world first: bad input fails before a window opens

  if (!glfwInit()) throw render::RenderError("pilsim view: GLFW could not start (is DISPLAY set?)");
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GLFWwindow* win = glfwCreateWindow(a.width, a.height, "pilsim view", nullptr, nullptr);
  if (!win)
    throw render::RenderError(
        "pilsim view: no window with an OpenGL 4.3 core context (under Xvfb, Mesa's llvmpipe "
        "gives one: install libgl1-mesa-dri; or run with xvfb-run -a -s \"-screen 0 1280x800x24\")");
  glfwMakeContextCurrent(win);
  glfwSwapInterval(a.frames > 0 ? 0 : 1);
  render::enable_gl_debug_output_in_debug_builds();

  ViewReport rep;
  rep.orbit = Orbit::overview();
  Input input;
  input.orbit = &rep.orbit;
  glfwSetWindowUserPointer(win, &input);
  glfwSetKeyCallback(win, on_key);
  glfwSetMouseButtonCallback(win, on_button);
  glfwSetCursorPosCallback(win, on_cursor);
  glfwSetScrollCallback(win, on_scroll);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the same layout every start (and for scripts)
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(win, true);  // chains to the callbacks above
  ImGui_ImplOpenGL3_Init("#version 430");
  struct ImGuiDown {
    ~ImGuiDown() {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
  };
  {
    ImGuiDown imgui_down;
    rep.gl = render::describe_current_gl();
    if (!a.quiet) std::cerr << "pilsim view: " << rep.gl << "\n";
    // the main view is only blitted, never read back: its image holds the colour alone
    render::RenderOptions window_image;
    window_image.colour_only = true;
    render::Renderer main_view(asset_root(), "", window_image), inset_view(asset_root());
    // the scene is drawn again only when it changed (a new pause, the camera moved, the
    // window resized); otherwise the last offscreen image is blitted again. While the view
    // moves it is drawn reduced, and sharp once it rests (scene_draw, window_pacing.h): the
    // renderer keeps both sizes' framebuffers and shadow maps, so neither is reallocated
    std::tuple<int, double, double, double, Eigen::Vector3d, bool, int, int> drawn{
        -1, 0, 0, 0, Eigen::Vector3d::Zero(), false, 0, 0};
    const int full_shadow_map = main_view.options().shadow_map_size;
    double last_change_s = -1e9;
    bool shown_reduced = false, changed_before = false;
    int inset_drawn = -1;
    bool inset_coarse = false;  // the inset was drawn with the moving view's coarser shadow map
    const int inset_w = 320, inset_h = 240;
    const render::Intrinsics Kin =
        render::Intrinsics::from_hfov(inset_w, inset_h, sc.camera.hfov_deg);

    SeenTexture seen_tex;
    Ui ui;
    ui.detector_inset = a.detector_inset;
    ui.playing = !a.paused;
    ui.speed = a.speed;
    session.start();
    const auto t0 = std::chrono::steady_clock::now();
    auto last_release = t0;
    int frame = 0;
    PaceInput pace;
    int events_seen = 0;
    for (; !glfwWindowShouldClose(win) && !ui.quit && (a.frames == 0 || frame < a.frames);
         ++frame) {
      // scripted runs never wait; an interactive window sleeps until input (or the worker's
      // next pause is due) once frames have gone quiet, and while minimised
      const double wait = a.frames > 0 ? 0.0 : idle_wait_s(pace);
      if (wait > 0)
        glfwWaitEventsTimeout(wait);
      else
        glfwPollEvents();
      bool changed = !input.keys.empty() || keys.count(frame) > 0;
      for (auto [it, end] = keys.equal_range(frame); it != end; ++it)
        apply_key(it->second, ui, rep.orbit, session);
      for (const std::string& k : input.keys) apply_key(k, ui, rep.orbit, session);
      input.keys.clear();

      if (a.frames > 0 && !a.realtime) {
        // scripted: one pause per frame while playing, waited for, so runs repeat exactly
        session.wait_idle();
        if (ui.playing || ui.step) {
          session.release();
          session.wait_idle();
        }
        ui.step = false;
      } else {
        const auto now = std::chrono::steady_clock::now();
        const double since = std::chrono::duration<double>(now - last_release).count();
        if ((ui.step || (ui.playing && since >= kReleaseEveryS / ui.speed)) && session.idle() &&
            session.at_pause()) {
          session.release();
          last_release = now;
          ui.step = false;
        }
      }

      const Panel p = session.panel();
      Picture pic = session.picture();
      int fbw = 0, fbh = 0, winw = 0, winh = 0;
      glfwGetFramebufferSize(win, &fbw, &fbh);
      glfwGetWindowSize(win, &winw, &winh);
      pace.minimised = fbw <= 0 || fbh <= 0 || glfwGetWindowAttrib(win, GLFW_ICONIFIED);
      pace.playing = ui.playing;
      pace.worker_busy = !session.idle();
      if (pace.minimised) continue;
      // ImGui places panels in screen units, GL draws in framebuffer pixels (HiDPI)
      const WindowLayout L = window_layout(winw, winh, fbw, fbh, inset_w, inset_h);
      rep.width = fbw;
      rep.height = fbh;
      rep.camera = rep.orbit.camera(fbw, fbh);

      std::vector<render::Body> scene = pic.bodies;
      if (ui.show_cue && p.cue.valid) {
        highlight_target(p.cue, scene);
        for (render::Body& b : cue_bodies(p.cue)) scene.push_back(std::move(b));
      }
      const auto key = std::make_tuple(p.pauses, rep.orbit.yaw, rep.orbit.pitch,
                                       rep.orbit.distance, rep.orbit.target, ui.show_cue, fbw, fbh);
      const bool last = a.frames > 0 && frame + 1 == a.frames;
      SceneDrawInput sd;
      sd.changed = key != drawn;
      // a scripted run (not --realtime) counts frames of 1/30 s, so a script draws the same
      // frames reduced every time; a window and --realtime go by the clock
      sd.now_s = a.frames > 0 && !a.realtime
                     ? frame / 30.0
                     : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      sd.last_change_s = last_change_s;
      sd.shown_reduced = shown_reduced;
      sd.changed_before = changed_before;
      sd.changes_soon = ui.playing && kReleaseEveryS / ui.speed < kSettleS;
      sd.rest = last && a.rest_at_last_frame;
      const SceneDraw how = scene_draw(sd);
      if (sd.changed) last_change_s = sd.now_s;
      changed_before = sd.changed;
      if (how != SceneDraw::keep) {
        shown_reduced = how == SceneDraw::reduced;
        const int d = shown_reduced ? kReducedDivisor : 1;
        main_view.options().shadow_map_size = shown_reduced ? kReducedShadowMap : full_shadow_map;
        main_view.draw(scene, shown_reduced ? rep.orbit.camera(std::max(fbw / d, 1),
                                                               std::max(fbh / d, 1))
                                            : rep.camera);
        drawn = key;
        ++rep.scene_draws;
        rep.reduced_draws += shown_reduced;
        changed = true;
      }

      rep.image_width = main_view.drawn_width();
      rep.image_height = main_view.drawn_height();
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glViewport(0, 0, fbw, fbh);
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      main_view.blit(0, 0, fbw, fbh);
      render::Camera head = pic.head;
      head.K = Kin;
      // the inset follows the main view: a coarser shadow map while the view moves, and drawn
      // again with the full one when the main view is drawn sharp at rest
      const bool inset_drawn_now =
          inset_drawn != p.pauses || (inset_coarse && how == SceneDraw::full);
      if (inset_drawn_now) {
        inset_coarse = how == SceneDraw::reduced;
        inset_view.options().shadow_map_size = inset_coarse ? kReducedShadowMap : full_shadow_map;
        inset_view.draw(pic.bodies, head);
        ++rep.inset_draws;
        inset_drawn = p.pauses;
        changed = true;
      }
      if (a.frames > 0) {
        rep.draw_log += how == SceneDraw::keep ? '.' : shown_reduced ? 'r' : 'F';
        rep.inset_log += inset_drawn_now ? (inset_coarse ? 'c' : 'F') : '.';
      }
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      inset_view.blit(L.blit_x, L.blit_y, L.blit_w, L.blit_h);
      glViewport(0, 0, fbw, fbh);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      seen_tex.update(p.seen);
      draw_panels(p, session, ui, rep, L.window_w, L.window_h, inset_w, inset_h, seen_tex);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      if (last && !a.screenshot.empty()) {
        cv::Mat rgb(fbh, fbw, CV_8UC3);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, fbw, fbh, GL_RGB, GL_UNSIGNED_BYTE, rgb.data);
        cv::Mat bgr;
        cv::flip(rgb, rgb, 0);
        cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
        const fs::path out(a.screenshot);
        if (out.has_parent_path()) fs::create_directories(out.parent_path());
        if (!cv::imwrite(a.screenshot, bgr))
          throw std::runtime_error(a.screenshot + ": cannot write the screenshot");
      }
      glfwSwapBuffers(win);
      changed = changed || input.events != events_seen;
      events_seen = input.events;
      pace.quiet_frames = changed ? 0 : pace.quiet_frames + 1;
      pace.sharpen_in_s = shown_reduced ? std::max(0.0, kSettleS - (sd.now_s - last_change_s)) : -1;
      rep.panel = p;
      rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rep.frames = frame + 1;
      rep.fps = rep.seconds > 0 ? rep.frames / rep.seconds : 0;
    }
    // the panels as they are now (the last frame's copy is what the window showed)
  }
  glfwDestroyWindow(win);
  if (!a.report.empty()) {
    const fs::path out(a.report);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    std::ofstream f(a.report);
    f << report_json(rep, session.vocab()).dump(2) << "\n";
    if (!f) throw std::runtime_error(a.report + ": cannot write the report");
  }
  return rep;
}

int cmd_view(const ViewArgs& a, const std::string& default_scenario) {
  const ViewReport r = run_viewer(a, default_scenario);
  if (!a.quiet) {
    std::cout << "pilsim view: " << r.frames << " frames in " << fmt("%.2f", r.seconds) << " s ("
              << fmt("%.1f", r.fps) << " fps) at " << r.width << "x" << r.height
              << "; step " << r.panel.step << ", phase " << r.panel.phase << "\n";
    if (!a.screenshot.empty()) std::cout << "  wrote " << a.screenshot << "\n";
  }
  return 0;
}

}  // namespace app::view
