// The random part of the virtual user's hand: who the user is (hand length, skin tone, wrist
// habits, how much the pose varies) and the noise of each pose, drawn from the episode's
// seed (pil::Rng: uniforms only, no libm in the draws, so the same seed gives the same hand
// bit for bit on one platform). sim/human_hand.h is the deterministic model they feed.
#pragma once

#include "pil/rng.h"
#include "sim/human_hand.h"

namespace perception {

// a user's hand drawn from rng: length in [0.18, 0.20], a skin tone on a light-to-dark ramp,
// wrist offsets (flexion and roll within +-6 deg, deviation within +-10 deg), pose noise in
// [0.01, 0.04) rad; always the same number of draws
sim::HandParams draw_hand_params(pil::Rng& rng, bool right = true);

// nominal angles + Gaussian noise of std dev `sigma` (Irwin-Hall, 12 uniforms per joint), the
// DIPs kept at 2/3 of their PIPs (plus half the noise), clamped to the limits
sim::HandJoints noisy_joints(sim::Gesture g, double sigma, pil::Rng& rng);

// sim::pose_gesture with the joints noisy_joints draws (params.pose_noise)
sim::PosedHand pose_gesture(const sim::GestureRequest& req, const sim::HandParams& params,
                            pil::Rng& noise);

}  // namespace perception
