// The table-assembly scene as the Bullet world builds it: where Robin, the table, the legs,
// the table top and the user stand, and the physics settings. Frames: world W, x forward
// from Robin towards the user, y left, z up; metres. Defaults are the default scene.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sim {

struct PhysicsSettings {
  double rate_hz = 240.0;  // simulation steps per second
  // 50 before issue 16, 20 until the legs became cylinders; the fewest with which a grasp
  // still slips as at 50 (the grasp rows reach their limit), the same episodes: performance.md
  int solver_iterations = 15;
  // the most a grasp holds before the leg slides in the hand (N, and N m about the grip):
  // friction and the SDH-2's grip force, mu 0.5 x 3 fingers x ~27 N (robin-facts.md)
  double grasp_hold_n = 40.0;
  // a motor whose URDF joint has no effort gets this torque (N m)
  double default_effort_nm = 250.0;
  double gravity = 9.81;  // m/s^2, along -z
  // the user's hand holds a leg it closed on with at most this (N): a leg pulled harder
  // (pushed into something while carried) falls from it
  double user_grip_n = 30.0;
  // the legs' friction (wood: 0.9), times this (a fault: a slippery or a sticky leg)
  double leg_friction_scale = 1.0;
};

// something else on the work surface (a bin, a second table part, the user's other arm):
// a static box or cylinder the robot knows of and plans around
struct Obstacle {
  std::string name;
  enum class Shape { box, cylinder } shape = Shape::box;
  Eigen::Vector3d size{0.1, 0.1, 0.1};  // box: x, y, z; cylinder: diameter, diameter, height
  Eigen::Vector3d position{0, 0, 0};    // the centre (m, world)
  double yaw_rad = 0.0;                 // turned about the vertical
  Eigen::Vector3d axis{0, 0, 1};        // a cylinder's axis before the yaw (lying: 1 0 0)
  bool user = false;                    // part of the user's body (a contact is with the user)
};

struct SceneSpec {
  PhysicsSettings physics;
  std::string urdf = "assets/robots/robin.urdf";  // relative to the asset root
  std::string meshes = "assets/meshes";

  double table_height = 0.75;                   // top surface
  Eigen::Vector3d table_center{0.7, 0.0, 0.0};  // on the floor, long side along y
  // the legs of the current table lie side by side on a rack in front of Robin, each
  // along x (towards the user); the legs of the later tables wait on a shelf behind Robin
  // and are put on the rack when it is empty
  int legs = 12;
  int rack_slots = 4;
  double leg_length = 0.4, leg_radius = 0.02, leg_mass = 0.3;
  double rack_height = 0.06;  // legs rest this high above the table
  double row_x = 0.85, first_leg_y = 0.05, leg_spacing = 0.1;
  Eigen::Vector3d shelf{-0.7, 0.0, 0.5};  // the shelf's top surface centre
  // the table top being assembled (upside down, sockets up) and its four sockets
  // on the user's own stand beside the table, at the table's height
  Eigen::Vector3d table_top_center{1.3, -0.5, 0.0};
  double table_top_size = 0.5, table_top_thickness = 0.03, socket_offset = 0.2;
  // places where Robin may put a leg down, on the table
  std::vector<Eigen::Vector2d> locations{{0.9, 0.56}, {0.8, 0.6}};
  // the user across the table: the hand's rest and handover poses, the face
  Eigen::Vector3d user_hand_rest{1.35, 0.1, 0.95};
  Eigen::Vector3d user_palm_handover{0.85, 0.5, 0.86};
  Eigen::Vector3d user_face{1.5, 0.0, 1.55};
  Eigen::Vector3d user_body{1.55, 0.0, 0.0};
  // more on the work surface: none in the default scene (cluttered_table.json has some)
  std::vector<Obstacle> obstacles;

  // the pose of rack slot k (centre of the leg, axis along x)
  Eigen::Isometry3d rack_pose(int k) const;
  // where leg i starts: the first legs in the rack's slots, the others on the shelf
  Eigen::Isometry3d leg_rest_pose(int i) const;
  // the pose of socket k of the table top (the leg standing in it, centre of the leg)
  Eigen::Isometry3d socket_pose(int k) const;
  // where a location is (on the table surface)
  Eigen::Vector3d location(int j) const;
};

}  // namespace sim
