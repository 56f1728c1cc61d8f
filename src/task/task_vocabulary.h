// The table-assembly task's reading of the vocabulary: what each action does to the hand
// and the arm. pil/ knows actions only by name; the task knows their effects, and so which
// are redundant (pil-spec.md, "Redundant actions are never offered").
#pragma once

#include <vector>

#include "pil/vocabulary.h"

namespace task {

enum class Move { none, object, human, location };
enum class HandOp { none, open, close };

// An action moves the arm (or not), then opens or closes the hand (or not). The user
// study's merged actions (section 4.3) do both: object = reach and close.
struct ActionEffect {
  Move move = Move::none;
  HandOp hand = HandOp::none;
  bool operator==(const ActionEffect&) const = default;
};

const char* move_name(Move m);
const char* hand_op_name(HandOp h);

class TaskVocabulary {
 public:
  // validates: every action has an effect, no two actions share one, initial in range
  TaskVocabulary(pil::Vocabulary vocab, std::vector<ActionEffect> effects, int initial_action);

  // section 2.1: open, close, object, human, location
  static TaskVocabulary paper();
  // section 4.3: close merged into object, open into human and location
  static TaskVocabulary merged();

  const pil::Vocabulary& vocab() const { return vocab_; }
  const ActionEffect& effect(int a) const { return effects_.at(a); }
  // a_0: the action the robot is taken to have just done at the start (open, section 2.2)
  int initial_action() const { return initial_; }
  // the action with exactly this effect, or -1
  int find_effect(ActionEffect e) const;

 private:
  pil::Vocabulary vocab_;
  std::vector<ActionEffect> effects_;
  int initial_;
};

}  // namespace task
