#include "perception/scene_view.h"

namespace perception {

std::vector<render::Body> to_bodies(const std::vector<sim::BodyPose>& snapshot) {
  std::vector<render::Body> out;
  out.reserve(snapshot.size() + 1);
  // the floor (a plane in Bullet, not in the snapshot): a slab that takes the shadows
  render::Body floor;
  floor.name = "floor";
  floor.mesh = "primitive:box";
  floor.X_WB.translation() = Eigen::Vector3d(0.5, 0, -0.005);
  floor.scale = Eigen::Vector3d(8, 8, 0.01);
  floor.colour = Eigen::Vector3d(0.62, 0.60, 0.56);
  floor.casts_shadow = false;  // under everything: it shades nothing drawn
  out.push_back(floor);
  for (const sim::BodyPose& b : snapshot) {
    if (b.mesh.empty()) continue;
    render::Body r;
    r.name = b.name;
    r.mesh = b.mesh;
    r.X_WB = b.X_WB;
    r.scale = b.scale;
    r.colour = b.colour;
    r.skin = b.skin;
    out.push_back(std::move(r));
  }
  return out;
}

render::Camera head_camera(const sim::SimWorld& world, const render::Intrinsics& K) {
  render::Camera c;
  c.K = K;
  c.X_WC = world.link_pose(world.model().link("left_eye_camera"));
  return c;
}

render::Camera overview_camera(const render::Intrinsics& K) {
  return render::Camera::look_at({0.55, -2.6, 2.3}, {0.8, 0.0, 0.75}, K);
}

}  // namespace perception
