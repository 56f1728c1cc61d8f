// The renderer (src/render) and the cameras of the scene (src/perception/scene_view):
// projection to the pixel and the millimetre, golden images, ids against depth edges, a gaze
// that moves the head camera's view, and clear errors. Runs headless: DISPLAY is unset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/scene_view.h"
#include "physical/physical_world.h"
#include "render/context.h"
#include "render/gl.h"
#include "render/gl_object.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "robot/gaze.h"
#include "robot/robot_model.h"
#include "sim/sim_world.h"
#include "task/table_assembly.h"
#include "task/task_vocabulary.h"

namespace {

namespace fs = std::filesystem;

render::HeadlessContext& context() {
  static std::unique_ptr<render::HeadlessContext> c = render::HeadlessContext::create();
  return *c;
}

render::Renderer& renderer() {
  context();
  static render::Renderer r(PILSIM_SOURCE_DIR);
  return r;
}

const robot::RobotModel& robin() {
  static const robot::RobotModel m =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  return m;
}

// the default scene at the start of an episode: Robin at rest, 12 legs on the rack
struct StartScene {
  sim::SceneSpec spec;
  sim::SimWorld sim;
  physical::PhysicalWorld world;
  StartScene()
      : sim(robin(), spec, PILSIM_SOURCE_DIR),
        world(task::TableAssembly(task::TaskVocabulary::paper(), task::TaskLayout{}), sim, {}) {}
};

StartScene& start_scene() {
  static StartScene s;
  return s;
}

// the start scene's bodies and a 320x240 overview camera on it, the context made first
struct OverviewShot {
  std::vector<render::Body> bodies;
  render::Camera cam;
};
OverviewShot start_overview_320() {
  context();
  const auto K = render::Intrinsics::from_hfov(320, 240, 65.0);
  return {perception::to_bodies(start_scene().sim.snapshot()), perception::overview_camera(K)};
}

// the centroid of the pixels with instance id `id`, and how many there are
std::pair<Eigen::Vector2d, int> centroid(const cv::Mat& ids, int id) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int r = 0; r < ids.rows; ++r)
    for (int c = 0; c < ids.cols; ++c)
      if (ids.at<int32_t>(r, c) == id) {
        sum += Eigen::Vector2d(c, r);
        ++n;
      }
  return {n ? Eigen::Vector2d(sum / n) : sum, n};
}

TEST(Context, HeadlessWithoutDisplay) {
  // ctest runs this program with DISPLAY unset: the context needs no X server
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
  const render::HeadlessContext& c = context();
  EXPECT_FALSE(c.renderer().empty());
  EXPECT_TRUE(c.platform() == "device" || c.platform() == "surfaceless") << c.platform();
  EXPECT_NE(c.description().find("OpenGL 4."), std::string::npos) << c.description();
}

TEST(Context, AWrongDeviceIndexIsNamed) {
  context();
  setenv("PILSIM_EGL_DEVICE", "97", 1);
  try {
    render::HeadlessContext::create();
    ADD_FAILURE() << "expected a RenderError";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("PILSIM_EGL_DEVICE=97"), std::string::npos) << e.what();
  }
  setenv("PILSIM_EGL_DEVICE", "one", 1);
  EXPECT_THROW(render::HeadlessContext::create(), render::RenderError);
  unsetenv("PILSIM_EGL_DEVICE");
  context().make_current();
}

TEST(Camera, ProjectAndUnprojectAgree) {
  const auto K = render::Intrinsics::from_hfov(640, 480, 65.0);
  EXPECT_NEAR(K.hfov_deg(), 65.0, 1e-9);
  const render::Camera cam = render::Camera::look_at({0.2, -1.0, 1.4}, {0.8, 0.2, 0.7}, K);
  const Eigen::Vector3d p(0.9, 0.1, 0.75);
  const auto uvz = cam.project(p);
  ASSERT_TRUE(uvz);
  EXPECT_LT((cam.unproject(uvz->x(), uvz->y(), uvz->z()) - p).norm(), 1e-12);
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0.2, -3.0, 1.4)));  // behind the camera
  // the target of look_at lands on the principal point
  const auto c = cam.project({0.8, 0.2, 0.7});
  EXPECT_NEAR(c->x(), K.cx, 1e-9);
  EXPECT_NEAR(c->y(), K.cy, 1e-9);
}

// a known 3D point lands on its computed pixel within 1 px, and its depth within 1 mm
TEST(Renderer, KnownPointsLandOnTheirPixelAndDepth) {
  const auto K = render::Intrinsics::from_hfov(640, 480, 65.0);
  const render::Camera cam = render::Camera::look_at({0.1, -0.9, 1.3}, {0.7, 0.1, 0.8}, K);
  // points given in the camera frame, spread over the image and over depth
  const std::vector<Eigen::Vector3d> in_camera{{0, 0, 1.0},       {0.31, -0.22, 1.1},
                                               {-0.37, 0.26, 0.9}, {0.05, 0.12, 2.3},
                                               {-0.61, -0.41, 1.6}, {0.72, 0.5, 1.5}};
  std::vector<render::Body> bodies;
  const double half = 0.001;  // the plates are 2 mm thick
  for (std::size_t i = 0; i < in_camera.size(); ++i) {
    render::Body b;
    b.name = "plate" + std::to_string(i);
    b.mesh = "primitive:box";
    b.X_WB.linear() = cam.X_WC.linear();  // faces parallel to the image plane
    b.X_WB.translation() = cam.X_WC * (in_camera[i] + Eigen::Vector3d(0, 0, half));
    const double side = 0.01 * in_camera[i].z();  // about 5 px wide at any depth
    b.scale = Eigen::Vector3d(side, side, 2 * half);
    b.colour = Eigen::Vector3d(0.9, 0.2, 0.1);
    bodies.push_back(b);
  }
  const render::Frame f = renderer().render(bodies, cam);
  ASSERT_EQ(f.rgb.cols, 640);
  ASSERT_EQ(f.rgb.rows, 480);
  for (std::size_t i = 0; i < in_camera.size(); ++i) {
    const Eigen::Vector3d p_W = cam.X_WC * in_camera[i];
    const auto uvz = cam.project(p_W);
    ASSERT_TRUE(uvz);
    const auto [c, n] = centroid(f.ids, static_cast<int>(i + 1));
    ASSERT_GT(n, 4) << "plate " << i << " not seen";
    EXPECT_LT((c - uvz->head<2>()).norm(), 1.0)
        << "plate " << i << " at " << c.transpose() << ", computed " << uvz->head<2>().transpose();
    const int u = static_cast<int>(std::lround(uvz->x())), v = static_cast<int>(std::lround(uvz->y()));
    EXPECT_NEAR(f.depth.at<float>(v, u), in_camera[i].z(), 1e-3) << "plate " << i;
    EXPECT_EQ(f.names[i], "plate" + std::to_string(i));
  }
}

// every pixel has an id exactly where it has a depth; depth jumps are id edges
TEST(Renderer, InstanceMaskAgreesWithDepthEdges) {
  StartScene& s = start_scene();
  const auto K = render::Intrinsics::from_hfov(640, 480, 65.0);
  const auto bodies = perception::to_bodies(s.sim.snapshot());
  for (const render::Camera& cam :
       {perception::overview_camera(K), perception::head_camera(s.sim, K),
        render::Camera::look_at({0.3, -0.3, 1.9}, {0.85, 0.2, 0.8}, K)}) {
    const render::Frame f = renderer().render(bodies, cam);
    int jumps = 0, jumps_on_id_edges = 0, drawn = 0;
    for (int r = 0; r < f.ids.rows; ++r)
      for (int c = 0; c < f.ids.cols; ++c) {
        const int id = f.ids.at<int32_t>(r, c);
        const float z = f.depth.at<float>(r, c);
        ASSERT_EQ(id == 0, z == 0.0f) << "pixel " << c << "," << r;
        drawn += id != 0;
        for (auto [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}}) {
          if (r + dr >= f.ids.rows || c + dc >= f.ids.cols) continue;
          const float z2 = f.depth.at<float>(r + dr, c + dc);
          if (z == 0.0f || z2 == 0.0f) continue;
          if (std::abs(z - z2) > 0.15f * std::min(z, z2)) {
            ++jumps;
            jumps_on_id_edges += id != f.ids.at<int32_t>(r + dr, c + dc);
          }
        }
      }
    EXPECT_GT(drawn, 640 * 480 / 5);
    ASSERT_GT(jumps, 100);
    EXPECT_GE(jumps_on_id_edges, 0.95 * jumps) << jumps_on_id_edges << " of " << jumps;
  }
}

// the head camera follows the KIT head's kinematics: after a gaze the target is in the
// middle of the image, and a marker there is what the centre pixel shows
TEST(Renderer, AGazeMovesTheHeadCameraView) {
  StartScene& s = start_scene();
  const auto K = render::Intrinsics::from_hfov(640, 480, 65.0);
  const robot::HeadGaze gaze(robin());
  const Eigen::VectorXd q0 = s.sim.joint_positions();
  const render::Camera before = perception::head_camera(s.sim, K);
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.9, 0.0, 1.0), Eigen::Vector3d(1.2, -0.35, 1.1)}) {
    const robot::GazeResult g = gaze.look_at(q0, target);
    ASSERT_TRUE(g.reached) << g.message;
    s.sim.reset_joints(g.q);
    const render::Camera cam = perception::head_camera(s.sim, K);
    const auto uv = cam.project(target);
    ASSERT_TRUE(uv);
    EXPECT_NEAR(uv->x(), K.cx, 6.0);  // the gaze tolerance, 0.5 degrees, is about 4.4 px
    EXPECT_NEAR(uv->y(), K.cy, 6.0);
    EXPECT_GT((cam.X_WC.translation() - before.X_WC.translation()).norm() +
                  Eigen::AngleAxisd(cam.X_WC.linear().transpose() * before.X_WC.linear()).angle(),
              0.05);
    auto bodies = perception::to_bodies(s.sim.snapshot());
    render::Body marker;
    marker.name = "marker";
    marker.mesh = "primitive:sphere";
    marker.X_WB.translation() = target;
    marker.scale = Eigen::Vector3d::Constant(0.03);
    marker.colour = Eigen::Vector3d(1, 0, 1);
    marker.unlit = true;
    bodies.push_back(marker);
    const render::Frame f = renderer().render(bodies, cam);
    const int centre_id = f.ids.at<int32_t>(static_cast<int>(std::lround(uv->y())),
                                            static_cast<int>(std::lround(uv->x())));
    ASSERT_GT(centre_id, 0);
    EXPECT_EQ(f.names[centre_id - 1], "marker");
    const cv::Vec3b px = f.rgb.at<cv::Vec3b>(static_cast<int>(std::lround(uv->y())),
                                             static_cast<int>(std::lround(uv->x())));
    EXPECT_EQ(px, cv::Vec3b(255, 0, 255));  // unlit magenta, in BGR
  }
  s.sim.reset_joints(q0);
}

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b, double* max_diff, double* share_over) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  cv::Mat flat = d.reshape(1);
  double mx = 0;
  cv::minMaxLoc(flat, nullptr, &mx);
  *max_diff = mx;
  *share_over = static_cast<double>(cv::countNonZero(flat > 32)) / static_cast<double>(flat.total());
  return cv::mean(flat)[0];
}

// golden images of the start scene, compared with a tolerance; regenerated only on purpose:
// PILSIM_UPDATE_GOLDEN=1 build/test_render --gtest_filter=Golden.*
TEST(Golden, StartSceneFromTheHeadAndTheOverview) {
  StartScene& s = start_scene();
  const auto K = render::Intrinsics::from_hfov(320, 240, 65.0);
  const auto bodies = perception::to_bodies(s.sim.snapshot());
  const bool update = std::getenv("PILSIM_UPDATE_GOLDEN") != nullptr;
  for (const auto& [name, cam] :
       {std::pair{std::string("head"), perception::head_camera(s.sim, K)},
        std::pair{std::string("overview"), perception::overview_camera(K)}}) {
    const render::Frame f = renderer().render(bodies, cam);
    const std::string file = std::string(PILSIM_TEST_DATA) + "/golden/" + name + "_rgb.png";
    const std::string dfile = std::string(PILSIM_TEST_DATA) + "/golden/" + name + "_depth.png";
    if (update) {
      fs::create_directories(fs::path(file).parent_path());
      render::write_png(f.rgb, file);
      render::write_png(render::depth_to_mm16(f.depth), dfile);
      continue;
    }
    const cv::Mat want = cv::imread(file, cv::IMREAD_COLOR);
    const cv::Mat want_depth = cv::imread(dfile, cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(want.empty()) << file << " missing (PILSIM_UPDATE_GOLDEN=1 writes it)";
    ASSERT_EQ(want.size(), f.rgb.size());
    double mx = 0, over = 0;
    const double mean = mean_abs_diff(f.rgb, want, &mx, &over);
    if (mean > 1.0 || over > 0.005) {
      const std::string got = (fs::temp_directory_path() / ("pilsim_golden_" + name + ".png")).string();
      render::write_png(f.rgb, got);
      ADD_FAILURE() << name << ": mean " << mean << ", max " << mx << ", share over 32: " << over
                    << "; this render is " << got;
    }
    EXPECT_LE(mx, 255.0);
    // depth: at most 1 mm apart where both drew, and the same pixels drawn but for edges
    const cv::Mat got_depth = render::depth_to_mm16(f.depth);
    int both = 0, close = 0, differ = 0;
    for (int r = 0; r < got_depth.rows; ++r)
      for (int c = 0; c < got_depth.cols; ++c) {
        const int a = got_depth.at<uint16_t>(r, c), b = want_depth.at<uint16_t>(r, c);
        if (a && b) {
          ++both;
          close += std::abs(a - b) <= 1;
        } else {
          differ += (a != 0) != (b != 0);
        }
      }
    EXPECT_GE(close, 0.995 * both) << name;
    EXPECT_LE(differ, 0.002 * static_cast<double>(got_depth.total())) << name;
  }
}

TEST(Renderer, RendersTheSceneNotABlank) {
  StartScene& s = start_scene();
  const auto K = render::Intrinsics::from_hfov(640, 480, 65.0);
  const render::Frame f = renderer().render(perception::to_bodies(s.sim.snapshot()),
                                            perception::overview_camera(K));
  // Robin's links and the user are in view, each with pixels of its own
  std::map<std::string, int> count;
  for (int r = 0; r < f.ids.rows; ++r)
    for (int c = 0; c < f.ids.cols; ++c)
      if (int id = f.ids.at<int32_t>(r, c)) ++count[f.names[id - 1]];
  for (const char* name : {"left_link4", "right_link2", "table", "user_body", "leg0", "floor"})
    EXPECT_GT(count[name], 50) << name;
  cv::Scalar mean, sd;
  cv::meanStdDev(f.rgb, mean, sd);
  EXPECT_GT(sd[0], 20.0);
}

TEST(Errors, AMissingMeshIsNamed) {
  render::Body b;
  b.name = "ghost";
  b.mesh = "no_such_mesh.glb";
  const auto K = render::Intrinsics::from_hfov(64, 48, 65.0);
  try {
    renderer().render({b}, render::Camera::look_at({0, 0, 1}, {1, 0, 1}, K));
    ADD_FAILURE() << "expected a RenderError";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("assets/meshes/no_such_mesh.glb"), std::string::npos)
        << e.what();
  }
  b.mesh = "primitive:torus";
  EXPECT_THROW(renderer().render({b}, render::Camera::look_at({0, 0, 1}, {1, 0, 1}, K)),
               render::RenderError);
}

TEST(Errors, ABrokenShaderIsNamed) {
  context();
  const fs::path dir = fs::temp_directory_path() / "pilsim_bad_shaders";
  fs::create_directories(dir);
  for (const char* f : {"shadow.vert", "shadow.frag", "scene.frag"})
    fs::copy_file(fs::path(PILSIM_SOURCE_DIR) / "shaders" / f, dir / f,
                  fs::copy_options::overwrite_existing);
  std::ofstream(dir / "scene.vert") << "#version 430 core\nvoid main() { this is not glsl }\n";
  try {
    render::Renderer r(PILSIM_SOURCE_DIR, dir.string());
    ADD_FAILURE() << "expected a RenderError";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "scene.vert").string()), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(ImageIo, DepthIsSixteenBitMillimetres) {
  cv::Mat d(1, 4, CV_32FC1);
  d.at<float>(0, 0) = 0.0f;
  d.at<float>(0, 1) = 1.2346f;
  d.at<float>(0, 2) = 70.0f;
  d.at<float>(0, 3) = 0.0004f;
  const cv::Mat mm = render::depth_to_mm16(d);
  ASSERT_EQ(mm.type(), CV_16UC1);
  EXPECT_EQ(mm.at<uint16_t>(0, 0), 0);
  EXPECT_EQ(mm.at<uint16_t>(0, 1), 1235);
  EXPECT_EQ(mm.at<uint16_t>(0, 2), 65535);
  EXPECT_EQ(mm.at<uint16_t>(0, 3), 0);
  cv::Mat ids(1, 3, CV_32SC1);
  ids.at<int32_t>(0, 0) = 0;
  ids.at<int32_t>(0, 1) = 1;
  ids.at<int32_t>(0, 2) = 2;
  const cv::Mat c = render::ids_to_colour(ids);
  EXPECT_EQ(c.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_NE(c.at<cv::Vec3b>(0, 1), c.at<cv::Vec3b>(0, 2));
}

// live GL names of textures and framebuffers in the current context (names are small integers)
std::pair<int, int> live_texture_and_framebuffer_names() {
  int tex = 0, fbo = 0;
  for (GLuint i = 1; i < 4096; ++i) {
    tex += glIsTexture(i) == GL_TRUE;
    fbo += glIsFramebuffer(i) == GL_TRUE;
  }
  return {tex, fbo};
}

// issue 18: the shadow map follows options().shadow_map_size (it once changed the viewport
// only, so the map was sampled at the wrong scale): after a change the render is the one a
// renderer made with that size gives, and the texture has that size
TEST(Renderer, ShadowMapSizeChangedThroughOptionsResizesTheTexture) {
  const auto [bodies, cam] = start_overview_320();
  render::Renderer r(PILSIM_SOURCE_DIR);
  const int default_size = render::RenderOptions{}.shadow_map_size;  // 1024 since issue 16
  EXPECT_EQ(r.shadow_map_texture_size(), default_size);
  const render::Frame first = r.render(bodies, cam);
  r.options().shadow_map_size = 512;
  const render::Frame changed = r.render(bodies, cam);
  EXPECT_EQ(r.shadow_map_texture_size(), 512);
  render::RenderOptions o;
  o.shadow_map_size = 512;
  render::Renderer fresh(PILSIM_SOURCE_DIR, "", o);
  const render::Frame want = fresh.render(bodies, cam);
  double mx = 0, over = 0;
  EXPECT_LT(mean_abs_diff(changed.rgb, want.rgb, &mx, &over), 0.01) << "max " << mx;
  // the size made a difference (the shadows' edges), and going back gives the first picture
  EXPECT_GT(mean_abs_diff(first.rgb, changed.rgb, &mx, &over), 0.01);
  r.options().shadow_map_size = default_size;
  const render::Frame back = r.render(bodies, cam);
  EXPECT_EQ(r.shadow_map_texture_size(), default_size);
  EXPECT_LT(mean_abs_diff(back.rgb, first.rgb, &mx, &over), 0.01) << "max " << mx;
}

// issue 18: a constructor that throws leaves no texture or framebuffer behind (the shadow
// map's were leaked), and a size the context cannot hold is named
TEST(Renderer, AFailedConstructorLeavesNoGlObjects) {
  context();
  renderer();
  const auto before = live_texture_and_framebuffer_names();
  for (int size : {0, -4, 1 << 20}) {
    render::RenderOptions o;
    o.shadow_map_size = size;
    try {
      render::Renderer r(PILSIM_SOURCE_DIR, "", o);
      ADD_FAILURE() << "expected a RenderError for shadow_map_size " << size;
    } catch (const render::RenderError& e) {
      EXPECT_NE(std::string(e.what()).find("shadow"), std::string::npos) << e.what();
    }
    EXPECT_EQ(live_texture_and_framebuffer_names(), before) << "shadow_map_size " << size;
  }
  // a renderer that goes deletes its names too
  { render::Renderer r(PILSIM_SOURCE_DIR); }
  EXPECT_EQ(live_texture_and_framebuffer_names(), before);
}

// GL errors are reported, not ignored; KHR_debug messages reach the given sink
TEST(Renderer, GlErrorsAreReportedAndDebugOutputReachesItsSink) {
  context();
  render::check_gl("a clean context");
  glEnable(0xDEAD);  // not a capability: GL_INVALID_ENUM
  try {
    render::check_gl("after glEnable(0xDEAD)");
    ADD_FAILURE() << "expected a RenderError";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("after glEnable(0xDEAD): GL_INVALID_ENUM"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(render::check_gl("drained"));
  std::ostringstream sink;
  ASSERT_TRUE(render::enable_gl_debug_output(&sink)) << "an OpenGL 4.3+ context has KHR_debug";
  glEnable(0xDEAD);
  glGetError();
  glDebugMessageCallback(nullptr, nullptr);
  glDisable(GL_DEBUG_OUTPUT);
  EXPECT_NE(sink.str().find("pilsim GL error"), std::string::npos) << sink.str();
}

// issue 18: without EGL_KHR_no_config_context the context is made with a config that renders
// OpenGL (it was created with EGL_NO_CONFIG_KHR unchecked)
TEST(Context, WithoutNoConfigContextAConfigIsChosen) {
  context();
  setenv("PILSIM_EGL_IGNORE_EXTENSIONS", "EGL_KHR_no_config_context", 1);
  std::unique_ptr<render::HeadlessContext> c;
  try {
    c = render::HeadlessContext::create();
  } catch (const render::RenderError& e) {
    unsetenv("PILSIM_EGL_IGNORE_EXTENSIONS");
    FAIL() << e.what();
  }
  unsetenv("PILSIM_EGL_IGNORE_EXTENSIONS");
  EXPECT_NE(c->description().find("EGL config"), std::string::npos) << c->description();
  {
    render::Renderer r(PILSIM_SOURCE_DIR);
    render::Body b;
    b.name = "box";
    b.mesh = "primitive:box";
    b.X_WB.translation() = Eigen::Vector3d(1, 0, 1);
    b.colour = Eigen::Vector3d(0.9, 0.1, 0.1);
    const auto K = render::Intrinsics::from_hfov(64, 48, 65.0);
    const render::Frame f = r.render({b}, render::Camera::look_at({0, 0, 1}, {1, 0, 1}, K));
    EXPECT_EQ(f.ids.at<int32_t>(24, 32), 1);
  }
  c.reset();
  context().make_current();
}

// issue 18: a face turned towards the camera is lit on its front even where its smoothed
// normal leans away from the camera (near a silhouette): the shader asks gl_FrontFacing. It
// flipped such normals by dot(n, v) and drew them dark. A quad facing the camera, with vertex
// normals leaning 11 degrees away from it, lit from the side they lean to.
TEST(Renderer, FrontFacesAreLitByTheirNormalNotFlippedBySilhouette) {
  context();
  const fs::path obj = fs::temp_directory_path() / ("pilsim_leaning_quad_" +
                                                    std::to_string(::getpid()) + ".obj");
  // the quad in y = 0, counter-clockwise seen from -y (the camera), normals (1, 0.2, 0)
  std::ofstream(obj) << "v -0.5 0 -0.5\nv 0.5 0 -0.5\nv 0.5 0 0.5\nv -0.5 0 0.5\n"
                        "vn 1 0.2 0\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";
  render::RenderOptions o;
  o.light.direction = Eigen::Vector3d(-0.6, 0.8, 0);  // towards the scene; lights +x, -y
  o.light.scene_centre = Eigen::Vector3d::Zero();
  o.light.scene_radius = 1.0;
  o.light.ambient = Eigen::Vector3d(0.05, 0.05, 0.05);
  render::Renderer r(PILSIM_SOURCE_DIR, "", o);
  render::Body b;
  b.name = "quad";
  b.mesh = obj.string();
  b.colour = Eigen::Vector3d(0.8, 0.8, 0.8);
  const auto K = render::Intrinsics::from_hfov(64, 48, 40.0);
  const render::Frame f = r.render({b}, render::Camera::look_at({0, -2, 0}, {0, 0, 0}, K));
  fs::remove(obj);
  ASSERT_EQ(f.ids.at<int32_t>(24, 32), 1);
  // lit: diffuse 0.43 of a 0.8 grey, about 150 of 255 after gamma; ambient alone is about 50
  const cv::Vec3b c = f.rgb.at<cv::Vec3b>(24, 32);
  EXPECT_GT(c[1], 120) << "the front face was drawn as if seen from behind";
}

}  // namespace

namespace {

// issue 16: a geometry-only render (the self-filter's mask) gives the lit render's depth and
// ids exactly, without a colour image and without drawing the shadow map
TEST(Renderer, GeometryShadingGivesTheLitRendersDepthAndIds) {
  const auto [bodies, cam] = start_overview_320();
  render::Renderer r(PILSIM_SOURCE_DIR);
  const render::Frame lit = r.render(bodies, cam);
  const int passes = r.shadow_passes() + r.shadow_passes_reused();
  const render::Frame geo = r.render(bodies, cam, render::Shading::geometry);
  EXPECT_TRUE(geo.rgb.empty());
  EXPECT_EQ(r.shadow_passes() + r.shadow_passes_reused(), passes) << "no shadow pass";
  EXPECT_EQ(cv::countNonZero(geo.ids != lit.ids), 0);
  cv::Mat diff;
  cv::absdiff(geo.depth, lit.depth, diff);
  double mx = 0;
  cv::minMaxLoc(diff, nullptr, &mx);
  EXPECT_EQ(mx, 0.0);
  EXPECT_GT(cv::countNonZero(geo.ids), geo.ids.total() / 2) << "the scene was drawn";
}

// issue 16: the shadow map is drawn again only when a caster moved; a reused map gives the
// picture a fresh renderer draws, and a moved caster's shadow moves with it
TEST(Renderer, TheShadowMapIsReusedOnlyWhileNothingMoves) {
  auto [bodies, cam] = start_overview_320();
  render::Renderer r(PILSIM_SOURCE_DIR);
  r.render(bodies, cam);
  const render::Frame again = r.render(bodies, cam);
  EXPECT_EQ(r.shadow_passes(), 1);
  EXPECT_EQ(r.shadow_passes_reused(), 1);
  render::Renderer fresh(PILSIM_SOURCE_DIR);
  double mx = 0, over = 0;
  EXPECT_EQ(mean_abs_diff(again.rgb, fresh.render(bodies, cam).rgb, &mx, &over), 0.0);
  // the user's body steps 30 cm aside: its shadow on the floor goes with it
  for (render::Body& b : bodies)
    if (b.name == "user_body") b.X_WB.translation().y() += 0.3;
  const render::Frame moved = r.render(bodies, cam);
  EXPECT_EQ(r.shadow_passes(), 2);
  render::Renderer fresh2(PILSIM_SOURCE_DIR);
  EXPECT_EQ(mean_abs_diff(moved.rgb, fresh2.render(bodies, cam).rgb, &mx, &over), 0.0);
  // the floor is drawn but casts nothing: moving it leaves the map as it was
  for (render::Body& b : bodies)
    if (b.name == "floor") b.X_WB.translation().z() -= 0.001;
  r.render(bodies, cam);
  EXPECT_EQ(r.shadow_passes(), 2);
}

}  // namespace

namespace {

// a body's skin colour recolours only its mesh's parts of the material "skin": the mannequin's
// face in the user's own tone, its hair as modelled (sim::SimWorld::set_user_skin)
TEST(Renderer, ASkinColourRecoloursTheFaceNotTheHair) {
  context();
  render::Body head;
  head.name = "user_head";
  head.mesh = "mannequin_head.glb";
  // the face (+x) towards a camera 0.8 m in front of it, level with the skull's centre
  head.X_WB.translation() = Eigen::Vector3d(0, 0, 0);
  const auto K = render::Intrinsics::from_hfov(80, 80, 30.0);
  const render::Camera cam = render::Camera::look_at({0.8, 0, 0.17}, {0, 0, 0.17}, K);
  render::RenderOptions o;
  o.light.direction = Eigen::Vector3d(-1, 0, -0.3);  // from behind the camera
  render::Renderer r(PILSIM_SOURCE_DIR, "", o);
  const render::Frame plain = r.render({head}, cam);
  head.skin = Eigen::Vector3d(0.1, 0.9, 0.1);  // a green no skin has
  const render::Frame green = r.render({head}, cam);
  int face = 0, hair = 0, greened = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x) {
      if (plain.ids.at<int32_t>(y, x) != 1) continue;
      const cv::Vec3b p = plain.rgb.at<cv::Vec3b>(y, x), g = green.rgb.at<cv::Vec3b>(y, x);
      // the mesh's skin (0.87, 0.68, 0.55) is light, its hair (0.24, 0.16, 0.10) dark (BGR)
      if (p[2] > 110) ++face;
      if (g[1] > g[2] + 40 && g[1] > g[0] + 40) ++greened;
      // the hair is drawn the same either way
      if (p[2] < 90 && p == g) ++hair;
    }
  ASSERT_GT(face, 300) << "the face is in view";
  EXPECT_GE(greened, 0.95 * face) << "the face took the skin colour";
  EXPECT_LE(greened, 1.05 * face);
  EXPECT_GT(hair, 50) << "the hair kept its own colour";
}

}  // namespace
