// A virtual user (section 4.1's simulated partner): the meaning it gives each gesture, how
// it wants each leg delivered, when it relies on the robot to predict, how it deviates,
// its feedback habits and its busy periods. Every draw comes from its own seeded stream.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <vector>

#include "pil/rng.h"
#include "task/perception.h"
#include "task/table_assembly.h"

namespace user {

enum class Delivery { palm, location };

struct UserProfile {
  // meanings[g]: the actions gesture g asks for; default: the paper's (section 2.1)
  std::vector<std::vector<int>> meanings;
  // chance that a leg goes into the palm (give_me) rather than to a pointed location
  double palm_prob = 0.5;
  // a fixed plan per leg (leg i uses plan[i % size]); empty: drawn with palm_prob
  std::vector<Delivery> plan;
  // chance, when a proactive robot goes on and announces the wanted action, that the user
  // changes the current leg's delivery instead (and shows the gesture for the other one)
  double deviation_prob = 0.0;
  // chance of a thumb_up when the announced action is the one wanted (else silence, also ok)
  double thumb_up_when_right = 0.1;
  // chance of a thumb_down when the announced action is not wanted (else silence)
  double thumb_down_when_wrong = 1.0;
  // chance that the user lets a proactive robot go on when its gaze announces the wanted
  // action (else it shows its planned gesture anyway, section 5's participant)
  double trust = 1.0;
  // chance that the user answers a proactive robot's wrong announcement by showing its own
  // gesture, which stands (table 1, row 13 after row 12), rather than with thumb_down
  double gesture_when_wrong = 1.0;
  // naive users (section 4.3): chance, per executed action, that the user shows its next
  // gesture while the robot is still busy with the action (counted, not acted on) ...
  double early_gesture_prob = 0.0;
  // ... and chance that a shown instruction gesture is outside the camera's view or too
  // brief to be detected (counted, not detected, shown again)
  double unseen_prob = 0.0;
  // chance to miss a ready window, and windows missed after each delivery (attaching a leg)
  double busy_prob = 0.0;
  int busy_after_delivery = 0;
  double busy_s = 4.0;  // how long a busy period lasts
  // the physical world: where the user holds out its open hand for a handover, as an offset
  // (x, y, z in metres) from the scene's nominal handover point; nullopt: drawn from the
  // episode's seed within +-5 cm across and -2..+3 cm up (every user has its own habit)
  std::optional<std::array<double, 3>> handover_offset_m;
  // and how far each handover's palm strays from that spot, uniformly in each axis (m)
  double handover_spread_m = 0.01;
};

// the paper's meanings: pointing -> object, location; give_me -> human; grasp -> close;
// release -> open (for vocabularies that have these names)
std::vector<std::vector<int>> paper_meanings(const task::TaskVocabulary& v);

// checks a profile against the vocabulary; throws std::invalid_argument naming the field
void validate(const UserProfile& p, const task::TaskVocabulary& v);

// what the user wants now
struct Intent {
  int action = -1;  // the wanted next action
  task::Sign sign;  // the gesture that asks for it, with its target
};

class VirtualUser {
 public:
  VirtualUser(const task::TaskVocabulary& vocab, UserProfile profile, pil::Rng rng);

  // the action the user wants next, and the gesture that asks for it
  Intent intent(const task::TableAssembly& task);

  // a ready window opens: is the user busy (it misses the window)?
  bool busy_now();
  // seconds until a busy user looks up again
  double busy_s() const { return profile_.busy_s; }

  // a proactive robot went on without waiting and announces `action` with its gaze: does
  // the user, watching, show its gesture (true) or answer with feedback (false)? Applies
  // the deviation habit, which may change `intent` (the user then shows its gesture).
  bool speaks_up(int action, Intent& intent, const task::TableAssembly& task);
  // naive habits (section 4.3): a gesture shown while the robot is busy with an action, and
  // a gesture shown where or so briefly that it is not detected
  // (a habit at 0 draws nothing, so a user without it meets the same draws as before)
  bool gestures_early() { return habit(profile_.early_gesture_prob); }
  bool shows_unseen() { return habit(profile_.unseen_prob); }

  // the robot announced `action` with its gaze: thumb_up, thumb_down or silence
  std::optional<task::Sign> feedback_for(int action, const Intent& wanted);

  // the robot executed an action; `effect` is what it did
  void observe_executed(const task::Effect& effect);
  // the robot could not carry out `action` (a world fault): a user whose leg could not be put
  // down at a location (the spot is taken, out of reach) takes it into the palm instead, and
  // one whose palm the robot could not reach has it put down at a location
  void observe_failed(int action, const task::TableAssembly& task);

  Delivery plan_for(int leg);
  const UserProfile& profile() const { return profile_; }
  // the gesture that asks for action a (-1 if none)
  int gesture_for(int action) const { return gesture_of_action_.at(action); }

 private:
  int choose_action(const task::TableAssembly& task);
  bool habit(double p) { return p > 0.0 && rng_.bernoulli(p); }

  const task::TaskVocabulary& vocab_;
  UserProfile profile_;
  pil::Rng rng_;
  std::vector<int> gesture_of_action_;
  std::map<int, Delivery> plans_;
  std::map<int, bool> deviated_;
  int busy_windows_ = 0;
};

}  // namespace user
