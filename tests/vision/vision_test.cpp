// The gesture detector (src/vision) and the gesture views (src/perception/gesture_view): the
// detector's geometry, clear model errors, and, on a rendered held-out set whose users and
// lighting were not in the training set, the shipped model's accuracy per class and its
// pointing-target error. Runs headless: DISPLAY is unset.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>

#include "app/dataset_cmd.h"
#include "app/scenario.h"
#include "perception/gesture_view.h"
#include "render/image_io.h"
#include "vision/gesture_detector.h"

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

std::string model_file() {
  return std::string(PILSIM_SOURCE_DIR) + "/assets/models/gesture_detector.yml";
}

app::GestureScene& scene() {
  static app::GestureScene s{app::Scenario{}};
  return s;
}

fs::path temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("pilsim_vision_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

TEST(VisionGeometry, RayMeetsTheTablePlane) {
  const auto p =
      vision::intersect_plane_z({1.2, 0.1, 1.1}, Vector3d(-0.5, 0.2, -0.7).normalized(), 0.75);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->z(), 0.75, 1e-12);
  EXPECT_NEAR(p->x(), 1.2 - 0.5 * 0.35 / 0.7, 1e-12);
  EXPECT_NEAR(p->y(), 0.1 + 0.2 * 0.35 / 0.7, 1e-12);
  // upwards or level: no hit
  EXPECT_FALSE(vision::intersect_plane_z({1, 0, 1}, {0, 0, 1}, 0.75));
  EXPECT_FALSE(vision::intersect_plane_z({1, 0, 1}, {1, 0, 0}, 0.75));
}

TEST(VisionGeometry, PinholeMatchesTheRenderCamera) {
  const auto K = render::Intrinsics::from_hfov(640, 480, 65.0);
  const render::Camera cam = render::Camera::look_at({0.1, 0.0, 1.6}, {1.4, 0.1, 1.2}, K);
  const vision::PinholeCamera pc = perception::pinhole(cam);
  const Vector3d p(1.1, 0.05, 1.05);
  const auto a = cam.project(p);
  const auto b = pc.project(p);
  ASSERT_TRUE(a && b);
  EXPECT_LT((*a - *b).norm(), 1e-9);
  EXPECT_LT((pc.unproject(b->x(), b->y(), b->z()) - p).norm(), 1e-12);
  EXPECT_FALSE(pc.project({-1.0, 0, 1.6}));
}

TEST(VisionGeometry, MedianPointOfAPlateFromDepth) {
  // a plate 1 m in front of a camera at the origin looking along +x (world)
  vision::PinholeCamera cam;
  cam.fx = cam.fy = 500;
  cam.cx = 320;
  cam.cy = 240;
  cam.X_WC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // z forward = +x, x right = -y, y down = -z
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(0));
  cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
  cv::rectangle(depth, cv::Rect(300, 200, 41, 31), cv::Scalar(1.0), cv::FILLED);
  cv::rectangle(mask, cv::Rect(300, 200, 41, 31), cv::Scalar(255), cv::FILLED);
  depth.at<float>(210, 310) = 5.0f;  // an outlier the median ignores
  const auto p = vision::median_point(depth, mask, cam);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 1.0, 1e-6);
  EXPECT_NEAR(p->y(), -(320.0 - 320) / 500, 1e-6);
  EXPECT_NEAR(p->z(), -(215.0 - 240) / 500, 1e-6);
  EXPECT_FALSE(vision::median_point(cv::Mat::zeros(480, 640, CV_32FC1), mask, cam));
}

TEST(VisionModel, MissingAndCorruptModelsAreNamed) {
  const fs::path dir = temp_dir("model");
  fs::create_directories(dir);
  const std::string missing = (dir / "nothing.yml").string();
  try {
    vision::GestureDetector::load(missing);
    ADD_FAILURE() << "expected a ModelError";
  } catch (const vision::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string junk = (dir / "junk.yml").string();
  std::ofstream(junk) << "this is: [not a model\n";
  try {
    vision::GestureDetector::load(junk);
    ADD_FAILURE() << "expected a ModelError";
  } catch (const vision::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(junk), std::string::npos) << e.what();
  }
  const std::string other = (dir / "other.yml").string();
  std::ofstream(other) << "%YAML:1.0\n---\ntag: something_else\n";
  EXPECT_THROW(vision::GestureDetector::load(other), vision::ModelError);
  // an untrained detector finds no gesture and cannot be saved
  vision::GestureDetector untrained;
  EXPECT_FALSE(untrained.trained());
  EXPECT_THROW(untrained.save((dir / "u.yml").string()), vision::ModelError);
  EXPECT_THROW(
      untrained.detect(cv::Mat(4, 4, CV_8UC1), cv::Mat(4, 4, CV_32FC1), vision::PinholeCamera{}),
      std::invalid_argument);
  fs::remove_all(dir);
}

TEST(VisionModel, TrainingIsDeterministic) {
  // the same samples in the same order give the same model file, byte for byte
  std::vector<std::vector<float>> X;
  std::vector<int> y;
  pil::Rng rng(3);
  for (int i = 0; i < 120; ++i) {
    std::vector<float> f(vision::GestureDetector::feature_size());
    for (float& v : f) v = static_cast<float>(rng.uniform() + (i % 6) * 0.1);
    X.push_back(f);
    y.push_back(i % 6);
  }
  const fs::path dir = temp_dir("det");
  fs::create_directories(dir);
  for (const char* n : {"a.yml", "b.yml"}) {
    vision::GestureDetector d;
    d.train(X, y);
    d.save((dir / n).string());
  }
  auto bytes = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(bytes(dir / "a.yml"), bytes(dir / "b.yml"));
  const vision::GestureDetector back = vision::GestureDetector::load((dir / "a.yml").string());
  EXPECT_TRUE(back.trained());
  fs::remove_all(dir);
}

TEST(GestureView, TheHandIsInTheHeadCamerasViewAndTheRayHitsItsTarget) {
  for (int i = 0; i < 12; ++i) {
    const auto s = scene().sample(91, i, perception::Split::any);
    EXPECT_TRUE(s.view.truth.in_view) << "sample " << i;
    // the hand is drawn: skin-coloured pixels of the hand's bodies
    int hand_px = 0;
    for (int r = 0; r < s.view.frame.ids.rows; ++r)
      for (int c = 0; c < s.view.frame.ids.cols; ++c) {
        const int id = s.view.frame.ids.at<int32_t>(r, c);
        if (id > 0 && s.view.frame.names[id - 1].rfind("user_hand", 0) == 0) ++hand_px;
      }
    EXPECT_GT(hand_px, 400) << "sample " << i;
    if (s.view.truth.gesture == sim::Gesture::pointing) {
      const sim::HandShape& h = s.view.truth.hand.world;
      const Vector3d t = *s.view.truth.target;
      const Vector3d o = h.index_ray_origin, d = h.index_ray_dir;
      EXPECT_LT(((t - o) - (t - o).dot(d) * d).norm(), 1e-6);
      EXPECT_NEAR(t.z(), 0.75, 1e-12);
    }
  }
}

TEST(GestureView, TrainingAndHeldOutUsersDoNotOverlap) {
  // skin tone position on the ramp, light azimuth, hand length and shirt are disjoint
  auto azimuth = [](const perception::GestureUser& u) {
    const Vector3d d = -u.scene.light.direction;
    double a = std::atan2(d.y(), d.x());
    if (a < 0) a += 2 * M_PI;
    return static_cast<int>(a / (M_PI / 4));  // the band of 45 degrees
  };
  for (int i = 0; i < 200; ++i) {
    pil::Rng a = pil::Rng::derive(i, "u"), b = pil::Rng::derive(i, "u");
    const auto tr = perception::draw_gesture_user(a, perception::Split::train);
    const auto ho = perception::draw_gesture_user(b, perception::Split::held_out);
    EXPECT_EQ(azimuth(tr) % 2, 0);
    EXPECT_EQ(azimuth(ho) % 2, 1);
    EXPECT_EQ(static_cast<int>((tr.hand.length - 0.18) / 0.005) % 2, 0);
    EXPECT_EQ(static_cast<int>((ho.hand.length - 0.18) / 0.005) % 2, 1);
    EXPECT_NE(tr.scene.shirt, ho.scene.shirt);
  }
}

// The shipped model on a held-out set rendered here: other seeds, and users (skin tones, hand
// sizes, shirts) and lighting (azimuths, colour temperatures) from the held-out ranges.
struct HeldOut {
  app::EvalTally tally;
  HeldOut() {
    const vision::GestureDetector det = vision::GestureDetector::load(model_file());
    const int n = 360;  // 60 per class
    for (int i = 0; i < n; ++i) {
      const auto s = scene().sample(20240606, i, perception::Split::held_out);
      // the depth as the dataset stores it (millimetres)
      const cv::Mat depth = render::depth_to_mm16(s.view.frame.depth);
      const auto t0 = std::chrono::steady_clock::now();
      const vision::HandDetection d =
          det.detect(s.view.frame.rgb, depth, perception::pinhole(s.view.camera));
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      tally.add(static_cast<int>(s.view.truth.gesture), d, s.view.truth, secs);
    }
    std::cout << tally.text();
  }
};

HeldOut& held_out() {
  static HeldOut h;
  return h;
}

// one test (ctest runs each test in its own process, and the set is rendered once per process)
TEST(VisionHeldOut, AccuracyPointingErrorAndPalm) {
  const app::EvalTally& t = held_out().tally;
  // every class at least 97 %
  for (int g = 0; g < vision::kGestures; ++g)
    EXPECT_GE(t.accuracy(g), 0.97) << vision::gesture_name(g) << "\n" << t.text();
  // the median pointing-target error at most 3 cm, the hand about 1 m from the head camera
  ASSERT_GE(t.pointing_error_m.size(), 50u);
  EXPECT_LE(app::quantile(t.pointing_error_m, 0.5), 0.03) << t.text();
  // the palm of give_me from depth within 5 cm (docs/vision.md: about 3.5 cm, mostly a bias
  // towards the camera from the fingers held towards it)
  ASSERT_GE(t.palm_error_m.size(), 50u);
  EXPECT_LE(app::quantile(t.palm_error_m, 0.5), 0.05) << t.text();
}

}  // namespace
