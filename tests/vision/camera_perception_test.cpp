// What reaches the loop from the camera (issue 15, part 5): CameraPerception renders each sign
// in the head camera through the sensor model and hands the loop what the detector read, not
// what was shown. At a high noise scale and a low threshold the detector misreads real rendered
// frames (no mock):
// a misread hand shape reaches the loop as that other gesture, a misread thumb as the other
// feedback, a hand below the threshold as a discard. Headless (DISPLAY unset).
#include <gtest/gtest.h>

#include <memory>

#include "app/factory.h"
#include "app/render_cmd.h"
#include "app/scenario.h"
#include "perception/camera_perception.h"
#include "perception/gesture_view.h"
#include "perception/scene_view.h"
#include "render/context.h"
#include "render/renderer.h"
#include "vision/gesture_detector.h"

namespace {

struct Rig {
  app::Scenario sc;
  std::unique_ptr<app::Physical> phys;
  std::unique_ptr<render::HeadlessContext> context;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<vision::GestureDetector> detector;
  std::unique_ptr<perception::CameraPerception> camera;

  Rig(double noise_scale, std::uint64_t seed, double threshold = 0.6) {
    sc.world = "physical";
    sc.perception = "camera";
    phys = app::make_physical(sc, nullptr, true, seed);
    context = render::HeadlessContext::create();
    renderer = std::make_unique<render::Renderer>(app::asset_root());
    vision::DetectorOptions o;
    o.table_height = phys->sim->scene().table_height;
    o.face_W = phys->sim->scene().user_face;
    o.confidence_threshold = threshold;
    detector = std::make_unique<vision::GestureDetector>(
        vision::GestureDetector::load(app::detector_model(sc), o));
    perception::CameraPerceptionOptions co;
    co.K = app::intrinsics(sc);
    co.sensor.noise_scale = noise_scale;
    camera = std::make_unique<perception::CameraPerception>(
        sc.vocab, *phys->world, *phys->sim, *renderer, *detector, pil::Rng::derive(seed, "camera"),
        co);
    perception::look_for_gesture(*phys->sim);  // the ready gaze of a camera episode
  }
};

// the vocabulary's gesture of a detector class (-1 for the thumbs)
int vocab_gesture(const app::Scenario& sc, int detected) {
  const pil::Vocabulary& v = sc.vocab.vocab();
  for (int g = 0; g < v.num_gestures(); ++g)
    if (v.gesture(g) == vision::gesture_name(detected)) return g;
  return -1;
}

TEST(CameraPerceptionLoop, AMisreadFrameReachesTheLoopAsWhatWasRead) {
  int wrong_instruction = 0, wrong_feedback = 0, discards = 0, right = 0;
  // twice the default sensor's noise, a threshold of 0.3 so that the classifier's unsure best
  // guesses reach the loop, and a leg (skin-coloured wood) moved since the robot saw the empty
  // workspace, held across the line of sight in front of the hand: the robot does not know it,
  // so it partly hides the hand or is taken for one. Users (episode seeds) one after the other
  // until one is misread (each seed gives the same frames every run)
  for (std::uint64_t seed = 1; seed <= 6 && wrong_instruction + wrong_feedback == 0; ++seed) {
    Rig rig(2.0, seed, 0.3);
    {
      const render::Camera head = perception::head_camera(*rig.phys->sim, app::intrinsics(rig.sc));
      const Eigen::Vector3d c = head.X_WC.translation();
      const Eigen::Vector3d spot =
          perception::gesture_spot(rig.phys->sim->scene(), head, rig.camera->user().scene.distance);
      const Eigen::Vector3d los = (spot - c).normalized();
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                      los.cross(Eigen::Vector3d::UnitZ()))
                       .toRotationMatrix();
      X.translation() = spot + rig.camera->user().scene.offset - 0.15 * los;
      rig.phys->sim->place_leg(rig.phys->sim->num_legs() - 1, X);
    }
    const pil::Vocabulary& v = rig.sc.vocab.vocab();
    const int give_me = vocab_gesture(rig.sc, vision::kGiveMe);
    const int grasp = vocab_gesture(rig.sc, vision::kGrasp);
    ASSERT_GE(give_me, 0);
    ASSERT_GE(grasp, 0);
    for (int i = 0; i < 12; ++i) {
      task::Sign shown;
      if (i % 3 == 2) {
        shown.kind = task::Sign::Kind::feedback;
        shown.id = (i / 3) % 2;  // thumb up, thumb down
      } else {
        shown.id = i % 3 == 0 ? give_me : grasp;
      }
      const task::Detection d = rig.camera->perceive(shown);
      ASSERT_TRUE(rig.camera->last().has_value());
      const vision::HandDetection& read = *rig.camera->last();
      const bool thumb = read.gesture == vision::kThumbUp || read.gesture == vision::kThumbDown;
      const bool unknown = !thumb && vocab_gesture(rig.sc, read.gesture) < 0;
      if (read.gesture < 0 || unknown || thumb != (shown.kind == task::Sign::Kind::feedback)) {
        // nothing read, below the threshold, a hand shape not in the vocabulary or a sign of
        // the other kind: the user repeats
        EXPECT_TRUE(d.discarded) << "sign " << i;
        ++discards;
        continue;
      }
      if (read.gesture == vision::kPointing && d.discarded) {
        // pointing read, but at no leg or location the robot knows: the user repeats
        ++discards;
        continue;
      }
      ASSERT_FALSE(d.discarded) << "sign " << i << ": read " << vision::gesture_name(read.gesture);
      EXPECT_DOUBLE_EQ(d.confidence, read.confidence);
      if (thumb) {
        // the feedback the detector read, right or wrong
        EXPECT_EQ(d.sign.kind, task::Sign::Kind::feedback);
        EXPECT_EQ(d.sign.id, read.gesture == vision::kThumbUp ? 0 : 1) << "sign " << i;
        (d.sign.id != shown.id ? wrong_feedback : right) += 1;
      } else {
        EXPECT_EQ(d.sign.kind, task::Sign::Kind::instruction);
        EXPECT_EQ(d.sign.id, vocab_gesture(rig.sc, read.gesture)) << "sign " << i;
        (d.sign.id != shown.id ? wrong_instruction : right) += 1;
        if (d.sign.id != shown.id)
          std::cout << "  seed " << seed << ": " << v.gesture(shown.id) << " read as "
                    << v.gesture(d.sign.id) << " @" << d.confidence << "\n";
      }
    }
  }
  std::cout << "  right " << right << ", wrong gestures " << wrong_instruction
            << ", wrong feedback " << wrong_feedback << ", discards " << discards << "\n";
  // misreads reach the loop as what was read, and the detector is not blind
  EXPECT_GE(wrong_instruction + wrong_feedback, 1);
  EXPECT_GE(right, 4);
}

TEST(CameraPerceptionLoop, AtTheDefaultSensorTheShownSignsAreRead) {
  Rig rig(1.0, 3);
  const int give_me = vocab_gesture(rig.sc, vision::kGiveMe);
  int right = 0;
  for (int i = 0; i < 6; ++i) {
    task::Sign shown;
    shown.id = give_me;
    const task::Detection d = rig.camera->perceive(shown);
    if (!d.discarded && d.sign.kind == shown.kind && d.sign.id == shown.id) ++right;
  }
  EXPECT_GE(right, 5);
}

}  // namespace
