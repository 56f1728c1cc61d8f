// The gesture detector (src/vision) and the gesture views (src/perception/gesture_view): the
// detector's geometry, clear model errors, and, on a rendered held-out set whose users and
// lighting were not in the training set, the shipped model's accuracy per class and its
// pointing-target error. Runs headless: DISPLAY is unset.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <opencv2/imgproc.hpp>

#include "app/dataset_cmd.h"
#include "app/scenario.h"
#include "perception/camera_perception.h"
#include "perception/gesture_view.h"
#include "render/image_io.h"
#include "vision/gesture_detector.h"

// Counting the heap: malloc and its kin are interposed for this program (not under the
// sanitizers, which interpose them themselves); counting is on only inside a test's window.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define PILSIM_COUNTS_ALLOCATIONS 1
#include <atomic>
#include <cerrno>
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}
namespace heap {
std::atomic<bool> counting{false};
std::atomic<std::size_t> bytes{0}, calls{0}, largest{0};
std::atomic<std::size_t> sizes[64];
std::atomic<int> nsizes{0};
void note(std::size_t n) {
  if (!counting.load(std::memory_order_relaxed)) return;
  bytes += n;
  ++calls;
  if (n >= 65536) {
    const int k = nsizes++;
    if (k < 64) sizes[k] = n;
  }
  std::size_t l = largest.load();
  while (n > l && !largest.compare_exchange_weak(l, n)) {
  }
}
}  // namespace heap
extern "C" void* malloc(std::size_t n) {
  heap::note(n);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  heap::note(a * b);
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  heap::note(n);
  return __libc_realloc(p, n);
}
extern "C" void* memalign(std::size_t al, std::size_t n) {
  heap::note(n);
  return __libc_memalign(al, n);
}
extern "C" void* aligned_alloc(std::size_t al, std::size_t n) {
  heap::note(n);
  return __libc_memalign(al, n);
}
extern "C" int posix_memalign(void** out, std::size_t al, std::size_t n) {
  heap::note(n);
  void* p = __libc_memalign(al, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
#endif

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

std::string model_file() {
  return std::string(PILSIM_SOURCE_DIR) + "/assets/models/gesture_detector.yml.gz";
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

// n random feature vectors, cycling through the six gestures and "not a hand"
void random_samples(int n, std::uint64_t seed, std::vector<std::vector<float>>& X,
                    std::vector<int>& y) {
  pil::Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    std::vector<float> f(vision::GestureDetector::feature_size());
    for (float& v : f) v = static_cast<float>(rng.uniform() + (i % 7) * 0.1);
    X.push_back(f);
    y.push_back(i % 7 == 6 ? vision::GestureDetector::kNotAHand : i % 7);
  }
}

TEST(VisionModel, TrainingIsDeterministic) {
  // the same samples in the same order give the same model file, byte for byte (the six
  // gestures and "not a hand")
  std::vector<std::vector<float>> X;
  std::vector<int> y;
  random_samples(140, 3, X, y);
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

// The shipped model was made by the code's recipe (docs/vision.md, "The shipped model"): the
// forest's parameters in its file are those a model trained now writes (150 trees, depth 20,
// each split drawn from 30 of the features, the twelfth pass's choice). A changed recipe
// without a retrained model, or an old model shipped, fails here.
TEST(VisionModel, TheShippedModelHasTheForestTheCodeTrains) {
  auto params = [](const std::string& file) {
    cv::FileStorage fs(file, cv::FileStorage::READ);
    EXPECT_TRUE(fs.isOpened()) << file;
    const cv::FileNode c = fs["classifier"];
    const cv::FileNode t = c["training_params"];
    return std::array<int, 4>{static_cast<int>(c["ntrees"]), static_cast<int>(t["max_depth"]),
                              static_cast<int>(t["min_sample_count"]),
                              static_cast<int>(t["nactive_vars"])};
  };
  std::vector<std::vector<float>> X;
  std::vector<int> y;
  random_samples(70, 5, X, y);
  const fs::path dir = temp_dir("recipe");
  fs::create_directories(dir);
  vision::GestureDetector d;
  d.train(X, y);
  d.save((dir / "now.yml").string());
  const std::array<int, 4> now = params((dir / "now.yml").string());
  EXPECT_EQ(now, (std::array<int, 4>{150, 20, 2, 30}));
  EXPECT_EQ(params(model_file()), now);
  fs::remove_all(dir);
}

TEST(GestureView, TheHandIsInTheHeadCamerasViewAndTheRayHitsItsTarget) {
  for (int i = 0; i < 12; ++i) {
    const auto s = scene().sample(91, i, perception::Split::any, perception::SensorSpec{});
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
  int same_shirt = 0;
  for (int i = 0; i < 200; ++i) {
    pil::Rng a = pil::Rng::derive(i, "u"), b = pil::Rng::derive(i, "u");
    const auto tr = perception::draw_gesture_user(a, perception::Split::train);
    const auto ho = perception::draw_gesture_user(b, perception::Split::held_out);
    EXPECT_EQ(azimuth(tr) % 2, 0);
    EXPECT_EQ(azimuth(ho) % 2, 1);
    const double band = 0.075 / perception::kLengthBands;
    EXPECT_EQ(static_cast<int>((tr.hand.length - 0.135) / band) % 2, 0);
    EXPECT_EQ(static_cast<int>((ho.hand.length - 0.135) / band) % 2, 1);
    // the ranges with ends: the held-out users lie between training's, never beyond them
    EXPECT_GT(ho.hand.length, 0.135 + band - 1e-9);
    EXPECT_LT(ho.hand.length, 0.21 - band + 1e-9);
    EXPECT_GT(ho.scene.distance, 0.4 + 0.8 / perception::kDistanceBands - 1e-9);
    EXPECT_LT(ho.scene.distance, 1.2 - 0.8 / perception::kDistanceBands + 1e-9);
    // the random hues come from alternate bands; only the orange sleeves (one user in
    // twelve, Robin's arm's hue on purpose) are the same for both
    if (tr.scene.shirt == ho.scene.shirt) ++same_shirt;
  }
  EXPECT_LE(same_shirt, 30);
}

// pilsim dataset --held-leg-share: a larger share puts the leg into more views, and the views
// that had it at the default share keep it where it was, with the same frame (the training set
// draws more views behind the leg, the in-range sets' own views unchanged)
TEST(GestureView, ALargerHeldLegShareKeepsTheDefaultsLegs) {
  const std::uint64_t seed = 77;
  int default_legs = 0;
  for (int i = 0; i < 24; ++i) {
    scene().set_held_leg_share(app::kHeldLegShare);
    const auto a = scene().sample(seed, i, perception::Split::train, perception::SensorSpec{});
    scene().set_held_leg_share(1.0);
    const auto b = scene().sample(seed, i, perception::Split::train, perception::SensorSpec{});
    scene().set_held_leg_share(app::kHeldLegShare);
    ASSERT_TRUE(b.user.scene.held_leg) << "sample " << i;
    if (!a.user.scene.held_leg) continue;
    ++default_legs;
    EXPECT_TRUE(a.user.scene.held_leg->isApprox(*b.user.scene.held_leg, 0.0)) << "sample " << i;
    EXPECT_EQ(cv::norm(a.view.frame.rgb, b.view.frame.rgb, cv::NORM_L1), 0.0) << "sample " << i;
    EXPECT_DOUBLE_EQ(a.visible, b.visible) << "sample " << i;
  }
  // seed 77 draws the leg in 2 of these 24 views at the default share (about one in ten)
  EXPECT_GE(default_legs, 1);
  EXPECT_LE(default_legs, 8);
  EXPECT_THROW(scene().set_held_leg_share(1.5), std::invalid_argument);
  EXPECT_THROW(scene().set_held_leg_share(std::nan("")), std::invalid_argument);
}

// The shipped model on a held-out set rendered here: other seeds, and users (skin tones, hand
// sizes, shirts) and lighting (azimuths, colour temperatures) from the held-out ranges.
struct HeldOut {
  app::EvalTally tally;
  HeldOut() {
    vision::DetectorOptions opt;
    opt.face_W = sim::SceneSpec{}.user_face;
    const vision::GestureDetector det = vision::GestureDetector::load(model_file(), opt);
    const int n = 360;  // 60 per class
    for (int i = 0; i < n; ++i) {
      const auto s = scene().sample(20240606, i, perception::Split::held_out, perception::SensorSpec{});
      // the depth as the loop gives it: what Robin knows of the view (its own bodies, the leg
      // it holds, the empty workspace) blanked, and the occluders
      const app::RobotDepth r =
          app::robot_depth(s.view.frame.depth, s.known, s.workspace, perception::SensorSpec{});
      const auto t0 = std::chrono::steady_clock::now();
      const vision::HandDetection d = det.detect(s.view.frame.rgb, r.depth,
                                                 perception::pinhole(s.view.camera), det.options(), r.occluders);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      tally.add(static_cast<int>(s.view.truth.gesture), d, s.view.truth, secs, s.visible);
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
  // issue 15's users (skin tones very light to very dark, child to large adult hands, dim to
  // bright light, 0.4 to 1.2 m, skin-like and orange sleeves) through the default sensor:
  // every class at least 85 % at the default threshold of 0.45, at least 88 % of the views
  // with the hand at least half seen, and at least 92 % of all (docs/vision.md: 95 to 99 % per
  // class on 600 frames, 98.0 % in all, 97.9 to 100 % half seen; on these 360 93.3 to 100 %
  // per class, 97.2 % in all, 96.6 to 100 % half seen. With 60 views a class, one view is 1.7
  // points and a class read 95 % of the time reads under 88 % about once in a hundred sets;
  // 65 % before the candidates and "not a hand"), and what is not read as shown is mostly a
  // discard (the user shows it again), not another gesture: at most 2 % misread (none of these
  // 360)
  int wrong = 0, n = 0;
  for (int g = 0; g < vision::kGestures; ++g) {
    EXPECT_GE(t.accuracy(g), 0.85) << vision::gesture_name(g) << "\n" << t.text();
    EXPECT_GE(t.accuracy_seen(g), 0.88) << vision::gesture_name(g) << "\n" << t.text();
    for (int c = 0; c < vision::kGestures; ++c) {
      n += t.confusion[g][c];
      if (c != g) wrong += t.confusion[g][c];
    }
    n += t.confusion[g][vision::kGestures];
  }
  EXPECT_LE(wrong, 0.02 * n) << t.text();
  int right = 0;
  for (int g = 0; g < vision::kGestures; ++g) right += t.confusion[g][g];
  EXPECT_GE(right, 0.92 * n) << t.text();
  // the median pointing-target error at most 3.5 cm, the hand about 1 m from the head camera
  // (3.0 cm on these 360, 3.1 cm on docs/vision.md's 600, a median 0.63 m from the palm)
  ASSERT_GE(t.pointing_error_m.size(), 35u);
  EXPECT_LE(app::quantile(t.pointing_error_m, 0.5), 0.035) << t.text();
  // and at least 80 % of them meet the table within 12 cm of the target, the radius within
  // which the robot takes it (camera_perception.h); a ray drawn along a forearm kept with the
  // hand meets none (docs/vision.md, the thirteenth pass: 98.2 % of these 57, 78.9 % before;
  // 90.5 and 91.2 % on the large sets of seeds 14 and 8, 72 % before)
  EXPECT_GE(t.rays_on_target(), 0.8) << t.text();
  // the palm of give_me from depth within 5 cm (docs/vision.md: about 3.5 cm, mostly a bias
  // towards the camera from the fingers held towards it)
  ASSERT_GE(t.palm_error_m.size(), 35u);
  EXPECT_LE(app::quantile(t.palm_error_m, 0.5), 0.05) << t.text();
}

// issue 15: a user in a skin-coloured shirt is one skin blob from the hand over the arm to the
// chest, and the chest is the nearest of it (the head camera looks down at the user). Its
// pixels at the user's body (which the robot knows from where the face is) are not the hand,
// and the forest passes over what is not a hand: for held-out users in such shirts, through
// the default sensor, the detector's palm lies on the hand (within 8 cm of the true palm; the
// chest is 20 cm or more behind it) for at least 9 of 12 (10 measured; docs/vision.md, "The
// detector")
TEST(VisionDetector, ASkinColouredShirtIsNotTakenForTheHand) {
  vision::DetectorOptions opt;
  opt.face_W = sim::SceneSpec{}.user_face;
  const vision::GestureDetector det = vision::GestureDetector::load(model_file(), opt);
  const std::uint64_t seed = 1515;
  int users = 0, on_hand = 0;
  for (int i = 0; users < 12 && i < 400; ++i) {
    // the user as the sample draws it (its own stream), to render only the skin-like shirts
    pil::Rng u = pil::Rng::derive(seed, "gesture_user/" + std::to_string(i));
    const perception::GestureUser user = perception::draw_gesture_user(u, perception::Split::held_out);
    const Vector3d k = user.scene.shirt.cwiseQuotient(user.hand.skin.cwiseMax(1e-3));
    if (k.maxCoeff() > 1.03 * k.minCoeff()) continue;
    const auto s = scene().sample(seed, i, perception::Split::held_out, perception::SensorSpec{});
    if (!s.view.truth.in_view || s.user.scene.held_leg) continue;
    ++users;
    const cv::Mat depth = render::depth_to_mm16(s.view.frame.depth);
    const vision::HandDetection d =
        det.detect(s.view.frame.rgb, depth, perception::pinhole(s.view.camera));
    const double off = d.hand_found ? (d.palm_W - s.view.truth.palm_W).norm() : 1.0;
    if (off < 0.08) ++on_hand;
    std::cout << "  sample " << i << ": " << vision::gesture_name(d.gesture) << " @"
              << d.confidence << ", palm " << off << " m off\n";
  }
  ASSERT_EQ(users, 12);
  EXPECT_GE(on_hand, 9);
}

// how many of the wholly seen give_me views (held_out, seed `seed`, samples `ids`, given as the
// loop gives them) the shipped model reads as give_me with the palm found within 12 cm
int give_me_palms_read(std::uint64_t seed, std::initializer_list<int> ids) {
  vision::DetectorOptions opt;
  opt.face_W = sim::SceneSpec{}.user_face;
  const vision::GestureDetector det = vision::GestureDetector::load(model_file(), opt);
  int read = 0;
  for (int i : ids) {
    const auto s = scene().sample(seed, i, perception::Split::held_out, perception::SensorSpec{});
    EXPECT_EQ(s.view.truth.gesture, sim::Gesture::give_me) << "sample " << i;
    EXPECT_GE(s.visible, 0.95) << "sample " << i;
    const app::RobotDepth r =
        app::robot_depth(s.view.frame.depth, s.known, s.workspace, perception::SensorSpec{});
    const vision::HandDetection d = det.detect(s.view.frame.rgb, r.depth,
                                               perception::pinhole(s.view.camera), det.options(), r.occluders);
    const double off = d.hand_found ? (d.palm_W - s.view.truth.palm_W).norm() : 1.0;
    std::cout << "  sample " << i << ": " << vision::gesture_name(d.gesture) << " @"
              << d.confidence << ", palm " << off << " m off\n";
    if (d.gesture == static_cast<int>(sim::Gesture::give_me) && off < 0.12) ++read;
  }
  return read;
}

// issue 15, the fifth pass: a give_me palm held up at about the camera's height is seen edge
// on, as a thin band whose depth changes fast across it, and the depth-edge cut splits it into
// pieces each smaller than a hand; joined, they are one candidate (docs/vision.md, "The
// detector", step 2). The validation set's wholly seen palms of that kind (seed 4, held_out:
// samples 199, 385, 739, 1057 and 1195, given as the loop gives them) had no candidate on the
// hand before; now each is found on the hand and read as give_me (at 0.87 to 1 measured; the
// palm 5 to 11 cm from the true palm's centre, since an edge-on palm shows only its edge).
TEST(VisionDetector, AGiveMePalmSeenEdgeOnIsFoundAndRead) {
  EXPECT_GE(give_me_palms_read(4, {199, 385, 739, 1057, 1195}), 4);
}

// issue 15, the seventh pass: a give_me palm held low, the forearm pointing at the camera, is
// seen both edge on and end on, and shows less than a hand's least area (0.0007 to 0.001 m^2
// measured: a band about 5 cm by 3 cm), in one piece or in pieces. Half a hand's least area is
// now every candidate's floor, not only a hand partly hidden or in pieces (docs/vision.md,
// "The detector", step 2). The large in-range set's wholly seen palms of that kind (seed 7,
// held_out: samples 145, 367, 391, 1381, 2281 and 2377) had no candidate before; now each is
// found on the hand and read as give_me (at 0.84 to 1 here).
TEST(VisionDetector, AGiveMePalmSeenEndOnIsFoundAndRead) {
  EXPECT_GE(give_me_palms_read(7, {145, 367, 391, 1381, 2281, 2377}), 5);
}

// issue 15, the eleventh pass: a give_me palm held low in front of the body, seen edge on, is
// nearly all depth edge, and the sensor loses 30 % of the pixels at a depth edge. Each lost
// pixel cut the 3x3 pixels round it, and the band fell apart into crumbs: no candidate at all.
// A pixel without depth is no depth jump now (docs/vision.md, "The detector", step 2). The
// large sets' wholly seen palms of that kind (held_out, seed 8: samples 85, 2227 and 2281;
// seed 9: 1027, 1693, 2233 and 2299) had no candidate on the hand before; now each is read as
// give_me (at 0.6 to 1 measured)
TEST(VisionDetector, AGiveMePalmSeenEdgeOnWithItsEdgeDepthsLostIsRead) {
  EXPECT_GE(give_me_palms_read(8, {85, 2227, 2281}) + give_me_palms_read(9, {1027, 1693, 2233, 2299}),
            6);
}

// issue 15, the sixth pass: light hands that the sensor's colour took out of skin's ranges are
// found and read. Two in a cool light that the sensor's white balance drew cooler still, grey
// as seen (the new in-range set, seed 5: samples 142, thumb up, and 185, thumb down), found
// since the skin test takes the colour balanced on the workspace's grey; two near white in a
// bright light (the in-range set, seed 2: sample 559, give me; the validation set, seed 4:
// sample 945, release, clipped), found since a clipped colour may be skin, and 559 also by the
// balance alone (docs/vision.md, "The detector", step 1). None of the four had a candidate on
// the hand before; without the balance 142 and 185 have none, without the clip rule 945.
TEST(VisionDetector, LightHandsTheSensorTookOutOfSkinsColoursAreFoundAndRead) {
  vision::DetectorOptions opt;
  opt.face_W = sim::SceneSpec{}.user_face;
  const vision::GestureDetector det = vision::GestureDetector::load(model_file(), opt);
  const struct {
    std::uint64_t seed;
    int i;
    sim::Gesture g;
  } views[] = {{5, 142, sim::Gesture::thumb_up},
               {5, 185, sim::Gesture::thumb_down},
               {2, 559, sim::Gesture::give_me},
               {4, 945, sim::Gesture::release}};
  int read = 0;
  for (const auto& v : views) {
    const auto s = scene().sample(v.seed, v.i, perception::Split::held_out, perception::SensorSpec{});
    ASSERT_EQ(s.view.truth.gesture, v.g) << "sample " << v.i;
    ASSERT_GE(s.user.hand.skin.minCoeff(), 0.6) << "sample " << v.i << " is a light hand";
    const app::RobotDepth r =
        app::robot_depth(s.view.frame.depth, s.known, s.workspace, perception::SensorSpec{});
    const vision::HandDetection d = det.detect(s.view.frame.rgb, r.depth,
                                               perception::pinhole(s.view.camera), det.options(), r.occluders);
    const double off = d.hand_found ? (d.palm_W - s.view.truth.palm_W).norm() : 1.0;
    std::cout << "  seed " << v.seed << " sample " << v.i << ": " << vision::gesture_name(d.gesture)
              << " @" << d.confidence << ", palm " << off << " m off\n";
    if (d.gesture == static_cast<int>(v.g) && off < 0.08) ++read;
  }
  EXPECT_EQ(read, 4);
}

// The camera perception's thresholds in a scenario (camera.threshold,
// camera.pointing_threshold) default to the detector's own, which eval-detector uses: the two
// are written in their own layers
TEST(VisionDetector, TheScenarioAndTheDetectorShareTheirThreshold) {
  EXPECT_DOUBLE_EQ(app::Scenario{}.camera.threshold, vision::DetectorOptions{}.confidence_threshold);
  EXPECT_DOUBLE_EQ(app::Scenario{}.camera.pointing_threshold,
                   vision::DetectorOptions{}.pointing_threshold);
}

// eval-detector counts a ray as on its target within the radius the camera perception takes a
// target in (docs/vision.md, the thirteenth pass)
TEST(VisionDetector, TheEvaluationAndTheLoopShareTheTargetRadius) {
  EXPECT_DOUBLE_EQ(app::kTargetRadius, perception::CameraPerceptionOptions{}.target_radius_m);
}

// issue 18: a frame allocates no full-frame image of the detector's own. It made about 15
// full-frame temporaries per frame, and a heap that grows and trims each frame made
// eval-detector's median 35 ms against the benchmark's 4 ms. After the first frame of a size,
// no allocation is larger than one 8-bit frame (OpenCV's connected components allocate their
// own label table, a quarter of the frame's int32 labels, which the detector cannot hand
// them) and all of a frame's together stay under eight 8-bit frames (700 kB measured on ideal
// frames, with OpenCV's filter rows and contour storage; 1.8 MB on the sensor's frames of issue
// 15, whose noise splits the skin mask into many small parts, each with its statistics row,
// and whose wrist cut keeps its own point lists); the float and int32 temporaries were 1.2 MB
// each, 15 of them. Since issue 15's candidates (up to three a frame, each segmented in its
// own box) the box images are views of frame-sized buffers made at the first frame. The frames
// are held-out samples 0, 2 and 3 of seed 5, whose hands the detector finds (sample 1's it
// now passes over as not a hand).
TEST(VisionHeap, AFrameAllocatesNoFullFrameImage) {
#ifndef PILSIM_COUNTS_ALLOCATIONS
  GTEST_SKIP() << "malloc is the sanitizer's here";
#else
  vision::DetectorOptions opt;
  opt.face_W = sim::SceneSpec{}.user_face;  // as train-detector, eval-detector and the loop
  const vision::GestureDetector det = vision::GestureDetector::load(model_file(), opt);
  std::vector<app::GestureScene::Sample> frames;
  for (int i : {0, 2, 3}) frames.push_back(scene().sample(5, i, perception::Split::held_out, perception::SensorSpec{}));
  std::vector<cv::Mat> depths;
  for (const auto& s : frames) depths.push_back(render::depth_to_mm16(s.view.frame.depth));
  const auto detect = [&](int i) {
    return det.detect(frames[i].view.frame.rgb, depths[i], perception::pinhole(frames[i].view.camera));
  };
  detect(0);  // the first frame of this size allocates the scratch images
  const std::size_t frame_bytes = frames[0].view.frame.rgb.total();  // 8-bit pixels: 307 kB
  const auto big = [] {
    std::string list;
    for (int k = 0; k < std::min(64, heap::nsizes.load()); ++k)
      list += std::to_string(heap::sizes[k].load()) + " ";
    return list;
  };
  for (int i = 1; i < 3; ++i) {
    heap::nsizes = 0;
    heap::bytes = 0;
    heap::calls = 0;
    heap::largest = 0;
    heap::counting = true;
    const vision::HandDetection d = detect(i);
    heap::counting = false;
    EXPECT_TRUE(d.hand_found);
    EXPECT_LT(heap::bytes.load(), 8 * frame_bytes)
        << "frame " << i << ": " << heap::calls.load() << " allocations, largest "
        << heap::largest.load() << "; of 64 kB or more: " << big();
    EXPECT_LE(heap::largest.load(), frame_bytes + 1024) << "frame " << i;
  }
#endif
}

}  // namespace
