#include "app/gesture_scene.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "app/factory.h"
#include "app/render_cmd.h"
#include "perception/camera_perception.h"
#include "perception/scene_view.h"
#include "perception/self_filter.h"
#include "perception/workspace_model.h"
#include "render/context.h"
#include "render/renderer.h"

namespace app {

struct GestureScene::Impl {
  std::unique_ptr<Physical> phys;
  render::Intrinsics K;
  std::unique_ptr<render::HeadlessContext> context;
  std::unique_ptr<render::Renderer> renderer;
  // the empty workspace as Robin saw it before the user stepped in, for the seed it was seen
  // with (as CameraPerception sees it at an episode's start)
  perception::WorkspaceModel workspace;
  std::optional<std::uint64_t> workspace_seed;
  double held_leg_share = kHeldLegShare;
};

GestureScene::GestureScene(const Scenario& sc) : impl_(std::make_unique<Impl>()) {
  impl_->phys = make_physical(sc, nullptr);
  impl_->K = intrinsics(sc);
  impl_->context = render::HeadlessContext::create();
  impl_->renderer = std::make_unique<render::Renderer>(asset_root());
}

GestureScene::~GestureScene() = default;

void GestureScene::set_held_leg_share(double share) {
  if (!(share >= 0.0 && share <= 1.0))
    throw std::invalid_argument("the held leg's share of the views must lie in [0, 1]");
  impl_->held_leg_share = share;
}

const std::string& GestureScene::driver() const { return impl_->context->description(); }

GestureScene::Sample GestureScene::sample(std::uint64_t seed, int i, perception::Split split,
                                          const perception::SensorSpec& sensor) {
  Sample s;
  const std::string n = std::to_string(i);
  pil::Rng user_rng = pil::Rng::derive(seed, "gesture_user/" + n);
  pil::Rng scene_rng = pil::Rng::derive(seed, "gesture_scene/" + n);
  pil::Rng pose_rng = pil::Rng::derive(seed, "gesture_pose/" + n);
  s.user = perception::draw_gesture_user(user_rng, split);
  sim::SimWorld& world = *impl_->phys->sim;
  if (impl_->workspace_seed != seed) {
    pil::Rng rng = pil::Rng::derive(seed, "workspace");
    impl_->workspace.capture(world, *impl_->renderer, impl_->K,
                             perception::workspace_looks(world.scene()), sensor, rng);
    impl_->workspace_seed = seed;
  }
  perception::ShownGesture shown;
  shown.gesture = static_cast<sim::Gesture>(i % sim::kGestures);
  const auto targets = perception::pointing_targets(world);
  const Eigen::Vector3d target = targets[scene_rng.below(targets.size())];
  if (shown.gesture == sim::Gesture::pointing) shown.target = target;
  s.gaze_offset = Eigen::Vector3d(scene_rng.uniform(-0.05, 0.05), scene_rng.uniform(-0.05, 0.05),
                                  scene_rng.uniform(-0.05, 0.05));
  // one view in ten (held_leg_share): Robin holds a leg across the line of sight, hiding part
  // of the hand
  const bool occlude = scene_rng.uniform() < impl_->held_leg_share;
  const double o_along = scene_rng.uniform(0.08, 0.2), o_side = scene_rng.uniform(-0.07, 0.07),
               o_angle = scene_rng.uniform(0.0, M_PI);
  perception::look_for_gesture(world, s.gaze_offset);
  if (occlude) {
    const render::Camera head = perception::head_camera(world, impl_->K);
    const Eigen::Vector3d c = head.X_WC.translation();
    const Eigen::Vector3d palm = perception::gesture_spot(world.scene(), head, s.user.scene.distance);
    const Eigen::Vector3d los = (palm - c).normalized();
    const Eigen::Vector3d right = los.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d up = right.cross(los);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis = std::cos(o_angle) * right + std::sin(o_angle) * up;
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    const double along = std::min(o_along, 0.6 * s.user.scene.distance);
    X.translation() = palm + s.user.scene.offset - along * los +
                      o_side * (std::sin(o_angle) * right - std::cos(o_angle) * up);
    s.user.scene.held_leg = X;
  }
  s.view = perception::render_gesture(world, *impl_->renderer, impl_->K, shown, s.user, pose_rng);
  const std::vector<render::Body> drawn =
      perception::gesture_bodies(world, s.view.truth.hand, s.user.scene);
  // how much of the hand is seen: its pixels in the frame, of those it has drawn alone
  {
    std::vector<render::Body> hand;
    for (const render::Body& b : drawn)
      if (b.name.rfind("user_hand", 0) == 0) hand.push_back(b);
    const render::Frame alone =
        impl_->renderer->render(hand, s.view.camera, render::Shading::geometry);
    std::vector<uchar> is_hand(s.view.frame.names.size() + 1, 0);
    for (std::size_t b = 0; b < s.view.frame.names.size(); ++b)
      is_hand[b + 1] = s.view.frame.names[b].rfind("user_hand", 0) == 0;
    int seen = 0;
    for (int r = 0; r < s.view.frame.ids.rows; ++r) {
      const int* id = s.view.frame.ids.ptr<int>(r);
      for (int c = 0; c < s.view.frame.ids.cols; ++c)
        if (id[c] > 0 && static_cast<std::size_t>(id[c]) < is_hand.size() && is_hand[id[c]]) ++seen;
    }
    const int whole = cv::countNonZero(alone.ids > 0);
    s.visible = whole > 0 ? std::min(1.0, static_cast<double>(seen) / whole) : 0.0;
  }
  // what Robin knows of the view: its own bodies by its model with the leg it holds (here the
  // scene's), and the empty workspace
  {
    std::vector<render::Body> bodies = impl_->workspace.robot_bodies(world, -1);
    for (const render::Body& b : drawn)
      if (b.name == "held_leg") bodies.push_back(b);
    s.known = impl_->renderer->render(bodies, s.view.camera, render::Shading::geometry).depth;
    s.workspace = impl_->workspace.expected_depth(s.view.camera);
  }
  pil::Rng motion_rng = pil::Rng::derive(seed, "gesture_motion/" + n);
  s.velocity = perception::draw_hand_velocity(motion_rng, 0.05);
  pil::Rng sensor_rng = pil::Rng::derive(seed, "sensor/" + n);
  s.motion = perception::sense(s.view, sensor, s.velocity, sensor_rng);
  return s;
}

RobotDepth robot_depth(const cv::Mat& seen, const cv::Mat& known, const cv::Mat& workspace,
                       const perception::SensorSpec& sensor) {
  RobotDepth r;
  r.depth = seen.clone();
  r.depth.setTo(0.0f, perception::self_filter_mask(seen, known, workspace,
                                                   perception::CameraPerceptionOptions{}.background_margin_m,
                                                   sensor, r.occluders));
  return r;
}

}  // namespace app
