// The user's hand shown to Robin's head camera: the virtual user's 20-joint hand (sim/
// human_hand.h) posed for a gesture in front of the user's chest, with the user's forearm
// and upper arm in a sleeve, under a light and a shirt colour that vary per scene, rendered
// from the head camera with its ground truth. The dataset generator and the camera
// perception use it; the detector (vision/) sees only the frame and the camera. See
// docs/vision.md.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "perception/sensor_model.h"
#include "pil/rng.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "sim/human_hand.h"
#include "sim/sim_world.h"
#include "vision/gesture_detector.h"

namespace perception {

// how one scene differs: the light, what is behind the hand, where the hand is shown
struct SceneVariation {
  render::Light light;                           // the key light and ambient
  Eigen::Vector3d background{0.80, 0.83, 0.86};  // the renderer's clear colour (sRGB)
  Eigen::Vector3d shirt{0.20, 0.32, 0.62};       // the user's shirt and sleeves (sRGB)
  // the palm centre's distance from the head camera (m) and its offset in the plane across
  // the line of sight (world, m), from the nominal spot in front of the user's right chest
  double distance = 1.0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  // a leg Robin holds between its camera and the hand (datasets: the hand partly hidden),
  // drawn as "held_leg" at this pose (the leg's centre, its axis along z)
  std::optional<Eigen::Isometry3d> held_leg;
};

// one virtual user as the camera sees them: the hand and the scene around it
struct GestureUser {
  sim::HandParams hand;
  SceneVariation scene;
};

// Which users and scenes a draw comes from. Training and held-out draws come from disjoint
// ranges: skin tones (held_out: tones between the training ramp's), hand lengths, light
// directions (azimuths), light colours and shirt colours, so a held-out test sees no user
// and no lighting that was trained on. `any` draws from the union (episodes).
enum class Split { train, held_out, shifted, any };
const char* split_name(Split s);  // "train", "held_out", "shifted", "any"

// the bands train (the even ones) and held_out (the odd ones) take of each range; a range
// with ends has an odd number, so that its ends are training's (docs/vision.md)
constexpr int kLengthBands = 7;    // hand length, 0.135 to 0.21 m
constexpr int kToneBands = 15;     // skin tone on the ramp
constexpr int kWarmthBands = 5;    // the light's colour temperature, warm to cool
constexpr int kDistanceBands = 9;  // the palm from the head camera, 0.4 to 1.2 m
constexpr int kAzimuthBands = 8;   // the key light's azimuth (a circle: no ends)
constexpr int kHueBands = 12;      // the shirt's hue (a circle)

// a user and a scene drawn from rng; always the same number of draws for a split
GestureUser draw_gesture_user(pil::Rng& rng, Split split);

// where the head looks while it waits for a gesture: between the user's face and the spot in
// front of the chest where gestures are shown, so both are in the head camera's view
Eigen::Vector3d gesture_gaze_point(const sim::SceneSpec& scene);
// turns Robin's head (at once, at rest: SimWorld::reset_joints) to look at
// gesture_gaze_point() + offset; the other joints keep their present targets. Returns the gaze
// error (rad). For datasets and tests; an episode's PhysicalWorld moves the head itself.
double look_for_gesture(sim::SimWorld& world,
                        const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());

// the nominal palm centre for a gesture shown to this camera (before the variation's offset)
Eigen::Vector3d gesture_spot(const sim::SceneSpec& scene, const render::Camera& head,
                             double distance);

// what the user shows: the gesture and, for pointing, the point on the table the index aims at
// (a leg's foot print or a location; z is the table top)
struct ShownGesture {
  sim::Gesture gesture = sim::Gesture::give_me;
  std::optional<Eigen::Vector3d> target;  // pointing only
  // where the palm centre is (a hand held out for a handover); nullopt: the user's gesture
  // spot in front of the chest (gesture_spot and the scene's offset)
  std::optional<Eigen::Vector3d> palm_at;
};

// the ground truth of one view
struct GestureTruth {
  sim::Gesture gesture = sim::Gesture::give_me;
  sim::PosedHand hand;                               // the posed hand (key points in the world)
  std::optional<Eigen::Vector3d> target;             // pointing: the aimed point
  Eigen::Vector3d palm_W = Eigen::Vector3d::Zero();  // the palm centre
  bool in_view = false;  // every key point of the hand projects inside the image
  bool held_out = false;  // the hand held out for a handover (ShownGesture::palm_at)
};

struct GestureView {
  render::Frame frame;
  render::Camera camera;
  GestureTruth truth;
};

// Poses the hand (sim::pose_gesture with the user's HandParams and pose noise from `noise`)
// at the user's gesture spot for the head camera's present pose, puts it in the world's
// snapshot (SimWorld::set_user_hand_shape; it stays there), adds the user's arm in a sleeve
// from the right shoulder to the wrist, colours the shirt, renders the head camera with the
// scene's light and background (the renderer's options are restored after) and returns the
// frame, the camera and the ground truth. Throws std::invalid_argument from pose_gesture (a
// pointing gesture without a target, a target within reach of the palm).
GestureView render_gesture(sim::SimWorld& world, render::Renderer& renderer,
                           const render::Intrinsics& K, const ShownGesture& shown,
                           const GestureUser& user, pil::Rng& noise);

// the bodies drawn for a posed hand in a world: the snapshot with the hand, the arm and the
// shirt colour (what render_gesture draws)
std::vector<render::Body> gesture_bodies(const sim::SimWorld& world, const sim::PosedHand& hand,
                                         const SceneVariation& scene);

// how fast the hand moves while the camera exposes (world, m/s): a hand held still drifts a
// few centimetres a second; with probability `brief` the sign is shown in passing, the hand
// still moving at up to 0.6 m/s (section 4.3: gestures shown too briefly). Always 5 draws.
Eigen::Vector3d draw_hand_velocity(pil::Rng& rng, double brief);

// the sensor (sensor_model.h) applied to a rendered view: the user's hand and forearm move at
// `velocity` (world, m/s) during the exposure. Returns what moved (the mask, the image
// motion at noise scale 1).
SensorMotion sense(GestureView& view, const SensorSpec& spec, const Eigen::Vector3d& velocity,
                   pil::Rng& rng);
// the pixels of the user's hand and forearm in a view (from its instance ids)
cv::Mat moving_mask(const render::Frame& frame);

// the detector's view of a render::Camera
vision::PinholeCamera pinhole(const render::Camera& camera);

// the points a user may point at on the table: the foot print of each leg on the rack (its
// centre projected onto the table top) and each location
std::vector<Eigen::Vector3d> pointing_targets(const sim::SimWorld& world);

}  // namespace perception
