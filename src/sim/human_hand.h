// The virtual user's hand: a 20-joint kinematic model (robin-facts.md, "The human hand for
// gestures"), posed for the six static gestures with per-user variation, and drawn for the
// renderer as one palm and 15 phalanges (BodyPose). See docs/hand.md.
//
// The wrist frame H: origin at the wrist, +x along the hand towards the fingers, -z the palm
// normal (the palm side), +z out of the back of the hand, +y towards the thumb for a right
// hand (towards the little finger for a left one). A left hand is the right one mirrored in
// H's y = 0 plane. Angles are radians, lengths metres.
//
// No randomness here: the per-user hand and the pose noise are drawn by perception/
// (hand_draws.h) from the episode's seed, and handed in as HandParams and HandJoints.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/sim_world.h"

namespace sim {

enum class Finger { thumb, index, middle, ring, little };
constexpr int kFingers = 5;
const char* finger_name(Finger f);  // "thumb", "index", ...

enum class Gesture { pointing, give_me, grasp, release, thumb_up, thumb_down };
constexpr int kGestures = 6;
const char* gesture_name(Gesture g);  // "pointing", "give_me", ...
std::optional<Gesture> gesture_from_name(std::string_view name);

// The 20 joints. Per finger (index, middle, ring, little): MCP flexion, MCP abduction, PIP,
// DIP; then the thumb: CMC flexion, CMC abduction, MCP, IP. Joint j of finger f (index..little)
// is 4 * (f - 1) + j; the thumb's are 16..19.
constexpr int kHandJoints = 20;
enum HandJoint : int {
  kMcpFlexion = 0,  // offsets within a finger's four
  kMcpAbduction = 1,
  kPip = 2,
  kDip = 3,
  kThumbCmcFlexion = 16,
  kThumbCmcAbduction = 17,
  kThumbMcp = 18,
  kThumbIp = 19,
};
// the index of a long finger's joint (finger index..little, offset kMcpFlexion..kDip)
constexpr int finger_joint(Finger f, int offset) { return 4 * (static_cast<int>(f) - 1) + offset; }
using HandJoints = std::array<double, kHandJoints>;

// "index_mcp_flexion", "index_mcp_abduction", "index_pip", "index_dip", ..., "thumb_cmc_flexion",
// "thumb_cmc_abduction", "thumb_mcp", "thumb_ip"
const char* hand_joint_name(int joint);
struct JointLimit {
  double lo, hi;  // rad
};
JointLimit hand_joint_limit(int joint);
// every joint within its limits; throws std::invalid_argument naming the first NaN joint
HandJoints clamp_joints(const HandJoints& q);

// Bones. Long fingers: metacarpal (inside the palm, not drawn), proximal, middle, distal. The
// thumb: metacarpal, proximal, distal (no middle phalanx; all three drawn).
enum class Bone { metacarpal, proximal, middle, distal };
const char* bone_name(Bone b);
// the bone's length as a fraction of the hand length; 0 for the thumb's middle
double bone_fraction(Finger f, Bone b);

// one user's hand
struct HandParams {
  double length = 0.19;                         // wrist crease to middle fingertip, m
  Eigen::Vector3d skin{0.87, 0.67, 0.53};       // RGB in [0, 1]
  Eigen::Vector3d wrist_offset{0.0, 0.0, 0.0};  // habitual wrist flexion, deviation, roll (rad)
  double pose_noise = 0.0;                      // std dev added to every joint (rad)
  bool right = true;                            // a right hand (thumb towards +y of H)
};
// throws std::invalid_argument naming a NaN or out-of-range field
void check_hand_params(const HandParams& p);

// the gesture's nominal joint angles (no noise)
HandJoints gesture_joints(Gesture g);

// one drawn bone: its frame (origin on its proximal joint, x along the bone), length, radius
struct BoneFrame {
  Eigen::Isometry3d X;  // in the frame the shape is expressed in
  double length = 0, radius = 0;
};

// the hand's geometry at a pose, in some frame F (H for hand_shape(p, q); W once placed)
struct HandShape {
  Eigen::Isometry3d X_FH = Eigen::Isometry3d::Identity();  // the wrist frame
  // drawn bones per finger (thumb first): long fingers proximal, middle, distal; the thumb
  // metacarpal, proximal, distal
  std::array<std::array<BoneFrame, 3>, kFingers> bones;
  std::array<Eigen::Vector3d, kFingers> base;  // the metacarpal's base (finger CMC)
  std::array<Eigen::Vector3d, kFingers> mcp;   // the MCP joint (the knuckle)
  std::array<Eigen::Vector3d, kFingers> tip;   // the end of the distal bone's axis
  Eigen::Vector3d palm_centre;                 // the palm's middle, mid-thickness
  Eigen::Vector3d palm_normal;                 // unit, out of the palm side (-z of H)
  Eigen::Vector3d index_ray_origin;            // the index MCP
  Eigen::Vector3d index_ray_dir;               // unit, from the index MCP through its tip
  Eigen::Vector3d thumb_dir;                   // unit, from the thumb MCP through its tip
};
// forward kinematics in H; clamps q (throws for NaN, see clamp_joints) and checks p
HandShape hand_shape(const HandParams& p, const HandJoints& q);
// the shape moved by X_GF (into frame G)
HandShape transformed(const HandShape& s, const Eigen::Isometry3d& X_GF);

// where and to whom the user shows a gesture
struct GestureRequest {
  Gesture gesture = Gesture::give_me;
  Eigen::Vector3d palm_centre{0, 0, 0};   // where the palm centre goes (world)
  Eigen::Vector3d viewer{0, 0, 1.6};      // the point shown to: Robin's head camera (world)
  std::optional<Eigen::Vector3d> target;  // pointing only: what the index points at (world)
};

// a hand posed in the world
struct PosedHand {
  Gesture gesture = Gesture::give_me;
  HandParams params;
  HandJoints q{};          // the angles used (noise added, clamped)
  Eigen::Isometry3d X_WH;  // the wrist frame
  HandShape world;         // geometry and key points in the world
};

// Orients the hand for the gesture (docs/hand.md):
// - pointing: the index ray passes exactly through `target`; back of the hand up as far as
//   that allows; the wrist's roll offset turns it about the ray;
// - give_me: palm normal up, fingers towards the viewer;
// - grasp: the thumb's side of the hand towards the viewer (the curl seen side on), fingers up;
// - release: the palm towards the viewer, fingers up;
// - thumb_up / thumb_down: the thumb (MCP to tip) along +z / -z world, the fingers' knuckles
//   towards the viewer;
// all but pointing then turned by the wrist offsets (in H: deviation about z, flexion about y,
// roll about x). The joints are q (clamped; NaN throws naming the joint); with pose noise they
// come from perception::noisy_joints. Throws std::invalid_argument for a NaN input (naming
// it), pointing without a target, or a target within reach of the palm centre.
PosedHand pose_gesture(const GestureRequest& req, const HandParams& params, const HandJoints& q);

// the drawn bodies: "<prefix>/palm" (hand_palm_round.glb scaled by length / 0.19) and one
// hand_phalanx.glb per bone, "<prefix>/<finger>/<bone>" (x scaled by the length, y and z by
// radius / 0.08), all coloured with the skin tone
std::vector<BodyPose> hand_bodies(const PosedHand& hand, const std::string& prefix = "user_hand");

}  // namespace sim
