// A virtual user (section 4.1's simulated partner): the meaning it gives each gesture, how
// it wants each leg delivered, when it relies on the robot to predict, how it deviates,
// its feedback habits and its busy periods. Every draw comes from its own seeded stream.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <tuple>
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
  // chance, at a ready window where the user would let the robot go on, that it changes
  // the current leg's delivery instead (and shows the gesture for the other one)
  double deviation_prob = 0.0;
  // chance of a thumb_up when the announced action is the one wanted (else silence, also ok)
  double thumb_up_when_right = 0.1;
  // chance of a thumb_down when the announced action is not wanted (else silence)
  double thumb_down_when_wrong = 1.0;
  // chance that the user stays silent when its own experience says the robot will propose
  // the wanted action by itself (section 3.3's proactive step)
  double trust = 1.0;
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

  // a ready window, the user free: stay silent and let the robot go on? Applies the
  // deviation habit, which may change `intent` (the user then shows its gesture).
  bool relies_on_robot(Intent& intent, const task::TableAssembly& task);

  // the robot announced `action` with its gaze: thumb_up, thumb_down or silence
  std::optional<task::Sign> feedback_for(int action, const Intent& wanted);

  // the gesture in force for the step just settled (what the user meant)
  void settled(int gesture);
  // the robot executed an action; `effect` is what it did
  void observe_executed(int action, int a_before, int h_before, const task::Effect& effect);

  Delivery plan_for(int leg);
  const UserProfile& profile() const { return profile_; }
  // the gesture that asks for action a (-1 if none)
  int gesture_for(int action) const { return gesture_of_action_.at(action); }

 private:
  int choose_action(const task::TableAssembly& task);

  const task::TaskVocabulary& vocab_;
  UserProfile profile_;
  pil::Rng rng_;
  std::vector<int> gesture_of_action_;
  std::map<int, Delivery> plans_;
  std::map<int, bool> deviated_;
  int busy_windows_ = 0;
  // the user's own experience of what follows what: (meant g, a_t, h_t, a_{t+1}) -> gesture
  // counts, mirrored from what it showed; used to judge if the robot will predict right
  using Context = std::tuple<int, int, int, int>;
  std::map<Context, std::vector<int>> experience_;
  std::optional<Context> last_context_;
  bool recorded_ = true;
  int meant_ = -1;
};

}  // namespace user
