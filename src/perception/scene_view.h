// What the cameras see of the Bullet world: its snapshot as the renderer's bodies, the head
// camera at the KIT head's left wide-angle camera (so every gaze moves the view), and the
// overview camera for teaching. The one place where sim/ meets render/.
#pragma once

#include <vector>

#include "render/camera.h"
#include "render/renderer.h"
#include "sim/sim_world.h"

namespace perception {

std::vector<render::Body> to_bodies(const std::vector<sim::BodyPose>& snapshot);

// the head camera's pose: link "left_eye_camera" of the URDF (x right, y down, z forward)
render::Camera head_camera(const sim::SimWorld& world, const render::Intrinsics& K);
// a fixed camera beside and above the scene that sees Robin, the table and the user
render::Camera overview_camera(const render::Intrinsics& K);

}  // namespace perception
