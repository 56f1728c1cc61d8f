#include "sim/human_hand.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace sim {

namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;
// the meshes are made for a hand of this length (hand_palm.glb: knuckles at x = 0.09)
constexpr double kMeshHandLength = 0.19;
constexpr double kPhalanxMeshRadius = 0.08;

// Bone lengths as fractions of the hand length, per finger (thumb, index, middle, ring,
// little) and bone (metacarpal, proximal, middle, distal). From robin-facts.md: the index,
// middle, ring and little middle and distal phalanges, the middle metacarpal and the three
// thumb bones. Ours (not given there), chosen to fit the same proportions: the index, ring and
// little metacarpals (0.374, 0.336, 0.295) and the proximal phalanges (0.245, 0.266, 0.244,
// 0.204).
constexpr double kBoneFraction[kFingers][4] = {
    {0.251, 0.196, 0.0, 0.158},    // thumb: metacarpal, proximal, (none), distal
    {0.374, 0.245, 0.143, 0.097},  // index
    {0.373, 0.266, 0.170, 0.108},  // middle
    {0.336, 0.244, 0.165, 0.107},  // ring
    {0.295, 0.204, 0.117, 0.093},  // little
};
// Bone radii as fractions of the hand length (ours): the proximal phalanx of each long finger;
// its middle phalanx is 0.9 and its distal 0.82 of that. The thumb's metacarpal, proximal and
// distal radii.
constexpr double kProximalRadius[kFingers] = {0.0, 0.050, 0.052, 0.049, 0.044};
constexpr double kThumbRadius[3] = {0.068, 0.060, 0.055};

// Where the metacarpals start (the finger CMC joints) and where the knuckles (MCPs) lie
// across the hand, in H of a right hand, as fractions of the hand length (ours: the knuckles
// span the palm mesh's 0.085 m width and sit at about its 0.09 m end; the little finger's
// knuckle is the most proximal). The metacarpal's length puts the MCP along x.
constexpr double kCmcX[kFingers] = {0.120, 0.095, 0.100, 0.115, 0.130};
constexpr double kCmcY[kFingers] = {0.140, 0.085, 0.030, -0.030, -0.080};
constexpr double kCmcZ[kFingers] = {-0.030, 0.0, 0.0, 0.0, 0.0};
constexpr double kMcpY[kFingers] = {0.0, 0.165, 0.055, -0.055, -0.165};  // long fingers
// the thumb's rest frame at its CMC: turned 30 deg from the fingers towards +y, and rolled
// -60 deg about its own axis so its nail faces mostly sideways (out of the hand, +y)
constexpr double kThumbYaw = 30 * kDeg, kThumbRoll = -60 * kDeg;
// the palm centre in H (the palm mesh's middle), as a fraction of the hand length
constexpr double kPalmCentreX = 0.045 / kMeshHandLength;

constexpr const char* kJointNames[kHandJoints] = {
    "index_mcp_flexion",  "index_mcp_abduction",  "index_pip",  "index_dip",
    "middle_mcp_flexion", "middle_mcp_abduction", "middle_pip", "middle_dip",
    "ring_mcp_flexion",   "ring_mcp_abduction",   "ring_pip",   "ring_dip",
    "little_mcp_flexion", "little_mcp_abduction", "little_pip", "little_dip",
    "thumb_cmc_flexion",  "thumb_cmc_abduction",  "thumb_mcp",  "thumb_ip",
};

// Limits of the long fingers (robin-facts.md) and of the thumb: its IP from robin-facts.md,
// its CMC and MCP ours.
constexpr JointLimit kFingerLimits[4] = {{0 * kDeg, 90 * kDeg},
                                         {-15 * kDeg, 42 * kDeg},
                                         {0 * kDeg, 100 * kDeg},
                                         {-10 * kDeg, 90 * kDeg}};
constexpr JointLimit kThumbLimits[4] = {{-20 * kDeg, 50 * kDeg},
                                        {-10 * kDeg, 60 * kDeg},
                                        {-10 * kDeg, 60 * kDeg},
                                        {-15 * kDeg, 80 * kDeg}};

// nominal poses in degrees: per long finger {MCP flexion, abduction, PIP} (the DIP is 2/3 of
// the PIP), the thumb {CMC flexion, CMC abduction, MCP, IP}
struct Nominal {
  double finger[4][3];
  double thumb[4];
};
const Nominal& nominal(Gesture g) {
  static const Nominal kPoses[kGestures] = {
      // pointing: index extended, the others curled, the thumb tucked over them
      {{{3, 0, 3}, {85, 0, 95}, {85, 0, 95}, {85, 0, 95}}, {40, 30, 35, 25}},
      // give_me: an open flat hand, the fingers together
      {{{5, -2, 5}, {5, 0, 5}, {5, -2, 5}, {5, -2, 5}}, {-5, 10, 5, 5}},
      // grasp: closing, half curled, the thumb opposed
      {{{45, 4, 50}, {45, 2, 50}, {45, 4, 50}, {45, 6, 50}}, {20, 45, 15, 15}},
      // release: opened wide, the fingers spread
      {{{2, 18, 2}, {2, 2, 2}, {2, 12, 2}, {2, 25, 2}}, {-15, 15, 0, 0}},
      // thumb_up: a fist, the thumb extended
      {{{85, 0, 95}, {85, 0, 95}, {85, 0, 95}, {85, 0, 95}}, {-18, 15, 0, 0}},
      // thumb_down: the same hand, turned over
      {{{85, 0, 95}, {85, 0, 95}, {85, 0, 95}, {85, 0, 95}}, {-18, 15, 0, 0}},
  };
  return kPoses[static_cast<int>(g)];
}

void check_finite(const Vector3d& v, const char* what) {
  if (!v.allFinite()) throw std::invalid_argument(std::string("hand: ") + what + " is not finite");
}

Matrix3d rot(const Vector3d& axis, double a) { return Eigen::AngleAxisd(a, axis).matrix(); }

// the rotation that takes unit a_F to unit a_W exactly and b_F (not along a_F) as close to b_W
// as that allows; `alt_W` replaces b_W when b_W is (nearly) along a_W
Matrix3d align(const Vector3d& a_F, const Vector3d& b_F, const Vector3d& a_W, Vector3d b_W,
               const Vector3d& alt_W) {
  auto frame = [](const Vector3d& a, const Vector3d& b) {
    Matrix3d F;
    F.col(0) = a.normalized();
    F.col(1) = (b - b.dot(F.col(0)) * F.col(0)).normalized();
    F.col(2) = F.col(0).cross(F.col(1));
    return F;
  };
  if (a_W.normalized().cross(b_W.normalized()).norm() < 0.1) b_W = alt_W;
  return frame(a_W, b_W) * frame(a_F, b_F).transpose();
}

// the wrist offsets as a rotation in H: deviation about z, flexion about y, roll about x
Matrix3d wrist_rotation(const Vector3d& off) {
  return rot(Vector3d::UnitZ(), off.y()) * rot(Vector3d::UnitY(), off.x()) *
         rot(Vector3d::UnitX(), off.z());
}

}  // namespace

const char* finger_name(Finger f) {
  static const char* kNames[kFingers] = {"thumb", "index", "middle", "ring", "little"};
  return kNames[static_cast<int>(f)];
}

const char* gesture_name(Gesture g) {
  static const char* kNames[kGestures] = {"pointing", "give_me",  "grasp",
                                          "release",  "thumb_up", "thumb_down"};
  return kNames[static_cast<int>(g)];
}

std::optional<Gesture> gesture_from_name(std::string_view name) {
  for (int g = 0; g < kGestures; ++g)
    if (name == gesture_name(static_cast<Gesture>(g))) return static_cast<Gesture>(g);
  return std::nullopt;
}

const char* bone_name(Bone b) {
  static const char* kNames[4] = {"metacarpal", "proximal", "middle", "distal"};
  return kNames[static_cast<int>(b)];
}

const char* hand_joint_name(int joint) {
  if (joint < 0 || joint >= kHandJoints) throw std::out_of_range("hand joint index");
  return kJointNames[joint];
}

JointLimit hand_joint_limit(int joint) {
  if (joint < 0 || joint >= kHandJoints) throw std::out_of_range("hand joint index");
  return joint >= 16 ? kThumbLimits[joint - 16] : kFingerLimits[joint % 4];
}

HandJoints clamp_joints(const HandJoints& q) {
  HandJoints out;
  for (int j = 0; j < kHandJoints; ++j) {
    if (std::isnan(q[j]))
      throw std::invalid_argument(std::string("hand joint ") + kJointNames[j] + " is NaN");
    const JointLimit l = hand_joint_limit(j);
    out[j] = std::clamp(q[j], l.lo, l.hi);
  }
  return out;
}

double bone_fraction(Finger f, Bone b) {
  return kBoneFraction[static_cast<int>(f)][static_cast<int>(b)];
}

void check_hand_params(const HandParams& p) {
  if (!(p.length > 0.05 && p.length < 0.5))
    throw std::invalid_argument("hand: length must be in (0.05, 0.5) m");
  for (int c = 0; c < 3; ++c)
    if (!(p.skin[c] >= 0 && p.skin[c] <= 1))
      throw std::invalid_argument("hand: skin colour must be RGB in [0, 1]");
  check_finite(p.wrist_offset, "wrist_offset");
  if (!(p.pose_noise >= 0 && p.pose_noise < 1))
    throw std::invalid_argument("hand: pose_noise must be in [0, 1) rad");
}

HandJoints gesture_joints(Gesture g) {
  const Nominal& n = nominal(g);
  HandJoints q;
  for (int f = 0; f < 4; ++f) {
    q[4 * f + kMcpFlexion] = n.finger[f][0] * kDeg;
    q[4 * f + kMcpAbduction] = n.finger[f][1] * kDeg;
    q[4 * f + kPip] = n.finger[f][2] * kDeg;
    q[4 * f + kDip] = n.finger[f][2] * kDeg * 2.0 / 3.0;
  }
  for (int j = 0; j < 4; ++j) q[16 + j] = n.thumb[j] * kDeg;
  return q;
}

HandShape hand_shape(const HandParams& p, const HandJoints& q_in) {
  check_hand_params(p);
  const HandJoints q = clamp_joints(q_in);
  const double L = p.length;
  HandShape s;
  auto bone = [&](int f, int k, const Vector3d& at, const Matrix3d& R, double len, double r) {
    BoneFrame& b = s.bones[f][k];
    b.X = Isometry3d::Identity();
    b.X.linear() = R;
    b.X.translation() = at;
    b.length = len;
    b.radius = r;
    return Vector3d(at + R * Vector3d(len, 0, 0));  // the next joint
  };
  // the long fingers: abduction about z (away from the middle finger's side), then flexion
  // about y (positive curls the finger towards -z, the palm)
  for (int f = 1; f < kFingers; ++f) {
    const int j0 = 4 * (f - 1);
    const double mc = kBoneFraction[f][0] * L;
    const Vector3d cmc(kCmcX[f] * L, kCmcY[f] * L, kCmcZ[f] * L);
    const double dy = kMcpY[f] * L - cmc.y();
    s.base[f] = cmc;
    s.mcp[f] = cmc + Vector3d(std::sqrt(mc * mc - dy * dy), dy, 0);
    const double side = f <= 2 ? 1.0 : -1.0;  // index and middle spread to +y, ring, little -y
    Matrix3d R = rot(Vector3d::UnitZ(), side * q[j0 + kMcpAbduction]) *
                 rot(Vector3d::UnitY(), q[j0 + kMcpFlexion]);
    const double r = kProximalRadius[f] * L;
    Vector3d at = bone(f, 0, s.mcp[f], R, kBoneFraction[f][1] * L, r);
    R = R * rot(Vector3d::UnitY(), q[j0 + kPip]);
    at = bone(f, 1, at, R, kBoneFraction[f][2] * L, 0.9 * r);
    R = R * rot(Vector3d::UnitY(), q[j0 + kDip]);
    s.tip[f] = bone(f, 2, at, R, kBoneFraction[f][3] * L, 0.82 * r);
  }
  // the thumb: from its rest frame, CMC abduction about its z (towards the palm side), CMC
  // flexion about its y (across the palm), MCP and IP about its y
  {
    s.base[0] = Vector3d(kCmcX[0] * L, kCmcY[0] * L, kCmcZ[0] * L);
    Matrix3d R = rot(Vector3d::UnitZ(), kThumbYaw) * rot(Vector3d::UnitX(), kThumbRoll) *
                 rot(Vector3d::UnitZ(), q[kThumbCmcAbduction]) *
                 rot(Vector3d::UnitY(), q[kThumbCmcFlexion]);
    s.mcp[0] = bone(0, 0, s.base[0], R, kBoneFraction[0][0] * L, kThumbRadius[0] * L);
    R = R * rot(Vector3d::UnitY(), q[kThumbMcp]);
    const Vector3d ip = bone(0, 1, s.mcp[0], R, kBoneFraction[0][1] * L, kThumbRadius[1] * L);
    R = R * rot(Vector3d::UnitY(), q[kThumbIp]);
    s.tip[0] = bone(0, 2, ip, R, kBoneFraction[0][3] * L, kThumbRadius[2] * L);
  }
  s.palm_centre = Vector3d(kPalmCentreX * L, 0, 0);
  s.palm_normal = -Vector3d::UnitZ();
  if (!p.right) {  // mirror in y = 0: points y -> -y, frames R -> M R M (still rotations)
    const Matrix3d M = Eigen::Vector3d(1, -1, 1).asDiagonal();
    for (int f = 0; f < kFingers; ++f) {
      for (BoneFrame& b : s.bones[f]) {
        b.X.linear() = M * b.X.linear() * M;
        b.X.translation() = M * b.X.translation();
      }
      s.base[f] = M * s.base[f];
      s.mcp[f] = M * s.mcp[f];
      s.tip[f] = M * s.tip[f];
    }
  }
  const int index = static_cast<int>(Finger::index);
  s.index_ray_origin = s.mcp[index];
  s.index_ray_dir = (s.tip[index] - s.mcp[index]).normalized();
  s.thumb_dir = (s.tip[0] - s.mcp[0]).normalized();
  return s;
}

HandShape transformed(const HandShape& s, const Isometry3d& X_GF) {
  HandShape o = s;
  o.X_FH = X_GF * s.X_FH;
  for (int f = 0; f < kFingers; ++f) {
    for (BoneFrame& b : o.bones[f]) b.X = X_GF * b.X;
    o.base[f] = X_GF * s.base[f];
    o.mcp[f] = X_GF * s.mcp[f];
    o.tip[f] = X_GF * s.tip[f];
  }
  o.palm_centre = X_GF * s.palm_centre;
  o.palm_normal = X_GF.linear() * s.palm_normal;
  o.index_ray_origin = X_GF * s.index_ray_origin;
  o.index_ray_dir = X_GF.linear() * s.index_ray_dir;
  o.thumb_dir = X_GF.linear() * s.thumb_dir;
  return o;
}

PosedHand pose_gesture(const GestureRequest& req, const HandParams& params, const HandJoints& q) {
  check_finite(req.palm_centre, "palm_centre");
  check_finite(req.viewer, "viewer");
  if (req.target) check_finite(*req.target, "pointing target");
  PosedHand out;
  out.gesture = req.gesture;
  out.params = params;
  out.q = clamp_joints(q);
  const HandShape h = hand_shape(params, out.q);

  const Vector3d up = Vector3d::UnitZ();
  Vector3d view = req.viewer - req.palm_centre;  // towards the viewer
  if (view.norm() < 1e-9) throw std::invalid_argument("hand: the viewer is at the palm centre");
  view.normalize();
  // the viewer's direction in the horizontal plane (the viewer itself when straight above)
  Vector3d view_h(view.x(), view.y(), 0);
  view_h = view_h.norm() > 1e-6 ? view_h.normalized() : Vector3d::UnitX();

  const Vector3d x_H = Vector3d::UnitX(), z_H = Vector3d::UnitZ();
  const Matrix3d off = wrist_rotation(params.wrist_offset);
  Matrix3d R = Matrix3d::Identity();
  switch (req.gesture) {
    case Gesture::pointing: {
      if (!req.target) throw std::invalid_argument("hand: pointing needs a target");
      // the ray from the palm centre's view: v_H = u + s d with |v_H| = |target - palm centre|
      const Vector3d u = h.index_ray_origin - h.palm_centre, d = h.index_ray_dir;
      const Vector3d to = *req.target - req.palm_centre;
      const double D = to.norm(), ud = u.dot(d);
      if (D <= u.norm() + 1e-3)
        throw std::invalid_argument("hand: the pointing target is within the hand");
      const double s = -ud + std::sqrt(ud * ud - u.squaredNorm() + D * D);
      const Vector3d v_H = u + s * d;
      // v_H onto the target's direction, the back of the hand up as far as that allows
      R = align(v_H, z_H, to, up, view_h);
      R = rot(to.normalized(), params.wrist_offset.z()) * R;  // the roll about the ray only
      break;
    }
    case Gesture::give_me:
      R = align(h.palm_normal, x_H, up, view_h, view) * off;
      break;
    case Gesture::grasp: {
      // seen from the thumb's side, so the curl (about y of H) shows as a "C"
      const Vector3d thumb_side(0, params.right ? 1 : -1, 0);
      R = align(thumb_side, x_H, view, up, -view_h) * off;
      break;
    }
    case Gesture::release:
      R = align(h.palm_normal, x_H, view, up, -view_h) * off;
      break;
    case Gesture::thumb_up:
      R = align(h.thumb_dir, x_H, up, view_h, view) * off;
      break;
    case Gesture::thumb_down:
      R = align(h.thumb_dir, x_H, -up, view_h, view) * off;
      break;
  }
  out.X_WH = Isometry3d::Identity();
  out.X_WH.linear() = R;
  out.X_WH.translation() = req.palm_centre - R * h.palm_centre;
  out.world = transformed(h, out.X_WH);
  return out;
}

std::vector<BodyPose> hand_bodies(const PosedHand& hand, const std::string& prefix) {
  std::vector<BodyPose> out;
  const double s = hand.params.length / kMeshHandLength;
  out.push_back(
      {prefix + "/palm", "hand_palm_round.glb", hand.X_WH, Vector3d::Constant(s), hand.params.skin,
       std::nullopt});
  for (int f = 0; f < kFingers; ++f) {
    const Bone kinds[3] = {f == 0 ? Bone::metacarpal : Bone::proximal,
                           f == 0 ? Bone::proximal : Bone::middle, Bone::distal};
    for (int k = 0; k < 3; ++k) {
      const BoneFrame& b = hand.world.bones[f][k];
      const double r = b.radius / kPhalanxMeshRadius;
      out.push_back({prefix + "/" + finger_name(static_cast<Finger>(f)) + "/" + bone_name(kinds[k]),
                     "hand_phalanx.glb", b.X, Vector3d(b.length, r, r), hand.params.skin, std::nullopt});
    }
  }
  return out;
}

}  // namespace sim
