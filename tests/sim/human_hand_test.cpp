// The virtual user's hand (src/sim/human_hand.h): the 20-joint model of robin-facts.md ("The
// human hand for gestures"), its limits and bone lengths, the six gestures' poses and
// orientations, per-user variation and determinism, and its bodies in a SimWorld snapshot.
#include "sim/human_hand.h"

#include "perception/hand_draws.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "robot/robot_model.h"
#include "sim/sim_world.h"

namespace {

using Eigen::Vector3d;
using sim::Finger;
using sim::Gesture;

constexpr double kDeg = M_PI / 180.0;
const Vector3d kViewer(0.15, 0.0, 1.6);  // about where Robin's head camera is
const Vector3d kPalm(1.2, 0.1, 1.0);     // the user's hand, across the table

Gesture gesture(int g) { return static_cast<Gesture>(g); }

sim::GestureRequest request(Gesture g, std::optional<Vector3d> target = std::nullopt) {
  sim::GestureRequest r;
  r.gesture = g;
  r.palm_centre = kPalm;
  r.viewer = kViewer;
  if (g == Gesture::pointing) r.target = target.value_or(Vector3d(0.6, 0.4, 0.75));
  return r;
}

sim::HandParams user(std::uint64_t seed, bool right = true) {
  pil::Rng rng = pil::Rng::derive(seed, "hand");
  return perception::draw_hand_params(rng, right);
}

double mean_tip_to_palm(const sim::HandShape& s) {
  double d = 0;
  for (int f = 1; f < sim::kFingers; ++f) d += (s.tip[f] - s.palm_centre).norm();
  return d / 4;
}

// distance of p from the ray o + t d, t >= 0
double ray_distance(const Vector3d& o, const Vector3d& d, const Vector3d& p) {
  const double t = std::max(0.0, (p - o).dot(d));
  return (o + t * d - p).norm();
}

TEST(HumanHand, TwentyJointsWithNamesAndLimits) {
  std::set<std::string> names;
  for (int j = 0; j < sim::kHandJoints; ++j) {
    names.insert(sim::hand_joint_name(j));
    EXPECT_LT(sim::hand_joint_limit(j).lo, sim::hand_joint_limit(j).hi);
  }
  EXPECT_EQ(names.size(), 20u);
  // robin-facts.md's limits
  auto lim = [](Finger f, int k) { return sim::hand_joint_limit(sim::finger_joint(f, k)); };
  EXPECT_NEAR(lim(Finger::ring, sim::kMcpFlexion).hi, 90 * kDeg, 1e-12);
  EXPECT_NEAR(lim(Finger::index, sim::kMcpAbduction).lo, -15 * kDeg, 1e-12);
  EXPECT_NEAR(lim(Finger::index, sim::kMcpAbduction).hi, 42 * kDeg, 1e-12);
  EXPECT_NEAR(lim(Finger::middle, sim::kPip).hi, 100 * kDeg, 1e-12);
  EXPECT_NEAR(lim(Finger::little, sim::kDip).lo, -10 * kDeg, 1e-12);
  EXPECT_NEAR(sim::hand_joint_limit(sim::kThumbIp).lo, -15 * kDeg, 1e-12);
  EXPECT_NEAR(sim::hand_joint_limit(sim::kThumbIp).hi, 80 * kDeg, 1e-12);
  EXPECT_STREQ(sim::hand_joint_name(sim::finger_joint(Finger::middle, sim::kPip)), "middle_pip");
}

TEST(HumanHand, JointLimitsHoldForEveryGestureAndNoise) {
  for (int g = 0; g < sim::kGestures; ++g) {
    for (double sigma : {0.0, 0.05, 0.5}) {
      pil::Rng rng(17 + g);
      for (int k = 0; k < 50; ++k) {
        const sim::HandJoints q = perception::noisy_joints(gesture(g), sigma, rng);
        for (int j = 0; j < sim::kHandJoints; ++j) {
          EXPECT_GE(q[j], sim::hand_joint_limit(j).lo) << sim::hand_joint_name(j);
          EXPECT_LE(q[j], sim::hand_joint_limit(j).hi) << sim::hand_joint_name(j);
        }
      }
    }
    // nominal: DIP = 2/3 PIP
    const sim::HandJoints q = sim::gesture_joints(gesture(g));
    for (int f = 1; f < sim::kFingers; ++f)
      EXPECT_NEAR(q[sim::finger_joint(Finger(f), sim::kDip)],
                  q[sim::finger_joint(Finger(f), sim::kPip)] * 2 / 3, 1e-12);
  }
  // out-of-range angles are clamped, and the posed hand uses the clamped ones
  sim::HandJoints q{};
  q.fill(5.0);
  const sim::PosedHand h = sim::pose_gesture(request(Gesture::grasp), sim::HandParams{}, q);
  for (int j = 0; j < sim::kHandJoints; ++j)
    EXPECT_DOUBLE_EQ(h.q[j], sim::hand_joint_limit(j).hi) << sim::hand_joint_name(j);
}

TEST(HumanHand, NanRaisesNamingTheJoint) {
  sim::HandJoints q = sim::gesture_joints(Gesture::give_me);
  q[sim::finger_joint(Finger::ring, sim::kDip)] = std::nan("");
  try {
    sim::clamp_joints(q);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ring_dip"), std::string::npos) << e.what();
  }
  q = sim::gesture_joints(Gesture::give_me);
  q[sim::kThumbIp] = std::nan("");
  EXPECT_THROW(sim::hand_shape(sim::HandParams{}, q), std::invalid_argument);
  try {
    sim::pose_gesture(request(Gesture::give_me), sim::HandParams{}, q);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thumb_ip"), std::string::npos) << e.what();
  }
  pil::Rng rng(1);
  sim::GestureRequest r = request(Gesture::pointing);
  r.target->y() = std::nan("");
  EXPECT_THROW(perception::pose_gesture(r, sim::HandParams{}, rng), std::invalid_argument);
  r = request(Gesture::give_me);
  r.palm_centre.x() = std::nan("");
  EXPECT_THROW(perception::pose_gesture(r, sim::HandParams{}, rng), std::invalid_argument);
  sim::HandParams p;
  p.length = std::nan("");
  EXPECT_THROW(perception::pose_gesture(request(Gesture::give_me), p, rng), std::invalid_argument);
  p = sim::HandParams{};
  p.pose_noise = std::nan("");
  EXPECT_THROW(perception::pose_gesture(request(Gesture::give_me), p, rng), std::invalid_argument);
  // pointing needs a target outside the hand
  r = request(Gesture::pointing);
  r.target.reset();
  EXPECT_THROW(perception::pose_gesture(r, sim::HandParams{}, rng), std::invalid_argument);
  r.target = kPalm + Vector3d(0.01, 0, 0);
  EXPECT_THROW(perception::pose_gesture(r, sim::HandParams{}, rng), std::invalid_argument);
}

TEST(HumanHand, BoneLengthsAreFractionsOfHandLength) {
  // robin-facts.md's fractions
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::index, sim::Bone::distal), 0.097);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::index, sim::Bone::middle), 0.143);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::middle, sim::Bone::distal), 0.108);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::middle, sim::Bone::middle), 0.170);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::middle, sim::Bone::metacarpal), 0.373);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::ring, sim::Bone::distal), 0.107);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::ring, sim::Bone::middle), 0.165);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::little, sim::Bone::distal), 0.093);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::little, sim::Bone::middle), 0.117);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::thumb, sim::Bone::distal), 0.158);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::thumb, sim::Bone::proximal), 0.196);
  EXPECT_DOUBLE_EQ(sim::bone_fraction(Finger::thumb, sim::Bone::metacarpal), 0.251);

  for (bool right : {true, false}) {
    for (int g = 0; g < sim::kGestures; ++g) {
      sim::HandParams p;
      p.length = 0.185;
      p.right = right;
      pil::Rng rng(3);
      const sim::HandShape s = sim::hand_shape(p, perception::noisy_joints(gesture(g), 0.05, rng));
      for (int f = 0; f < sim::kFingers; ++f) {
        const Finger fi = static_cast<Finger>(f);
        const sim::Bone drawn[3] = {f == 0 ? sim::Bone::metacarpal : sim::Bone::proximal,
                                    f == 0 ? sim::Bone::proximal : sim::Bone::middle,
                                    sim::Bone::distal};
        EXPECT_NEAR((s.mcp[f] - s.base[f]).norm(),
                    sim::bone_fraction(fi, sim::Bone::metacarpal) * p.length, 1e-12);
        // joint to joint along the drawn bones, up to the tip
        EXPECT_LT((s.bones[f][0].X.translation() - (f == 0 ? s.base[f] : s.mcp[f])).norm(), 1e-12);
        for (int k = 0; k < 3; ++k) {
          const double want = sim::bone_fraction(fi, drawn[k]) * p.length;
          EXPECT_NEAR(s.bones[f][k].length, want, 1e-12);
          const Vector3d next = k < 2 ? s.bones[f][k + 1].X.translation() : s.tip[f];
          EXPECT_NEAR((next - s.bones[f][k].X.translation()).norm(), want, 1e-12)
              << sim::finger_name(fi) << " " << sim::bone_name(drawn[k]);
          // the bone's x axis runs along it
          EXPECT_LT((s.bones[f][k].X * Vector3d(want, 0, 0) - next).norm(), 1e-12);
        }
      }
      // a right hand's thumb is on +y of H, a left hand's on -y
      EXPECT_GT((right ? 1 : -1) * s.base[0].y(), 0.02);
      EXPECT_GT((right ? 1 : -1) * s.mcp[1].y(), 0.02);  // the index beside it
    }
  }
}

TEST(HumanHand, PointingRayHitsTheTarget) {
  const std::vector<Vector3d> targets = {{0.45, 0.50, 0.76},  {0.45, -0.40, 0.76},
                                         {0.20, 0.0, 0.80},   {0.60, 0.90, 0.75},
                                         {1.30, -0.95, 0.40}, {0.50, 0.10, 1.90}};
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const sim::HandParams p = user(seed, seed % 3 != 0);
    pil::Rng noise = pil::Rng::derive(seed, "hand_pose");
    for (const Vector3d& t : targets) {
      EXPECT_GT((t - kPalm).norm(), 0.7);
      const sim::PosedHand h = perception::pose_gesture(request(Gesture::pointing, t), p, noise);
      EXPECT_LT(ray_distance(h.world.index_ray_origin, h.world.index_ray_dir, t), 1e-3)
          << "seed " << seed << " target " << t.transpose();
      // the ray is the index finger's: from its MCP through its tip
      EXPECT_NEAR(h.world.index_ray_dir.dot((h.world.tip[1] - h.world.mcp[1]).normalized()), 1.0,
                  1e-12);
      // the palm centre is where it was asked for
      EXPECT_LT((h.world.palm_centre - kPalm).norm(), 1e-12);
      // the index is extended, the other fingers curled in
      EXPECT_GT((h.world.tip[1] - h.world.palm_centre).norm(), 0.11);
      for (int f = 2; f < sim::kFingers; ++f)
        EXPECT_LT((h.world.tip[f] - h.world.palm_centre).norm(), 0.06);
    }
  }
}

TEST(HumanHand, GiveMePalmFacesUp) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::HandParams p = user(seed, seed % 2 == 0);
    pil::Rng noise = pil::Rng::derive(seed, "hand_pose");
    const sim::PosedHand h = perception::pose_gesture(request(Gesture::give_me), p, noise);
    EXPECT_GT(h.world.palm_normal.z(), std::cos(15 * kDeg)) << "seed " << seed;
    EXPECT_LT((h.world.palm_centre - kPalm).norm(), 1e-12);
    // the fingers point towards the viewer
    const Vector3d fingers = h.X_WH.linear().col(0);
    EXPECT_GT(fingers.dot((kViewer - kPalm).normalized()), 0.5);
  }
}

TEST(HumanHand, ThumbUpAndDown) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::HandParams p = user(seed, seed % 2 == 0);
    pil::Rng noise = pil::Rng::derive(seed, "hand_pose");
    const sim::PosedHand up = perception::pose_gesture(request(Gesture::thumb_up), p, noise);
    const sim::PosedHand down = perception::pose_gesture(request(Gesture::thumb_down), p, noise);
    for (const auto* h : {&up, &down}) {
      const double sign = h == &up ? 1 : -1;
      const sim::HandShape& s = h->world;
      EXPECT_GT(sign * (s.tip[0].z() - s.base[0].z()), 0.04) << "seed " << seed;
      EXPECT_GT(sign * (s.tip[0].z() - s.mcp[0].z()), 0.04) << "seed " << seed;
      EXPECT_GT(sign * s.thumb_dir.z(), std::cos(20 * kDeg));
      // the thumb's tip is the hand's top (bottom) point
      for (int f = 1; f < sim::kFingers; ++f) EXPECT_GT(sign * (s.tip[0].z() - s.tip[f].z()), 0);
    }
  }
}

TEST(HumanHand, SameSeedSameHandDifferentSeedsDiffer) {
  auto posed = [](std::uint64_t seed, Gesture g) {
    const sim::HandParams p = user(seed);
    pil::Rng noise = pil::Rng::derive(seed, "hand_pose");
    return sim::hand_bodies(perception::pose_gesture(request(g), p, noise));
  };
  auto same = [](const std::vector<sim::BodyPose>& a, const std::vector<sim::BodyPose>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].name != b[i].name || a[i].mesh != b[i].mesh ||
          a[i].X_WB.matrix() != b[i].X_WB.matrix() || a[i].scale != b[i].scale ||
          a[i].colour != b[i].colour)
        return false;
    return true;
  };
  for (int g = 0; g < sim::kGestures; ++g) {
    EXPECT_TRUE(same(posed(7, gesture(g)), posed(7, gesture(g)))) << g;
    EXPECT_FALSE(same(posed(7, gesture(g)), posed(8, gesture(g)))) << g;
  }
  const sim::HandParams a = user(7), b = user(7), c = user(8);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.skin, b.skin);
  EXPECT_EQ(a.wrist_offset, b.wrist_offset);
  EXPECT_EQ(a.pose_noise, b.pose_noise);
  EXPECT_NE(a.length, c.length);
  EXPECT_NE(a.skin, c.skin);
  // the drawn parameters stay in their ranges
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const sim::HandParams p = user(seed);
    EXPECT_GE(p.length, 0.18);
    EXPECT_LT(p.length, 0.20);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.skin[k], 0);
      EXPECT_LE(p.skin[k], 1);
    }
    EXPECT_GE(p.skin.x(), p.skin.z());  // a skin tone: red over blue
    EXPECT_LE(p.wrist_offset.cwiseAbs().maxCoeff(), 10 * kDeg);
    EXPECT_GE(p.pose_noise, 0.01);
    EXPECT_LT(p.pose_noise, 0.04);
    EXPECT_NO_THROW(sim::check_hand_params(p));
  }
}

TEST(HumanHand, GesturesAreGeometricallyDistinct) {
  const sim::HandParams p;  // no noise, no wrist offsets
  auto shape = [&](Gesture g) { return sim::hand_shape(p, sim::gesture_joints(g)); };
  const sim::HandShape point = shape(Gesture::pointing), give = shape(Gesture::give_me),
                       grasp = shape(Gesture::grasp), release = shape(Gesture::release),
                       fist = shape(Gesture::thumb_up);
  // grasp closes the fingers, release opens them
  EXPECT_GT(mean_tip_to_palm(release) - mean_tip_to_palm(grasp), 0.03);
  EXPECT_GT(mean_tip_to_palm(grasp) - mean_tip_to_palm(fist), 0.03);
  // release spreads the fingers, give_me holds them together
  auto spread = [](const sim::HandShape& s) { return (s.tip[1] - s.tip[4]).norm(); };
  EXPECT_GT(spread(release) - spread(give), 0.04);
  // pointing: only the index is out
  EXPECT_GT((point.tip[1] - point.palm_centre).norm() - (fist.tip[1] - fist.palm_centre).norm(),
            0.07);
  // the thumb is out in thumb_up, tucked in pointing
  EXPECT_GT((fist.tip[0] - fist.palm_centre).norm() - (point.tip[0] - point.palm_centre).norm(),
            0.02);
  // the same fist, turned: the thumb points opposite ways in the world
  pil::Rng noise(5);
  const sim::PosedHand up = perception::pose_gesture(request(Gesture::thumb_up), p, noise);
  const sim::PosedHand down = perception::pose_gesture(request(Gesture::thumb_down), p, noise);
  EXPECT_LT(up.world.thumb_dir.dot(down.world.thumb_dir), -0.99);
  // release: the palm faces the viewer; grasp: the thumb's side; the fingers up as far as
  // that allows
  const Vector3d view = (kViewer - kPalm).normalized();
  for (Gesture g : {Gesture::grasp, Gesture::release}) {
    const sim::PosedHand h = perception::pose_gesture(request(g), p, noise);
    const Vector3d towards = g == Gesture::release ? h.world.palm_normal : h.X_WH.linear().col(1);
    EXPECT_GT(towards.dot(view), 0.999);
    EXPECT_NEAR(h.X_WH.linear().col(0).z(), std::sqrt(1 - view.z() * view.z()), 1e-9);
  }
}

TEST(HumanHand, BodiesForTheRenderer) {
  const sim::HandParams p = user(11);
  pil::Rng noise(2);
  const sim::PosedHand h = perception::pose_gesture(request(Gesture::grasp), p, noise);
  const std::vector<sim::BodyPose> bodies = sim::hand_bodies(h);
  ASSERT_EQ(bodies.size(), 16u);  // the palm and 15 phalanges (docs/meshes.md)
  EXPECT_EQ(bodies[0].name, "user_hand/palm");
  EXPECT_EQ(bodies[0].mesh, "hand_palm_round.glb");
  EXPECT_TRUE(bodies[0].X_WB.isApprox(h.X_WH));
  EXPECT_NEAR(bodies[0].scale.x(), p.length / 0.19, 1e-12);
  std::set<std::string> names;
  for (const sim::BodyPose& b : bodies) {
    names.insert(b.name);
    ASSERT_TRUE(b.colour.has_value());
    EXPECT_EQ(*b.colour, p.skin);
    EXPECT_NEAR(b.X_WB.linear().determinant(), 1.0, 1e-9) << b.name;
  }
  EXPECT_EQ(names.size(), 16u);
  EXPECT_TRUE(names.count("user_hand/index/proximal"));
  EXPECT_TRUE(names.count("user_hand/thumb/metacarpal"));
  EXPECT_TRUE(names.count("user_hand/little/distal"));
  // a phalanx: x scaled by its length, y and z by radius / 0.08; the unit mesh's far end
  // (x = 1) lands on the next joint
  const sim::BodyPose& idx_distal = bodies[1 + 3 * 1 + 2];
  EXPECT_EQ(idx_distal.name, "user_hand/index/distal");
  EXPECT_EQ(idx_distal.mesh, "hand_phalanx.glb");
  const Vector3d far = idx_distal.X_WB * Vector3d(idx_distal.scale.x(), 0, 0);
  EXPECT_LT((far - h.world.tip[1]).norm(), 1e-12);
  EXPECT_NEAR(idx_distal.scale.x(), 0.097 * p.length, 1e-12);
  EXPECT_NEAR(idx_distal.scale.y(), idx_distal.scale.z(), 1e-15);
  EXPECT_GT(idx_distal.scale.y() * 0.08, 0.005);  // a radius of 5 to 12 mm
  EXPECT_LT(idx_distal.scale.y() * 0.08, 0.012);
  EXPECT_EQ(sim::hand_bodies(h, "hand2")[5].name.rfind("hand2/", 0), 0u);
}

TEST(HumanHand, GestureNames) {
  for (int g = 0; g < sim::kGestures; ++g)
    EXPECT_EQ(sim::gesture_from_name(sim::gesture_name(gesture(g))), gesture(g));
  EXPECT_FALSE(sim::gesture_from_name("wave").has_value());
}

TEST(HumanHand, SnapshotDrawsTheShapeInPlaceOfThePalm) {
  const robot::RobotModel model =
      robot::RobotModel::load(std::string(PILSIM_SOURCE_DIR) + "/assets/robots/robin.urdf");
  sim::SimWorld w(model, sim::SceneSpec{}, PILSIM_SOURCE_DIR);
  auto count = [](const std::vector<sim::BodyPose>& v, const std::string& prefix) {
    int n = 0;
    for (const auto& b : v) n += b.name.rfind(prefix, 0) == 0;
    return n;
  };
  const auto before = w.snapshot();
  EXPECT_EQ(count(before, "user_hand"), 1);
  pil::Rng noise(1);
  const auto bodies =
      sim::hand_bodies(perception::pose_gesture(request(Gesture::thumb_up), user(3), noise));
  w.set_user_hand_shape(bodies);
  const auto with = w.snapshot();
  EXPECT_EQ(with.size(), before.size() - 1 + bodies.size());
  EXPECT_EQ(count(with, "user_hand/"), 16);
  for (const auto& b : with) EXPECT_NE(b.name, "user_hand");
  const std::string json = w.snapshot_json("x");
  w.set_user_hand_shape(std::nullopt);
  EXPECT_EQ(count(w.snapshot(), "user_hand"), 1);
  EXPECT_EQ(w.snapshot_json("x"), json);  // state.jsonl is not changed by the drawing
}

}  // namespace
