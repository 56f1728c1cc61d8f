#include "perception/gesture_view.h"

#include "perception/hand_draws.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "perception/scene_view.h"
#include "robot/gaze.h"

namespace perception {
namespace {

using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;

// the skin ramp of draw_hand_params (light to dark); a user's tone is at t in [0, 5)
const Vector3d kTones[] = {{0.96, 0.80, 0.69}, {0.89, 0.69, 0.56}, {0.78, 0.57, 0.43},
                           {0.62, 0.43, 0.31}, {0.45, 0.30, 0.21}, {0.33, 0.22, 0.16}};
constexpr int kToneSteps = static_cast<int>(std::size(kTones)) - 1;

Vector3d tone(double t) {
  const int k = std::clamp(static_cast<int>(t), 0, kToneSteps - 1);
  return kTones[k] + (t - k) * (kTones[k + 1] - kTones[k]);
}

// shirt colours (sRGB), none of them skin-like (no reds, oranges or browns): training and
// held-out palettes are disjoint
const Vector3d kShirtsTrain[] = {{0.20, 0.32, 0.62}, {0.15, 0.45, 0.30}, {0.30, 0.30, 0.33},
                                 {0.45, 0.25, 0.55}, {0.10, 0.12, 0.20}, {0.55, 0.62, 0.70}};
const Vector3d kShirtsHeld[] = {
    {0.12, 0.25, 0.45}, {0.25, 0.50, 0.45}, {0.42, 0.44, 0.48}, {0.30, 0.20, 0.42}};

// a value in [lo, hi) taken from alternating bands: `bands` equal bands, the even ones for
// training and the odd ones held out; `any` uses the whole range
double banded(pil::Rng& rng, double lo, double hi, int bands, Split split) {
  const double u = rng.uniform();
  const double w = (hi - lo) / bands;
  const int half = (bands + 1) / 2;
  const int k_draw = static_cast<int>(rng.below(static_cast<std::uint64_t>(half)));
  if (split == Split::any) return lo + u * (hi - lo);
  int k = 2 * k_draw + (split == Split::held_out ? 1 : 0);
  if (k >= bands) k = bands - 1 - (split == Split::held_out ? 0 : 1);
  return lo + (k + u) * w;
}

Eigen::Isometry3d frame_along_z(const Vector3d& origin, const Vector3d& z_dir) {
  const Vector3d z = z_dir.normalized();
  const Vector3d ref = std::abs(z.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d x = ref.cross(z).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = origin;
  return X;
}

// the user's right shoulder (the mannequin faces -x, so its right is +y)
Vector3d right_shoulder(const sim::SceneSpec& s) {
  return {s.user_body.x(), s.user_body.y() + 0.2, 1.5};
}

}  // namespace

const char* split_name(Split s) {
  switch (s) {
    case Split::train:
      return "train";
    case Split::held_out:
      return "held_out";
    case Split::any:
      return "any";
  }
  return "?";
}

GestureUser draw_gesture_user(pil::Rng& rng, Split split) {
  GestureUser u;
  // the hand: wrist offsets and pose noise as draw_hand_params draws them; the length and
  // the skin tone from bands that a split owns
  u.hand = draw_hand_params(rng, true);
  u.hand.length = banded(rng, 0.18, 0.20, 4, split);
  // skin: 10 bands over the ramp's 5 steps; each tone +-0.02 per channel
  u.hand.skin = tone(banded(rng, 0.0, kToneSteps, 10, split));
  for (int c = 0; c < 3; ++c)
    u.hand.skin[c] = std::clamp(u.hand.skin[c] + rng.uniform(-0.02, 0.02), 0.0, 1.0);
  SceneVariation& v = u.scene;
  // the key light: from above, an azimuth in one of 8 bands of 45 degrees around the scene,
  // an elevation of 35 to 75 degrees
  const double az = banded(rng, 0.0, 2 * M_PI, 8, split);
  const double el = rng.uniform(35.0, 75.0) * kDeg;
  v.light.direction =
      -Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  // colour temperature (warm to cool) and brightness
  const double warm = banded(rng, -1.0, 1.0, 4, split);
  const double bright = rng.uniform(0.75, 1.1);
  v.light.colour = bright * Vector3d(0.93 + 0.06 * warm, 0.91, 0.88 - 0.08 * warm);
  const double amb = rng.uniform(0.22, 0.40);
  v.light.ambient = Vector3d(amb, amb * 1.04, amb * 1.1);
  const double grey = rng.uniform(0.55, 0.9);
  v.background = Vector3d(grey, grey * 1.02, grey * 1.05).cwiseMin(1.0);
  const std::uint64_t n_train = std::size(kShirtsTrain), n_held = std::size(kShirtsHeld);
  const std::uint64_t pick = rng.below(split == Split::held_out ? n_held
                                       : split == Split::train  ? n_train
                                                                : n_train + n_held);
  v.shirt = split == Split::held_out ? kShirtsHeld[pick]
            : pick < n_train         ? kShirtsTrain[pick]
                                     : kShirtsHeld[pick - n_train];
  v.distance = rng.uniform(0.9, 1.15);
  v.offset = Vector3d(rng.uniform(-0.06, 0.06), rng.uniform(-0.08, 0.08), rng.uniform(-0.06, 0.06));
  return u;
}

Eigen::Vector3d gesture_gaze_point(const sim::SceneSpec& scene) {
  const Vector3d spot(scene.user_body.x() - 0.35, scene.user_body.y() + 0.12, 1.15);
  return scene.user_face + 0.6 * (spot - scene.user_face);
}

double look_for_gesture(sim::SimWorld& world, const Eigen::Vector3d& offset) {
  const robot::HeadGaze head(world.model());
  const robot::GazeResult g =
      head.look_at(world.targets(), gesture_gaze_point(world.scene()) + offset);
  world.reset_joints(g.q);
  return g.error_rad;
}

Eigen::Vector3d gesture_spot(const sim::SceneSpec& scene, const render::Camera& head,
                             double distance) {
  const Vector3d spot(scene.user_body.x() - 0.35, scene.user_body.y() + 0.12, 1.15);
  const Vector3d c = head.X_WC.translation();
  return c + distance * (spot - c).normalized();
}

vision::PinholeCamera pinhole(const render::Camera& camera) {
  vision::PinholeCamera p;
  p.fx = camera.K.fx;
  p.fy = camera.K.fy;
  p.cx = camera.K.cx;
  p.cy = camera.K.cy;
  p.X_WC = camera.X_WC;
  return p;
}

std::vector<Eigen::Vector3d> pointing_targets(const sim::SimWorld& world) {
  const sim::SceneSpec& s = world.scene();
  std::vector<Vector3d> out;
  for (int i = 0; i < world.num_legs(); ++i) {
    const Vector3d p = world.leg_pose(i).translation();
    // on the table (the rack), not on the shelf behind Robin
    if (p.z() < s.table_height - 0.05 || p.x() < 0.2) continue;
    out.emplace_back(p.x(), p.y(), s.table_height);
  }
  for (int j = 0; j < static_cast<int>(s.locations.size()); ++j) {
    const Vector3d p = s.location(j);
    out.emplace_back(p.x(), p.y(), s.table_height);
  }
  return out;
}

std::vector<render::Body> gesture_bodies(const sim::SimWorld& world, const sim::PosedHand& hand,
                                         const SceneVariation& scene) {
  std::vector<render::Body> bodies = to_bodies(world.snapshot());
  for (render::Body& b : bodies)
    if (b.name == "user_body") b.colour = scene.shirt;
  // the arm in a sleeve: shoulder -> elbow -> wrist, the elbow down and out
  const Vector3d S = right_shoulder(world.scene());
  const Vector3d W = hand.X_WH.translation();
  const double upper = 0.30, fore = 0.27;
  const Vector3d sw = W - S;
  const double d = std::max(sw.norm(), 1e-6);
  const double k = std::max(1.0, d / (0.99 * (upper + fore)));  // stretched when out of reach
  const double a = upper * k, b = fore * k;
  const double x = (a * a - b * b + d * d) / (2 * d);
  const double h = std::sqrt(std::max(0.0, a * a - x * x));
  const Vector3d axis = sw / d;
  Vector3d out = Vector3d(0, 0.35, -1.0) - Vector3d(0, 0.35, -1.0).dot(axis) * axis;
  if (out.norm() < 1e-6) out = Vector3d::UnitY();
  const Vector3d E = S + x * axis + h * out.normalized();
  // a sleeved segment from `from` to `to`: the mesh (`mesh_length` long, along its -z from
  // its origin) stretched to the distance between them
  auto sleeve = [&](const char* name, const char* mesh, const Vector3d& from, const Vector3d& to,
                    double mesh_length) {
    render::Body b;
    b.name = name;
    b.mesh = mesh;
    b.X_WB = frame_along_z(from, from - to);
    b.scale = Vector3d(1, 1, (to - from).norm() / mesh_length);
    b.colour = scene.shirt;
    bodies.push_back(b);
  };
  sleeve("user_upper_arm", "mannequin_upper_arm.glb", S, E, 0.30);
  sleeve("user_forearm", "mannequin_forearm.glb", E, W, 0.27);
  return bodies;
}

GestureView render_gesture(sim::SimWorld& world, render::Renderer& renderer,
                           const render::Intrinsics& K, const ShownGesture& shown,
                           const GestureUser& user, pil::Rng& noise) {
  GestureView v;
  v.camera = head_camera(world, K);
  const SceneVariation& sv = user.scene;
  sim::GestureRequest req;
  req.gesture = shown.gesture;
  Vector3d palm;
  if (shown.palm_at) {
    palm = *shown.palm_at;
  } else {
    palm = gesture_spot(world.scene(), v.camera, sv.distance);
    const Vector3d los = (palm - v.camera.X_WC.translation()).normalized();
    palm += sv.offset - sv.offset.dot(los) * los;
  }
  req.palm_centre = palm;
  req.viewer = v.camera.X_WC.translation();
  if (shown.gesture == sim::Gesture::pointing) req.target = shown.target;
  v.truth.hand = pose_gesture(req, user.hand, noise);
  v.truth.gesture = shown.gesture;
  v.truth.target = req.target;
  v.truth.palm_W = v.truth.hand.world.palm_centre;
  v.truth.held_out = shown.palm_at.has_value();
  world.set_user_hand_shape(sim::hand_bodies(v.truth.hand));
  bool in_view = true;
  const sim::HandShape& hs = v.truth.hand.world;
  std::vector<Vector3d> keys(hs.tip.begin(), hs.tip.end());
  keys.push_back(hs.palm_centre);
  keys.push_back(hs.X_FH.translation());
  for (const Vector3d& p : keys) {
    const auto uvz = v.camera.project(p);
    if (!uvz || uvz->x() < 0 || uvz->y() < 0 || uvz->x() > K.width - 1 || uvz->y() > K.height - 1)
      in_view = false;
  }
  v.truth.in_view = in_view;
  const std::vector<render::Body> bodies = gesture_bodies(world, v.truth.hand, sv);
  const render::RenderOptions saved = renderer.options();
  renderer.options().light = sv.light;
  renderer.options().background = sv.background;
  try {
    v.frame = renderer.render(bodies, v.camera);
  } catch (...) {
    renderer.options() = saved;
    throw;
  }
  renderer.options() = saved;
  return v;
}

}  // namespace perception
