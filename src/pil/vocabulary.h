// The vocabularies of section 2.1 as data: gestures G, feedback F, actions A, gazes E,
// hand states H, and the pairing of each action with the gaze that announces it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pil {

// A set of actions as a bit mask (at most 64 actions).
class ActionMask {
 public:
  ActionMask() = default;
  explicit ActionMask(std::uint64_t bits) : bits_(bits) {}
  static ActionMask all(int n) { return ActionMask(n >= 64 ? ~0ull : ((1ull << n) - 1)); }

  bool has(int a) const { return (bits_ >> a) & 1u; }
  void set(int a) { bits_ |= (1ull << a); }
  void clear(int a) { bits_ &= ~(1ull << a); }
  bool empty() const { return bits_ == 0; }
  int count() const { return __builtin_popcountll(bits_); }
  std::uint64_t bits() const { return bits_; }
  ActionMask without(ActionMask o) const { return ActionMask(bits_ & ~o.bits_); }
  bool operator==(const ActionMask&) const = default;

 private:
  std::uint64_t bits_ = 0;
};

class Vocabulary {
 public:
  // Builds and validates; throws std::invalid_argument naming what is wrong.
  Vocabulary(std::vector<std::string> gestures, std::string ok_gesture, std::string not_ok_gesture,
             std::vector<std::string> actions, std::vector<std::string> gazes,
             std::vector<int> gaze_of_action, int ready_gaze, std::vector<std::string> hand_states,
             int occupied_hand_state);

  // the paper's table-assembly vocabulary (section 2.1)
  static Vocabulary paper();

  int num_gestures() const { return static_cast<int>(gestures_.size()); }
  int num_actions() const { return static_cast<int>(actions_.size()); }
  int num_gazes() const { return static_cast<int>(gazes_.size()); }
  int num_hand_states() const { return static_cast<int>(hand_states_.size()); }

  const std::string& gesture(int g) const { return gestures_.at(g); }
  const std::string& action(int a) const { return actions_.at(a); }
  const std::string& gaze(int e) const { return gazes_.at(e); }
  const std::string& hand_state(int h) const { return hand_states_.at(h); }
  const std::string& ok_gesture() const { return ok_gesture_; }
  const std::string& not_ok_gesture() const { return not_ok_gesture_; }

  const std::vector<std::string>& gestures() const { return gestures_; }
  const std::vector<std::string>& actions() const { return actions_; }
  const std::vector<std::string>& gazes() const { return gazes_; }
  const std::vector<std::string>& hand_states() const { return hand_states_; }

  // index by name, or -1
  int find_gesture(std::string_view name) const;
  int find_action(std::string_view name) const;
  int find_gaze(std::string_view name) const;
  int find_hand_state(std::string_view name) const;

  // the gaze that announces action a (the action-gaze pairing, section 2.1)
  int gaze_of(int a) const { return gaze_of_action_.at(a); }
  // the gaze that says "ready for the next gesture" (face)
  int ready_gaze() const { return ready_gaze_; }
  // the hand state that means "holding an object"
  int occupied() const { return occupied_; }
  int free_hand() const { return occupied_ == 0 ? 1 : 0; }

  bool operator==(const Vocabulary&) const = default;

 private:
  std::vector<std::string> gestures_;
  std::string ok_gesture_, not_ok_gesture_;
  std::vector<std::string> actions_;
  std::vector<std::string> gazes_;
  std::vector<int> gaze_of_action_;
  int ready_gaze_ = 0;
  std::vector<std::string> hand_states_;
  int occupied_ = 0;
};

// s_t = (g_t, a_t, h_t), section 2.2: gesture in force, last executed action, hand state.
struct State {
  int g = 0;
  int a = 0;
  int h = 0;
  bool operator==(const State&) const = default;
};

}  // namespace pil
