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

// skin tones from very light to very dark (sRGB; Fitzpatrick I to VI and beyond the
// training ramp's ends for the shifted set); a user's tone is at t in [0, 7)
const Vector3d kTones[] = {{0.98, 0.86, 0.78}, {0.96, 0.80, 0.69}, {0.89, 0.69, 0.56},
                           {0.78, 0.57, 0.43}, {0.62, 0.43, 0.31}, {0.45, 0.30, 0.21},
                           {0.33, 0.22, 0.16}, {0.22, 0.14, 0.10}};
constexpr int kToneSteps = static_cast<int>(std::size(kTones)) - 1;
const Vector3d kLighter{1.0, 0.93, 0.88}, kDarker{0.15, 0.095, 0.07};  // shifted only

Vector3d tone(double t) {
  const int k = std::clamp(static_cast<int>(t), 0, kToneSteps - 1);
  return kTones[k] + (t - k) * (kTones[k + 1] - kTones[k]);
}

// an sRGB colour from hue (degrees), saturation and value
Vector3d hsv(double h, double s, double v) {
  h = std::fmod(std::fmod(h, 360.0) + 360.0, 360.0) / 60.0;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

// a value in [lo, hi) taken from alternating bands: `bands` equal bands, the even ones for
// training and the odd ones held out; `any` uses the whole range. A range with ends (a
// length, a distance, not an angle) has an odd number of bands, so that both its ends are
// training's and every held-out band lies between two that training saw: the in-range set
// asks the detector to interpolate, the shifted one to extrapolate
double banded(pil::Rng& rng, double lo, double hi, int bands, Split split) {
  const double u = rng.uniform();
  const double w = (hi - lo) / bands;
  const int n = split == Split::held_out ? bands / 2 : (bands + 1) / 2;
  const int k_draw = static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
  if (split == Split::any) return lo + u * (hi - lo);
  const int k = 2 * k_draw + (split == Split::held_out ? 1 : 0);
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
    case Split::shifted:
      return "shifted";
    case Split::any:
      return "any";
  }
  return "?";
}

GestureUser draw_gesture_user(pil::Rng& rng, Split split) {
  GestureUser u;
  const bool shifted = split == Split::shifted;
  // the ranges a split draws from: train and held_out take alternate bands of the same
  // ranges, shifted lies outside them (docs/vision.md, "Users and scenes")
  const Split band = shifted ? Split::any : split;
  const bool side = rng.uniform() < 0.5;  // shifted: below or above a range
  // the hand: pose noise as draw_hand_params draws it; the length (a child's to a large
  // adult's), the skin tone and the wrist's habitual turn and tilt from the split's ranges
  u.hand = draw_hand_params(rng, true);
  const double len = banded(rng, 0.135, 0.21, kLengthBands, band);
  u.hand.length = !shifted ? len : side ? 0.115 + (len - 0.135) / 0.075 * 0.02
                                        : 0.21 + (len - 0.135) / 0.075 * 0.015;
  const double t = banded(rng, 0.0, kToneSteps, kToneBands, band);
  u.hand.skin = !shifted ? tone(t)
                : side   ? kTones[0] + (t / kToneSteps) * (kLighter - kTones[0])
                         : kTones[kToneSteps] + (t / kToneSteps) * (kDarker - kTones[kToneSteps]);
  for (int c = 0; c < 3; ++c)
    u.hand.skin[c] = std::clamp(u.hand.skin[c] + rng.uniform(-0.02, 0.02), 0.0, 1.0);
  const double wk = shifted ? 1.6 : 1.0;  // flexion, deviation, roll
  u.hand.wrist_offset = wk * Vector3d(rng.uniform(-15, 15), rng.uniform(-15, 15),
                                      rng.uniform(-20, 20)) * kDeg;
  SceneVariation& v = u.scene;
  // the key light: from above, an azimuth in one of 8 bands of 45 degrees around the scene,
  // an elevation of 35 to 75 degrees
  const double az = banded(rng, 0.0, 2 * M_PI, kAzimuthBands, band);
  const double el = rng.uniform(35.0, 75.0) * kDeg;
  v.light.direction =
      -Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  // dim to bright, warm to cool, a green or magenta cast; shifted: dimmer or brighter and
  // more strongly cast than training saw
  const double warm = banded(rng, -1.0, 1.0, kWarmthBands, band) * (shifted ? 1.6 : 1.0);
  const double tint = rng.uniform(-1.0, 1.0) * (shifted ? 0.12 : 0.06);
  const double b = rng.uniform(0.0, 1.0);
  const double bright = !shifted ? 0.35 + 0.95 * b : side ? 0.2 + 0.12 * b : 1.35 + 0.2 * b;
  const Vector3d cast(0.93 + 0.06 * warm, 0.91 + tint, 0.88 - 0.08 * warm);
  v.light.colour = bright * cast;
  const double amb = rng.uniform(0.22, 0.40) * std::sqrt(bright);
  v.light.ambient = amb * Vector3d(cast.x() / 0.93, cast.y() / 0.91 * 1.04, cast.z() / 0.88 * 1.1);
  const double grey = rng.uniform(0.35, 0.9);
  v.background = Vector3d(grey, grey * 1.02, grey * 1.05).cwiseMin(1.0);
  // the shirt and sleeves: any colour, hues in 12 bands; one user in eight wears a
  // skin-like sleeve (near the hand's own tone), one in twelve an orange one (Robin's arm's)
  const double hue = banded(rng, 0.0, 360.0, kHueBands, band);
  const double sat = rng.uniform(0.1, 0.85), val = rng.uniform(0.15, 0.85);
  const double kind = rng.uniform();
  const double k = rng.uniform(0.85, 1.1);
  v.shirt = kind < 0.125  ? Vector3d((k * u.hand.skin).cwiseMin(1.0))
            : kind < 0.21 ? hsv(18 + 14 * sat, 0.7 + 0.2 * val, 0.65 + 0.3 * sat)
                          : hsv(hue, sat, val);
  // where the hand is shown: 0.4 to 1.2 m from the camera (shifted: farther), and in one
  // view in twenty near the edge of the image
  const double dist = banded(rng, 0.4, 1.2, kDistanceBands, band);
  v.distance = shifted ? 1.2 + (dist - 0.4) / 0.8 * 0.25 : dist;
  const bool edge = rng.uniform() < 0.05;
  const double edge_side = rng.uniform() < 0.5 ? -1.0 : 1.0;
  v.offset = Vector3d(rng.uniform(-0.06, 0.06), rng.uniform(-0.08, 0.08), rng.uniform(-0.06, 0.06));
  if (edge) v.offset.y() += edge_side * 0.38 * v.distance;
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

Eigen::Vector3d draw_hand_velocity(pil::Rng& rng, double brief) {
  const bool passing = rng.uniform() < brief;
  const double speed = passing ? rng.uniform(0.2, 0.6) : rng.uniform(0.0, 0.06);
  // a direction uniform over the sphere
  const double cz = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2 * M_PI);
  const double r = std::sqrt(std::max(0.0, 1.0 - cz * cz));
  return speed * Vector3d(r * std::cos(phi), r * std::sin(phi), cz);
}

cv::Mat moving_mask(const render::Frame& frame) {
  std::vector<uchar> moves(frame.names.size() + 1, 0);
  for (std::size_t i = 0; i < frame.names.size(); ++i) {
    const std::string& n = frame.names[i];
    moves[i + 1] = (n.rfind("user_hand", 0) == 0 || n == "user_forearm") ? 255 : 0;
  }
  cv::Mat m(frame.ids.size(), CV_8UC1);
  for (int v = 0; v < m.rows; ++v) {
    const int* id = frame.ids.ptr<int>(v);
    uchar* out = m.ptr<uchar>(v);
    for (int u = 0; u < m.cols; ++u)
      out[u] = id[u] > 0 && id[u] < static_cast<int>(moves.size()) ? moves[id[u]] : 0;
  }
  return m;
}

SensorMotion sense(GestureView& view, const SensorSpec& spec, const Eigen::Vector3d& velocity,
                   pil::Rng& rng) {
  SensorMotion m;
  m.mask = moving_mask(view.frame);
  // the palm's image motion over the exposure
  const Vector3d p0 = view.truth.palm_W, p1 = p0 + velocity * spec.exposure_time_s;
  const auto a = view.camera.project(p0), b = view.camera.project(p1);
  if (a && b) m.px = Eigen::Vector2d(b->x() - a->x(), b->y() - a->y());
  apply_sensor(view.frame, spec, m, rng);  // draws nothing at noise scale 0
  return m;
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
    render::Body s;
    s.name = name;
    s.mesh = mesh;
    s.X_WB = frame_along_z(from, from - to);
    s.scale = Vector3d(1, 1, (to - from).norm() / mesh_length);
    s.colour = scene.shirt;
    bodies.push_back(s);
  };
  sleeve("user_upper_arm", "mannequin_upper_arm.glb", S, E, 0.30);
  sleeve("user_forearm", "mannequin_forearm.glb", E, W, 0.27);
  if (scene.held_leg) {
    render::Body leg;
    leg.name = "held_leg";
    leg.mesh = "leg.glb";
    leg.X_WB = *scene.held_leg;
    leg.X_WB.translate(Vector3d(0, 0, -world.scene().leg_length / 2));  // the mesh starts at the end
    bodies.push_back(leg);
  }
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
  world.set_user_skin(user.hand.skin);  // their face in their own tone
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
