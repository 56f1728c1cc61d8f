#include "perception/hand_draws.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace perception {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = M_PI / 180.0;

// approximately standard normal: the sum of 12 uniforms less 6 (portable: no libm)
double gauss(pil::Rng& rng) {
  double s = -6.0;
  for (int i = 0; i < 12; ++i) s += rng.uniform();
  return s;
}

}  // namespace

sim::HandParams draw_hand_params(pil::Rng& rng, bool right) {
  // skin tones from light to dark; a user's lies between two neighbours
  static const Vector3d kTones[] = {{0.96, 0.80, 0.69}, {0.89, 0.69, 0.56}, {0.78, 0.57, 0.43},
                                    {0.62, 0.43, 0.31}, {0.45, 0.30, 0.21}, {0.33, 0.22, 0.16}};
  constexpr int kSteps = static_cast<int>(std::size(kTones)) - 1;
  sim::HandParams p;
  p.right = right;
  p.length = rng.uniform(0.18, 0.20);
  const double t = rng.uniform() * kSteps;
  const int k = std::min(static_cast<int>(t), kSteps - 1);
  p.skin = kTones[k] + (t - k) * (kTones[k + 1] - kTones[k]);
  for (int c = 0; c < 3; ++c)
    p.skin[c] = std::clamp(p.skin[c] + rng.uniform(-0.02, 0.02), 0.0, 1.0);
  p.wrist_offset = Vector3d(rng.uniform(-6, 6), rng.uniform(-10, 10), rng.uniform(-6, 6)) * kDeg;
  p.pose_noise = rng.uniform(0.01, 0.04);
  return p;
}

sim::HandJoints noisy_joints(sim::Gesture g, double sigma, pil::Rng& rng) {
  if (!(sigma >= 0)) throw std::invalid_argument("hand: pose noise must be >= 0");
  sim::HandJoints q = sim::gesture_joints(g);
  for (int j = 0; j < sim::kHandJoints; ++j) {
    const double n = gauss(rng);  // always drawn, so a stream's use does not depend on q
    if (j < 16 && j % 4 == sim::kDip)
      q[j] = q[j - 1] * 2.0 / 3.0 + 0.5 * sigma * n;  // the PIP (j - 1) already has its noise
    else
      q[j] += sigma * n;
  }
  return sim::clamp_joints(q);
}

sim::PosedHand pose_gesture(const sim::GestureRequest& req, const sim::HandParams& params,
                            pil::Rng& noise) {
  sim::check_hand_params(params);
  return sim::pose_gesture(req, params, noisy_joints(req.gesture, params.pose_noise, noise));
}

}  // namespace perception
