#include "task/task_vocabulary.h"

#include <stdexcept>

namespace task {

const char* move_name(Move m) {
  switch (m) {
    case Move::none:
      return "none";
    case Move::object:
      return "object";
    case Move::human:
      return "human";
    case Move::location:
      return "location";
  }
  return "?";
}

const char* hand_op_name(HandOp h) {
  switch (h) {
    case HandOp::none:
      return "none";
    case HandOp::open:
      return "open";
    case HandOp::close:
      return "close";
  }
  return "?";
}

TaskVocabulary::TaskVocabulary(pil::Vocabulary vocab, std::vector<ActionEffect> effects,
                               int initial_action)
    : vocab_(std::move(vocab)), effects_(std::move(effects)), initial_(initial_action) {
  if (static_cast<int>(effects_.size()) != vocab_.num_actions())
    throw std::invalid_argument("actions: every action needs an effect");
  for (size_t i = 0; i < effects_.size(); ++i) {
    if (effects_[i].move == Move::none && effects_[i].hand == HandOp::none)
      throw std::invalid_argument("actions: '" + vocab_.action(static_cast<int>(i)) +
                                  "' neither moves nor opens or closes the hand");
    for (size_t j = 0; j < i; ++j)
      if (effects_[i] == effects_[j])
        throw std::invalid_argument("actions: '" + vocab_.action(static_cast<int>(i)) + "' and '" +
                                    vocab_.action(static_cast<int>(j)) + "' have the same effect");
  }
  if (initial_ < 0 || initial_ >= vocab_.num_actions())
    throw std::invalid_argument("initial_action: not an action of the vocabulary");
}

TaskVocabulary TaskVocabulary::paper() {
  return TaskVocabulary(pil::Vocabulary::paper(),
                        {{Move::none, HandOp::open},
                         {Move::none, HandOp::close},
                         {Move::object, HandOp::none},
                         {Move::human, HandOp::none},
                         {Move::location, HandOp::none}},
                        0);
}

TaskVocabulary TaskVocabulary::merged() {
  pil::Vocabulary v({"pointing", "give_me", "grasp", "release"}, "thumb_up", "thumb_down",
                    {"object", "human", "location"}, {"hand", "object", "palm", "position", "face"},
                    {1, 2, 3}, 4, {"free", "occupied"}, 1);
  return TaskVocabulary(
      std::move(v),
      {{Move::object, HandOp::close}, {Move::human, HandOp::open}, {Move::location, HandOp::open}},
      1);
}

int TaskVocabulary::find_effect(ActionEffect e) const {
  for (size_t i = 0; i < effects_.size(); ++i)
    if (effects_[i] == e) return static_cast<int>(i);
  return -1;
}

}  // namespace task
