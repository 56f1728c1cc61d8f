#include "pil/vocabulary.h"

#include <set>
#include <stdexcept>

namespace pil {
namespace {

int find(const std::vector<std::string>& names, std::string_view name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

void check_names(const std::vector<std::string>& names, const char* what, size_t max) {
  if (names.empty())
    throw std::invalid_argument(std::string(what) + ": expected at least one name");
  if (names.size() > max)
    throw std::invalid_argument(std::string(what) + ": at most " + std::to_string(max) + " names");
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (n.empty()) throw std::invalid_argument(std::string(what) + ": empty name");
    if (!seen.insert(n).second)
      throw std::invalid_argument(std::string(what) + ": duplicate name '" + n + "'");
  }
}

}  // namespace

Vocabulary::Vocabulary(std::vector<std::string> gestures, std::string ok_gesture,
                       std::string not_ok_gesture, std::vector<std::string> actions,
                       std::vector<std::string> gazes, std::vector<int> gaze_of_action,
                       int ready_gaze, std::vector<std::string> hand_states,
                       int occupied_hand_state)
    : gestures_(std::move(gestures)),
      ok_gesture_(std::move(ok_gesture)),
      not_ok_gesture_(std::move(not_ok_gesture)),
      actions_(std::move(actions)),
      gazes_(std::move(gazes)),
      gaze_of_action_(std::move(gaze_of_action)),
      ready_gaze_(ready_gaze),
      hand_states_(std::move(hand_states)),
      occupied_(occupied_hand_state) {
  check_names(gestures_, "gestures", 64);
  check_names(actions_, "actions", 64);
  check_names(gazes_, "gazes", 64);
  if (hand_states_.size() != 2)
    throw std::invalid_argument("hand_states: expected exactly two (free and occupied)");
  check_names(hand_states_, "hand_states", 2);
  if (ok_gesture_.empty() || not_ok_gesture_.empty() || ok_gesture_ == not_ok_gesture_)
    throw std::invalid_argument("feedback: expected two different gesture names (ok, not ok)");
  if (find(gestures_, ok_gesture_) >= 0 || find(gestures_, not_ok_gesture_) >= 0)
    throw std::invalid_argument("feedback: a feedback gesture is also an instruction gesture");
  if (gaze_of_action_.size() != actions_.size())
    throw std::invalid_argument("actions: every action needs its gaze");
  std::set<int> used;
  for (size_t a = 0; a < actions_.size(); ++a) {
    const int e = gaze_of_action_[a];
    if (e < 0 || e >= num_gazes())
      throw std::invalid_argument("actions: gaze of '" + actions_[a] + "' is not a known gaze");
    if (e == ready_gaze)
      throw std::invalid_argument("actions: '" + actions_[a] + "' uses the ready gaze");
  }
  if (ready_gaze_ < 0 || ready_gaze_ >= num_gazes())
    throw std::invalid_argument("ready_gaze: not a known gaze");
  if (occupied_ < 0 || occupied_ > 1) throw std::invalid_argument("occupied: not a hand state");
}

Vocabulary Vocabulary::paper() {
  // G, F, A, E, H of section 2.1; hand -> open/close, object, palm -> human, position -> location
  return Vocabulary({"pointing", "give_me", "grasp", "release"}, "thumb_up", "thumb_down",
                    {"open", "close", "object", "human", "location"},
                    {"hand", "object", "palm", "position", "face"}, {0, 0, 1, 2, 3}, 4,
                    {"free", "occupied"}, 1);
}

int Vocabulary::find_gesture(std::string_view name) const { return find(gestures_, name); }
int Vocabulary::find_action(std::string_view name) const { return find(actions_, name); }
int Vocabulary::find_gaze(std::string_view name) const { return find(gazes_, name); }
int Vocabulary::find_hand_state(std::string_view name) const { return find(hand_states_, name); }

}  // namespace pil
