// PhysicalWorld: the handover: the user holds out its hand, the robot locates the palm and
// brings the leg over it.
#include "physical/physical_world.h"

#include <algorithm>
#include <cmath>
#include "physical/internal.h"

namespace physical {

using namespace detail;
using task::HandOp;
using task::Move;

Eigen::Vector3d PhysicalWorld::handover_point() const {
  return seen_palm_.value_or(sim_.scene().user_palm_handover);
}

bool PhysicalWorld::reach_palm(std::string& why, std::string& note) {
  const Eigen::Vector3d up(0, 0, options_.handover_height + options_.grasp_depth);
  // where the user likes to take this leg; a hand already held out there (the handover
  // before did not end in a release) stays where it is
  const int k = handover_stats_.handovers++;
  Eigen::Vector3d held =
      options_.user_palm ? options_.user_palm(k) : sim_.scene().user_palm_handover;
  const bool out = (sim_.user_hand().translation() - held).norm() < 0.1;
  if (out) held = sim_.user_hand().translation();
  // where the robot expects the palm: the one it saw last (it looks again below), or, when
  // it has no eyes for it (the oracle perception), where the palm is
  const Eigen::Vector3d expected = palm_eyes_ ? handover_point() : held;

  // the arm brings the leg over the expected palm and waits there, as high as it reaches up
  // to pre_handover_height: clear of the user's hand and of the head camera's line of sight
  for (const double f : {1.0, 0.6, 0.3}) {
    const Eigen::Vector3d wait =
        expected + up + Eigen::Vector3d(0, 0, f * options_.pre_handover_height);
    std::string ignored;
    if (move_hand(hand_pose_at(wait), false, {}, ignored)) break;
  }
  // the user holds out the open hand, palm up, under the leg
  if (!out) {
    const double tu = sim_.time();
    move_user_hand(held, 0.5);
    user_time_ += sim_.time() - tu;
  }
  Eigen::Vector3d palm = held;
  handing_over_ = true;  // the robot now believes the hand is held out where it locates it
  if (palm_eyes_) {
    // the robot looks before it hands over: the head turns to the expected palm and the
    // camera locates it; only what was seen goes into the handover pose
    look_at(expected);
    const std::optional<Eigen::Vector3d> seen = palm_eyes_(held, expected);
    palm = expected;
    if (seen && (*seen - expected).norm() <= options_.palm_search_m) {
      palm = *seen;
      seen_palm_ = palm;
      ++handover_stats_.palms_seen;
      const double err = (palm - held).norm();  // evaluation only
      handover_stats_.palm_error_sum_m += err;
      handover_stats_.palm_error_max_m = std::max(handover_stats_.palm_error_max_m, err);
    } else {
      ++handover_stats_.palms_missed;
      note = seen ? "the palm was seen too far from where it was expected: handed over there"
                  : "the palm was not seen: handed over where it was expected";
    }
  }
  // a fault: what the robot saw is off by a few centimetres, in a direction of its own
  if (const double e = options_.faults.handover_error_m; e > 0.0) {
    const double a = fault_rng_.uniform(0.0, 2.0 * kPi), r = e * fault_rng_.uniform(0.5, 1.0);
    palm += Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
  }
  palm_estimate_ = palm;
  // and lowers the leg onto it
  return move_hand(hand_pose_at(palm + up), false, {}, why);
}

Eigen::Isometry3d PhysicalWorld::believed_hand() const {
  if (!palm_eyes_) return sim_.user_hand();  // the oracle: an ideal sensor
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = handing_over_ ? palm_estimate_ : sim_.scene().user_hand_rest;
  return X;
}

bool PhysicalWorld::within_reach_of_palm(int leg) const {
  // the palm's centre near the leg's axis (the segment between its ends), the leg on the palm
  const Eigen::Isometry3d L = sim_.leg_pose(leg);
  const Eigen::Vector3d c = sim_.user_hand().translation(), a = L.linear().col(2);
  const double half = sim_.scene().leg_length / 2;
  const double t = std::clamp((c - L.translation()).dot(a), -half, half);
  const Eigen::Vector3d nearest = L.translation() + t * a;
  return (nearest - c).norm() <= options_.user_reach_m + sim_.scene().leg_radius +
                                     sim::kPalmHalfThickness;
}

task::Release PhysicalWorld::hand_over(int leg) {
  // a fault: the user's palm moves away just as the robot lets go
  if (options_.faults.palm_away_prob > 0.0 &&
      fault_rng_.uniform() < options_.faults.palm_away_prob) {
    const double a = fault_rng_.uniform(0.0, 2.0 * kPi);
    const Eigen::Vector3d to = sim_.user_hand().translation() +
                               options_.faults.palm_away_m *
                                   Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    ++outcome_stats_.palms_moved_away;
    const double tu = sim_.time();
    move_user_hand(to, 0.25);
    user_time_ += sim_.time() - tu;
  }
  // the robot opens its hand: the leg is free, and the user's hand closes on it once it lies
  // on the palm within the fingers' reach
  sim_.detach_from_robot();
  bool taken = false;
  auto take = [&] {
    if (taken || !sim_.leg_touches_user_hand(leg) || !within_reach_of_palm(leg)) return;
    sim_.carry_with_user_hand(leg);
    taken = true;
  };
  run_fingers(kOpenProximal, kOpenDistal, false, -1, take);
  const long n = std::lround(options_.take_window_s / sim_.dt());
  for (long s = 0; s < n && !taken; ++s) {
    sim_.step();
    take();
  }
  handing_over_ = false;
  if (taken) return {task::Release::Kind::delivered, ""};
  ++outcome_stats_.handovers_failed;
  // the palm the robot saw last may be where the hand was not (a palm seen a few
  // centimetres off): the next handover looks for it where the user holds it out, not there
  // again, or a palm once seen wrong and not seen since is missed at every try after
  seen_palm_.reset();
  // the user's hand, empty, goes back to rest; the leg lies where it fell
  const double t1 = sim_.time();
  move_user_hand(sim_.scene().user_hand_rest, 0.4);
  user_time_ += sim_.time() - t1;
  return where_it_fell(leg, "handover failed, the user's hand did not close on it");
}

}  // namespace physical
